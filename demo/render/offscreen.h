// The offscreen backend: an OSMesa (llvmpipe) OpenGL 3.3 core context that needs no display.
#pragma once

#include <memory>

#include "render/frame.h"
#include "render/gl_api.h"

namespace avalon {

/// An OSMesa context rendering into its own RGBA buffer of a fixed size.
class OffscreenContext {
 public:
  /// Creates the context and makes it current. Throws std::runtime_error if OSMesa cannot give an
  /// OpenGL 3.3 core profile context or the size is not in [1, 8192].
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /// Makes this the calling thread's current context (done by the constructor).
  void MakeCurrent();
  /// OSMesaGetProcAddress, for Renderer and Overlay.
  static GlProcLoader Loader();
  /// Waits for drawing into the default framebuffer to finish and copies it out, top row first.
  void ReadFrame(Frame* frame);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_;
  int height_;
};

}  // namespace avalon
