// The vehicle's battery: a store of electric energy that the propulsion, the thrusters, the pumps
// and a constant hotel load draw from, substep by substep (the DSRV's silver-zinc batteries,
// docs/references.md §3.1; sizing in assets/vehicles/dsrv.toml and docs/vehicles.md, "Battery").
//
// Every substep of length dt the battery takes E ← E − P dt with the electric power
//   P = Σ_shafts max(0, 2π n τ_m) / η_motor          (each thruster and the propulsor: the shaft
//                                                      power its motor delivers, n [rev/s], τ_m the
//                                                      motor torque, thruster.h)
//     + Σ_ballast Q_p · max(0, p_sea − p_tank) / η_pump   (hydraulic power of each ballast pump)
//     + Σ_trim P_trim · |ṁ| / ṁ_max                   (the trim pump, at its rated power when the
//                                                      liquid moves at its rated rate)
//     + P_hotel + P_external                          (life support, electronics; the runner's
//                                                      own loads such as the skirt's pump)
// read from the loads' last substep (the battery is stepped after them: it is added last). Power
// a shaft gives back (negative shaft power) is not stored: no regeneration. When E reaches the
// reserve the battery is flat: flat() turns true at that time, E stays at the reserve, and what is
// drawn afterwards is counted as unmet. The battery applies no force; it is an Effector so that it
// is stepped with the others, once per substep, in the same clock. Energy in J, power in W.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "avalon/effector.h"

namespace avalon {

class BallastTank;
class Thruster;
class TrimSystem;

struct BatterySettings {
  std::string name = "battery";
  double capacity = 3.6e6;        ///< usable energy at full charge [J], > 0 (file: capacity_kWh)
  double initial_charge = 1.0;    ///< state of charge at start, in (0, 1]
  double reserve = 0.0;           ///< state of charge at which it counts as flat, in [0, 1)
  double hotel_load = 0.0;        ///< constant draw: life support, electronics, lights [W], >= 0
  double motor_efficiency = 1.0;  ///< shaft power / electric power of every motor, in (0, 1]
  double pump_efficiency = 1.0;   ///< hydraulic power Q·Δp / electric power of a pump, in (0, 1]
  double trim_pump_power = 0.0;   ///< trim pump at its rated transfer rate [W], >= 0
};

/// Checks settings as an API entry check; throws std::invalid_argument naming the field.
void ValidateBatterySettings(const BatterySettings& settings);

/// Energy drawn since the start, by consumer [J].
struct EnergyUse {
  double propulsion = 0;  ///< the propulsion role's shaft (propulsor or main propeller)
  double thrusters = 0;   ///< every other thruster
  double pumps = 0;       ///< ballast and trim pumps
  double hotel = 0;       ///< the hotel load
  double external = 0;    ///< loads set by SetExternalLoad (the skirt's pump)
  double total() const { return propulsion + thrusters + pumps + hotel + external; }
};

class Battery final : public Effector {
 public:
  /// Throws std::invalid_argument for invalid settings.
  explicit Battery(const BatterySettings& settings);

  /// Draws from every Thruster, VectoredPropulsor, BallastTank and TrimSystem in `effectors`
  /// (they must outlive the battery, as the action's effectors do); the one named `propulsion`
  /// (the propulsion role, may be "") counts as propulsion. Call before the first Step.
  void Connect(const std::vector<std::unique_ptr<Effector>>& effectors,
               std::string_view propulsion);

  /// Replaces the capacity [J] (a scenario's smaller battery) and resets the energy to
  /// initial_charge · capacity. Call before the first Step. Throws std::invalid_argument for a
  /// capacity that is not finite and > 0.
  void SetCapacity(double capacity);

  /// An extra draw from now on [W] (the runner's skirt dewatering pump). Allocation-free; a
  /// non-finite or negative value is taken as 0 (this is called on the substep path).
  void SetExternalLoad(double power);

  double energy() const { return energy_; }  ///< left [J]
  double capacity() const { return settings_.capacity; }
  double state_of_charge() const { return energy_ / settings_.capacity; }  ///< in [0, 1]
  double power() const { return power_; }            ///< electric draw of the last substep [W]
  const EnergyUse& drawn() const { return drawn_; }  ///< since the start [J]
  double unmet() const { return unmet_; }            ///< drawn while flat, not delivered [J]
  bool flat() const { return flat_time_ >= 0; }
  double flat_time() const { return flat_time_; }  ///< water clock when it went flat [s]; < 0 never
  const BatterySettings& settings() const { return settings_; }

  std::string_view name() const override { return settings_.name; }
  void Step(const EffectorContext& ctx, EffectorOutput* out) override;

 private:
  struct TrimLoad {
    const TrimSystem* trim = nullptr;
    double last_fraction = 0;
  };
  BatterySettings settings_;
  std::vector<const Thruster*> shafts_;
  int propulsion_index_ = -1;
  std::vector<const BallastTank*> ballast_;
  std::vector<TrimLoad> trims_;
  double external_ = 0;
  double energy_;
  double floor_;
  double power_ = 0;
  EnergyUse drawn_;
  double unmet_ = 0;
  double flat_time_ = -1;
};

}  // namespace avalon
