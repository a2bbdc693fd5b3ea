// DemoSession: the docking scenario as the demo plays it. It owns the ScenarioRunner, maps the
// operator's commands (demo/render/controls.h) to the DSRV's actuators, fills the instrument panel
// and gives the renderer the vehicles' poses in the mesh convention.
//
// Manual control: with the autopilot off, the operator's hover-thruster toggles, propulsor rpm and
// held trim go to the runner as its OperatorControls, which it applies in every substep after its
// own controls and before the hydrodynamics reads them; rudder, stern plane, ballast pump and sea
// valve are set directly, since the runner does not drive them.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "avalon/scenario/mission.h"
#include "avalon/scenario/runner.h"
#include "avalon/scenario/scenario.h"
#include "avalon/vehicle_state.h"
#include "render/controls.h"
#include "render/instruments.h"

namespace avalon {

class BallastTank;
class Thruster;
class TrimSystem;

/// What the operator has set by hand (used while the autopilot is off).
struct OperatorSettings {
  bool autopilot = true;     ///< the scenario's docking autopilot drives the thrusters
  double propulsor_rpm = 0;  ///< [rev/min], negative astern
  double rudder = 0;         ///< [rad], SNAME sign: positive turns to port
  double stern_plane = 0;    ///< [rad], positive pitches the bow down
  /// Hover thruster toggles −1, 0, +1 along each thruster's axis, in InstrumentPanel order:
  /// forward transverse, aft transverse (axis to starboard), forward vertical, aft vertical (up).
  std::array<int, 4> thrusters{};
  bool pump_running = false;
  bool sea_valve_open = false;
  double ballast_rate = 0.5;  ///< pump speed or valve opening, fraction of full, [0.1, 1]
  double trim_hold = 0.5;     ///< trim forward fraction held while manual, [0, 1]
};

class DemoSession {
 public:
  /// Builds the scenario's world. Throws ConfigError naming the file and field.
  explicit DemoSession(Scenario scenario);
  DemoSession(const DemoSession&) = delete;
  DemoSession& operator=(const DemoSession&) = delete;

  ScenarioRunner& runner() { return runner_; }
  const ScenarioRunner& runner() const { return runner_; }
  const OperatorSettings& operator_settings() const { return operator_; }

  /// Steps the simulation up to `time` [s] (clamped to the scenario's duration). A scenario with
  /// a [mission] runs as the rescue mission (avalon/scenario/mission.h), which ends when done.
  void AdvanceTo(double time) { mission_ ? mission_->Advance(time) : runner_.Advance(time); }
  bool finished() const { return mission_ ? mission_->finished() : runner_.finished(); }
  /// The rescue mission, or nullptr.
  const MissionRunner* mission() const { return mission_.get(); }

  /// Applies a command meant for the vehicles (ApplyUiCommand returned false for it). A vehicle
  /// command switches the autopilot off first, as taking the controls does. Returns a short
  /// message when the command cannot act in this scenario (empty when it did act).
  std::string ApplyVehicleCommand(OperatorCommand command);
  /// Engages or disengages the docking autopilot. Engaging centres the rudder and stern plane.
  void SetAutopilot(bool on);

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
  /// Hands the operator's settings to the runner (engaged while the autopilot is off).
  void PushOperatorControls();
  void ToggleThruster(int index, int direction);

  ScenarioRunner runner_;
  std::unique_ptr<MissionRunner> mission_;  // drives runner_ when the scenario is a mission
  OperatorSettings operator_;
  /// What "Toggle Current" starts: the scenario's own current, or 0.5 kn from the east if it has
  /// none.
  CurrentSettings preset_current_;
  std::array<Thruster*, 4> thrusters_{};  // InstrumentPanel order; null if the vehicle lacks one
  Thruster* propulsion_ = nullptr;
  BallastTank* ballast_ = nullptr;
  TrimSystem* trim_ = nullptr;
};

/// R from the SNAME body frame S (x forward, y starboard, z down) to the mesh frame (x forward,
/// y port, z up): diag(1, −1, −1).
Eigen::Isometry3d MeshPoseFromSname(const Matrix3& R_WS, const Vector3& p_WoO_W);

}  // namespace avalon
