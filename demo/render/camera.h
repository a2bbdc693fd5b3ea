// The views: the thesis's top, side and DSRV-camera views, plus chase and free orbit.
#pragma once

#include <limits>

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
  /// Off-axis lens shift: moves the picture's content right by this much of the half-width (NDC),
  /// without changing the perspective, e.g. to clear the instrument panel on the left.
  double lens_shift_x = 0;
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
  /// Centre of the target hatch seat's face in W [m]; NaN: the aft seat of the submarine's mesh
  /// (AftSeatCentre in docking_scene.h). The side and top views frame the DSRV and this seat.
  Eigen::Vector3d seat_W = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// The skirt camera, in the DSRV's body: inside the mating skirt, looking out along its axis.
  Eigen::Vector3d p_skirt_camera_dsrv = Eigen::Vector3d(0, 0, -1.3);  ///< [m]
  Eigen::Vector3d skirt_axis_dsrv = -Eigen::Vector3d::UnitZ();        ///< unit, towards the seat
  /// Lens shift of the top and side views (CameraPose::lens_shift_x): where the free part of the
  /// picture is centred when instruments cover its left side (0: centred).
  double framing_shift_x = 0;
};

/// The free-orbit camera's state, changed by mouse input.
struct OrbitState {
  double azimuth = 2.4;     ///< about world up, from world x (or y if x is vertical) [rad]
  double elevation = 0.35;  ///< above the horizontal [rad], clamped to (-1.5, 1.5)
  double distance = 18.0;   ///< from the DSRV [m], clamped to [2, 500]
};

/// The camera for a view. Pure function of its inputs; never throws. The top and side views frame
/// the DSRV (a 15 m hull) and its target seat together, as close as keeps both in the picture,
/// so the DSRV fills a useful part of the frame throughout the approach.
CameraPose ComputeCamera(ViewMode view, const ViewTargets& targets, const OrbitState& orbit);

/// The skirt camera (the DSRV's landing CCTV): inside the mating skirt, looking down its axis at
/// the hatch seat, the DSRV's bow at the top of the picture. Wide angle (fov_y 1.5 rad) and no
/// thinning of the water's extinction. The DSRV's own hull should not be drawn in it.
CameraPose SkirtCamera(const ViewTargets& targets);

/// Where a world point appears in a camera's picture of aspect width / height: normalised device
/// coordinates in [-1, 1] (x right, y up) in *ndc; false if it is behind the camera.
bool ProjectToNdc(const CameraPose& camera, double aspect, const Eigen::Vector3d& p_W,
                  Eigen::Vector2d* ndc);

/// Right-handed view matrix (world → camera, camera looks down its -z).
Eigen::Matrix4f ViewMatrix(const CameraPose& camera);
/// OpenGL projection matrix (camera → clip) for an aspect ratio width / height.
Eigen::Matrix4f ProjectionMatrix(const CameraPose& camera, double aspect);

}  // namespace avalon
