// The OpenGL 3.3 core renderer shared by the offscreen (OSMesa) and window (GLFW) backends.
#pragma once

#include <memory>

#include <Eigen/Core>

#include "render/camera.h"
#include "render/gl_api.h"
#include "render/scene.h"

namespace avalon {

/// The underwater look: light and colour are absorbed along every path through the water
/// (Beer-Lambert, per colour channel, red first), so distant things fade into the water colour.
struct UnderwaterLook {
  Eigen::Vector3f water_colour{0.010f, 0.075f, 0.095f};  ///< colour of distant water, linear RGB
  Eigen::Vector3f extinction{0.16f, 0.045f, 0.040f};     ///< per-channel extinction [1/m], >= 0
  /// Diffuse attenuation of the downwelling light [1/m] per channel (red first): a surface deeper
  /// than the camera gets less ambient light, and bluer; one above it more. Relative to the
  /// camera's depth, so the exposure follows the camera as a diver's eye would.
  Eigen::Vector3f downwelling_attenuation{0.030f, 0.012f, 0.010f};
  float ambient = 0.45f;      ///< dim downwelling daylight left at depth, >= 0 (0: none)
  float beam_scatter = 1.0f;  ///< strength of the visible floodlight beams in the water, >= 0
  float marine_snow = 1.0f;   ///< density of drifting particles, 0 disables
  /// Linear scale before the filmic tone curve (ACES, Narkowicz's fit): 1 leaves the scene's
  /// radiance as is; higher opens up the dark water without clipping the floodlit patches.
  float exposure = 1.8f;
};

/// How the renderer shades the scene.
enum class ShadingStyle {
  /// The docking demo's picture: floodlights with their beams, fog, marine snow (UnderwaterLook).
  kUnderwater,
  /// The instructor station's tactical view: each surface lit per vertex by daylight from above
  /// and a lamp at the eye; no floodlights, beams, fog or marine snow (the water behind is kept).
  /// Every vehicle is legible at any range, and a frame costs a fraction of kUnderwater's.  As in
  /// every style, the hidden side of a closed mesh (ClosedSurfaceSides, mesh.h) is culled, which
  /// halves the triangles of the thousand markers, where llvmpipe's cost lies.
  kTactical,
};

/// Per-frame drawing options.
struct DrawOptions {
  UnderwaterLook look;
  ShadingStyle style = ShadingStyle::kUnderwater;
  bool show_grid = false;  ///< the thesis's reference grid around the DSRV
  /// Grid centre [m] and axes: a level square grid, drawn in the plane through the centre that is
  /// perpendicular to the world up, with lines along grid_axis_W (made horizontal here).
  Eigen::Vector3d grid_centre_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d grid_axis_W = Eigen::Vector3d::UnitX();
  double grid_spacing = 2.0;  ///< between lines [m], > 0
  int grid_half_lines = 8;    ///< lines each side of the centre, >= 1
  double time = 0;            ///< simulation time [s]; the marine snow drifts with it
};

/// What the last Draw or DrawInset call drew, after culling what is out of view.
struct DrawStatistics {
  int draw_calls = 0;  ///< mesh draw calls (the water, lines and particles not counted)
  int instances = 0;   ///< copies drawn from the scene's instance batches
};

namespace internal {
class RendererImpl;
}

/// Draws a RenderScene into the current framebuffer. Needs a current OpenGL 3.3 core context for
/// its whole life (construction, Draw and destruction).
class Renderer {
 public:
  /// @param loader the context's GetProcAddress.
  /// @param msaa_samples multisample anti-aliasing samples (1 disables). Under llvmpipe 4 samples
  /// cost about three times the frame time of 1, so the headless default is 1.
  /// Throws std::runtime_error if a GL entry point is missing or a shader fails to compile.
  Renderer(GlProcLoader loader, int msaa_samples = 1);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders the scene into framebuffer target_framebuffer (0: the default one), of width × height
  /// pixels. Uploads meshes added since the last call. Never throws.
  void Draw(const RenderScene& scene, const CameraPose& camera, const DrawOptions& options,
            int width, int height, unsigned target_framebuffer = 0);

  /// Renders the scene into the rectangle of width × height pixels whose lower-left corner is
  /// (x, y) in framebuffer target_framebuffer, leaving the rest of it as it was: a
  /// picture-in-picture over a frame already drawn (without MSAA). Never throws.
  void DrawInset(const RenderScene& scene, const CameraPose& camera, const DrawOptions& options,
                 int x, int y, int width, int height, unsigned target_framebuffer = 0);

  const internal::GlApi& gl() const;
  /// What the last Draw or DrawInset drew.
  const DrawStatistics& last_draw() const;

 private:
  std::unique_ptr<internal::RendererImpl> impl_;
};

}  // namespace avalon
