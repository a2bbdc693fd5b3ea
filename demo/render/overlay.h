// The Dear ImGui overlay: instrument panel, strip charts, controls help and (in the window) the
// menus. Draws through the renderer's GL loader, so it appears in headless video too.
#pragma once

#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "render/controls.h"
#include "render/gl_api.h"
#include "render/instruments.h"

struct ImGuiContext;

namespace avalon {

namespace internal {
class ImGuiGl3;
}

/// What the overlay shows.
struct OverlayOptions {
  bool instruments = true;  ///< the instrument panel and strip charts
  bool help = false;        ///< the controls help (all bindings)
  bool menu_bar = false;    ///< View / Environment / Simulation menus (interactive window only)
  float ui_scale = 1.0f;    ///< font and widget scale, > 0 (e.g. 1.5 for 1080p video)
};

/// Owns an ImGui context and draws the overlay over the current framebuffer. Needs a current
/// OpenGL 3.3 core context for its whole life.
class Overlay {
 public:
  /// Throws std::runtime_error if the GL entry points or the shader fail.
  explicit Overlay(GlProcLoader loader);
  ~Overlay();
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  /// The overlay's ImGui context (the window backend feeds it input through imgui_impl_glfw).
  ImGuiContext* context() const { return context_; }

  /// Starts a frame of width × height pixels, dt [s] after the previous one. With
  /// platform_input, the caller has already run the platform backend's NewFrame for this context.
  void BeginFrame(int width, int height, double dt, bool platform_input = false);
  /// Draws the overlay; commands chosen from the menus are appended to *commands (may be null).
  void Draw(const InstrumentPanel& panel, const OverlayOptions& options,
            std::vector<OperatorCommand>* commands);
  /// Renders the frame's draw lists into the current framebuffer.
  void EndFrame();

  /// Called (with this overlay's context current) when the overlay is destroyed: the window
  /// backend uses it to shut its ImGui platform backend down first. Empty to clear.
  void SetShutdownHook(std::function<void()> hook) { shutdown_hook_ = std::move(hook); }

 private:
  void DrawContents(const InstrumentPanel& panel, const OverlayOptions& options,
                    std::vector<OperatorCommand>* commands);

  ImGuiContext* context_ = nullptr;
  std::function<void()> shutdown_hook_;
  float laid_out_scale_ = 0.0f;  // the UI scale the windows were last laid out at
  internal::GlApi gl_;
  std::unique_ptr<internal::ImGuiGl3> backend_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace avalon
