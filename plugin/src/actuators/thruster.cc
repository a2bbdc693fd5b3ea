#include "avalon/actuators/thruster.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "avalon/water.h"

namespace avalon {
namespace {

constexpr double kTwoPi = 6.283185307179586;
// Curves are evaluated with |J| at most this: beyond it no open-water data exist, and a cubic K(J)
// times n² would grow without bound as n → 0 at a finite speed of advance.
constexpr double kMaxAdvanceRatio = 5.0;

void Require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("thruster: " + message);
}

bool AllFinite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

}  // namespace

double PropellerCurve::Evaluate(double j) const {
  if (!table_j.empty()) {
    if (j <= table_j.front()) return table_value.front();
    if (j >= table_j.back()) return table_value.back();
    const auto upper = std::upper_bound(table_j.begin(), table_j.end(), j);
    const std::size_t i = std::size_t(upper - table_j.begin());
    const double t = (j - table_j[i - 1]) / (table_j[i] - table_j[i - 1]);
    return table_value[i - 1] + t * (table_value[i] - table_value[i - 1]);
  }
  // Horner's rule.
  double value = 0;
  for (auto c = polynomial.rbegin(); c != polynomial.rend(); ++c) value = value * j + *c;
  return value;
}

void PropellerCurve::Validate(std::string_view what) const {
  const std::string name(what);
  if (table_j.empty()) {
    if (polynomial.empty()) throw std::invalid_argument(name + ": curve is empty");
    if (!AllFinite(polynomial)) throw std::invalid_argument(name + ": non-finite coefficient");
    return;
  }
  if (table_j.size() != table_value.size() || table_j.size() < 2)
    throw std::invalid_argument(name + ": table needs matching J and value lists of 2+ entries");
  if (!AllFinite(table_j) || !AllFinite(table_value))
    throw std::invalid_argument(name + ": non-finite table entry");
  for (std::size_t i = 1; i < table_j.size(); ++i)
    if (!(table_j[i] > table_j[i - 1]))
      throw std::invalid_argument(name + ": table J must increase strictly");
}

void ValidateThrusterSettings(const ThrusterSettings& s) {
  Require(s.position.allFinite(), "position must be finite");
  Require(s.direction.allFinite() && s.direction.norm() > 1e-9, "direction must be non-zero");
  Require(std::isfinite(s.diameter) && s.diameter > 0, "diameter must be > 0");
  s.thrust_coefficient.Validate("thrust_coefficient");
  s.torque_coefficient.Validate("torque_coefficient");
  const bool has_reverse_thrust = !s.reverse_thrust_coefficient.polynomial.empty() ||
                                  !s.reverse_thrust_coefficient.table_j.empty();
  const bool has_reverse_torque = !s.reverse_torque_coefficient.polynomial.empty() ||
                                  !s.reverse_torque_coefficient.table_j.empty();
  if (has_reverse_thrust) s.reverse_thrust_coefficient.Validate("reverse_thrust_coefficient");
  if (has_reverse_torque) s.reverse_torque_coefficient.Validate("reverse_torque_coefficient");
  Require(s.wake_fraction >= 0 && s.wake_fraction < 1, "wake_fraction must be in [0, 1)");
  Require(s.handedness == 1 || s.handedness == -1, "handedness must be +1 or -1");
  Require(std::isfinite(s.max_rpm) && s.max_rpm > 0, "max_rpm must be > 0");
  Require(s.max_thrust > 0 && !std::isnan(s.max_thrust), "max_thrust must be > 0");
  Require(std::isfinite(s.dead_band_rpm) && s.dead_band_rpm >= 0, "dead_band_rpm must be >= 0");
  Require(std::isfinite(s.toggle_rpm) && s.toggle_rpm >= 0, "toggle_rpm must be >= 0");
  if (s.dynamics == RotorDynamics::kFirstOrder)
    Require(std::isfinite(s.time_constant) && s.time_constant > 0, "time_constant must be > 0");
  if (s.dynamics == RotorDynamics::kMotor) {
    const MotorSettings& m = s.motor;
    Require(std::isfinite(m.inertia) && m.inertia > 0, "motor.inertia must be > 0");
    Require(std::isfinite(m.torque_constant) && m.torque_constant > 0,
            "motor.torque_constant must be > 0");
    Require(std::isfinite(m.back_emf_constant) && m.back_emf_constant > 0,
            "motor.back_emf_constant must be > 0");
    Require(std::isfinite(m.resistance) && m.resistance > 0, "motor.resistance must be > 0");
    Require(std::isfinite(m.max_voltage) && m.max_voltage > 0, "motor.max_voltage must be > 0");
  }
}

PropellerLoad PropellerOpenWater(const ThrusterSettings& s, double density, double shaft_speed,
                                 double advance_speed) {
  PropellerLoad load;
  if (shaft_speed == 0) return load;
  const double abs_n = std::abs(shaft_speed);
  load.advance_ratio = advance_speed / (abs_n * s.diameter);
  const bool reverse = shaft_speed < 0;
  const PropellerCurve& kt = reverse && (!s.reverse_thrust_coefficient.polynomial.empty() ||
                                         !s.reverse_thrust_coefficient.table_j.empty())
                                 ? s.reverse_thrust_coefficient
                                 : s.thrust_coefficient;
  const PropellerCurve& kq = reverse && (!s.reverse_torque_coefficient.polynomial.empty() ||
                                         !s.reverse_torque_coefficient.table_j.empty())
                                 ? s.reverse_torque_coefficient
                                 : s.torque_coefficient;
  const double j = std::clamp(load.advance_ratio, -kMaxAdvanceRatio, kMaxAdvanceRatio);
  const double d2 = s.diameter * s.diameter;
  const double d4 = d2 * d2;
  const double n_abs_n = shaft_speed * abs_n;
  // Open-water propeller law (Carlton 2019 §6.2): T = ρD⁴K_T n|n|, Q = ρD⁵K_Q n|n|.
  load.thrust = density * d4 * kt.Evaluate(j) * n_abs_n;
  load.torque = density * d4 * s.diameter * kq.Evaluate(j) * n_abs_n;
  return load;
}

Thruster::Thruster(const ThrusterSettings& settings) : settings_(settings) {
  ValidateThrusterSettings(settings_);
  direction_ = settings_.direction.normalized();
  settings_.direction = direction_;
}

void Thruster::SetRpm(double rpm) {
  if (!std::isfinite(rpm))
    throw std::invalid_argument("thruster '" + settings_.name + "': rpm must be finite");
  rpm_command_ = std::clamp(rpm, -settings_.max_rpm, settings_.max_rpm);
}

void Thruster::SetNormalized(double command) {
  if (!std::isfinite(command))
    throw std::invalid_argument("thruster '" + settings_.name + "': command must be finite");
  rpm_command_ = std::clamp(command, -1.0, 1.0) * settings_.max_rpm;
}

void Thruster::SetToggle(int state) {
  if (state < -1 || state > 1)
    throw std::invalid_argument("thruster '" + settings_.name + "': toggle must be -1, 0 or +1");
  const double rpm = settings_.toggle_rpm > 0 ? settings_.toggle_rpm : settings_.max_rpm;
  rpm_command_ = std::clamp(state * rpm, -settings_.max_rpm, settings_.max_rpm);
}

void Thruster::SetDirection(const Vector3& direction) {
  const double norm = direction.norm();
  if (norm > 1e-12 && direction.allFinite()) direction_ = direction / norm;
}

double Thruster::power() const { return kTwoPi * (rpm_ / 60.0) * torque_; }

const PropellerCurve& Thruster::TorqueCurve(bool reverse) const {
  const PropellerCurve& r = settings_.reverse_torque_coefficient;
  return reverse && (!r.polynomial.empty() || !r.table_j.empty()) ? r
                                                                  : settings_.torque_coefficient;
}

double Thruster::LoadCoefficient(double density, double omega, bool reverse, double wetted) const {
  // Q = c ω|ω| with ω = 2πn and c = ρD⁵K_Q(J)/(2π)², K_Q from the curve for the shaft's sense of
  // rotation and used as published: negative where the flow drives the propeller (windmilling).
  // At ω = 0 the advance ratio is unbounded; the curve is read at its limit for the inflow's sign.
  double j = 0;
  if (omega != 0) {
    j = advance_speed_ * kTwoPi / (std::abs(omega) * settings_.diameter);
  } else if (advance_speed_ != 0) {
    j = std::copysign(kMaxAdvanceRatio, advance_speed_);
  }
  j = std::clamp(j, -kMaxAdvanceRatio, kMaxAdvanceRatio);
  const double d5 = std::pow(settings_.diameter, 5);
  return wetted * density * d5 * TorqueCurve(reverse).Evaluate(j) / (kTwoPi * kTwoPi);
}

void Thruster::StepRotor(double dt, double density, double wetted) {
  if (!(dt > 0)) return;
  double target = std::abs(rpm_command_) < settings_.dead_band_rpm ? 0.0 : rpm_command_;
  target = std::clamp(target, -settings_.max_rpm, settings_.max_rpm);
  switch (settings_.dynamics) {
    case RotorDynamics::kInstant:
      rpm_ = target;
      break;
    case RotorDynamics::kFirstOrder:
      // τ ṅ = n_c − n, exact over the substep.
      rpm_ = target + (rpm_ - target) * std::exp(-dt / settings_.time_constant);
      break;
    case RotorDynamics::kMotor: {
      const MotorSettings& m = settings_.motor;
      const double omega = rpm_ * kTwoPi / 60.0;
      const double omega_cmd = target * kTwoPi / 60.0;
      // The load now (the curve for the present sense of rotation, or the command's from rest)
      // and at the command, whose steady-state voltage V = k_e ω_c + R Q(ω_c)/k_t settles the
      // motor on it.
      const double c =
          LoadCoefficient(density, omega, omega != 0 ? omega < 0 : omega_cmd < 0, wetted);
      const double c_cmd = LoadCoefficient(density, omega_cmd, omega_cmd < 0, wetted);
      const double voltage =
          std::clamp(m.back_emf_constant * omega_cmd +
                         m.resistance * c_cmd * omega_cmd * std::abs(omega_cmd) / m.torque_constant,
                     -m.max_voltage, m.max_voltage);
      // J ω̇ = k_t (V − k_e ω)/R − Q(ω). For c >= 0 (a load) backward Euler with c held,
      // c ω⁺|ω⁺| + β ω⁺ − γ = 0 with β = k_t k_e/R + J/dt, γ = k_t V/R + J ω/dt, solved in closed
      // form: monotone and stable for any substep. For c < 0 (the flow drives the propeller) Q is
      // linearised about ω, Q(ω) + s (ω⁺ − ω), with s = max(0, dQ/dω) implicit: dQ/dω includes
      // the change of J with ω, which is what makes windmilling settle.
      const double beta = m.torque_constant * m.back_emf_constant / m.resistance + m.inertia / dt;
      const double gamma = m.torque_constant * voltage / m.resistance + m.inertia * omega / dt;
      double omega_next;
      if (c >= 0) {
        const double root =
            2.0 * std::abs(gamma) / (beta + std::sqrt(beta * beta + 4.0 * c * std::abs(gamma)));
        omega_next = std::copysign(root, gamma);
        rotor_load_ = c * omega_next * std::abs(omega_next);
      } else {
        const bool reverse = omega < 0;
        auto load_at = [&](double w) {
          return LoadCoefficient(density, w, reverse, wetted) * w * std::abs(w);
        };
        const double q = c * omega * std::abs(omega);
        const double h = 1e-6 * std::max(1.0, std::abs(omega));
        const double slope = std::max(0.0, (load_at(omega + h) - load_at(omega - h)) / (2 * h));
        omega_next = (gamma - q + slope * omega) / (beta + slope);
        rotor_load_ = q + slope * (omega_next - omega);
      }
      rpm_ = std::clamp(omega_next * 60.0 / kTwoPi, -settings_.max_rpm, settings_.max_rpm);
      // The motor's torque on the rotor from the rotor's own balance over the substep,
      // J (ω⁺ − ω)/dt = τ_m − Q: k_t·i⁺ unless the speed limit cut ω⁺. The stator passes −τ_m to
      // the hull, so hull and rotor exchange angular momentum exactly.
      motor_torque_ = m.inertia * (rpm_ * kTwoPi / 60.0 - omega) / dt + rotor_load_;
      break;
    }
  }
  rpm_ = std::clamp(rpm_, -settings_.max_rpm, settings_.max_rpm);
}

void Thruster::Step(const EffectorContext& ctx, EffectorOutput* out) {
  const double density = ctx.water.density();
  const Vector3& p = settings_.position;
  // Speed of advance: the propeller's speed through the water along its axis (the local flow,
  // water relative to the point, includes body rotation and current), reduced by the wake.
  const double inflow = -ctx.FlowAt(p).dot(direction_);
  advance_speed_ = (1.0 - settings_.wake_fraction) * inflow;
  // Thrust fades out as the disc leaves the water: wetted share of the disc's height.
  const double wetted = std::clamp(ctx.DepthAt(p) / settings_.diameter + 0.5, 0.0, 1.0);
  StepRotor(ctx.dt, density, wetted);
  const PropellerLoad load = PropellerOpenWater(settings_, density, rpm_ / 60.0, advance_speed_);
  advance_ratio_ = load.advance_ratio;
  double thrust = load.thrust * wetted;
  double torque = load.torque * wetted;
  const bool motor = settings_.dynamics == RotorDynamics::kMotor;
  if (motor) torque = rotor_load_;  // what the rotor felt over the substep
  // A thrust limit is a power limit: the torque is scaled with the thrust (the motor model's
  // torque is its own; its supply voltage limits its power).
  if (std::abs(thrust) > settings_.max_thrust) {
    const double scale = settings_.max_thrust / std::abs(thrust);
    thrust *= scale;
    if (!motor) torque *= scale;
  }
  thrust_ = thrust;
  torque_ = torque;
  if (!motor) motor_torque_ = torque;  // no rotor inertia: the shaft passes Q straight on
  out->AddForceAt(thrust * direction_, p);
  // Reaction torque: the motor turns the rotor with τ_m about h·d and the stator, part of the hull,
  // takes −τ_m. In steady running τ_m = Q (the water's drag torque); while the rotor speeds up or
  // slows down τ_m = Q + J ω̇ (Newton's third law at the stator).
  out->wrench.moment -= double(settings_.handedness) * motor_torque_ * direction_;
}

}  // namespace avalon
