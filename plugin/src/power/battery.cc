#include "avalon/power/battery.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "avalon/actuators/ballast.h"
#include "avalon/actuators/propulsor.h"
#include "avalon/actuators/thruster.h"
#include "avalon/actuators/trim.h"

namespace avalon {
namespace {

constexpr double kTwoPi = 6.283185307179586;

void Require(bool ok, const BatterySettings& s, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument("battery '" + s.name + "': " + field + " " + what);
}

}  // namespace

void ValidateBatterySettings(const BatterySettings& s) {
  Require(std::isfinite(s.capacity) && s.capacity > 0, s, "capacity", "must be > 0");
  Require(s.initial_charge > 0 && s.initial_charge <= 1, s, "initial_charge", "must be in (0, 1]");
  Require(s.reserve >= 0 && s.reserve < 1, s, "reserve", "must be in [0, 1)");
  Require(s.reserve < s.initial_charge, s, "reserve", "must be below initial_charge");
  Require(std::isfinite(s.hotel_load) && s.hotel_load >= 0, s, "hotel_load", "must be >= 0");
  Require(s.motor_efficiency > 0 && s.motor_efficiency <= 1, s, "motor_efficiency",
          "must be in (0, 1]");
  Require(s.pump_efficiency > 0 && s.pump_efficiency <= 1, s, "pump_efficiency",
          "must be in (0, 1]");
  Require(std::isfinite(s.trim_pump_power) && s.trim_pump_power >= 0, s, "trim_pump_power",
          "must be >= 0");
}

Battery::Battery(const BatterySettings& settings)
    : settings_((ValidateBatterySettings(settings), settings)),
      energy_(settings.initial_charge * settings.capacity),
      floor_(settings.reserve * settings.capacity) {}

void Battery::Connect(const std::vector<std::unique_ptr<Effector>>& effectors,
                      std::string_view propulsion) {
  for (const auto& e : effectors) {
    const Thruster* t = dynamic_cast<const Thruster*>(e.get());
    if (auto* p = dynamic_cast<const VectoredPropulsor*>(e.get())) t = &p->thruster();
    if (t) {
      if (!propulsion.empty() && e->name() == propulsion) propulsion_index_ = int(shafts_.size());
      shafts_.push_back(t);
    }
    if (auto* b = dynamic_cast<const BallastTank*>(e.get())) ballast_.push_back(b);
    if (auto* trim = dynamic_cast<const TrimSystem*>(e.get()))
      trims_.push_back({trim, trim->forward_fraction()});
  }
}

void Battery::SetCapacity(double capacity) {
  BatterySettings s = settings_;
  s.capacity = capacity;
  ValidateBatterySettings(s);
  settings_ = s;
  energy_ = s.initial_charge * s.capacity;
  floor_ = s.reserve * s.capacity;
}

void Battery::SetExternalLoad(double power) {
  external_ = std::isfinite(power) ? std::max(0.0, power) : 0.0;
}

void Battery::Step(const EffectorContext& ctx, EffectorOutput*) {
  const double dt = ctx.dt;
  // Shafts: the motor's mechanical output 2π n τ_m over the motor's efficiency; nothing back.
  double propulsion = 0, thrusters = 0;
  for (size_t i = 0; i < shafts_.size(); ++i) {
    const Thruster& t = *shafts_[i];
    const double shaft = kTwoPi * (t.rpm() / 60.0) * t.motor_torque();
    const double electric = std::max(0.0, shaft) / settings_.motor_efficiency;
    (int(i) == propulsion_index_ ? propulsion : thrusters) += electric;
  }
  // Pumps: ballast water out against the sea, Q_p (p_sea − p_tank) (the head ballast.h states);
  // trim liquid at the rated power in proportion to its transfer rate.
  double pumps = 0;
  for (const BallastTank* b : ballast_) {
    const double head = ctx.PressureAt(b->settings().position) - b->settings().tank_pressure;
    pumps += b->pump_rate() * std::max(0.0, head) / settings_.pump_efficiency;
  }
  for (TrimLoad& load : trims_) {
    const TrimSystemSettings& s = load.trim->settings();
    const double fraction = load.trim->forward_fraction();
    if (dt > 0) {
      const double rate = std::abs(fraction - load.last_fraction) * s.mass / dt;  // [kg/s]
      pumps += settings_.trim_pump_power * std::min(1.0, rate / s.max_transfer_rate);
    }
    load.last_fraction = fraction;
  }
  const double hotel = settings_.hotel_load;
  power_ = propulsion + thrusters + pumps + hotel + external_;

  drawn_.propulsion += propulsion * dt;
  drawn_.thrusters += thrusters * dt;
  drawn_.pumps += pumps * dt;
  drawn_.hotel += hotel * dt;
  drawn_.external += external_ * dt;

  // Discharge; the substep that crosses the reserve sets the time it was crossed.
  const double demand = power_ * dt;
  const double available = energy_ - floor_;
  if (demand <= available) {
    energy_ -= demand;
    return;
  }
  if (!flat()) flat_time_ = ctx.state.time + (power_ > 0 ? available / power_ : 0.0);
  unmet_ += demand - std::max(0.0, available);
  energy_ = floor_;
}

}  // namespace avalon
