#include "render/window.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include "render/overlay.h"

namespace avalon {
namespace {

std::string LastGlfwError() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description != nullptr ? description : "unknown GLFW error";
}

}  // namespace

struct Window::Impl {
  GLFWwindow* window = nullptr;
  std::vector<OperatorCommand> commands;
  GamepadMapper gamepad;
  OrbitState* orbit = nullptr;
  Overlay* overlay = nullptr;
  bool dragging = false;
  double last_x = 0;
  double last_y = 0;

  bool OverlayWantsMouse() const {
    if (overlay == nullptr) return false;
    ImGui::SetCurrentContext(overlay->context());
    return ImGui::GetIO().WantCaptureMouse;
  }
};

bool Window::DisplayAvailable() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x11 != nullptr && *x11 != '\0') || (wayland != nullptr && *wayland != '\0');
}

Window::Window(int width, int height, const std::string& title, bool vsync)
    : impl_(std::make_unique<Impl>()) {
  impl_->orbit = &orbit_;
  if (!glfwInit()) throw std::runtime_error("cannot open a window: " + LastGlfwError());
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  impl_->window =
      glfwCreateWindow(std::max(width, 1), std::max(height, 1), title.c_str(), nullptr, nullptr);
  if (impl_->window == nullptr) {
    const std::string reason = LastGlfwError();
    glfwTerminate();
    throw std::runtime_error("cannot open an OpenGL 3.3 core window: " + reason);
  }
  glfwMakeContextCurrent(impl_->window);
  glfwSwapInterval(vsync ? 1 : 0);
  glfwSetWindowUserPointer(impl_->window, impl_.get());
  // Installed before imgui_impl_glfw, which chains to them.
  glfwSetKeyCallback(impl_->window, [](GLFWwindow* w, int key, int, int action, int) {
    auto* impl = static_cast<Impl*>(glfwGetWindowUserPointer(w));
    OperatorCommand command;
    if (CommandForKey(key, action, &command)) impl->commands.push_back(command);
  });
  glfwSetMouseButtonCallback(impl_->window, [](GLFWwindow* w, int button, int action, int) {
    auto* impl = static_cast<Impl*>(glfwGetWindowUserPointer(w));
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    impl->dragging = action == GLFW_PRESS && !impl->OverlayWantsMouse();
    glfwGetCursorPos(w, &impl->last_x, &impl->last_y);
  });
  glfwSetCursorPosCallback(impl_->window, [](GLFWwindow* w, double x, double y) {
    auto* impl = static_cast<Impl*>(glfwGetWindowUserPointer(w));
    if (!impl->dragging) return;
    impl->orbit->azimuth -= 0.006 * (x - impl->last_x);
    impl->orbit->elevation =
        std::clamp(impl->orbit->elevation + 0.006 * (y - impl->last_y), -1.5, 1.5);
    impl->last_x = x;
    impl->last_y = y;
  });
  glfwSetScrollCallback(impl_->window, [](GLFWwindow* w, double, double dy) {
    auto* impl = static_cast<Impl*>(glfwGetWindowUserPointer(w));
    if (impl->OverlayWantsMouse()) return;
    impl->orbit->distance = std::clamp(impl->orbit->distance * std::pow(0.9, dy), 2.0, 500.0);
  });
}

Window::~Window() {
  if (impl_->overlay != nullptr) {
    // The overlay outlives the window: detach from it now.
    ImGui::SetCurrentContext(impl_->overlay->context());
    ImGui_ImplGlfw_Shutdown();
    impl_->overlay->SetShutdownHook(nullptr);
  }
  glfwDestroyWindow(impl_->window);
  glfwTerminate();
}

GlProcLoader Window::Loader() {
  return [](const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); };
}

void Window::AttachOverlay(Overlay* overlay) {
  if (overlay == nullptr || impl_->overlay != nullptr) return;
  impl_->overlay = overlay;
  ImGui::SetCurrentContext(overlay->context());
  ImGui_ImplGlfw_InitForOpenGL(impl_->window, true);
  // If the overlay goes first, it shuts the GLFW backend down while its context still exists.
  Impl* impl = impl_.get();
  overlay->SetShutdownHook([impl] {
    ImGui_ImplGlfw_Shutdown();
    impl->overlay = nullptr;
  });
}

void Window::PollEvents(double dt) {
  glfwPollEvents();
  if (glfwJoystickIsGamepad(GLFW_JOYSTICK_1)) {
    GLFWgamepadstate state;
    if (glfwGetGamepadState(GLFW_JOYSTICK_1, &state)) {
      GamepadSnapshot snapshot;
      for (int i = 0; i < kGamepadButtonCount; ++i)
        snapshot.buttons[std::size_t(i)] = state.buttons[i];
      for (int i = 0; i < kGamepadAxisCount; ++i) snapshot.axes[std::size_t(i)] = state.axes[i];
      impl_->gamepad.Update(snapshot, dt, &impl_->commands);
    }
  }
}

std::vector<OperatorCommand> Window::TakeCommands() {
  std::vector<OperatorCommand> out;
  out.swap(impl_->commands);
  return out;
}

void Window::BeginOverlayFrame(Overlay* overlay, double dt) {
  int width = 0;
  int height = 0;
  FramebufferSize(&width, &height);
  ImGui::SetCurrentContext(overlay->context());
  const bool attached = impl_->overlay == overlay;
  if (attached) ImGui_ImplGlfw_NewFrame();
  overlay->BeginFrame(width, height, dt, attached);
}

bool Window::ShouldClose() const { return glfwWindowShouldClose(impl_->window) != 0; }

void Window::RequestClose() { glfwSetWindowShouldClose(impl_->window, GLFW_TRUE); }

void Window::FramebufferSize(int* width, int* height) const {
  glfwGetFramebufferSize(impl_->window, width, height);
}

void Window::SwapBuffers() { glfwSwapBuffers(impl_->window); }

}  // namespace avalon
