// OperatorConsole: the operator's vehicle commands (operator_command.h) mapped to the DSRV's
// actuators, the current and the moving submarine, as the thesis's Table 4 and §VII.A.2 describe.
// The ScenarioRunner owns one: the window's keys and a scenario timeline's `command = "operator"`
// entries reach it through ScenarioRunner::ApplyOperatorCommand (between substeps) and the
// timeline (inside a substep), and a flight recording replays through the same path.
//
// Manual control: a DSRV command switches the autopilot off first, as taking the controls does.
// While it is off, the hover-thruster toggles, the propulsor rpm and the held trim are applied in
// every substep after the runner's own controls and before the hydrodynamics reads them (the
// autopilot keeps running underneath); rudder, stern plane, ballast pump and sea valve are set
// directly, since the runner does not drive them.
//
// Units SI; angles SNAME (the rudder positive turns to port, the stern plane positive dives).
#pragma once

#include <array>
#include <string_view>

#include "avalon/scenario/operator_command.h"
#include "avalon/water.h"

namespace avalon {

class AttachedVehicle;
class BallastTank;
class SubmarineModel;
class Thruster;
class TrimSystem;

/// What the operator has set by hand (used while the autopilot is off).
struct OperatorSettings {
  bool autopilot = true;     ///< the scenario's docking autopilot drives the thrusters
  double propulsor_rpm = 0;  ///< [rev/min], negative astern
  double rudder = 0;         ///< [rad], SNAME sign: positive turns to port
  double stern_plane = 0;    ///< [rad], positive pitches the bow down
  /// Hover thruster toggles −1, 0, +1 along each thruster's axis, in kOperatorThrusterNames
  /// order: forward transverse, aft transverse (axis to starboard), forward vertical, aft
  /// vertical (up).
  std::array<int, 4> thrusters{};
  bool pump_running = false;
  bool sea_valve_open = false;
  double ballast_rate = 0.5;  ///< pump speed or valve opening, fraction of full, [0.1, 1]
  double trim_hold = 0.5;     ///< trim forward fraction held while manual, [0, 1]
};

/// The DSRV vehicle file's hover thrusters the Table 4 buttons drive, in OperatorSettings order.
inline constexpr std::array<const char*, 4> kOperatorThrusterNames{
    "fwd_transverse_thruster", "aft_transverse_thruster", "fwd_vertical_thruster",
    "aft_vertical_thruster"};

/// The thesis's submarine orders (§VII.A.2): course steps and the "Q" speed.
inline constexpr double kSubmarineCourseStep = 10.0 * 3.14159265358979323846 / 180.0;  ///< [rad]
inline constexpr double kSubmarineAheadSpeed = 4.0 * 1852.0 / 3600.0;  ///< 4 kn [m/s]

class OperatorConsole {
 public:
  /// dsrv, water and submarine outlive the console. submarine_moving: the scenario's submarine is
  /// "moving" (orders act on its model) rather than resting on the bed (orders are refused).
  OperatorConsole(AttachedVehicle& dsrv, Water& water, SubmarineModel& submarine,
                  bool submarine_moving);

  /// Applies a command. Returns "" when it acted, or why it cannot act here (static text). Never
  /// throws or allocates (except that a current toggle copies the preset current).
  std::string_view Apply(OperatorCommand command);
  /// Engages or disengages the docking autopilot. Engaging centres the rudder and stern plane;
  /// disengaging takes over the propulsor rpm and trim where the autopilot left them.
  void SetAutopilot(bool on);
  /// In every substep, after the runner's controls: the hand settings while the autopilot is off.
  void ApplyHandControls() const;

  const OperatorSettings& settings() const { return settings_; }
  /// The DSRV's actuators the console drives (null where the vehicle lacks one): the four
  /// thrusters in InstrumentPanel order, the propulsion shaft, the variable ballast tank.
  const std::array<Thruster*, 4>& thrusters() const { return thrusters_; }
  const Thruster* propulsion() const { return propulsion_; }
  const BallastTank* ballast() const { return ballast_; }

 private:
  void ToggleThruster(int index, int direction);

  AttachedVehicle& dsrv_;
  Water& water_;
  SubmarineModel& submarine_;
  bool submarine_moving_;
  OperatorSettings settings_;
  /// What "Toggle Current" starts: the scenario's own current, or 0.5 kn from the east if it has
  /// none.
  CurrentSettings preset_current_;
  std::array<Thruster*, 4> thrusters_{};  // null where the vehicle lacks one
  Thruster* propulsion_ = nullptr;
  BallastTank* ballast_ = nullptr;
  TrimSystem* trim_ = nullptr;
};

}  // namespace avalon
