#include "render/internal/imgui_gl3.h"

#include <cstddef>
#include <cstdint>

namespace avalon::internal {
namespace {

constexpr const char* kVertex = R"(#version 330 core
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_colour;
uniform mat4 u_projection;
out vec2 v_uv;
out vec4 v_colour;
void main() {
  v_uv = a_uv;
  v_colour = a_colour;
  gl_Position = u_projection * vec4(a_position, 0.0, 1.0);
}
)";

constexpr const char* kFragment = R"(#version 330 core
in vec2 v_uv;
in vec4 v_colour;
uniform sampler2D u_texture;
out vec4 frag_colour;
void main() { frag_colour = v_colour * texture(u_texture, v_uv); }
)";

}  // namespace

ImGuiGl3::ImGuiGl3(const GlApi& gl) : gl_(gl), program_(gl, kVertex, kFragment) {
  gl_.GenVertexArrays(1, &vao_);
  gl_.GenBuffers(1, &vbo_);
  gl_.GenBuffers(1, &ebo_);
  gl_.BindVertexArray(vao_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  gl_.EnableVertexAttribArray(0);
  gl_.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(ImDrawVert),
                          reinterpret_cast<void*>(offsetof(ImDrawVert, pos)));
  gl_.EnableVertexAttribArray(1);
  gl_.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(ImDrawVert),
                          reinterpret_cast<void*>(offsetof(ImDrawVert, uv)));
  gl_.EnableVertexAttribArray(2);
  gl_.VertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(ImDrawVert),
                          reinterpret_cast<void*>(offsetof(ImDrawVert, col)));
  gl_.BindVertexArray(0);

  ImGuiIO& io = ImGui::GetIO();
  unsigned char* pixels = nullptr;
  int width = 0;
  int height = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  gl_.GenTextures(1, &font_texture_);
  gl_.BindTexture(GL_TEXTURE_2D, font_texture_);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl_.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  io.Fonts->SetTexID(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(font_texture_)));
}

ImGuiGl3::~ImGuiGl3() {
  gl_.DeleteTextures(1, &font_texture_);
  gl_.DeleteBuffers(1, &vbo_);
  gl_.DeleteBuffers(1, &ebo_);
  gl_.DeleteVertexArrays(1, &vao_);
}

void ImGuiGl3::Render(const ImDrawData* draw_data, int width, int height) {
  if (draw_data == nullptr || width <= 0 || height <= 0) return;
  gl_.Enable(GL_BLEND);
  gl_.BlendEquation(GL_FUNC_ADD);
  gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl_.Disable(GL_CULL_FACE);
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Enable(GL_SCISSOR_TEST);
  gl_.Viewport(0, 0, width, height);
  const float scale_x = draw_data->FramebufferScale.x;
  const float scale_y = draw_data->FramebufferScale.y;
  // Orthographic projection from ImGui's display rectangle (y down) to clip space.
  const float l = draw_data->DisplayPos.x;
  const float r = l + draw_data->DisplaySize.x;
  const float t = draw_data->DisplayPos.y;
  const float b = t + draw_data->DisplaySize.y;
  const float projection[16] = {
      2.0f / (r - l),    0, 0, 0, 0, 2.0f / (t - b), 0, 0, 0, 0, -1, 0, (r + l) / (l - r),
      (t + b) / (b - t), 0, 1};
  gl_.UseProgram(program_.id());
  gl_.Uniform1i(program_.Uniform("u_texture"), 0);
  gl_.UniformMatrix4fv(program_.Uniform("u_projection"), 1, GL_FALSE, projection);
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindVertexArray(vao_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  for (int n = 0; n < draw_data->CmdListsCount; ++n) {
    const ImDrawList* list = draw_data->CmdLists[n];
    gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(list->VtxBuffer.Size * int(sizeof(ImDrawVert))),
                   list->VtxBuffer.Data, GL_STREAM_DRAW);
    gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                   GLsizeiptr(list->IdxBuffer.Size * int(sizeof(ImDrawIdx))), list->IdxBuffer.Data,
                   GL_STREAM_DRAW);
    for (int c = 0; c < list->CmdBuffer.Size; ++c) {
      const ImDrawCmd& cmd = list->CmdBuffer[c];
      if (cmd.UserCallback != nullptr) continue;
      const float x0 = (cmd.ClipRect.x - l) * scale_x;
      const float y0 = (cmd.ClipRect.y - t) * scale_y;
      const float x1 = (cmd.ClipRect.z - l) * scale_x;
      const float y1 = (cmd.ClipRect.w - t) * scale_y;
      if (x1 <= x0 || y1 <= y0) continue;
      // GL's scissor origin is the bottom-left corner.
      gl_.Scissor(int(x0), int(float(height) - y1), int(x1 - x0), int(y1 - y0));
      gl_.BindTexture(GL_TEXTURE_2D,
                      static_cast<unsigned>(reinterpret_cast<std::uintptr_t>(cmd.GetTexID())));
      gl_.DrawElements(GL_TRIANGLES, GLsizei(cmd.ElemCount),
                       sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT,
                       reinterpret_cast<void*>(std::size_t(cmd.IdxOffset) * sizeof(ImDrawIdx)));
    }
  }
  gl_.Disable(GL_SCISSOR_TEST);
  gl_.Disable(GL_BLEND);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.BindVertexArray(0);
  gl_.UseProgram(0);
}

}  // namespace avalon::internal
