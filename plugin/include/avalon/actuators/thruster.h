// Thrusters and propellers: open-water propeller law, rotor dynamics, limits, dead band.
//
//   T = ρ D⁴ K_T(J) n|n|      along the thruster's direction d [N]
//   Q = ρ D⁵ K_Q(J) n|n|      the water's torque on the propeller [N·m]; the hull takes the
//                             motor's −τ_m·h·d (τ_m = Q in steady running, Q + J ω̇ for kMotor)
// with n the shaft speed [rev/s] (rpm / 60), D the diameter [m], h = +1 for a propeller that turns
// right-handed about d at positive n (then the water's drag torque, and so the torque on the
// vehicle, is about −d), and the advance ratio J = V_a / (|n| D), V_a = (1 − w) · (inflow along d),
// the inflow being the water velocity relative to the thruster, taken from the local flow
// (body rotation and current included). The curves are evaluated with |J| ≤ 5, beyond any
// open-water data. Positive n pushes the vehicle along +d; negative n uses
// the reverse curves. Thrust and torque fade to zero as the thruster leaves the water (its depth
// goes from +D/2 to −D/2). Everything is in the SNAME body frame S about the reference point O.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "avalon/effector.h"
#include "avalon/types.h"

namespace avalon {

/// A non-dimensional coefficient as a function of the advance ratio: K(J).
/// Either a polynomial (c0 + c1 J + c2 J² ...) or a table linear in J (constant beyond its ends).
/// A single polynomial coefficient is a constant.
struct PropellerCurve {
  std::vector<double> polynomial;   ///< c0, c1, ...; used when `table_j` is empty
  std::vector<double> table_j;      ///< advance ratios, strictly increasing
  std::vector<double> table_value;  ///< K at table_j
  /// K(J). Does not allocate.
  double Evaluate(double j) const;
  /// Throws std::invalid_argument for an empty curve, mismatched table sizes, a table that does not
  /// increase, or non-finite numbers; `what` names the curve in the message.
  void Validate(std::string_view what) const;
};

/// How the shaft speed follows its command.
enum class RotorDynamics {
  kInstant,     ///< n = command at once
  kFirstOrder,  ///< τ ṅ = n_cmd − n, discretised exactly (exponential over the substep)
  kMotor,       ///< DC motor with the propeller as its load (MotorSettings)
};

/// A permanent-magnet DC motor driving the propeller:
///   J ω̇ = k_t i − Q(ω),  i = (V − k_e ω) / R,  ω = 2π n,
/// Q(ω) = ρD⁵K_Q(J)n|n| with the reverse curve at n < 0 and K_Q as published (negative K_Q, the
/// flow driving the propeller, makes the motor a generator). Stepped by backward Euler (the
/// back-EMF and a positive load implicit; a negative load explicit), so it is stable for any
/// substep with a load. The voltage for a speed command is its steady-state value
/// V = k_e ω_cmd + R Q(ω_cmd)/k_t, clamped to ±max_voltage, so the motor settles on the command.
/// The hull takes the motor's torque −k_t i, not −Q: they differ by J ω̇ while the rotor speeds
/// up or slows down.
struct MotorSettings {
  double inertia = 0.01;           ///< rotor + propeller + entrained water [kg·m²], > 0
  double torque_constant = 0.1;    ///< k_t [N·m/A], > 0
  double back_emf_constant = 0.1;  ///< k_e [V·s/rad], > 0 (equals k_t in SI for an ideal motor)
  double resistance = 1.0;         ///< armature R [Ω], > 0
  double max_voltage = 48.0;       ///< supply [V], > 0
};

struct ThrusterSettings {
  std::string name = "thruster";
  Vector3 position = Vector3::Zero();                ///< propeller centre from O [m], S
  Vector3 direction = Vector3::UnitX();              ///< thrust axis for positive n, S (normalised)
  double diameter = 0.1;                             ///< D [m], > 0
  PropellerCurve thrust_coefficient{{0.4}, {}, {}};  ///< K_T(J), n > 0
  PropellerCurve torque_coefficient{{0.05}, {}, {}};  ///< K_Q(J), n > 0
  /// Curves for n < 0 (J still computed with |n|; K_T > 0 here gives thrust along −d).
  /// Empty = same as forward.
  PropellerCurve reverse_thrust_coefficient;
  PropellerCurve reverse_torque_coefficient;
  double wake_fraction = 0;  ///< w in V_a = (1 − w) V, in [0, 1)
  /// +1 when positive n turns the propeller right-handed about `direction`, −1 left-handed.
  int handedness = 1;
  double max_rpm = 3000;     ///< |n| limit [rev/min], > 0
  double max_thrust = 1e9;   ///< |T| limit [N], > 0
  double dead_band_rpm = 0;  ///< commands with |n_cmd| below this give 0 [rev/min]
  /// Shaft speed of a three-state toggle at +1 [rev/min] (thesis thrusters); 0 = max_rpm.
  double toggle_rpm = 0;
  RotorDynamics dynamics = RotorDynamics::kFirstOrder;
  double time_constant = 0.1;  ///< τ for kFirstOrder [s], > 0
  MotorSettings motor;         ///< for kMotor
};

/// Checks settings as an API entry check; throws std::invalid_argument naming the field.
void ValidateThrusterSettings(const ThrusterSettings& settings);

/// What a propeller produces for a shaft speed and an inflow, before depth scaling.
struct PropellerLoad {
  double thrust = 0;  ///< along +d [N] (negative: along −d)
  double torque = 0;  ///< Q, the water's drag torque magnitude with sign of n [N·m]
  double advance_ratio = 0;
};

/// The open-water law alone: T = ρD⁴K_T(J)n|n|, Q = ρD⁵K_Q(J)n|n| for a shaft speed n [rev/s]
/// and a speed of advance V_a [m/s] (the propeller's speed through the water along +d, wake
/// already applied), J = V_a / (|n| D). Zero for n = 0. Does not allocate.
PropellerLoad PropellerOpenWater(const ThrusterSettings& settings, double density,
                                 double shaft_speed, double advance_speed);

class Thruster : public Effector {
 public:
  /// Throws std::invalid_argument for invalid settings.
  explicit Thruster(const ThrusterSettings& settings);

  // Commands (each replaces the previous one). Throw std::invalid_argument for NaN/inf.
  /// Shaft speed command [rev/min]; clamped to ±max_rpm.
  void SetRpm(double rpm);
  /// Normalised command in [−1, 1] (clamped): rpm = command · max_rpm.
  void SetNormalized(double command);
  /// Thesis three-state toggle: −1, 0 or +1 (else std::invalid_argument): rpm = state·toggle_rpm.
  void SetToggle(int state);

  double rpm_command() const { return rpm_command_; }
  double rpm() const { return rpm_; }        ///< present shaft speed [rev/min]
  double thrust() const { return thrust_; }  ///< last substep's thrust along +d [N]
  /// Last substep's Q [N·m], the water's torque on the propeller (sign of n; negative when the
  /// flow drives it). For kMotor, the load the rotor felt over the substep.
  double torque() const { return torque_; }
  /// Last substep's torque of the motor on the rotor τ_m [N·m], about h·d, sign of n; the hull
  /// takes −τ_m. Q in steady running; Q + J ω̇ for kMotor while the rotor accelerates; Q for the
  /// other dynamics (they have no rotor inertia).
  double motor_torque() const { return motor_torque_; }
  double advance_ratio() const { return advance_ratio_; }
  double power() const;  ///< shaft power 2π n Q [W]
  const ThrusterSettings& settings() const { return settings_; }
  /// Swivels the thrust axis (vectored propulsors); normalised here. Not for the substep path
  /// of someone else's effector: call it before Step.
  void SetDirection(const Vector3& direction);
  const Vector3& direction() const { return direction_; }

  std::string_view name() const override { return settings_.name; }
  void Step(const EffectorContext& ctx, EffectorOutput* out) override;

 private:
  void StepRotor(double dt, double density, double wetted);
  const PropellerCurve& TorqueCurve(bool reverse) const;
  /// c of the load Q = c ω|ω| at shaft speed ω [rad/s] and the present speed of advance.
  double LoadCoefficient(double density, double omega, bool reverse, double wetted) const;

  ThrusterSettings settings_;
  Vector3 direction_;
  double rpm_command_ = 0;
  double rpm_ = 0;
  double thrust_ = 0;
  double torque_ = 0;
  double motor_torque_ = 0;
  double rotor_load_ = 0;
  double advance_ratio_ = 0;
  double advance_speed_ = 0;
};

}  // namespace avalon
