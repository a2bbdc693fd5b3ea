// The operator's commands: the thesis's Table 4 (Zehner 1993, "User interface commands"), its
// submarine orders (§VII.A.2) and the demo's own commands, as one enum. A front end turns keys,
// gamepad buttons and menus into these (demo/render/controls.h); the vehicle commands go to the
// runner (ScenarioRunner::ApplyOperatorCommand), the display ones stay with the front end. A
// scenario's timeline and a flight recording name them by OperatorCommandName.
#pragma once

#include <optional>
#include <string_view>

namespace avalon {

/// What the operator asked for. Thruster commands toggle: the first press runs the thruster in
/// that direction, a second press stops it, the opposite direction reverses it.
enum class OperatorCommand {
  kPropulsorRpmUp,          ///< Table 4: SpaceBall forward, increase propulsor RPM
  kPropulsorRpmDown,        ///< Table 4: SpaceBall back, decrease propulsor RPM
  kPropulsorStop,           ///< Table 4: "S" key, stop propulsor
  kRudderLeft,              ///< Table 4: SpaceBall rotate left, rudder for a turn to the left
  kRudderRight,             ///< Table 4: SpaceBall rotate right, rudder for a turn to the right
  kSternPlaneDive,          ///< §VII.A.1: SpaceBall z rotation, propulsor pitched nose down
  kSternPlaneRise,          ///< §VII.A.1: SpaceBall z rotation, propulsor pitched nose up
  kForwardTransverseLeft,   ///< Table 4: button 1, forward transverse thruster pushes left
  kForwardTransverseRight,  ///< Table 4: button 4, forward transverse thruster pushes right
  kAftTransverseLeft,       ///< Table 4: button 5, aft transverse thruster pushes left
  kAftTransverseRight,      ///< Table 4: button 8, aft transverse thruster pushes right
  kForwardVerticalUp,       ///< Table 4: button 3, forward vertical thruster pushes up
  kForwardVerticalDown,     ///< Table 4: button 7, forward vertical thruster pushes down
  kAftVerticalUp,           ///< Table 4: button 2, aft vertical thruster pushes up
  kAftVerticalDown,         ///< Table 4: button 6, aft vertical thruster pushes down
  kBallastPumpToggle,       ///< Table 4: "P" key, start/stop ballast pump
  kSeaValveToggle,          ///< Table 4: "F" key, open/shut sea valve
  kBallastRateUp,           ///< Table 4: up arrow, increase pump rate or flood rate
  kBallastRateDown,         ///< Table 4: down arrow, decrease pump rate or flood rate
  kCurrentToggle,           ///< Table 4: menu "Toggle Current", start/stop the preset current
  kGridToggle,              ///< Table 4: menu "Reference Grid", show/hide the reference grid
  kQuit,                    ///< Table 4: "Esc" key, stop the simulation
  kSubmarineCourseLeft,     ///< §VII.A.2: left arrow, submarine ordered course -10°
  kSubmarineCourseRight,    ///< §VII.A.2: right arrow, submarine ordered course +10°
  kSubmarineAhead,          ///< §VII.A.2: "Q" key, submarine speed 4 knots
  kSubmarineStop,           ///< §VII.A.2: "A" key, submarine all stop
  kViewNext,                ///< cycle top → side → DSRV → chase → orbit
  kViewTop,                 ///< the thesis's top view
  kViewSide,                ///< the thesis's side view
  kViewDsrv,                ///< the thesis's DSRV view
  kViewChase,               ///< chase camera
  kViewOrbit,               ///< free orbit camera
  kPauseToggle,             ///< pause / resume the simulation
  kTimeScaleUp,             ///< run faster (doubles the time scale)
  kTimeScaleDown,           ///< run slower (halves the time scale)
  kAutopilotToggle,         ///< docking autopilot on / off
  kHelpToggle,              ///< show / hide the controls help overlay
  kInstrumentsToggle,       ///< show / hide the instrument panel
  kSkirtCameraToggle,       ///< the skirt camera inset during the landing on / off
  kCollisionToggle,         ///< the collision overlay (hulls, contact points) on / off
};
inline constexpr int kOperatorCommandCount =
    static_cast<int>(OperatorCommand::kCollisionToggle) + 1;

/// Short identifier of a command ("propulsor_rpm_up"), for logs, timelines and recordings;
/// "unknown" for a value outside the enum.
const char* OperatorCommandName(OperatorCommand command);
/// The command of an identifier; nullopt if there is none.
std::optional<OperatorCommand> ParseOperatorCommand(std::string_view name);
/// True for the commands that act on the simulation (the DSRV, the submarine, the current, the
/// autopilot); false for the display commands (views, grid, help, pause, time scale, quit).
bool IsVehicleCommand(OperatorCommand command);

}  // namespace avalon
