// The state of a vehicle in the marine convention, as the hydrodynamics action last saw it.
#pragma once

#include "avalon/frames.h"
#include "avalon/types.h"

namespace avalon {

/// A state the model cannot have produced honestly (a sign typo in the coefficients, an unstable
/// set of them, a NaN from outside). Latched: the first one stays until the action is rebuilt.
enum class StateFault : int {
  kNone = 0,
  kNonFinite,    ///< the substep met or produced a NaN or infinity; the body was left alone
  kSpeed,        ///< speed through the water above the model's max_speed (ModelLimits)
  kAngularRate,  ///< angular rate above the model's max_angular_rate
};

/// "none", "non-finite state", "speed beyond the model's max_speed", ...
const char* StateFaultName(StateFault fault);

struct VehicleState {
  double time = 0;  ///< water clock [s]
  // Pose.
  Matrix3 R_WS = Matrix3::Identity();      ///< SNAME body frame in the world
  Vector3 p_WoO_W = Vector3::Zero();       ///< reference point O in the world [m]
  Matrix3 R_NS = Matrix3::Identity();      ///< SNAME body frame in NED
  Vector3 position_ned = Vector3::Zero();  ///< O in NED from the water's origin [m] (n, e, d)
  double depth = 0;                        ///< of O [m]
  // Velocities of O, in S.
  Vector6 nu = Vector6::Zero();         ///< over ground [u v w p q r] [m/s, rad/s]
  Vector6 nu_r = Vector6::Zero();       ///< through the water (relative to the current)
  Vector3 current_S = Vector3::Zero();  ///< water velocity at O [m/s], S
  // Mass properties in force (dry mass plus payloads: ballast, trim, people).
  double mass = 0;                              ///< [kg]
  Vector3 center_of_gravity = Vector3::Zero();  ///< r_OG [m], S
  // Hydrostatics.
  double submerged_volume = 0;                   ///< [m^3]
  Vector3 center_of_buoyancy = Vector3::Zero();  ///< of the submerged part, r_OB [m], S
  double wetted_fraction = 1;                    ///< submerged / displaced volume, in [0, 1]
  // Health (latched at the first fault).
  StateFault fault = StateFault::kNone;
  double fault_time = 0;   ///< water clock at the fault [s]
  double fault_value = 0;  ///< the offending speed [m/s] or rate [rad/s]; 0 for kNonFinite

  /// φ θ ψ of R_NS [rad] (frames.h), computed on each call. Const, so that assigning to it (which
  /// would do nothing) does not compile: set R_NS instead.
  const EulerAngles attitude() const { return EulerFromRotation(R_NS); }
  /// Speed over ground [m/s].
  double Speed() const { return nu.head<3>().norm(); }
  /// Speed through the water [m/s].
  double SpeedThroughWater() const { return nu_r.head<3>().norm(); }
  /// World position of a point given in S from O [m].
  Vector3 PointWorld(const Vector3& p_OP_S) const { return p_WoO_W + R_WS * p_OP_S; }
};

}  // namespace avalon
