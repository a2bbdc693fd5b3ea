// The window backend: a GLFW window with an OpenGL 3.3 core context, keyboard, mouse and gamepad
// input turned into OperatorCommands, presenting the same Renderer and Overlay as the headless
// path.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/controls.h"
#include "render/gl_api.h"

namespace avalon {

class Overlay;

class Window {
 public:
  /// True if the environment names an X11 or Wayland display.
  static bool DisplayAvailable();

  /// Opens the window and makes its context current. Throws std::runtime_error with GLFW's
  /// reason if there is no display or no OpenGL 3.3 core context.
  Window(int width, int height, const std::string& title, bool vsync = true);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  /// glfwGetProcAddress, for Renderer and Overlay (valid while a window context is current).
  static GlProcLoader Loader();

  /// Routes the window's input to the overlay's ImGui context too (menus, help window). Destroy
  /// the overlay and the renderer before the window: they free GL objects in its context.
  void AttachOverlay(Overlay* overlay);
  /// Processes window events and polls the first gamepad; dt is the time since the last poll [s].
  void PollEvents(double dt);
  /// The commands that arrived since the last call, oldest first.
  std::vector<OperatorCommand> TakeCommands();
  /// Starts the overlay's frame with this window's input (after PollEvents).
  void BeginOverlayFrame(Overlay* overlay, double dt);

  bool ShouldClose() const;
  void RequestClose();
  void FramebufferSize(int* width, int* height) const;
  void SwapBuffers();

  /// The free-orbit camera, steered by dragging with the left mouse button and scrolling.
  OrbitState& orbit() { return orbit_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  OrbitState orbit_;
};

}  // namespace avalon
