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

// What the wide views keep in the picture: the DSRV's hull (half its 15 m length) and the seat
// (its radius, with a little deck around it). The aft seat of the submarine mesh when the
// targets name none (features.toml).
constexpr double kDsrvFramingRadius = 7.8;  // [m]
constexpr double kSeatFramingRadius = 1.5;  // [m]
constexpr double kFramedSeatX = -10.0;      // [m]
constexpr double kFramedSeatZ = 5.18;       // [m]
// The thesis switched fog off outside the DSRV view; the wide views keep a fifth of it, so depth
// still reads while the DSRV keeps its colour at 20-40 m.
constexpr double kWideViewFog = 0.2;

// The smallest sphere holding two spheres.
void EnclosingSphere(const Eigen::Vector3d& a, double ra, const Eigen::Vector3d& b, double rb,
                     Eigen::Vector3d* centre, double* radius) {
  const double d = (b - a).norm();
  if (d + rb <= ra || d < 1e-9) {
    *centre = a;
    *radius = std::max(ra, rb);
  } else if (d + ra <= rb) {
    *centre = b;
    *radius = rb;
  } else {
    *radius = 0.5 * (d + ra + rb);
    *centre = a + (b - a) / d * (*radius - ra);
  }
}

// Distance at which a sphere of this radius fills the vertical field of view with a margin (the
// 16:9 picture is wider than tall, so the height is what limits).
double FramingDistance(double radius, double fov_y) {
  return 1.08 * radius / std::sin(0.5 * fov_y);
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
  // The top and side views frame a sphere around the DSRV's hull and the target seat.
  const Eigen::Vector3d seat =
      targets.seat_W.allFinite()
          ? targets.seat_W
          : sub + targets.X_W_submarine.linear() * Eigen::Vector3d(kFramedSeatX, 0, kFramedSeatZ);
  Eigen::Vector3d frame_centre;
  double frame_radius = 0;
  EnclosingSphere(dsrv, kDsrvFramingRadius, seat, kSeatFramingRadius, &frame_centre, &frame_radius);

  CameraPose camera;
  camera.up_W = up;
  switch (view) {
    case ViewMode::kTop: {
      // Looking down on the DSRV and its seat, the submarine's bow at the top of the screen.
      camera.target_W = frame_centre;
      camera.eye_W = frame_centre + up * std::max(12.0, FramingDistance(frame_radius, 1.0));
      camera.up_W = sub_forward;
      camera.fov_y = 1.0;
      camera.fog_scale = kWideViewFog;
      camera.lens_shift_x = targets.framing_shift_x;
      break;
    }
    case ViewMode::kSide: {
      // From abeam of the submarine (its port side), a little above the pair, looking slightly
      // down so the seat on the deck shows.
      const Eigen::Vector3d abeam = up.cross(sub_forward).normalized();
      const double distance = std::max(14.0, FramingDistance(frame_radius, 0.9));
      camera.target_W = frame_centre;
      camera.eye_W = frame_centre + abeam * distance + up * (0.18 * distance);
      camera.fov_y = 0.9;
      camera.fog_scale = kWideViewFog;
      camera.lens_shift_x = targets.framing_shift_x;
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

CameraPose SkirtCamera(const ViewTargets& targets) {
  const Eigen::Matrix3d& R = targets.X_W_dsrv.linear();
  CameraPose camera;
  camera.eye_W = targets.X_W_dsrv * targets.p_skirt_camera_dsrv;
  camera.target_W = camera.eye_W + R * targets.skirt_axis_dsrv.normalized() * 5.0;
  camera.up_W = R.col(0);  // the bow at the top of the picture
  camera.fov_y = 1.5;
  camera.near_clip = 0.03;
  camera.far_clip = 300.0;
  camera.fog_scale = 1.0;
  return camera;
}

bool ProjectToNdc(const CameraPose& camera, double aspect, const Eigen::Vector3d& p_W,
                  Eigen::Vector2d* ndc) {
  const Eigen::Vector4f clip = ProjectionMatrix(camera, aspect) * ViewMatrix(camera) *
                               Eigen::Vector4f(float(p_W.x()), float(p_W.y()), float(p_W.z()), 1);
  if (!(clip.w() > 1e-6f)) return false;
  *ndc = Eigen::Vector2d(clip.x() / clip.w(), clip.y() / clip.w());
  return true;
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
  p(0, 2) = -camera.lens_shift_x;  // x_ndc += shift (w = -z_camera)
  p(2, 2) = (f + n) / (n - f);
  p(2, 3) = 2.0 * f * n / (n - f);
  p(3, 2) = -1.0;
  return p.cast<float>();
}

}  // namespace avalon
