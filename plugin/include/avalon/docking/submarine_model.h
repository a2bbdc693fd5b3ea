// The thesis's submarine (Zehner 1993 §III.C, Eq 21–22): a kinematic target whose speed and yaw
// rate follow their commands through an ideal autopilot with one time constant T_a,
//     u̇ = (u_c − u) / T_a,     ṙ = (r_c − r) / T_a,
// integrated with Heun's method (the explicit trapezoid rule, McGhee 1975) together with the
// kinematics of thesis Eq 6–7 for a boat at constant list φ and trim θ:
//     ṗ_ned = R_NS(φ, θ, ψ) [u 0 0]ᵀ,     ψ̇ = r cos φ / cos θ.
// All quantities are SI and marine convention (NED position, Euler angles of the SNAME frame).
//
// Ordered course (the thesis's operator orders, §VII.A.2: course 10° to port or starboard, 4 kn,
// all stop). The thesis gives the autopilot that regulates course only as "a fixed time constant";
// ours closes the course loop on Eq 22 with the yaw-rate command
//     r_c = k (ψ_c − ψ),   k = 1 / (4 T_a),
// wrapped to ±π and clamped to max_yaw_rate. With Eq 22 the heading error e = ψ_c − ψ then obeys
// T_a ë + ė + k e = 0, whose roots are both −1/(2 T_a): the fastest response without overshoot
// (critical damping), with T_a the only time constant. From rest (r = 0) an order of e₀ gives
//     e(t) = e₀ (1 + t / (2 T_a)) e^(−t / (2 T_a)),   r(t) = e₀ t / (4 T_a²) e^(−t / (2 T_a)).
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

  /// Commanded speed u_c [m/s] and yaw rate r_c [rad/s] (clamped to the settings' limits); ends
  /// an ordered course. Throws std::invalid_argument for non-finite values (an API entry check).
  void Command(double speed, double yaw_rate);
  /// Orders speed u_c [m/s] (clamped), keeping the yaw-rate command or ordered course. Throws
  /// std::invalid_argument for a non-finite value.
  void OrderSpeed(double speed);
  /// Orders course ψ_c [rad] (wrapped to (−π, π]): from now on r_c is the course law above.
  /// Throws std::invalid_argument for a non-finite value.
  void OrderCourse(double heading);
  /// The yaw-rate gain k of the course law [1/s]: 1 / (4 T_a).
  double course_gain() const { return 0.25 / settings_.time_constant; }
  bool course_ordered() const { return course_ordered_; }
  /// The ordered course ψ_c [rad]; the present heading when no course is ordered.
  double ordered_course() const { return course_ordered_ ? course_ : motion_.attitude.yaw; }
  double commanded_speed() const { return speed_command_; }
  /// r_c [rad/s] at the present state (the course law's output while a course is ordered).
  double commanded_yaw_rate() const { return YawRateCommand(motion_.attitude.yaw); }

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
  double YawRateCommand(double yaw) const;

  SubmarineModelSettings settings_;
  SubmarineMotion motion_;
  double speed_command_ = 0;
  double yaw_rate_command_ = 0;
  bool course_ordered_ = false;
  double course_ = 0;  // ψ_c [rad] while course_ordered_
};

}  // namespace avalon
