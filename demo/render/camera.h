// The views: the thesis's top, side and DSRV-camera views, plus chase and free orbit.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace avalon {

/// Which viewpoint the renderer uses. The first three are the thesis's (Zehner 1993, §VII.B).
enum class ViewMode {
  kTop,    ///< looking straight down on the DSRV and the submarine
  kSide,   ///< from abeam of the submarine, level, seeing both vehicles
  kDsrv,   ///< the DSRV's own camera: at its nose, looking forward and down
  kChase,  ///< behind and above the DSRV, turning with its heading
  kOrbit,  ///< free orbit around the DSRV (mouse drag / scroll in the window)
};
inline constexpr int kViewModeCount = 5;

/// Short lower-case name ("top", "side", "dsrv", "chase", "orbit"), as used by --view flags.
const char* ViewModeName(ViewMode view);
/// Parses a name from ViewModeName; returns false (view untouched) for anything else.
bool ParseViewMode(const char* name, ViewMode* view);
/// The next view in the cycle top → side → dsrv → chase → orbit → top.
ViewMode NextView(ViewMode view);

/// A perspective camera in the world frame W.
struct CameraPose {
  Eigen::Vector3d eye_W = Eigen::Vector3d(-20, 0, 5);  ///< camera position [m]
  Eigen::Vector3d target_W = Eigen::Vector3d::Zero();  ///< point looked at [m]
  Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();     ///< screen-up hint (not parallel to view)
  double fov_y = 0.9;                                  ///< vertical field of view [rad]
  double near_clip = 0.1;                              ///< [m], > 0
  double far_clip = 2000.0;                            ///< [m], > near_clip
  /// Scales the water's extinction along lines of sight, in [0, 1]. The thesis switched fog off
  /// outside the DSRV view; the top and side views keep a little (0.35) so depth still reads.
  double fog_scale = 1.0;
};

/// Where the vehicles are. Body frames follow the mesh convention: x forward, y port, z up (FLU),
/// so "forward" is the body x axis and "down" the body -z axis.
struct ViewTargets {
  Eigen::Isometry3d X_W_dsrv = Eigen::Isometry3d::Identity();       ///< DSRV pose in W [m]
  Eigen::Isometry3d X_W_submarine = Eigen::Isometry3d::Identity();  ///< submarine pose in W [m]
  Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();                  ///< world up, unit
  Eigen::Vector3d p_camera_dsrv = Eigen::Vector3d(7.6, 0, -0.3);    ///< DSRV camera in its body [m]
  double dsrv_camera_tilt = 0.6;  ///< DSRV camera looks this far below its body x axis [rad]
};

/// The free-orbit camera's state, changed by mouse input.
struct OrbitState {
  double azimuth = 2.4;     ///< about world up, from world x (or y if x is vertical) [rad]
  double elevation = 0.35;  ///< above the horizontal [rad], clamped to (-1.5, 1.5)
  double distance = 18.0;   ///< from the DSRV [m], clamped to [2, 500]
};

/// The camera for a view. Pure function of its inputs; never throws.
CameraPose ComputeCamera(ViewMode view, const ViewTargets& targets, const OrbitState& orbit);

/// Right-handed view matrix (world → camera, camera looks down its -z).
Eigen::Matrix4f ViewMatrix(const CameraPose& camera);
/// OpenGL projection matrix (camera → clip) for an aspect ratio width / height.
Eigen::Matrix4f ProjectionMatrix(const CameraPose& camera, double aspect);

}  // namespace avalon
