// DemoSession: the docking scenario as the demo plays it. It owns the ScenarioRunner, maps the
// operator's commands (demo/render/controls.h) to the DSRV's actuators, fills the instrument panel
// and gives the renderer the vehicles' poses in the mesh convention.
//
// Operator input: every vehicle command goes to the runner's OperatorConsole through
// ScenarioRunner::ApplyOperatorCommand (avalon/scenario/operator_console.h says what each does),
// and the session records it with its substep for the flight recorder
// (avalon/scenario/flight_recording.h): Recording() is the flight so far, to write on exit.
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "avalon/scenario/flight_recording.h"
#include "avalon/scenario/mission.h"
#include "avalon/scenario/operator_console.h"
#include "avalon/scenario/runner.h"
#include "avalon/scenario/scenario.h"
#include "avalon/vehicle_state.h"
#include "render/controls.h"
#include "render/instruments.h"

namespace avalon {

class BallastTank;
class Thruster;

class DemoSession {
 public:
  /// Builds the scenario's world. Throws ConfigError naming the file and field.
  explicit DemoSession(Scenario scenario);
  DemoSession(const DemoSession&) = delete;
  DemoSession& operator=(const DemoSession&) = delete;

  ScenarioRunner& runner() { return runner_; }
  const ScenarioRunner& runner() const { return runner_; }
  const OperatorSettings& operator_settings() const { return runner_.operator_settings(); }

  /// Steps the simulation up to `time` [s] (clamped to the scenario's duration). A scenario with
  /// a [mission] runs as the rescue mission (avalon/scenario/mission.h), which ends when done.
  void AdvanceTo(double time) { mission_ ? mission_->Advance(time) : runner_.Advance(time); }
  bool finished() const { return mission_ ? mission_->finished() : runner_.finished(); }
  /// The rescue mission, or nullptr.
  const MissionRunner* mission() const { return mission_.get(); }

  /// Applies a command meant for the vehicles (ApplyUiCommand returned false for it) and records
  /// it. A DSRV command switches the autopilot off first, as taking the controls does. Returns a
  /// short message when the command cannot act in this scenario (empty when it did act). While a
  /// replay runs (StartReplay), the controls are the recording's: nothing is applied.
  std::string ApplyVehicleCommand(OperatorCommand command);

  /// The flight so far: every vehicle command with the substep it reached the runner at, and
  /// `end` at the present substep. scenario_file is the file the scenario came from.
  FlightRecording Recording(const std::filesystem::path& scenario_file) const;
  /// Replays a recording through the runner (its inputs at their substeps).
  void StartReplay(const FlightRecording& recording);
  bool replaying() const { return replaying_; }

  /// Fills the instrument panel from the live state (everything but the display-side fields:
  /// time scale, real-time factor, pause and view). Pushes one sample onto each strip chart.
  void FillPanel(InstrumentPanel* panel) const;

  /// Poses of the DSRV and the submarine in the world, in the mesh convention (FLU, origin O).
  Eigen::Isometry3d DsrvMeshPose() const;
  Eigen::Isometry3d SubmarineMeshPose() const;
  /// The mission's mother submarine, if there is one.
  std::optional<Eigen::Isometry3d> MotherMeshPose() const;
  /// The submarine's state for DIS (pose and velocity; mass properties left at zero).
  VehicleState SubmarineState() const;

 private:
  ScenarioRunner runner_;
  std::unique_ptr<MissionRunner> mission_;  // drives runner_ when the scenario is a mission
  std::vector<RecordedInput> recorded_;
  bool replaying_ = false;
};

/// R from the SNAME body frame S (x forward, y starboard, z down) to the mesh frame (x forward,
/// y port, z up): diag(1, −1, −1).
Eigen::Isometry3d MeshPoseFromSname(const Matrix3& R_WS, const Vector3& p_WoO_W);

}  // namespace avalon
