// A Dear ImGui renderer on the renderer's own GL loader. Debian's libimgui.a carries
// imgui_impl_opengl3, but that backend loads GL through libGL/GLX, which has no current context
// under OSMesa; this one draws through GlApi, so the overlay works in both backends.
#pragma once

#include <imgui.h>

#include "render/gl_api.h"
#include "render/internal/gl_program.h"

namespace avalon::internal {

class ImGuiGl3 {
 public:
  /// Builds the font atlas texture of the current ImGui context. Needs a current GL context.
  explicit ImGuiGl3(const GlApi& gl);
  ~ImGuiGl3();
  ImGuiGl3(const ImGuiGl3&) = delete;
  ImGuiGl3& operator=(const ImGuiGl3&) = delete;

  /// Draws ImGui's draw lists over the current framebuffer (width × height pixels).
  void Render(const ImDrawData* draw_data, int width, int height);

 private:
  const GlApi& gl_;
  GlProgram program_;
  unsigned vao_ = 0;
  unsigned vbo_ = 0;
  unsigned ebo_ = 0;
  unsigned font_texture_ = 0;
};

}  // namespace avalon::internal
