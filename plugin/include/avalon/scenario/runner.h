// ScenarioRunner: builds a scenario's world (seabed, submarine, DSRV with its vehicle file's
// actuators, water and current) and runs it substep by substep, headless and deterministic.
//
//   avalon::ScenarioRunner runner(avalon::LoadScenario("assets/scenarios/aligned_approach.toml"));
//   std::ofstream csv("out.csv");
//   runner.SetTelemetry(&csv);
//   runner.Run();                       // or: while (!runner.finished()) runner.Step();
//   avalon::ScenarioSummary summary = runner.Summary();
//
// A renderer steps it frame by frame (Advance) and reads every body's pose, the DSRV's
// VehicleState, the actuators, the mating phase and skirt pressure between frames. The operator's
// commands reach it through ApplyOperatorCommand (operator_console.h); a flight recording replays
// them at their substeps (SetReplay, flight_recording.h).
//
// Inside (plugin/src/scenario/): docking_world.h builds the Bullet bodies and shapes and reads
// contacts and clearance; telemetry.h writes the CSV; summary.h checks the criteria and writes the
// report; the trim systems are driven by TrimController (avalon/docking/trim_controller.h).
//
// World frame W: z up, gravity (0, 0, −g); NED's north is W's +y, east +x, the NED origin at
// W's origin (the mean free surface). Same scenario, same telemetry, bit for bit: fixed substep,
// no wall clock, timeline and effectors in file order.
#pragma once

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "avalon/docking/autopilot.h"
#include "avalon/docking/mating.h"
#include "avalon/docking/submarine_model.h"
#include "avalon/docking/trim_controller.h"
#include "avalon/frames.h"
#include "avalon/scenario/flight_recording.h"
#include "avalon/scenario/operator_console.h"
#include "avalon/scenario/scenario.h"
#include "avalon/scenario/summary.h"
#include "avalon/vehicle_state.h"

class btDiscreteDynamicsWorld;
class btRigidBody;

namespace avalon {

class AttachedVehicle;
class Battery;
class Water;

/// A rigid pose in the Bullet world: R_WB and p_WoBo_W of the body frame B.
struct BodyPose {
  Matrix3 R_WB = Matrix3::Identity();
  Vector3 p_W = Vector3::Zero();
};

/// A front end's direct hand on the DSRV's controls, by actuator name (the window's keys go through
/// ApplyOperatorCommand and the OperatorConsole instead). While `engaged`, every
/// substep applies these commands after the runner's own (autopilot and timeline), so they are
/// what the actuators see in that substep; the autopilot keeps running underneath. Actuators not
/// named here stay with the runner.
struct OperatorControls {
  /// A shaft command for a Thruster or a VectoredPropulsor, by actuator name.
  struct Shaft {
    std::string name;
    bool toggle = true;  ///< true: `value` is Zehner's three-state toggle −1, 0, +1
    double value = 0;    ///< the toggle, or (toggle = false) the shaft speed [rev/min]
  };
  /// A trim system's forward fraction [0, 1], by actuator name.
  struct Trim {
    std::string name;
    double forward_fraction = 0.5;
  };
  bool engaged = false;  ///< false: the runner's own controls act alone
  std::vector<Shaft> shafts;
  std::vector<Trim> trims;
};

class ScenarioRunner {
 public:
  /// Builds the world. Throws ConfigError (vehicle file problems, a scenario the vehicle cannot
  /// run such as a thruster name it lacks) naming the file and field.
  explicit ScenarioRunner(Scenario scenario);
  ~ScenarioRunner();
  ScenarioRunner(const ScenarioRunner&) = delete;
  ScenarioRunner& operator=(const ScenarioRunner&) = delete;

  /// CSV telemetry sink (header written at once); nullptr stops it. Not owned.
  void SetTelemetry(std::ostream* csv);

  /// Gives the controls to the operator (`engaged`) or back to the runner; call between
  /// substeps. Throws std::invalid_argument for a name that is not a thruster, propulsor or trim
  /// system of the DSRV, a toggle other than −1, 0, +1, or a non-finite value.
  void SetOperatorControls(const OperatorControls& controls);

  /// The operator's command (the window's keys, operator_console.h), applied now, between
  /// substeps. Returns "" when it acted, or why it cannot act in this scenario (static text).
  std::string_view ApplyOperatorCommand(OperatorCommand command);
  /// The operator's hand settings (autopilot engaged or not, rpm, rudder, toggles, ballast).
  const OperatorSettings& operator_settings() const { return console_->settings(); }
  const OperatorConsole& operator_console() const { return *console_; }
  /// Replays recorded operator inputs: each is applied at the start of its substep, exactly where
  /// ApplyOperatorCommand had applied it (flight_recording.h). Call before the first Step.
  /// Throws std::invalid_argument for a display command or substeps that decrease.
  void SetReplay(std::vector<RecordedInput> inputs);

  /// One fixed substep. Never throws; allocation-free except for telemetry stream I/O.
  void Step();
  /// Steps until `time` [s] (or the end).
  void Advance(double time);
  /// Runs to the scenario's duration.
  void Run() { Advance(scenario_.duration); }
  bool finished() const;
  double time() const { return time_; }
  double substep() const { return substep_; }
  /// Substeps run so far (the flight recorder's clock).
  long long step_count() const { return step_count_; }

  const Scenario& scenario() const { return scenario_; }
  btDiscreteDynamicsWorld& world() { return *world_; }
  const btDiscreteDynamicsWorld& world() const { return *world_; }
  const Water& water() const { return *water_; }
  /// Replaces the steady part of the current from now on (the thesis's "Toggle Current" menu).
  /// Throws std::invalid_argument for a non-finite or malformed current.
  void SetCurrent(const CurrentSettings& current);
  btRigidBody* dsrv_body() { return dsrv_body_; }
  const btRigidBody* dsrv_body() const { return dsrv_body_; }
  /// The scenario's [submarine] body, whichever submarine is the target.
  btRigidBody* submarine_body();
  const btRigidBody* submarine_body() const;
  AttachedVehicle& dsrv() { return *dsrv_; }
  const AttachedVehicle& dsrv() const { return *dsrv_; }
  const VehicleState& dsrv_state() const;
  BodyPose dsrv_pose() const;
  BodyPose submarine_pose() const;
  /// The submarine's kinematic model (also holds the resting boat's pose): the scenario's
  /// [submarine], whichever submarine is the target.
  const SubmarineModel& submarine() const;

  // The rescue mission's mother submarine (Scenario::mother; MissionRunner drives these).
  bool has_mother() const;
  /// Its kinematic model and body; has_mother() must hold.
  const SubmarineModel& mother() const;
  const btRigidBody* mother_body() const;
  BodyPose mother_pose() const;
  /// Orders the mother's speed [m/s] and yaw rate [rad/s] (SubmarineModel::Command).
  void CommandMother(double speed, double yaw_rate);
  /// Makes the mother (true) or the scenario's submarine (false) the target: the submarine whose
  /// seats the guidance lands on, whose contacts the mating monitor reads and whose hull the
  /// clearance is measured to. Call between substeps; has_mother() must hold for true.
  void SetTargetMother(bool mother);
  bool target_is_mother() const;
  /// Starts a new mating (MatingMonitor::Restart) with the people now aboard. Between substeps;
  /// throws std::invalid_argument for settings out of range.
  void RestartMating(const MatingSettings& settings);
  /// Applies one timeline entry now, as the timeline would at its time (names must exist on the
  /// DSRV, as the scenario reader checks for the file's timeline). Never throws.
  void Command(const TimelineEntry& entry);
  /// Shaft energy the thrusters and the propulsor have delivered since the start [J]: the sum
  /// over substeps of each shaft's power 2π n Q, where positive (a windmilling shaft gives none
  /// back), times the substep.
  double shaft_energy() const;
  const MatingMonitor& mating() const { return *mating_; }
  const Autopilot& autopilot() const { return *autopilot_; }
  /// The trim systems as the autopilot and the timeline drive them, and their reach.
  const TrimController& trim() const { return *trim_; }
  /// The DSRV's battery (energy left, draws by consumer, when it went flat), or nullptr when its
  /// vehicle file has no [battery]. Besides the vehicle's own loads it carries the skirt's
  /// dewatering pump; once flat, the runner turns every shaft to 0 rpm.
  const Battery* battery() const;
  /// Thrust fraction [-1, 1] the autopilot asked of each allocator channel.
  const AutopilotOutputs& controls() const { return controls_; }
  /// Names of the allocator channels (thrusters and propulsor), in order.
  const std::vector<std::string>& channel_names() const { return channel_names_; }
  /// Present hull clearance DSRV–submarine [m] (negative: penetration).
  double clearance() const { return clearance_; }
  /// Rim–seat contact points of the last substep (on the target seat).
  int rim_contact_points() const;
  /// Impulse of every DSRV contact in the last substep, with anything [N·s].
  double contact_impulse() const;
  /// The target seat's centre and outward normal in W.
  Vector3 seat_center_W() const;
  Vector3 seat_normal_W() const;

  ScenarioSummary Summary() const;

 private:
  struct Impl;
  void ApplyTimeline();
  BodyPose TargetPose() const;
  void MoveSubmarine();
  void UpdateControls();
  void DrawPower();
  SeatTarget CurrentSeat() const;

  Scenario scenario_;
  double substep_;
  double time_ = 0;
  long long step_count_ = 0;
  std::unique_ptr<Impl> impl_;
  btDiscreteDynamicsWorld* world_ = nullptr;
  std::unique_ptr<Water> water_;
  btRigidBody* dsrv_body_ = nullptr;
  btRigidBody* sub_body_ = nullptr;
  std::unique_ptr<AttachedVehicle> dsrv_;
  std::unique_ptr<SubmarineModel> sub_model_;
  std::unique_ptr<MatingMonitor> mating_;
  std::unique_ptr<Autopilot> autopilot_;
  std::unique_ptr<TrimController> trim_;
  std::unique_ptr<OperatorConsole> console_;
  std::vector<RecordedInput> replay_;
  size_t next_replay_ = 0;
  AutopilotOutputs controls_;
  std::vector<std::string> channel_names_;
  size_t next_event_ = 0;
  int target_seat_ = 0;
  double clearance_ = 1e300;
  double min_clearance_ = 1e300;
  double min_rim_height_ = 1e300;
  bool hull_contact_ = false;
  double peak_impulse_ = 0;
};

}  // namespace avalon
