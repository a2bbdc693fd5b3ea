// The outcome of a scenario run: what happened (phase times, landing, contacts, clearance,
// rescuees, events), the pass/fail criteria checked against it, and the text report avalon-sim
// prints. ScenarioRunner::Summary() fills it (runner.h).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "avalon/docking/mating.h"
#include "avalon/power/battery.h"
#include "avalon/scenario/scenario.h"

namespace avalon {

/// The outcome of a run.
struct ScenarioSummary {
  std::string name;
  bool passed = false;
  std::vector<std::string> failed_criteria;  ///< empty when passed
  double time = 0;                           ///< simulated [s]
  MatingPhase final_phase = MatingPhase::kFree;
  double phase_times[kMatingPhaseCount];  ///< first entry [s], < 0 if never
  bool landed = false;
  double landing_speed = 0;  ///< [m/s]
  bool hard_landing = false;
  double landing_impulse = 0;       ///< peak rim–seat impulse of the first second [N·s]
  double peak_contact_impulse = 0;  ///< any DSRV contact, any substep [N·s]
  double min_clearance = 0;         ///< DSRV hull to submarine hull and sail [m]
  bool hull_contact = false;        ///< DSRV hull touched the submarine
  double min_rim_height = 0;        ///< rim centre above the target seat [m]
  bool mating_failed = false;
  std::string mating_failure;
  bool lifted_clear = false;
  int rescuees_aboard = 0;
  std::vector<MatingEvent> events;
  std::vector<std::string> notes;  ///< guidance messages (trim authority, ...)
  // The DSRV's battery (avalon/power/battery.h); all zero without a [battery].
  bool has_battery = false;
  double battery_capacity = 0;    ///< usable energy at full charge [J]
  double battery_energy = 0;      ///< left at the end [J]
  EnergyUse energy_drawn;         ///< since the start, by consumer [J]
  double battery_flat_time = -1;  ///< water clock when it went flat [s]; < 0 never
};

/// Why a run with a flat battery failed, as a sentence: when, what was drawn and by what.
std::string BatteryFlatReason(const ScenarioSummary& summary);

/// The criteria that `summary` does not meet, each as a sentence ("never reached SEALED");
/// empty when all hold. `rescuees` is how many the scenario's mating was to take off.
std::vector<std::string> FailedCriteria(const ScenarioCriteria& criteria,
                                        const ScenarioSummary& summary, int rescuees);

/// Writes the summary as text (what avalon-sim prints).
void WriteSummary(const ScenarioSummary& summary, std::ostream& out);

}  // namespace avalon
