#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace avalon {
namespace {

constexpr const char* kViewNames[kViewModeCount] = {"top", "side", "dsrv", "chase", "orbit"};

// A unit horizontal vector (perpendicular to up): v's horizontal part, or a fallback if v is
// vertical.
Eigen::Vector3d Horizontal(const Eigen::Vector3d& v, const Eigen::Vector3d& up) {
  Eigen::Vector3d h = v - v.dot(up) * up;
  if (h.norm() < 1e-6) {
    h = up.unitOrthogonal();
  }
  return h.normalized();
}

}  // namespace

const char* ViewModeName(ViewMode view) { return kViewNames[static_cast<int>(view)]; }

bool ParseViewMode(const char* name, ViewMode* view) {
  if (name == nullptr) return false;
  for (int i = 0; i < kViewModeCount; ++i) {
    if (std::strcmp(name, kViewNames[i]) == 0) {
      *view = static_cast<ViewMode>(i);
      return true;
    }
  }
  return false;
}

ViewMode NextView(ViewMode view) {
  return static_cast<ViewMode>((static_cast<int>(view) + 1) % kViewModeCount);
}

CameraPose ComputeCamera(ViewMode view, const ViewTargets& targets, const OrbitState& orbit) {
  const Eigen::Vector3d up = targets.up_W.normalized();
  const Eigen::Vector3d dsrv = targets.X_W_dsrv.translation();
  const Eigen::Vector3d sub = targets.X_W_submarine.translation();
  const Eigen::Vector3d dsrv_forward = targets.X_W_dsrv.linear().col(0);
  const Eigen::Vector3d sub_forward = Horizontal(targets.X_W_submarine.linear().col(0), up);
  // Horizontal distance between the vehicles: the wide views frame both.
  const Eigen::Vector3d gap = dsrv - sub;
  const double separation = (gap - gap.dot(up) * up).norm();

  CameraPose camera;
  camera.up_W = up;
  switch (view) {
    case ViewMode::kTop: {
      // Looking down from above the DSRV, the submarine's bow at the top of the screen.
      camera.target_W = dsrv;
      camera.eye_W = dsrv + up * std::max(30.0, 1.2 * separation + 10.0);
      camera.up_W = sub_forward;
      camera.fov_y = 1.0;
      camera.fog_scale = 0.35;
      break;
    }
    case ViewMode::kSide: {
      // From abeam of the submarine (its port side), level with the midpoint of the two vehicles.
      const Eigen::Vector3d mid = 0.5 * (dsrv + sub);
      const Eigen::Vector3d abeam = up.cross(sub_forward).normalized();
      camera.target_W = mid;
      camera.eye_W = mid + abeam * std::max(45.0, 1.1 * separation + 25.0) + up * 4.0;
      camera.fov_y = 0.9;
      camera.fog_scale = 0.35;
      break;
    }
    case ViewMode::kDsrv: {
      // The DSRV's camera: fixed to its hull, tilted down towards the mating hatch below.
      const Eigen::Matrix3d& R = targets.X_W_dsrv.linear();
      const double t = targets.dsrv_camera_tilt;
      const Eigen::Vector3d look_B(std::cos(t), 0, -std::sin(t));
      camera.eye_W = targets.X_W_dsrv * targets.p_camera_dsrv;
      camera.target_W = camera.eye_W + R * look_B * 10.0;
      camera.up_W = R.col(2);
      camera.fov_y = 1.05;
      camera.near_clip = 0.05;
      break;
    }
    case ViewMode::kChase: {
      // Behind and above the DSRV along its horizontal heading.
      const Eigen::Vector3d heading = Horizontal(dsrv_forward, up);
      camera.target_W = dsrv + heading * 2.0;
      camera.eye_W = dsrv - heading * 14.0 + up * 5.0;
      camera.fov_y = 0.85;
      break;
    }
    case ViewMode::kOrbit: {
      const double elevation = std::clamp(orbit.elevation, -1.5, 1.5);
      const double distance = std::clamp(orbit.distance, 2.0, 500.0);
      // Azimuth is measured about up from the world axis most nearly horizontal among x and y.
      const Eigen::Vector3d e1 = Horizontal(
          std::abs(up.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY(), up);
      const Eigen::Vector3d e2 = up.cross(e1);
      const Eigen::Vector3d dir =
          std::cos(elevation) * (std::cos(orbit.azimuth) * e1 + std::sin(orbit.azimuth) * e2) +
          std::sin(elevation) * up;
      camera.target_W = dsrv;
      camera.eye_W = dsrv + dir * distance;
      break;
    }
  }
  return camera;
}

Eigen::Matrix4f ViewMatrix(const CameraPose& camera) {
  const Eigen::Vector3d f = (camera.target_W - camera.eye_W).normalized();
  Eigen::Vector3d s = f.cross(camera.up_W);
  if (s.norm() < 1e-9) s = f.unitOrthogonal();
  s.normalize();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(camera.eye_W);
  m(1, 3) = -u.dot(camera.eye_W);
  m(2, 3) = f.dot(camera.eye_W);
  return m.cast<float>();
}

Eigen::Matrix4f ProjectionMatrix(const CameraPose& camera, double aspect) {
  const double t = 1.0 / std::tan(0.5 * camera.fov_y);
  const double n = camera.near_clip;
  const double f = camera.far_clip;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (f + n) / (n - f);
  p(2, 3) = 2.0 * f * n / (n - f);
  p(3, 2) = -1.0;
  return p.cast<float>();
}

}  // namespace avalon
