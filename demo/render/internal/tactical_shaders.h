// The tactical style's shaders (ShadingStyle::kTactical, the instructor station's view): every
// surface lit once per vertex by the dim daylight from above and a lamp at the eye, with no
// floodlights, no beams and no fog, so the fragment shader only writes the interpolated colour.
// Under llvmpipe the underwater style's per-pixel lamp loop is most of a frame; an instructor
// watching a thousand Ghosts needs every one of them legible, not the floodlit patches.
//
// The vertex shader is compiled behind the renderer's shared water GLSL (WaterShader in
// renderer.cc), whose Display (exposure and the filmic curve) and uniforms u_eye and u_up it
// uses, so the tactical picture keeps the underwater one's tone; and behind kMeshPlacement
// (renderer.cc), the mesh attributes with ModelMatrix() and NormalMatrix().
#pragma once

namespace avalon::internal {

inline constexpr const char* kTacticalMeshVertex = R"(
uniform vec3 u_albedo;
uniform float u_emissive;
out vec3 v_colour;
void main() {
  mat4 model = ModelMatrix();
  mat3 normal_matrix = NormalMatrix();
  vec4 p = model * vec4(a_position, 1.0);
  vec3 n = normalize(normal_matrix * a_normal);
  vec3 v = normalize(u_eye - p.xyz);
  // Two-sided, as the underwater style's gl_FrontFacing test: a normal facing away from the eye
  // is turned towards it.
  float facing = dot(n, v);
  if (facing < 0.0) {
    n = -n;
    facing = -facing;
  }
  // Daylight from above (a hemisphere: full on faces up, a quarter on faces down) and a lamp
  // at the eye, which gives every face turned to the viewer its shape.
  float sky = 0.25 + 0.75 * (0.5 + 0.5 * dot(n, u_up));
  vec3 light = vec3(0.22 * sky + 0.16 * facing);
  v_colour = Display(u_albedo * (light + u_emissive)).rgb;
  gl_Position = u_view_projection * p;
}
)";

inline constexpr const char* kTacticalMeshFragment = R"(#version 330 core
in vec3 v_colour;
out vec4 frag_colour;
void main() { frag_colour = vec4(v_colour, 1.0); }
)";

}  // namespace avalon::internal
