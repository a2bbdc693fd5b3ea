// Variable ballast: a tank flooded through a sea valve and emptied by a pump (Zehner 1993
// Appendix C `Ballast_System`: pump on/off and rate, sea valve open/shut and orifice, capacity).
//
// With Δp = p_sea − p_tank the sea pressure at the tank over the tank's own (gauge) pressure:
//   flood  Q_f = s_v · C_d A_v √(2 Δp / ρ)          (orifice law; only for Δp > 0)
//   pump   Q_p = s_p · Q_max · max(0, 1 − Δp / p_shutoff)   (linear pump curve: the rate falls as
//          the head rises and stops at the shut-off head)
//   dV/dt  = Q_f − Q_p,  0 ≤ V ≤ capacity,
// s_v ∈ [0, 1] the valve opening and s_p ∈ [0, 1] the pump speed. The water, ρV, is a point mass
// at the tank's centroid, so the CG moves as it fills.
#pragma once

#include <string>
#include <string_view>

#include "avalon/effector.h"
#include "avalon/types.h"

namespace avalon {

struct BallastTankSettings {
  std::string name = "ballast";
  Vector3 position = Vector3::Zero();   ///< tank centroid from O [m], S
  double capacity = 1.0;                ///< [m³], > 0
  double initial_volume = 0;            ///< water in the tank at start [m³], in [0, capacity]
  double valve_area = 1e-3;             ///< A_v of the fully open sea valve [m²], > 0
  double discharge_coefficient = 0.61;  ///< C_d of the orifice (sharp-edged: 0.61), in (0, 1]
  double pump_max_flow = 0.01;          ///< Q_max at zero head [m³/s], > 0
  double pump_shutoff_pressure = 2e7;   ///< head at which the pump delivers nothing [Pa], > 0
  double tank_pressure = 0;             ///< gauge pressure inside the tank [Pa] (0: vented, 1 atm)
};

void ValidateBallastTankSettings(const BallastTankSettings& settings);

class BallastTank final : public Effector {
 public:
  explicit BallastTank(const BallastTankSettings& settings);

  // Commands; throw std::invalid_argument for NaN/inf. Fractions are clamped to [0, 1].
  void SetValveOpening(double fraction);  ///< s_v: 0 shut, 1 fully open
  void SetPumpSpeed(double fraction);     ///< s_p: 0 off, 1 full
  void OpenValve() { SetValveOpening(1); }
  void CloseValve() { SetValveOpening(0); }
  void StartPump() { SetPumpSpeed(1); }
  void StopPump() { SetPumpSpeed(0); }
  /// Sets the water volume directly (initial conditions, a scenario) [m³]; clamped.
  void SetVolume(double volume);

  double volume() const { return volume_; }          ///< [m³]
  double water_mass() const { return water_mass_; }  ///< last substep's ρV [kg]
  double flood_rate() const { return flood_rate_; }  ///< last substep's Q_f [m³/s]
  double pump_rate() const { return pump_rate_; }    ///< last substep's Q_p [m³/s]
  double valve_opening() const { return valve_; }
  double pump_speed() const { return pump_; }
  const BallastTankSettings& settings() const { return settings_; }

  /// Q_f and Q_p for a pressure difference Δp [Pa] and density [kg/m³] at the present commands.
  double FloodRate(double delta_p, double density) const;
  double PumpRate(double delta_p) const;

  std::string_view name() const override { return settings_.name; }
  void Step(const EffectorContext& ctx, EffectorOutput* out) override;

 private:
  BallastTankSettings settings_;
  double volume_;
  double valve_ = 0;
  double pump_ = 0;
  double water_mass_ = 0;
  double flood_rate_ = 0;
  double pump_rate_ = 0;
};

}  // namespace avalon
