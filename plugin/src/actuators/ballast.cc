#include "avalon/actuators/ballast.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "avalon/water.h"

namespace avalon {

void ValidateBallastTankSettings(const BallastTankSettings& s) {
  auto require = [&](bool ok, const char* message) {
    if (!ok) throw std::invalid_argument("ballast tank '" + s.name + "': " + message);
  };
  require(s.position.allFinite(), "position must be finite");
  require(std::isfinite(s.capacity) && s.capacity > 0, "capacity must be > 0");
  require(
      std::isfinite(s.initial_volume) && s.initial_volume >= 0 && s.initial_volume <= s.capacity,
      "initial_volume must be in [0, capacity]");
  require(std::isfinite(s.valve_area) && s.valve_area > 0, "valve_area must be > 0");
  require(std::isfinite(s.discharge_coefficient) && s.discharge_coefficient > 0 &&
              s.discharge_coefficient <= 1,
          "discharge_coefficient must be in (0, 1]");
  require(std::isfinite(s.pump_max_flow) && s.pump_max_flow > 0, "pump_max_flow must be > 0");
  require(std::isfinite(s.pump_shutoff_pressure) && s.pump_shutoff_pressure > 0,
          "pump_shutoff_pressure must be > 0");
  require(std::isfinite(s.tank_pressure), "tank_pressure must be finite");
}

BallastTank::BallastTank(const BallastTankSettings& settings)
    : settings_(settings), volume_(settings.initial_volume) {
  ValidateBallastTankSettings(settings_);
}

void BallastTank::SetValveOpening(double fraction) {
  if (!std::isfinite(fraction))
    throw std::invalid_argument("ballast tank '" + settings_.name +
                                "': valve opening must be finite");
  valve_ = std::clamp(fraction, 0.0, 1.0);
}

void BallastTank::SetPumpSpeed(double fraction) {
  if (!std::isfinite(fraction))
    throw std::invalid_argument("ballast tank '" + settings_.name + "': pump speed must be finite");
  pump_ = std::clamp(fraction, 0.0, 1.0);
}

void BallastTank::SetVolume(double volume) {
  if (!std::isfinite(volume))
    throw std::invalid_argument("ballast tank '" + settings_.name + "': volume must be finite");
  volume_ = std::clamp(volume, 0.0, settings_.capacity);
}

double BallastTank::FloodRate(double delta_p, double density) const {
  // Orifice law (Idelchik; White 2011 eq. 6.104): Q = C_d A √(2Δp/ρ), inflow only.
  if (valve_ <= 0 || delta_p <= 0) return 0;
  return valve_ * settings_.discharge_coefficient * settings_.valve_area *
         std::sqrt(2.0 * delta_p / density);
}

double BallastTank::PumpRate(double delta_p) const {
  // Linear pump curve: full flow at zero head, none at the shut-off head.
  if (pump_ <= 0) return 0;
  const double head_share = std::max(0.0, delta_p) / settings_.pump_shutoff_pressure;
  return pump_ * settings_.pump_max_flow * std::max(0.0, 1.0 - head_share);
}

void BallastTank::Step(const EffectorContext& ctx, EffectorOutput* out) {
  const double density = ctx.water.density();
  const double delta_p = ctx.PressureAt(settings_.position) - settings_.tank_pressure;
  double flood = FloodRate(delta_p, density);
  double pump = PumpRate(delta_p);
  // Capacity limits: a full tank takes in no more than leaves it, an empty one gives out no
  // more than comes in; the reported rates are what actually flows.
  if (volume_ >= settings_.capacity && flood > pump) flood = pump;
  if (volume_ <= 0 && pump > flood) pump = flood;
  const double before = volume_;
  volume_ = std::clamp(volume_ + (flood - pump) * ctx.dt, 0.0, settings_.capacity);
  flood_rate_ = flood;
  pump_rate_ = pump;
  water_mass_ = density * volume_;
  if (water_mass_ > 0) out->point_masses.push_back({water_mass_, settings_.position});
  // What crossed the hull: sea water in through the valve (it arrives at the water's velocity: the
  // vehicle feels −ṁ·v_r at the tank) and water out through the pump (it leaves with the tank).
  // A clamp at either end takes its excess off the flow that caused it.
  double in = flood * ctx.dt, out_volume = pump * ctx.dt;
  const double excess = (in - out_volume) - (volume_ - before);
  if (excess > 0) in -= excess;
  if (excess < 0) out_volume += excess;
  if (in > 0) out->mass_exchanges.push_back({density * in, settings_.position});
  if (out_volume > 0) out->mass_exchanges.push_back({-density * out_volume, settings_.position});
}

}  // namespace avalon
