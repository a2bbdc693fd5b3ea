#include "avalon/scenario/operator_command.h"

namespace avalon {
namespace {

using C = OperatorCommand;

// In enum order (the controls test checks that every name is distinct and parses back).
constexpr const char* kCommandNames[kOperatorCommandCount] = {
    "propulsor_rpm_up",
    "propulsor_rpm_down",
    "propulsor_stop",
    "rudder_left",
    "rudder_right",
    "stern_plane_dive",
    "stern_plane_rise",
    "forward_transverse_left",
    "forward_transverse_right",
    "aft_transverse_left",
    "aft_transverse_right",
    "forward_vertical_up",
    "forward_vertical_down",
    "aft_vertical_up",
    "aft_vertical_down",
    "ballast_pump_toggle",
    "sea_valve_toggle",
    "ballast_rate_up",
    "ballast_rate_down",
    "current_toggle",
    "grid_toggle",
    "quit",
    "submarine_course_left",
    "submarine_course_right",
    "submarine_ahead",
    "submarine_stop",
    "view_next",
    "view_top",
    "view_side",
    "view_dsrv",
    "view_chase",
    "view_orbit",
    "pause_toggle",
    "time_scale_up",
    "time_scale_down",
    "autopilot_toggle",
    "help_toggle",
    "instruments_toggle",
    "skirt_camera_toggle",
    "collision_toggle",
};

}  // namespace

const char* OperatorCommandName(OperatorCommand command) {
  const int i = static_cast<int>(command);
  return i >= 0 && i < kOperatorCommandCount ? kCommandNames[i] : "unknown";
}

std::optional<OperatorCommand> ParseOperatorCommand(std::string_view name) {
  for (int i = 0; i < kOperatorCommandCount; ++i) {
    if (name == kCommandNames[i]) return OperatorCommand(i);
  }
  return std::nullopt;
}

bool IsVehicleCommand(OperatorCommand command) {
  switch (command) {
    case C::kGridToggle:
    case C::kQuit:
    case C::kViewNext:
    case C::kViewTop:
    case C::kViewSide:
    case C::kViewDsrv:
    case C::kViewChase:
    case C::kViewOrbit:
    case C::kPauseToggle:
    case C::kTimeScaleUp:
    case C::kTimeScaleDown:
    case C::kHelpToggle:
    case C::kInstrumentsToggle:
    case C::kSkirtCameraToggle:
    case C::kCollisionToggle:
      return false;
    default:
      return static_cast<int>(command) >= 0 && static_cast<int>(command) < kOperatorCommandCount;
  }
}

}  // namespace avalon
