// MissionRunner: the whole rescue as one run (docs/mission.md). The DSRV rides piggyback on the
// aft seat of a mother submarine (MOSUB, the scenario's `[mother]`), releases, transits to the
// disabled submarine (the scenario's `[submarine]`), lands and seals on its rescue seat, works
// the hatch procedure, takes a load of rescuees aboard while variable ballast passes the other
// way, floods the skirt, releases, returns to the MOSUB, mates with it while it is under way,
// offloads, and repeats until the crew is out.
//
//   avalon::MissionRunner mission(avalon::LoadScenario("assets/scenarios/rescue_mission.toml"));
//   mission.Run();
//   avalon::WriteMissionSummary(mission.Summary(), std::cout);
//
// One Bullet world holds both submarines (ScenarioRunner with Scenario::mother): the mission
// makes one or the other the runner's target, restarts the mating monitor for each mating, and
// drives the runner's autopilot goals and mating commands. Every step it takes is logged with its
// time and reason. Frames and units as runner.h (SI; NED positions from the water's origin).
#pragma once

#include <array>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "avalon/scenario/runner.h"
#include "avalon/scenario/scenario.h"

namespace avalon {

/// What the mission is doing. The same step happens at either submarine (MissionRunner::at_mother
/// says which).
enum class MissionPhase : int {
  kSeal = 0,      ///< rim on the seat: seat, then dewater the skirt (to SEALED)
  kDrainTrunk,    ///< the submarine drains the upper hatch cavity and the trunk
  kOpenHatches,   ///< upper, then lower hatch
  kTransfer,      ///< rescuees in (ballast out), or out to the mother (ballast back)
  kCloseHatches,  ///< hatches shut before the skirt is flooded
  kFloodSkirt,    ///< flood valve open until the seal lets go (to RELEASED)
  kLiftOff,       ///< climb off the seat to the hover point
  kTransit,       ///< depth, heading and speed hold towards the aim point
  kApproach,      ///< slow down and descend (or climb) to the aim point's depth
  kLand,          ///< landing guidance until the rim touches the seat
  kDone,          ///< the crew is out and on the mother
  kFailed,        ///< see MissionSummary::failure
};
constexpr int kMissionPhaseCount = 12;
std::string_view MissionPhaseName(MissionPhase phase);

/// One step of the log: a phase entered, or an event within one.
struct MissionEvent {
  double time = 0;  ///< [s]
  int trip = 0;     ///< 0 before the first release from the mother
  MissionPhase phase = MissionPhase::kSeal;
  bool at_mother = false;
  std::array<char, 200> reason{};  ///< NUL-terminated (fixed: logging does not allocate)
  std::string_view Reason() const { return std::string_view(reason.data()); }
};

/// One phase of one trip as it happened.
struct MissionLeg {
  MissionPhase phase = MissionPhase::kSeal;
  bool at_mother = false;
  double start = 0;     ///< [s]
  double duration = 0;  ///< [s]
};

/// One round trip: from leaving the mother's seat to the end of the offload on it.
struct MissionTrip {
  int number = 0;    ///< 1, 2, ...
  int rescued = 0;   ///< people brought to the mother on this trip
  double start = 0;  ///< [s]
  double end = 0;    ///< [s]
  /// Shaft energy of the thrusters and the propulsor over the trip [J]
  /// (ScenarioRunner::shaft_energy; not the battery's, which also feeds pumps and hotel load).
  double shaft_energy = 0;
  /// Electric energy the battery gave over the trip [J] (avalon/power/battery.h: motors, pumps,
  /// the skirt's pump and the hotel load), and the state of charge at the trip's end; 0 and 0
  /// without a [battery].
  double battery_energy = 0;
  double state_of_charge = 0;
  double peak_contact_impulse = 0;  ///< any DSRV contact, any substep of the trip [N·s]
  /// (W − B)/B of the DSRV after the transfer at the disabled submarine and after the offload,
  /// W its weight and B the buoyancy of its displaced volume (the skirt's air excluded: it is
  /// flooded before the DSRV leaves).
  double imbalance_after_pickup = 0;
  double imbalance_after_offload = 0;
  double ballast_passed = 0;  ///< variable ballast water passed out for the rescuees [kg]
  /// The rim's landing on the disabled submarine's seat and on the mother's: normal speed
  /// [m/s] and peak rim impulse of the first second [N·s] (MatingMonitor::landing_*).
  double landing_speed_rescue = 0, landing_impulse_rescue = 0;
  double landing_speed_mother = 0, landing_impulse_mother = 0;
  std::vector<MissionLeg> legs;
};

struct MissionSummary {
  std::string name;
  bool passed = false;
  std::string failure;  ///< why it failed (empty when passed)
  int crew = 0;         ///< to bring out
  int rescued = 0;      ///< on the mother
  int trips_planned = 0;
  double time = 0;             ///< simulated [s]
  double start_seal_time = 0;  ///< the DSRV sealed on the mother at the start [s]
  double shaft_energy = 0;     ///< whole mission [J]
  bool has_battery = false;
  double battery_capacity = 0;      ///< [J]
  double battery_energy = 0;        ///< drawn over the whole mission [J]
  double state_of_charge = 0;       ///< at the end
  double peak_contact_impulse = 0;  ///< whole mission [N·s]
  double imbalance_at_start = 0;    ///< (W − B)/B before the first release
  std::vector<MissionTrip> trips;
  std::vector<MissionEvent> events;
};

/// Writes the summary as text: the outcome, a table of trips, each trip's phase times, the log.
void WriteMissionSummary(const MissionSummary& summary, std::ostream& out);

/// The scenario with the DSRV's start pose on the mother's seat (level, the mother's heading and
/// speed), as the mission starts. Throws ConfigError for a scenario without `[mission]`.
Scenario MissionStart(Scenario scenario);

class MissionRunner {
 public:
  /// Places the DSRV on the mother's seat (MissionStart) and builds the runner. Throws
  /// ConfigError for a scenario without `[mission]`, or as ScenarioRunner does.
  explicit MissionRunner(Scenario scenario);
  /// Drives a runner the caller owns (the demo's), built from MissionStart's scenario and not yet
  /// stepped. Throws ConfigError for a scenario without `[mission]`.
  explicit MissionRunner(ScenarioRunner& runner);
  ~MissionRunner();
  MissionRunner(const MissionRunner&) = delete;
  MissionRunner& operator=(const MissionRunner&) = delete;

  /// One fixed substep of the mission: its step logic, then the runner's. Never throws.
  void Step();
  /// Steps until `time` [s], the end of the mission or the scenario's duration.
  void Advance(double time);
  void Run();
  /// Done, failed, or out of time.
  bool finished() const;

  MissionPhase phase() const { return phase_; }
  bool at_mother() const { return runner_->target_is_mother(); }
  int trip() const { return trip_; }
  int rescued() const { return rescued_; }
  double time() const { return runner_->time(); }
  /// The phase as the demo shows it: "Trip 2/3: transit to the disabled submarine".
  std::string Caption() const;

  ScenarioRunner& runner() { return *runner_; }
  const ScenarioRunner& runner() const { return *runner_; }
  const std::vector<MissionEvent>& events() const { return events_; }
  MissionSummary Summary() const;

  static constexpr int kMaxEvents = 512;

 private:
  void Enter(MissionPhase phase, const char* format, ...);
  void Log(const char* format, ...);
  void Fail(const char* format, ...);
  void Decide();
  void StartMating(bool at_mother);
  void BeginTrip();
  void EndTrip();
  /// The aim point astern of and above the target seat [m], NED, and the target's heading.
  Vector3 AimPoint() const;
  double Imbalance() const;
  void Aim(double depth, double speed);

  void Start();

  std::unique_ptr<ScenarioRunner> owned_;  // when the mission built its runner
  ScenarioRunner* runner_ = nullptr;
  MissionSettings settings_;
  MissionPhase phase_ = MissionPhase::kSeal;
  double phase_start_ = 0;
  bool phase_at_mother_ = true;  // where the present phase began
  int phase_trip_ = 0;           // and in which trip
  double complete_since_ = -1;   // the transfer's count complete since [s]
  int trip_ = 0;
  int rescued_ = 0;      // on the mother
  int to_pick_up_ = 0;   // this trip's load
  double next_aim_ = 0;  // when the transit heading is next re-aimed [s]
  double transit_depth_ = 0;
  bool dewater_requested_ = false;
  size_t mating_events_seen_ = 0;
  double start_seal_time_ = -1;
  double imbalance_at_start_ = 0;
  double trip_energy_start_ = 0;
  double trip_battery_start_ = 0;
  double peak_impulse_ = 0;
  std::array<char, 240> failure_{};
  std::vector<MissionTrip> trips_;
  std::vector<MissionEvent> events_;
  int dropped_events_ = 0;
  TimelineEntry hold_, land_, depart_, off_, dewater_, transfer_, flood_;
};

}  // namespace avalon
