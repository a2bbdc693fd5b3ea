// The thesis's submarine (Zehner 1993 §III.C, Eq 21–22): a kinematic target whose speed and yaw
// rate follow their commands through an ideal autopilot with one time constant T_a,
//     u̇ = (u_c − u) / T_a,     ṙ = (r_c − r) / T_a,
// integrated with Heun's method (the explicit trapezoid rule, McGhee 1975) together with the
// kinematics of thesis Eq 6–7 for a boat at constant list φ and trim θ:
//     ṗ_ned = R_NS(φ, θ, ψ) [u 0 0]ᵀ,     ψ̇ = r cos φ / cos θ.
// All quantities are SI and marine convention (NED position, Euler angles of the SNAME frame).
#pragma once

#include "avalon/frames.h"
#include "avalon/types.h"

namespace avalon {

struct SubmarineModelSettings {
  double time_constant = 30.0;  ///< T_a of the speed and yaw-rate responses [s], > 0
  double max_speed = 10.0;      ///< |u_c| is clamped to this [m/s] (688 class: ~33 kn submerged)
  double max_yaw_rate = 0.05;   ///< |r_c| is clamped to this [rad/s]
};

/// The submarine's kinematic state.
struct SubmarineMotion {
  Vector3 position_ned = Vector3::Zero();  ///< reference point O [m], NED
  EulerAngles attitude;                    ///< list φ and trim θ stay constant; ψ integrates r
  double speed = 0;                        ///< u, along the body x axis [m/s]
  double yaw_rate = 0;                     ///< r, about the body z axis [rad/s]
};

class SubmarineModel {
 public:
  /// Throws std::invalid_argument for a non-positive time constant, negative limits or a
  /// non-finite initial state.
  SubmarineModel(const SubmarineModelSettings& settings, const SubmarineMotion& initial);

  /// Commanded speed u_c [m/s] and yaw rate r_c [rad/s] (clamped to the settings' limits).
  /// Throws std::invalid_argument for non-finite values (an API entry check).
  void Command(double speed, double yaw_rate);
  double commanded_speed() const { return speed_command_; }
  double commanded_yaw_rate() const { return yaw_rate_command_; }

  /// Advances the model by dt [s] with one Heun step. Never throws or allocates.
  void Step(double dt);

  const SubmarineMotion& motion() const { return motion_; }
  const SubmarineModelSettings& settings() const { return settings_; }
  /// R_NS of the body.
  Matrix3 R_NS() const { return RotationFromEuler(motion_.attitude); }
  /// Velocity of O over ground [m/s], NED.
  Vector3 VelocityNed() const;
  /// Angular velocity of the body [rad/s], NED (the yaw rate about the body z axis).
  Vector3 AngularVelocityNed() const;

 private:
  SubmarineModelSettings settings_;
  SubmarineMotion motion_;
  double speed_command_ = 0;
  double yaw_rate_command_ = 0;
};

}  // namespace avalon
