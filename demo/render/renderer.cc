#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "render/internal/gl_program.h"
#include "render/internal/tactical_shaders.h"

namespace avalon {
namespace internal {
namespace {

// Shared GLSL: the water's colour seen along a direction, the Beer-Lambert fog, and the light the
// floodlight beams scatter towards the eye (single scattering, marched in a few steps).
constexpr const char* kWaterGlsl = R"(
uniform vec3 u_eye;
uniform vec3 u_up;
uniform vec3 u_water;
uniform vec3 u_extinction;
uniform vec3 u_view_extinction;
uniform float u_ambient;
uniform float u_beam_scatter;
uniform int u_light_count;
uniform vec3 u_light_pos[4];
uniform vec3 u_light_dir[4];
uniform vec3 u_light_colour[4];
uniform float u_light_cos_inner[4];
uniform float u_light_cone_scale[4];  // 1 / (cos inner - cos outer): no division per pixel
uniform float u_light_cos_outer[4];
uniform float u_light_range[4];

vec3 WaterColour(vec3 dir) {
  // Brighter towards the surface, dark below: the downwelling light of open water.
  float h = dot(dir, u_up);
  return u_water * (0.25 + 1.1 * smoothstep(-0.5, 1.0, h)) * (0.4 + 2.0 * u_ambient);
}

// The beam's edge: smoothstep(cos outer, cos inner, cos_angle), exactly 0 outside the outer cone.
float Cone(int i, float cos_angle) {
  float t = clamp((cos_angle - u_light_cos_outer[i]) * u_light_cone_scale[i], 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

vec3 LightRadiance(int i, vec3 p, out vec3 l) {
  vec3 d = u_light_pos[i] - p;
  float dist = max(length(d), 1e-3);
  l = d / dist;
  float cone = Cone(i, dot(-l, u_light_dir[i]));
  float r = dist / u_light_range[i];
  return u_light_colour[i] * cone / (1.0 + r * r) * exp(-u_extinction * dist);
}

vec3 BeamScatter(vec3 p_end) {
  if (u_beam_scatter <= 0.0 || u_light_count == 0) return vec3(0.0);
  vec3 ray = p_end - u_eye;
  float len = min(length(ray), 60.0);
  vec3 dir = ray / max(length(ray), 1e-4);
  vec3 sum = vec3(0.0);
  for (int i = 0; i < u_light_count; ++i) {
    // Single scattering from a lamp of falloff R^2 / (R^2 + d^2), integrated in closed form along
    // the ray: R^2 / h' * [atan((len - t0) / h') + atan(t0 / h')], with t0 the ray parameter
    // closest to the lamp and h'^2 = h^2 + R^2 (h the lamp's distance from the ray). The beam
    // cone and the water's extinction are taken at the closest point, which keeps it O(1).
    vec3 to_light = u_light_pos[i] - u_eye;
    float t0 = dot(to_light, dir);
    float R = u_light_range[i];
    float h2 = max(dot(to_light, to_light) - t0 * t0, 0.0) + R * R;
    float h = sqrt(h2);
    float integral = R * R / h * (atan((len - t0) / h) + atan(t0 / h));
    float tc = clamp(t0, 0.0, len);
    vec3 pc = u_eye + dir * tc;
    vec3 from_light = pc - u_light_pos[i];
    float dl = max(length(from_light), 1e-3);
    float cone = Cone(i, dot(from_light / dl, u_light_dir[i]));
    sum += u_light_colour[i] * cone * integral * exp(-u_extinction * (dl + tc));
  }
  return sum * u_beam_scatter * 0.004;
}

vec3 Fog(vec3 colour, vec3 p) {
  vec3 d = p - u_eye;
  float dist = length(d);
  vec3 transmittance = exp(-u_view_extinction * dist);
  return colour * transmittance + WaterColour(d / max(dist, 1e-4)) * (1.0 - transmittance);
}

uniform float u_exposure;

vec4 Display(vec3 c) {
  // Exposure, then the ACES filmic curve (Narkowicz 2015's fit: a toe that keeps the dark water
  // from crushing to black, a shoulder that rolls the floodlit patches off instead of clipping),
  // then a gamma of 2 (sqrt is far cheaper than pow under llvmpipe).
  c *= u_exposure;
  c = (c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14);
  return vec4(sqrt(clamp(c, 0.0, 1.0)), 1.0);
}
)";

// Where a mesh vertex is placed, shared by every mesh vertex shader (kMeshVertex and the
// tactical one, render/internal/tactical_shaders.h): its attributes, and the model and normal
// matrices of a single object (uniforms) or of an instance batch's copy (a per-copy attribute).
constexpr const char* kMeshPlacement = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
#ifdef INSTANCED
layout(location = 2) in mat4 a_model;  // a rigid pose per copy: its rotation turns the normals
#else
uniform mat4 u_model;
uniform mat4 u_normal_matrix;
#endif
uniform mat4 u_view_projection;
mat4 ModelMatrix() {
#ifdef INSTANCED
  return a_model;
#else
  return u_model;
#endif
}
mat3 NormalMatrix() {
#ifdef INSTANCED
  return mat3(a_model);
#else
  return mat3(u_normal_matrix);
#endif
}
)";

// What varies slowly over a surface is computed per vertex and interpolated: the beams'
// in-scattered light, the fog along the line of sight, and each lamp's falloff and absorption
// along its path. Per pixel remain the beam cones, the normals and the highlights, which are
// what make the floodlit patches crisp. (Under llvmpipe exp/atan per pixel cost most of a frame.)
constexpr const char* kMeshVertex = R"(
out vec3 v_position;
out vec3 v_normal;
out vec3 v_scatter;
out vec3 v_fog_colour;
out vec3 v_transmittance;
out vec3 v_lamp[4];
out vec3 v_ambient;
uniform vec3 u_downwelling;
void main() {
  mat4 model = ModelMatrix();
  mat3 normal_matrix = NormalMatrix();
  vec4 p = model * vec4(a_position, 1.0);
  v_position = p.xyz;
  // Downwelling daylight, attenuated per channel with depth below the camera (Beer-Lambert).
  float below_eye = clamp(dot(u_eye - p.xyz, u_up), -20.0, 60.0);
  v_ambient = u_ambient * exp(-u_downwelling * below_eye) * mix(vec3(0.4), 3.0 * u_water, 0.35);
  v_normal = normal_matrix * a_normal;
  v_scatter = BeamScatter(p.xyz);
  vec3 d = p.xyz - u_eye;
  float dist = length(d);
  v_transmittance = exp(-u_view_extinction * dist);
  v_fog_colour = WaterColour(d / max(dist, 1e-4)) * (1.0 - v_transmittance);
  for (int i = 0; i < 4; ++i) {
    float dl = length(u_light_pos[i] - p.xyz);
    float r = dl / u_light_range[i];
    v_lamp[i] = i < u_light_count
                    ? 2.5 * u_light_colour[i] / (1.0 + r * r) * exp(-u_extinction * dl)
                    : vec3(0.0);
  }
  gl_Position = u_view_projection * p;
}
)";

constexpr const char* kMeshFragment = R"(
in vec3 v_position;
in vec3 v_normal;
in vec3 v_scatter;
in vec3 v_fog_colour;
in vec3 v_transmittance;
in vec3 v_lamp[4];
in vec3 v_ambient;
uniform vec3 u_albedo;
uniform float u_specular;
uniform float u_shininess;
uniform float u_emissive;
out vec4 frag_colour;
void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(u_eye - v_position);
  float sky = 0.5 + 0.5 * dot(n, u_up);
  // Dim daylight from above, already tinted by the water it came through.
  vec3 ambient = v_ambient * (0.25 + 0.75 * sky);
  vec3 diffuse = vec3(0.0);
  vec3 specular = vec3(0.0);
  // LIGHT_MASK (defined in front of this source) names the lamps that can reach the surface
  // drawn: the renderer leaves out, per object, the lamps whose cone misses it or whose light
  // is spent in the water before it gets there (llvmpipe runs both sides of every branch, so a
  // test per pixel would save nothing).
  for (int i = 0; i < 4; ++i) {
    if (((LIGHT_MASK >> i) & 1) == 0) continue;
    vec3 l = normalize(u_light_pos[i] - v_position);
    vec3 radiance = Cone(i, dot(-l, u_light_dir[i])) * v_lamp[i];
    diffuse += radiance * max(dot(n, l), 0.0);
#ifdef SPECULAR
    // Schlick's rational stand-in for pow(n.h, shininess): no exp/log per pixel.
    float nh = max(dot(n, normalize(l + v)), 0.0);
    specular += radiance * (nh / (u_shininess - u_shininess * nh + nh));
#endif
  }
  specular *= u_specular;
  vec3 colour = u_albedo * (ambient + diffuse + u_emissive) + specular;
  frag_colour = Display(colour * v_transmittance + v_fog_colour + v_scatter);
}
)";

constexpr int kBackgroundColumns = 32;
constexpr int kBackgroundRows = 18;
constexpr const char* kBackgroundVertex = R"(
uniform mat4 u_inverse_view_projection;
uniform int u_columns;
uniform int u_rows;
out vec3 v_colour;
void main() {
  // Two triangles per cell, six vertices, numbered along rows of cells.
  int cell = gl_VertexID / 6;
  int corner = gl_VertexID - 6 * cell;
  int dx = (corner == 1 || corner == 2 || corner == 4) ? 1 : 0;
  int dy = (corner == 2 || corner == 4 || corner == 5) ? 1 : 0;
  int column = cell - u_columns * (cell / u_columns) + dx;
  int row = cell / u_columns + dy;
  vec2 ndc = vec2(float(column) / float(u_columns), float(row) / float(u_rows)) * 2.0 - 1.0;
  vec4 p = u_inverse_view_projection * vec4(ndc, 1.0, 1.0);
  vec3 dir = normalize(p.xyz / p.w - u_eye);
  v_colour = WaterColour(dir) + BeamScatter(u_eye + dir * 60.0);
  gl_Position = vec4(ndc, 1.0, 1.0);
}
)";

constexpr const char* kBackgroundFragment = R"(
in vec3 v_colour;
out vec4 frag_colour;
void main() { frag_colour = Display(v_colour); }
)";

constexpr const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_colour;
uniform mat4 u_view_projection;
uniform float u_point_scale;
out vec3 v_position;
out vec4 v_colour;
void main() {
  v_position = a_position;
  v_colour = a_colour;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
  gl_PointSize = clamp(u_point_scale / max(gl_Position.w, 0.1), 1.0, 4.0);
}
)";

constexpr const char* kLineFragment = R"(
in vec3 v_position;
in vec4 v_colour;
out vec4 frag_colour;
void main() {
  vec3 d = v_position - u_eye;
  // Lines and particles are faint self-lit marks: they fade more slowly than reflected light.
  vec3 transmittance = exp(-0.35 * u_view_extinction * length(d));
  frag_colour = vec4(Display(v_colour.rgb * transmittance).rgb,
                     v_colour.a * dot(transmittance, vec3(0.2, 0.5, 0.3)));
}
)";

// A shader stage with the shared water functions in front of its body.
std::string WaterShader(const char* body) {
  return std::string("#version 330 core\n") + kWaterGlsl + body;
}

// A sphere around a mesh's vertices (mesh frame [m]): what frustum culling and the choice of
// the lamps that can reach a surface test.
struct BoundingSphere {
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  float radius = 0;
};

constexpr int kLampCells = 8;

struct GpuMesh {
  unsigned vao = 0;
  unsigned vbo = 0;
  unsigned ebo = 0;
  int index_count = 0;
  BoundingSphere bound;
  // Boxes around the mesh's surface in the cells of a kLampCells^3 grid over its bounds (mesh
  // frame [m]): a lamp must reach one of them to be shaded on the mesh. One sphere around a
  // hull 110 m long holds every lamp near it, whatever way the lamp points.
  std::vector<Eigen::AlignedBox3f> cells;
  SurfaceSides sides = SurfaceSides::kBoth;  // which faces can be seen: the rest are culled
};

// An instance batch's vertex array: the mesh's buffers and a buffer of per-copy poses.
struct GpuBatch {
  unsigned vao = 0;
  unsigned instance_vbo = 0;
  MeshId mesh = 0;
};

// A lamp in the world for this frame, as the shaders see it.
struct LampInWorld {
  Eigen::Vector3f position;
  Eigen::Vector3f direction;  // unit
  Eigen::Vector3f colour;
  float outer_angle;
  float range;
};

// Below this linear radiance (before exposure) a lamp's light on a surface is not worth shading:
// added to the darkest water the scenes show (about 3e-3), it moves the display by under 1/255.
constexpr float kNegligibleLampRadiance = 1e-4f;

// A material whose specular reflectance is below this fraction of its largest diffuse albedo is
// shaded without highlights: at the peak of the lobe the highlight would add under a tenth of
// the diffuse light the same lamp gives (the sand's 0.02 against 0.5), in a spot a few pixels
// wide, and the seabed it concerns fills much of most views. It saves a normalisation and a
// division per lamp per pixel.
constexpr float kNegligibleSpecular = 0.1f;

// The boxes, one per cell of a kLampCells^3 grid over box, around the parts of the triangles of
// data in that cell (by each triangle's bounding box, so a large triangle counts in every cell it
// may cross): their union covers the whole surface, and each is no larger than its piece of it.
std::vector<Eigen::AlignedBox3f> TouchedCells(const MeshData& data,
                                              const Eigen::AlignedBox3f& box) {
  std::vector<Eigen::AlignedBox3f> grid(kLampCells * kLampCells * kLampCells);
  if (box.isEmpty()) return {};
  const Eigen::Vector3f size = box.sizes().cwiseMax(1e-6f) / float(kLampCells);
  auto cell_of = [&](const Eigen::Vector3f& p) {
    const Eigen::Vector3f c = ((p - box.min()).cwiseQuotient(size)).array().floor();
    return c.cwiseMax(0.0f).cwiseMin(float(kLampCells - 1)).cast<int>().eval();
  };
  for (std::size_t t = 0; t + 2 < data.indices.size(); t += 3) {
    Eigen::AlignedBox3f triangle;
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t index = data.indices[t + k];
      if (index < data.positions.size()) triangle.extend(data.positions[index]);
    }
    if (triangle.isEmpty()) continue;
    const Eigen::Vector3i lo = cell_of(triangle.min());
    const Eigen::Vector3i hi = cell_of(triangle.max());
    for (int x = lo.x(); x <= hi.x(); ++x) {
      for (int y = lo.y(); y <= hi.y(); ++y) {
        for (int z = lo.z(); z <= hi.z(); ++z) {
          const Eigen::Vector3f corner =
              box.min() + size.cwiseProduct(Eigen::Vector3f(float(x), float(y), float(z)));
          // The outer cells reach to the bounds (rounding may put a vertex just past them).
          Eigen::AlignedBox3f cell(corner, corner + size);
          if (x == 0) cell.min().x() = box.min().x();
          if (y == 0) cell.min().y() = box.min().y();
          if (z == 0) cell.min().z() = box.min().z();
          if (x == kLampCells - 1) cell.max().x() = box.max().x();
          if (y == kLampCells - 1) cell.max().y() = box.max().y();
          if (z == kLampCells - 1) cell.max().z() = box.max().z();
          grid[std::size_t((x * kLampCells + y) * kLampCells + z)].extend(
              triangle.intersection(cell));
        }
      }
    }
  }
  std::vector<Eigen::AlignedBox3f> cells;
  for (const Eigen::AlignedBox3f& cell : grid) {
    if (!cell.isEmpty()) cells.push_back(cell);
  }
  return cells;
}

bool ShadesHighlights(const Material& m) {
  return m.specular >= kNegligibleSpecular * m.albedo.maxCoeff() && m.specular > 0;
}

// Whether lamp `lamp` can add visible light anywhere in the sphere (c, r) [m, world]: inside its
// cone (the shader's smoothstep is exactly 0 outside the outer angle), and, at the nearest
// point, bright enough after the water between lamp, surface and eye. `reflectance` bounds what
// the material returns of the light (diffuse albedo + specular).
bool LampReaches(const LampInWorld& lamp, const Eigen::Vector3f& c, float r,
                 const Eigen::Vector3f& eye, const Eigen::Vector3f& extinction,
                 const Eigen::Vector3f& view_extinction, float reflectance) {
  const Eigen::Vector3f v = c - lamp.position;
  const float distance = v.norm();
  if (distance > r) {
    const float axis_angle = std::acos(std::clamp(v.dot(lamp.direction) / distance, -1.0f, 1.0f));
    if (axis_angle > lamp.outer_angle + std::asin(std::min(r / distance, 1.0f))) return false;
  }
  const float d_lamp = std::max(distance - r, 0.0f);
  const float d_eye = std::max((c - eye).norm() - r, 0.0f);
  const float falloff = 2.5f / (1.0f + (d_lamp / lamp.range) * (d_lamp / lamp.range));
  const Eigen::Vector3f seen =
      (lamp.colour.array() * (-extinction.array() * d_lamp - view_extinction.array() * d_eye).exp())
          .matrix();
  return falloff * seen.maxCoeff() * reflectance >= kNegligibleLampRadiance;
}

// Whether the sphere (c, r) [m, world] is at least partly inside the view frustum of
// view_projection (Gribb and Hartmann's planes from the rows of the matrix).
bool SphereInFrustum(const Eigen::Matrix4f& view_projection, const Eigen::Vector3f& c, float r) {
  const Eigen::Vector4f p(c.x(), c.y(), c.z(), 1.0f);
  for (int row = 0; row < 3; ++row) {
    for (float sign : {1.0f, -1.0f}) {
      const Eigen::Vector4f plane = view_projection.row(3) + sign * view_projection.row(row);
      if (plane.dot(p) < -r * plane.head<3>().norm()) return false;
    }
  }
  return true;
}

struct LineVertex {
  float position[3];
  float colour[4];
};

// Deterministic pseudo-random numbers in [0, 1) (a fixed linear congruential sequence).
float Hash(std::uint32_t* state) {
  *state = *state * 1664525u + 1013904223u;
  return float(*state >> 8) / float(1u << 24);
}

constexpr int kSnowParticles = 1500;
constexpr float kSnowBox = 30.0f;  // particles fill a cube of this side around the eye [m]

}  // namespace

class RendererImpl {
 public:
  RendererImpl(GlProcLoader loader, int msaa_samples)
      : gl_(LoadGlApi(loader)), samples_(std::max(1, msaa_samples)) {
    background_program_ = GlProgram(gl_, WaterShader(kBackgroundVertex).c_str(),
                                    WaterShader(kBackgroundFragment).c_str());
    line_program_ = GlProgram(gl_, kLineVertex, WaterShader(kLineFragment).c_str());
    gl_.GenVertexArrays(1, &empty_vao_);
    gl_.GenVertexArrays(1, &line_vao_);
    gl_.GenBuffers(1, &line_vbo_);
    gl_.BindVertexArray(line_vao_);
    gl_.BindBuffer(GL_ARRAY_BUFFER, line_vbo_);
    gl_.EnableVertexAttribArray(0);
    gl_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex), nullptr);
    gl_.EnableVertexAttribArray(1);
    gl_.VertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                            reinterpret_cast<void*>(offsetof(LineVertex, colour)));
    gl_.BindVertexArray(0);
    std::uint32_t seed = 12345u;
    snow_seeds_.resize(kSnowParticles);
    for (auto& p : snow_seeds_) p = Eigen::Vector3f(Hash(&seed), Hash(&seed), Hash(&seed));
    line_vertices_.reserve(4 * 64 + kSnowParticles);
  }

  ~RendererImpl() {
    ReleaseMeshes();
    gl_.DeleteVertexArrays(1, &empty_vao_);
    gl_.DeleteVertexArrays(1, &line_vao_);
    gl_.DeleteBuffers(1, &line_vbo_);
    ReleaseTargets();
  }

  const GlApi& gl() const { return gl_; }
  const DrawStatistics& statistics() const { return statistics_; }

  void Draw(const RenderScene& scene, const CameraPose& camera, const DrawOptions& options,
            int width, int height, unsigned target) {
    if (width <= 0 || height <= 0) return;
    UploadNewMeshes(scene);
    const bool multisample = samples_ > 1 && EnsureTargets(width, height);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, multisample ? msaa_fbo_ : target);
    gl_.Viewport(0, 0, width, height);
    gl_.Disable(GL_SCISSOR_TEST);
    DrawInViewport(scene, camera, options, width, height);
    if (multisample) {
      gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
      gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
      gl_.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT,
                          GL_NEAREST);
      gl_.BindFramebuffer(GL_FRAMEBUFFER, target);
    }
  }

  void DrawInset(const RenderScene& scene, const CameraPose& camera, const DrawOptions& options,
                 int x, int y, int width, int height, unsigned target) {
    if (width <= 0 || height <= 0) return;
    UploadNewMeshes(scene);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, target);
    gl_.Viewport(x, y, width, height);
    gl_.Enable(GL_SCISSOR_TEST);
    gl_.Scissor(x, y, width, height);
    DrawInViewport(scene, camera, options, width, height);
    gl_.Disable(GL_SCISSOR_TEST);
  }

 private:
  // The mesh program that shades the lamps in light_mask (bit i: lamp i), with or without
  // highlights, for single objects or for instance batches, compiled on first use.
  const GlProgram& MeshProgram(unsigned light_mask, bool instanced, bool highlights) {
    GlProgram& program = mesh_programs_[instanced ? 1 : 0][highlights ? 1 : 0][light_mask];
    if (program.id() == 0) {
      const std::string defines = std::string(instanced ? "#define INSTANCED\n" : "") +
                                  (highlights ? "#define SPECULAR\n" : "") + "#define LIGHT_MASK " +
                                  std::to_string(light_mask) + "\n";
      program =
          GlProgram(gl_, WaterShader((defines + kMeshPlacement + kMeshVertex).c_str()).c_str(),
                    WaterShader((defines + kMeshFragment).c_str()).c_str());
    }
    return program;
  }

  // The tactical style's program (render/internal/tactical_shaders.h), compiled on first use.
  const GlProgram& TacticalProgram(bool instanced) {
    GlProgram& program = tactical_programs_[instanced ? 1 : 0];
    if (program.id() == 0) {
      const std::string defines = instanced ? "#define INSTANCED\n" : "";
      program = GlProgram(
          gl_, WaterShader((defines + kMeshPlacement + kTacticalMeshVertex).c_str()).c_str(),
          kTacticalMeshFragment);
    }
    return program;
  }

  // Makes program current for this viewport, setting its per-frame uniforms on first use.
  void UseMeshProgram(const GlProgram& program, const RenderScene& scene, const CameraPose& camera,
                      const DrawOptions& options, const Eigen::Matrix4f& view_projection) {
    if (std::find(programs_ready_.begin(), programs_ready_.end(), &program) !=
        programs_ready_.end()) {
      gl_.UseProgram(program.id());
      return;
    }
    SetWaterUniforms(program, scene, camera, options.look);
    gl_.UniformMatrix4fv(program.Uniform("u_view_projection"), 1, GL_FALSE, view_projection.data());
    programs_ready_.push_back(&program);
  }

  // The instance batches: the copies in view, one draw per batch.
  void DrawInstanceBatches(const RenderScene& scene, const CameraPose& camera,
                           const DrawOptions& options, const Eigen::Matrix4f& view_projection,
                           const Eigen::Vector3f& extinction,
                           const Eigen::Vector3f& view_extinction) {
    const Eigen::Vector3f eye = camera.eye_W.cast<float>();
    for (std::size_t b = 0; b < scene.instance_batches().size(); ++b) {
      const InstanceBatch& batch = scene.instance_batches()[b];
      if (batch.X_WO.empty() || batch.mesh >= meshes_.size()) continue;
      const GpuMesh& mesh = meshes_[batch.mesh];
      instance_data_.clear();
      unsigned mask = 0;
      for (const Eigen::Isometry3f& X : batch.X_WO) {
        const Eigen::Vector3f centre = X * mesh.bound.centre;
        if (!SphereInFrustum(view_projection, centre, mesh.bound.radius)) continue;
        if (options.style != ShadingStyle::kTactical) {
          mask |= LampMask(mesh, X.matrix(), 1.0f, false, eye, extinction, view_extinction,
                           batch.material);
        }
        instance_data_.insert(instance_data_.end(), X.matrix().data(), X.matrix().data() + 16);
      }
      const int copies = int(instance_data_.size() / 16);
      if (copies == 0) continue;
      const GpuBatch& gpu = BatchArrays(b, batch.mesh);
      const GlProgram& program = options.style == ShadingStyle::kTactical
                                     ? TacticalProgram(true)
                                     : MeshProgram(mask, true, ShadesHighlights(batch.material));
      UseMeshProgram(program, scene, camera, options, view_projection);
      SetMaterialUniforms(program, batch.material);
      SetFaceCulling(mesh.sides, false);  // the copies' poses are rigid: no mirror images
      gl_.BindVertexArray(gpu.vao);
      gl_.BindBuffer(GL_ARRAY_BUFFER, gpu.instance_vbo);
      gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(instance_data_.size() * sizeof(float)),
                     instance_data_.data(), GL_STREAM_DRAW);
      gl_.DrawElementsInstanced(GL_TRIANGLES, GLsizei(mesh.index_count), GL_UNSIGNED_INT, nullptr,
                                copies);
      ++statistics_.draw_calls;
      statistics_.instances += copies;
    }
  }

  // The lamps (bit i: lamp i) that can light mesh, placed by model (scaled by at most scale),
  // of material m: those that reach its bounding sphere and, if by_cells, one of its cells (an
  // instance batch of a thousand copies tests the spheres only: the cells would cost more than
  // they save there).
  unsigned LampMask(const GpuMesh& mesh, const Eigen::Matrix4f& model, float scale, bool by_cells,
                    const Eigen::Vector3f& eye, const Eigen::Vector3f& extinction,
                    const Eigen::Vector3f& view_extinction, const Material& m) const {
    const float reflectance = m.albedo.maxCoeff() + m.specular + m.emissive;
    const Eigen::Vector3f centre = (model * mesh.bound.centre.homogeneous()).head<3>();
    unsigned mask = 0;
    for (std::size_t i = 0; i < lamps_.size(); ++i) {
      if (!LampReaches(lamps_[i], centre, mesh.bound.radius * scale, eye, extinction,
                       view_extinction, reflectance)) {
        continue;
      }
      if (!by_cells || mesh.cells.empty()) {
        mask |= 1u << i;
        continue;
      }
      const LampInWorld& lamp = lamps_[i];
      // The box's reach along the lamp's axis from its centre (the support of the placed box).
      const Eigen::Vector3f axis_in_mesh =
          (model.block<3, 3>(0, 0).transpose() * lamp.direction).cwiseAbs();
      for (const Eigen::AlignedBox3f& cell : mesh.cells) {
        const Eigen::Vector3f c = (model * cell.center().homogeneous()).head<3>();
        const Eigen::Vector3f half = 0.5f * cell.sizes();
        // Wholly behind the lamp (a cone narrower than a half-space), or outside its cone
        // or its reach by the cell's bounding sphere.
        if (lamp.outer_angle < 1.5f &&
            (c - lamp.position).dot(lamp.direction) + half.dot(axis_in_mesh) < 0) {
          continue;
        }
        if (LampReaches(lamp, c, half.norm() * scale, eye, extinction, view_extinction,
                        reflectance)) {
          mask |= 1u << i;
          break;
        }
      }
    }
    return mask;
  }

  // Culls the faces of a closed surface that can only be seen from inside it, so they are never
  // rasterised and shaded (without this a hull's far side, drawn before its near side, went
  // through the whole lamp loop). A mirroring scale turns the winding over.
  void SetFaceCulling(SurfaceSides sides, bool mirrored) {
    if (sides == SurfaceSides::kBoth) {
      gl_.Disable(GL_CULL_FACE);
      return;
    }
    gl_.Enable(GL_CULL_FACE);
    gl_.CullFace((sides == SurfaceSides::kCounterClockwiseOut) != mirrored ? GL_BACK : GL_FRONT);
  }

  void SetMaterialUniforms(const GlProgram& program, const Material& m) {
    gl_.Uniform3fv(program.Uniform("u_albedo"), 1, m.albedo.data());
    gl_.Uniform1f(program.Uniform("u_specular"), m.specular);
    gl_.Uniform1f(program.Uniform("u_shininess"), std::max(m.shininess, 1.0f));
    gl_.Uniform1f(program.Uniform("u_emissive"), m.emissive);
  }

  // Batch b's vertex array for mesh, made on first use (or when the batch's mesh changed).
  const GpuBatch& BatchArrays(std::size_t b, MeshId mesh_id) {
    if (batches_.size() <= b) batches_.resize(b + 1);
    GpuBatch& batch = batches_[b];
    if (batch.vao != 0 && batch.mesh == mesh_id) return batch;
    ReleaseBatch(&batch);
    const GpuMesh& mesh = meshes_[mesh_id];
    batch.mesh = mesh_id;
    gl_.GenVertexArrays(1, &batch.vao);
    gl_.GenBuffers(1, &batch.instance_vbo);
    gl_.BindVertexArray(batch.vao);
    gl_.BindBuffer(GL_ARRAY_BUFFER, mesh.vbo);
    gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.ebo);
    gl_.EnableVertexAttribArray(0);
    gl_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    gl_.EnableVertexAttribArray(1);
    gl_.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                            reinterpret_cast<void*>(3 * sizeof(float)));
    gl_.BindBuffer(GL_ARRAY_BUFFER, batch.instance_vbo);
    for (unsigned column = 0; column < 4; ++column) {
      gl_.EnableVertexAttribArray(2 + column);
      gl_.VertexAttribPointer(2 + column, 4, GL_FLOAT, GL_FALSE, 16 * sizeof(float),
                              reinterpret_cast<void*>(std::uintptr_t(4 * column) * sizeof(float)));
      gl_.VertexAttribDivisor(2 + column, 1);
    }
    gl_.BindVertexArray(0);
    return batch;
  }

  void ReleaseBatch(GpuBatch* batch) {
    if (batch->vao == 0) return;
    gl_.DeleteVertexArrays(1, &batch->vao);
    gl_.DeleteBuffers(1, &batch->instance_vbo);
    *batch = GpuBatch{};
  }

  // The frame's lamps in the world, in the order of the shaders' arrays.
  void PlaceLamps(const RenderScene& scene) {
    lamps_.clear();
    const std::size_t count = std::min(scene.lights().size(), RenderScene::kMaxLights);
    for (std::size_t i = 0; i < count; ++i) {
      const SpotLight& light = scene.lights()[i];
      lamps_.push_back({scene.LightPosition_W(i).cast<float>(),
                        scene.LightDirection_W(i).normalized().cast<float>(), light.colour,
                        float(light.outer_angle), float(light.range)});
    }
  }

  // Clears the current viewport (within the scissor, if on) and draws the scene into it.
  void DrawInViewport(const RenderScene& scene, const CameraPose& camera,
                      const DrawOptions& options, int width, int height) {
    gl_.Enable(GL_DEPTH_TEST);
    gl_.DepthFunc(GL_LEQUAL);
    gl_.DepthMask(GL_TRUE);
    gl_.Disable(GL_BLEND);
    gl_.Disable(GL_CULL_FACE);
    gl_.ClearColor(0, 0, 0, 1);
    gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    const Eigen::Matrix4f view_projection =
        ProjectionMatrix(camera, double(width) / double(height)) * ViewMatrix(camera);

    // Last added first: the scenes add the seabed before the vehicles on it, so drawing it last
    // lets the depth test reject its pixels behind them before they are shaded. Objects outside
    // the view are skipped; each one is drawn by the program that shades only the lamps that can
    // reach it.
    PlaceLamps(scene);
    const Eigen::Vector3f eye = camera.eye_W.cast<float>();
    const Eigen::Vector3f extinction = options.look.extinction.cwiseMax(0.0f);
    const Eigen::Vector3f view_extinction =
        extinction * float(std::clamp(camera.fog_scale, 0.0, 1.0));
    programs_ready_.clear();
    statistics_ = DrawStatistics{};
    for (auto it = scene.objects().rbegin(); it != scene.objects().rend(); ++it) {
      const RenderObject& object = *it;
      if (!object.visible || object.mesh >= meshes_.size()) continue;
      const GpuMesh& mesh = meshes_[object.mesh];
      Eigen::Matrix4d model = object.X_WO.matrix();
      model.block<3, 3>(0, 0) = object.X_WO.linear() * object.scale.asDiagonal();
      const Eigen::Matrix4f model_f = model.cast<float>();
      const Eigen::Vector3f centre = (model_f * mesh.bound.centre.homogeneous()).head<3>();
      const float radius = mesh.bound.radius * float(object.scale.cwiseAbs().maxCoeff());
      if (!SphereInFrustum(view_projection, centre, radius)) continue;
      const Material& m = object.material;
      const GlProgram& program =
          options.style == ShadingStyle::kTactical
              ? TacticalProgram(false)
              : MeshProgram(LampMask(mesh, model_f, float(object.scale.cwiseAbs().maxCoeff()), true,
                                     eye, extinction, view_extinction, m),
                            false, ShadesHighlights(m));
      UseMeshProgram(program, scene, camera, options, view_projection);
      Eigen::Matrix4f normal_matrix = Eigen::Matrix4f::Identity();
      normal_matrix.block<3, 3>(0, 0) =
          (object.X_WO.linear() * object.scale.cwiseInverse().asDiagonal()).cast<float>();
      gl_.UniformMatrix4fv(program.Uniform("u_model"), 1, GL_FALSE, model_f.data());
      gl_.UniformMatrix4fv(program.Uniform("u_normal_matrix"), 1, GL_FALSE, normal_matrix.data());
      SetMaterialUniforms(program, m);
      SetFaceCulling(mesh.sides, object.scale.prod() < 0);
      gl_.BindVertexArray(mesh.vao);
      gl_.DrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
      ++statistics_.draw_calls;
    }

    DrawInstanceBatches(scene, camera, options, view_projection, extinction, view_extinction);

    // The water behind everything, drawn where nothing else was (depth test at the far plane).
    gl_.Disable(GL_CULL_FACE);
    SetWaterUniforms(background_program_, scene, camera, options.look);
    const Eigen::Matrix4f inverse = view_projection.inverse();
    gl_.UniformMatrix4fv(background_program_.Uniform("u_inverse_view_projection"), 1, GL_FALSE,
                         inverse.data());
    gl_.Uniform1i(background_program_.Uniform("u_columns"), kBackgroundColumns);
    gl_.Uniform1i(background_program_.Uniform("u_rows"), kBackgroundRows);
    gl_.BindVertexArray(empty_vao_);
    gl_.DrawArrays(GL_TRIANGLES, 0, 6 * kBackgroundColumns * kBackgroundRows);

    DrawLinesAndSnow(scene, camera, options, view_projection, height);

    gl_.BindVertexArray(0);
    gl_.UseProgram(0);
  }

  void ReleaseMeshes() {
    for (GpuMesh& m : meshes_) {
      gl_.DeleteVertexArrays(1, &m.vao);
      gl_.DeleteBuffers(1, &m.vbo);
      gl_.DeleteBuffers(1, &m.ebo);
    }
    meshes_.clear();
    for (GpuBatch& batch : batches_) ReleaseBatch(&batch);
    batches_.clear();
  }

  void UploadNewMeshes(const RenderScene& scene) {
    if (scene.uid() != scene_uid_) {
      // Another scene than last time: its mesh ids mean other meshes.
      ReleaseMeshes();
      scene_uid_ = scene.uid();
    }
    while (meshes_.size() < scene.meshes().size()) {
      const MeshData& data = scene.meshes()[meshes_.size()];
      GpuMesh mesh;
      Eigen::AlignedBox3f box;
      for (const Eigen::Vector3f& p : data.positions) box.extend(p);
      if (!box.isEmpty()) mesh.bound.centre = box.center();
      for (const Eigen::Vector3f& p : data.positions) {
        mesh.bound.radius = std::max(mesh.bound.radius, (p - mesh.bound.centre).norm());
      }
      std::vector<float> interleaved;
      interleaved.reserve(6 * data.positions.size());
      for (std::size_t i = 0; i < data.positions.size(); ++i) {
        const Eigen::Vector3f n =
            i < data.normals.size() ? data.normals[i] : Eigen::Vector3f::UnitZ();
        interleaved.insert(interleaved.end(), {data.positions[i].x(), data.positions[i].y(),
                                               data.positions[i].z(), n.x(), n.y(), n.z()});
      }
      gl_.GenVertexArrays(1, &mesh.vao);
      gl_.GenBuffers(1, &mesh.vbo);
      gl_.GenBuffers(1, &mesh.ebo);
      gl_.BindVertexArray(mesh.vao);
      gl_.BindBuffer(GL_ARRAY_BUFFER, mesh.vbo);
      gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(interleaved.size() * sizeof(float)),
                     interleaved.data(), GL_STATIC_DRAW);
      gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.ebo);
      gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                     GLsizeiptr(data.indices.size() * sizeof(std::uint32_t)), data.indices.data(),
                     GL_STATIC_DRAW);
      gl_.EnableVertexAttribArray(0);
      gl_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
      gl_.EnableVertexAttribArray(1);
      gl_.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                              reinterpret_cast<void*>(3 * sizeof(float)));
      gl_.BindVertexArray(0);
      mesh.index_count = int(data.indices.size());
      mesh.sides = ClosedSurfaceSides(data);
      mesh.cells = TouchedCells(data, box);
      meshes_.push_back(mesh);
    }
  }

  // The multisampled colour and depth targets, resized with the output.
  bool EnsureTargets(int width, int height) {
    if (msaa_fbo_ != 0 && width == target_width_ && height == target_height_) return true;
    ReleaseTargets();
    gl_.GenFramebuffers(1, &msaa_fbo_);
    gl_.GenRenderbuffers(2, msaa_rbo_);
    gl_.BindRenderbuffer(GL_RENDERBUFFER, msaa_rbo_[0]);
    gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width, height);
    gl_.BindRenderbuffer(GL_RENDERBUFFER, msaa_rbo_[1]);
    gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH_COMPONENT24, width,
                                       height);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                msaa_rbo_[0]);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_rbo_[1]);
    const bool complete = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    if (!complete) {
      // Fall back to drawing straight into the target, without anti-aliasing.
      ReleaseTargets();
      samples_ = 1;
      return false;
    }
    target_width_ = width;
    target_height_ = height;
    return true;
  }

  void ReleaseTargets() {
    if (msaa_fbo_ == 0) return;
    gl_.DeleteFramebuffers(1, &msaa_fbo_);
    gl_.DeleteRenderbuffers(2, msaa_rbo_);
    msaa_fbo_ = 0;
    msaa_rbo_[0] = msaa_rbo_[1] = 0;
  }

  void SetWaterUniforms(const GlProgram& program, const RenderScene& scene,
                        const CameraPose& camera, const UnderwaterLook& look) {
    gl_.UseProgram(program.id());
    const Eigen::Vector3f eye = camera.eye_W.cast<float>();
    const Eigen::Vector3f up = scene.up_W().cast<float>();
    gl_.Uniform3fv(program.Uniform("u_eye"), 1, eye.data());
    gl_.Uniform3fv(program.Uniform("u_up"), 1, up.data());
    gl_.Uniform3fv(program.Uniform("u_water"), 1, look.water_colour.data());
    const Eigen::Vector3f extinction = look.extinction.cwiseMax(0.0f);
    gl_.Uniform3fv(program.Uniform("u_extinction"), 1, extinction.data());
    const Eigen::Vector3f view_extinction =
        extinction * float(std::clamp(camera.fog_scale, 0.0, 1.0));
    gl_.Uniform3fv(program.Uniform("u_view_extinction"), 1, view_extinction.data());
    gl_.Uniform1f(program.Uniform("u_ambient"), std::max(look.ambient, 0.0f));
    gl_.Uniform1f(program.Uniform("u_beam_scatter"), std::max(look.beam_scatter, 0.0f));
    gl_.Uniform1f(program.Uniform("u_exposure"), std::max(look.exposure, 0.0f));
    const Eigen::Vector3f downwelling = look.downwelling_attenuation.cwiseMax(0.0f);
    gl_.Uniform3fv(program.Uniform("u_downwelling"), 1, downwelling.data());
    const int count = int(std::min(scene.lights().size(), RenderScene::kMaxLights));
    float pos[12] = {}, dir[12] = {}, colour[12] = {}, cos_inner[4] = {}, cos_outer[4] = {},
          cone_scale[4] = {}, range[4] = {};
    for (int i = 0; i < count; ++i) {
      const SpotLight& light = scene.lights()[std::size_t(i)];
      const Eigen::Vector3f p = scene.LightPosition_W(std::size_t(i)).cast<float>();
      const Eigen::Vector3f d = scene.LightDirection_W(std::size_t(i)).cast<float>();
      for (int k = 0; k < 3; ++k) {
        pos[3 * i + k] = p[k];
        dir[3 * i + k] = d[k];
        colour[3 * i + k] = light.colour[k];
      }
      cos_inner[i] = float(std::cos(light.inner_angle));
      cone_scale[i] = 1.0f / std::max(cos_inner[i] - float(std::cos(light.outer_angle)), 1e-6f);
      cos_outer[i] = float(std::cos(light.outer_angle));
      range[i] = float(light.range);
    }
    gl_.Uniform1i(program.Uniform("u_light_count"), count);
    gl_.Uniform3fv(program.Uniform("u_light_pos"), 4, pos);
    gl_.Uniform3fv(program.Uniform("u_light_dir"), 4, dir);
    gl_.Uniform3fv(program.Uniform("u_light_colour"), 4, colour);
    gl_.Uniform1fv(program.Uniform("u_light_cos_inner"), 4, cos_inner);
    gl_.Uniform1fv(program.Uniform("u_light_cone_scale"), 4, cone_scale);
    gl_.Uniform1fv(program.Uniform("u_light_cos_outer"), 4, cos_outer);
    gl_.Uniform1fv(program.Uniform("u_light_range"), 4, range);
  }

  void DrawLinesAndSnow(const RenderScene& scene, const CameraPose& camera,
                        const DrawOptions& options, const Eigen::Matrix4f& view_projection,
                        int height) {
    line_vertices_.clear();
    const Eigen::Vector3d up = scene.up_W();
    int grid_vertices = 0;
    if (options.show_grid && options.grid_spacing > 0 && options.grid_half_lines >= 1) {
      // The thesis's red reference grid: level, centred on the DSRV.
      Eigen::Vector3d a = options.grid_axis_W - options.grid_axis_W.dot(up) * up;
      if (a.norm() < 1e-6) a = up.unitOrthogonal();
      a.normalize();
      const Eigen::Vector3d b = up.cross(a);
      const int n = std::min(options.grid_half_lines, 32);
      const double extent = options.grid_spacing * n;
      for (int i = -n; i <= n; ++i) {
        const double offset = options.grid_spacing * i;
        const float alpha = i == 0 ? 1.0f : 0.7f;
        for (const auto& [along, across] : {std::pair{a, b}, std::pair{b, a}}) {
          const Eigen::Vector3d p0 = options.grid_centre_W + across * offset - along * extent;
          const Eigen::Vector3d p1 = options.grid_centre_W + across * offset + along * extent;
          for (const Eigen::Vector3d* p : {&p0, &p1}) {
            line_vertices_.push_back(
                {{float(p->x()), float(p->y()), float(p->z())}, {1.0f, 0.08f, 0.05f, alpha}});
          }
        }
      }
      grid_vertices = int(line_vertices_.size());
    }
    int snow_count = 0;
    if (options.look.marine_snow > 0) {
      // Particles fill a cube around the eye, wrapping as the eye moves, and sink slowly.
      snow_count = std::min(kSnowParticles, int(kSnowParticles * options.look.marine_snow));
      const Eigen::Vector3f eye = camera.eye_W.cast<float>();
      const Eigen::Vector3f sink = -scene.up_W().cast<float>() * float(0.03 * options.time);
      for (int i = 0; i < snow_count; ++i) {
        Eigen::Vector3f p;
        for (int k = 0; k < 3; ++k) {
          const float u = snow_seeds_[std::size_t(i)][k] * kSnowBox + sink[k] - eye[k];
          const float wrapped = u - kSnowBox * std::floor(u / kSnowBox);
          p[k] = eye[k] + wrapped - 0.5f * kSnowBox;
        }
        line_vertices_.push_back({{p.x(), p.y(), p.z()}, {0.75f, 0.8f, 0.75f, 0.55f}});
      }
    }
    if (line_vertices_.empty()) return;
    SetWaterUniforms(line_program_, scene, camera, options.look);
    gl_.UniformMatrix4fv(line_program_.Uniform("u_view_projection"), 1, GL_FALSE,
                         view_projection.data());
    gl_.Uniform1f(line_program_.Uniform("u_point_scale"), float(height) / 240.0f);
    gl_.Enable(GL_BLEND);
    gl_.BlendEquation(GL_FUNC_ADD);
    gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    gl_.Enable(GL_PROGRAM_POINT_SIZE);
    gl_.DepthMask(GL_FALSE);
    gl_.BindVertexArray(line_vao_);
    gl_.BindBuffer(GL_ARRAY_BUFFER, line_vbo_);
    gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(line_vertices_.size() * sizeof(LineVertex)),
                   line_vertices_.data(), GL_STREAM_DRAW);
    if (grid_vertices > 0) gl_.DrawArrays(GL_LINES, 0, grid_vertices);
    if (snow_count > 0) gl_.DrawArrays(GL_POINTS, grid_vertices, snow_count);
    gl_.DepthMask(GL_TRUE);
    gl_.Disable(GL_BLEND);
  }

  GlApi gl_;
  int samples_;
  static constexpr unsigned kLightMasks = 1u << RenderScene::kMaxLights;
  GlProgram mesh_programs_[2][2][kLightMasks];    // [instanced][highlights][light mask]
  GlProgram tactical_programs_[2];                // [instanced]
  std::vector<const GlProgram*> programs_ready_;  // uniforms set for the current viewport
  std::vector<LampInWorld> lamps_;
  std::vector<GpuBatch> batches_;
  std::vector<float> instance_data_;
  DrawStatistics statistics_;
  GlProgram background_program_;
  GlProgram line_program_;
  std::vector<GpuMesh> meshes_;
  std::uint64_t scene_uid_ = 0;
  unsigned empty_vao_ = 0;
  unsigned line_vao_ = 0;
  unsigned line_vbo_ = 0;
  unsigned msaa_fbo_ = 0;
  unsigned msaa_rbo_[2] = {0, 0};
  int target_width_ = 0;
  int target_height_ = 0;
  std::vector<Eigen::Vector3f> snow_seeds_;
  std::vector<LineVertex> line_vertices_;
};

namespace {

// The options as the renderer applies them: the tactical style has no fog, beams or marine snow.
DrawOptions StyledOptions(const DrawOptions& options) {
  if (options.style != ShadingStyle::kTactical) return options;
  DrawOptions styled = options;
  styled.look.extinction.setZero();
  styled.look.beam_scatter = 0;
  styled.look.marine_snow = 0;
  return styled;
}

}  // namespace

}  // namespace internal

Renderer::Renderer(GlProcLoader loader, int msaa_samples)
    : impl_(std::make_unique<internal::RendererImpl>(loader, msaa_samples)) {}

Renderer::~Renderer() = default;

void Renderer::Draw(const RenderScene& scene, const CameraPose& camera, const DrawOptions& options,
                    int width, int height, unsigned target_framebuffer) {
  impl_->Draw(scene, camera, internal::StyledOptions(options), width, height, target_framebuffer);
}

void Renderer::DrawInset(const RenderScene& scene, const CameraPose& camera,
                         const DrawOptions& options, int x, int y, int width, int height,
                         unsigned target_framebuffer) {
  impl_->DrawInset(scene, camera, internal::StyledOptions(options), x, y, width, height,
                   target_framebuffer);
}

const internal::GlApi& Renderer::gl() const { return impl_->gl(); }

const DrawStatistics& Renderer::last_draw() const { return impl_->statistics(); }

}  // namespace avalon
