#include "render/skirt_camera.h"

#include <algorithm>
#include <cmath>

namespace avalon {

SkirtCameraInset ComputeSkirtInset(const ViewTargets& targets, const SkirtCameraMarks& marks,
                                   int frame_width, int frame_height) {
  SkirtCameraInset inset;
  inset.shown = true;
  const float margin = std::max(4.0f, 0.015f * float(frame_height));
  inset.height = std::round(0.36f * float(frame_height));
  inset.width = std::round(inset.height * 4.0f / 3.0f);
  inset.x = float(frame_width) - inset.width - margin;
  inset.y = float(frame_height) - inset.height - margin;
  inset.offset = marks.offset;
  inset.tilt_deg = marks.tilt * 180.0 / M_PI;
  inset.rim_height = marks.rim_height;

  const CameraPose camera = SkirtCamera(targets);
  const double aspect = double(inset.width) / double(inset.height);
  auto to_pixels = [&](const Eigen::Vector2d& ndc, float* px, float* py) {
    *px = inset.x + float(0.5 * (ndc.x() + 1.0)) * inset.width;
    *py = inset.y + float(0.5 * (1.0 - ndc.y())) * inset.height;
  };
  // Pixels per metre at a distance along the axis: the projection's focal length.
  const double focal_px = 0.5 * inset.height / std::tan(0.5 * camera.fov_y);
  const Eigen::Vector3d axis = (camera.target_W - camera.eye_W).normalized();

  Eigen::Vector2d ndc;
  const double seat_depth = (marks.seat_W - camera.eye_W).dot(axis);
  if (seat_depth > camera.near_clip && ProjectToNdc(camera, aspect, marks.seat_W, &ndc)) {
    inset.seat_visible = true;
    to_pixels(ndc, &inset.seat_x, &inset.seat_y);
    inset.seat_radius = float(focal_px * marks.seat_inner_radius / seat_depth);
  }
  // The rim lands at the seat's distance: its opening drawn at that scale, capped to the inset.
  const double depth = std::max(seat_depth, 0.3);
  inset.rim_radius =
      std::min(float(focal_px * marks.rim_inner_radius / depth), 0.48f * inset.height);
  // The seat normal's direction seen from the camera: a point one metre from the eye against it.
  if (ProjectToNdc(camera, aspect, camera.eye_W - marks.seat_normal_W.normalized(), &ndc) &&
      std::abs(ndc.x()) < 1.5 && std::abs(ndc.y()) < 1.5) {
    inset.tilt_visible = true;
    to_pixels(ndc, &inset.tilt_x, &inset.tilt_y);
  }
  return inset;
}

void DrawSkirtCamera(Renderer* renderer, RenderScene* scene, const DockingSceneIds& ids,
                     const ViewTargets& targets, const DrawOptions& options,
                     const SkirtCameraInset& inset, int frame_height) {
  if (!inset.shown) return;
  const bool dsrv_visible = scene->object(ids.dsrv).visible;
  const bool lamps_visible = scene->object(ids.lamps).visible;
  scene->SetVisible(ids.dsrv, false);
  scene->SetVisible(ids.lamps, false);
  DrawOptions inset_options = options;
  inset_options.show_grid = false;
  // OpenGL's viewport origin is the lower-left corner.
  const int y_gl = frame_height - int(inset.y + inset.height);
  renderer->DrawInset(*scene, SkirtCamera(targets), inset_options, int(inset.x), y_gl,
                      int(inset.width), int(inset.height));
  scene->SetVisible(ids.dsrv, dsrv_visible);
  scene->SetVisible(ids.lamps, lamps_visible);
}

bool SkirtCameraWanted(const Eigen::Vector3d& rim_W, const Eigen::Vector3d& seat_W) {
  return (rim_W - seat_W).norm() < 12.0;
}

}  // namespace avalon
