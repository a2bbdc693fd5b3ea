#include "render/controls.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <GLFW/glfw3.h>

namespace avalon {
namespace {

using C = OperatorCommand;
constexpr int kNone = -1;

// Table 4 first, in the thesis's order, then §VII.A's submarine keys and the demo's commands.
// Thruster keys are the SpaceBall button numbers, so the thesis's figure 19 still applies.
const std::vector<ControlBinding> kBindings = {
    {C::kPropulsorRpmUp, GLFW_KEY_W, "W", kNone, GLFW_GAMEPAD_AXIS_LEFT_Y, -1, "Left stick up",
     "SpaceBall Forward", "Increase propulsor RPM"},
    {C::kPropulsorRpmDown, GLFW_KEY_X, "X", kNone, GLFW_GAMEPAD_AXIS_LEFT_Y, +1, "Left stick down",
     "SpaceBall Back", "Decrease propulsor RPM"},
    {C::kPropulsorStop, GLFW_KEY_S, "S", GLFW_GAMEPAD_BUTTON_LEFT_THUMB, kNone, 0,
     "Left stick press", "Keyboard \"S\" Key", "Stop propulsor"},
    {C::kRudderLeft, GLFW_KEY_J, "J", kNone, GLFW_GAMEPAD_AXIS_LEFT_X, -1, "Left stick left",
     "SpaceBall Rotate Left", "Rudder angle causes a turn to the left"},
    {C::kRudderRight, GLFW_KEY_L, "L", kNone, GLFW_GAMEPAD_AXIS_LEFT_X, +1, "Left stick right",
     "SpaceBall Rotate Right", "Rudder angle causes a turn to the right"},
    {C::kForwardTransverseLeft, GLFW_KEY_1, "1", GLFW_GAMEPAD_BUTTON_LEFT_BUMPER, kNone, 0,
     "Left bumper", "SpaceBall Button 1", "Forward transverse thruster pushes left"},
    {C::kForwardTransverseRight, GLFW_KEY_4, "4", GLFW_GAMEPAD_BUTTON_RIGHT_BUMPER, kNone, 0,
     "Right bumper", "SpaceBall Button 4", "Forward transverse thruster pushes right"},
    {C::kAftTransverseLeft, GLFW_KEY_5, "5", GLFW_GAMEPAD_BUTTON_X, kNone, 0, "X",
     "SpaceBall Button 5", "Aft transverse thruster pushes left"},
    {C::kAftTransverseRight, GLFW_KEY_8, "8", GLFW_GAMEPAD_BUTTON_B, kNone, 0, "B",
     "SpaceBall Button 8", "Aft transverse thruster pushes right"},
    {C::kForwardVerticalUp, GLFW_KEY_3, "3", GLFW_GAMEPAD_BUTTON_DPAD_UP, kNone, 0, "D-pad up",
     "SpaceBall Button 3", "Forward vertical thruster pushes up"},
    {C::kForwardVerticalDown, GLFW_KEY_7, "7", GLFW_GAMEPAD_BUTTON_DPAD_DOWN, kNone, 0,
     "D-pad down", "SpaceBall Button 7", "Forward vertical thruster pushes down"},
    {C::kAftVerticalUp, GLFW_KEY_2, "2", GLFW_GAMEPAD_BUTTON_Y, kNone, 0, "Y", "SpaceBall Button 2",
     "Aft vertical thruster pushes up"},
    {C::kAftVerticalDown, GLFW_KEY_6, "6", GLFW_GAMEPAD_BUTTON_A, kNone, 0, "A",
     "SpaceBall Button 6", "Aft vertical thruster pushes down"},
    {C::kBallastPumpToggle, GLFW_KEY_P, "P", GLFW_GAMEPAD_BUTTON_DPAD_LEFT, kNone, 0, "D-pad left",
     "Keyboard \"P\" Key", "Start/stop ballast pump"},
    {C::kSeaValveToggle, GLFW_KEY_F, "F", GLFW_GAMEPAD_BUTTON_DPAD_RIGHT, kNone, 0, "D-pad right",
     "Keyboard \"F\" Key", "Open/shut sea valve"},
    {C::kBallastRateUp, GLFW_KEY_UP, "Up arrow", kNone, GLFW_GAMEPAD_AXIS_RIGHT_TRIGGER, +1,
     "Right trigger", "Keyboard Up arrow", "Increase pump rate or flood rate"},
    {C::kBallastRateDown, GLFW_KEY_DOWN, "Down arrow", kNone, GLFW_GAMEPAD_AXIS_LEFT_TRIGGER, +1,
     "Left trigger", "Keyboard Down Arrow", "Decrease pump rate or flood rate"},
    {C::kCurrentToggle, GLFW_KEY_C, "C", kNone, kNone, 0, "", "Menu \"Toggle Current\"",
     "Starts/stops a preset ocean current"},
    {C::kGridToggle, GLFW_KEY_G, "G", GLFW_GAMEPAD_BUTTON_RIGHT_THUMB, kNone, 0,
     "Right stick press", "Menu \"Reference Grid\"", "Engages/disengages reference grid"},
    {C::kQuit, GLFW_KEY_ESCAPE, "Esc", kNone, kNone, 0, "", "Keyboard \"Esc\"",
     "Stop the simulation"},
    {C::kSternPlaneDive, GLFW_KEY_I, "I", kNone, GLFW_GAMEPAD_AXIS_RIGHT_Y, -1, "Right stick up",
     "", "Stern plane: pitch the DSRV nose down (SpaceBall Z rotation in §VII.A.1)"},
    {C::kSternPlaneRise, GLFW_KEY_K, "K", kNone, GLFW_GAMEPAD_AXIS_RIGHT_Y, +1, "Right stick down",
     "", "Stern plane: pitch the DSRV nose up (SpaceBall Z rotation in §VII.A.1)"},
    {C::kSubmarineCourseLeft, GLFW_KEY_LEFT, "Left arrow", kNone, kNone, 0, "", "",
     "Submarine ordered course 10 degrees to port (§VII.A.2)"},
    {C::kSubmarineCourseRight, GLFW_KEY_RIGHT, "Right arrow", kNone, kNone, 0, "", "",
     "Submarine ordered course 10 degrees to starboard (§VII.A.2)"},
    {C::kSubmarineAhead, GLFW_KEY_Q, "Q", kNone, kNone, 0, "", "",
     "Submarine speed 4 knots (§VII.A.2)"},
    {C::kSubmarineStop, GLFW_KEY_A, "A", kNone, kNone, 0, "", "", "Submarine all stop (§VII.A.2)"},
    {C::kViewNext, GLFW_KEY_V, "V", GLFW_GAMEPAD_BUTTON_BACK, kNone, 0, "Back", "",
     "Next view (top, side, DSRV, chase, orbit)"},
    {C::kViewTop, GLFW_KEY_F1, "F1", kNone, kNone, 0, "", "", "Top view"},
    {C::kViewSide, GLFW_KEY_F2, "F2", kNone, kNone, 0, "", "", "Side view"},
    {C::kViewDsrv, GLFW_KEY_F3, "F3", kNone, kNone, 0, "", "", "DSRV camera view"},
    {C::kViewChase, GLFW_KEY_F4, "F4", kNone, kNone, 0, "", "", "Chase view"},
    {C::kViewOrbit, GLFW_KEY_F5, "F5", kNone, kNone, 0, "", "",
     "Free orbit view (drag with the mouse, scroll to zoom)"},
    {C::kPauseToggle, GLFW_KEY_SPACE, "Space", GLFW_GAMEPAD_BUTTON_START, kNone, 0, "Start", "",
     "Pause / resume"},
    {C::kTimeScaleUp, GLFW_KEY_EQUAL, "=", kNone, kNone, 0, "", "", "Double the time scale"},
    {C::kTimeScaleDown, GLFW_KEY_MINUS, "-", kNone, kNone, 0, "", "", "Halve the time scale"},
    {C::kAutopilotToggle, GLFW_KEY_T, "T", GLFW_GAMEPAD_BUTTON_GUIDE, kNone, 0, "Guide", "",
     "Docking autopilot on / off"},
    {C::kHelpToggle, GLFW_KEY_H, "H", kNone, kNone, 0, "", "", "Show / hide this help"},
    {C::kInstrumentsToggle, GLFW_KEY_TAB, "Tab", kNone, kNone, 0, "", "",
     "Show / hide the instruments"},
    {C::kSkirtCameraToggle, GLFW_KEY_F6, "F6", kNone, kNone, 0, "", "",
     "Skirt camera (landing CCTV) inset on / off"},
    {C::kCollisionToggle, GLFW_KEY_F7, "F7", kNone, kNone, 0, "", "",
     "Collision overlay on / off: the hulls the physics collides and the live contact points"},
};

// Commands that step a setting, so holding the key keeps stepping it.
bool Repeats(OperatorCommand command) {
  switch (command) {
    case C::kPropulsorRpmUp:
    case C::kPropulsorRpmDown:
    case C::kRudderLeft:
    case C::kRudderRight:
    case C::kSternPlaneDive:
    case C::kSternPlaneRise:
    case C::kBallastRateUp:
    case C::kBallastRateDown:
    case C::kTimeScaleUp:
    case C::kTimeScaleDown:
      return true;
    default:
      return false;
  }
}

}  // namespace

const std::vector<ControlBinding>& ControlBindings() { return kBindings; }

const ControlBinding& BindingFor(OperatorCommand command) {
  for (const ControlBinding& binding : kBindings) {
    if (binding.command == command) return binding;
  }
  // Every enumerator is in kBindings (the controls test checks it); this is unreachable.
  return kBindings.front();
}

bool CommandForKey(int key, int action, OperatorCommand* command) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return false;
  for (const ControlBinding& binding : kBindings) {
    if (binding.key != key) continue;
    if (action == GLFW_REPEAT && !Repeats(binding.command)) return false;
    *command = binding.command;
    return true;
  }
  return false;
}

void GamepadMapper::Update(const GamepadSnapshot& snapshot, double dt,
                           std::vector<OperatorCommand>* commands) {
  if (first_) {
    // Buttons already held when the pad appears do not fire; idle every axis direction.
    previous_buttons_ = snapshot.buttons;
    held_time_.fill(-1.0);
    first_ = false;
  }
  if (!std::isfinite(dt) || dt < 0) dt = 0;
  for (const ControlBinding& binding : kBindings) {
    if (binding.gamepad_button >= 0 && binding.gamepad_button < kGamepadButtonCount) {
      const auto b = std::size_t(binding.gamepad_button);
      if (snapshot.buttons[b] && !previous_buttons_[b]) commands->push_back(binding.command);
    }
    if (binding.gamepad_axis >= 0 && binding.gamepad_axis < kGamepadAxisCount) {
      const auto a = std::size_t(binding.gamepad_axis);
      const float value = std::isfinite(snapshot.axes[a]) ? snapshot.axes[a] : 0.0f;
      const bool pushed = value * float(binding.axis_sign) > kThreshold;
      double& held = held_time_[2 * a + (binding.axis_sign > 0 ? 1 : 0)];
      if (!pushed) {
        held = -1.0;
      } else if (held < 0) {
        held = 0.0;
        commands->push_back(binding.command);
      } else {
        held += dt;
        if (held >= kRepeatPeriod) {
          held -= kRepeatPeriod;
          commands->push_back(binding.command);
        }
      }
    }
  }
  previous_buttons_ = snapshot.buttons;
}

bool ApplyUiCommand(OperatorCommand command, UiState* state) {
  switch (command) {
    case C::kViewNext:
      state->view = NextView(state->view);
      return true;
    case C::kViewTop:
      state->view = ViewMode::kTop;
      return true;
    case C::kViewSide:
      state->view = ViewMode::kSide;
      return true;
    case C::kViewDsrv:
      state->view = ViewMode::kDsrv;
      return true;
    case C::kViewChase:
      state->view = ViewMode::kChase;
      return true;
    case C::kViewOrbit:
      state->view = ViewMode::kOrbit;
      return true;
    case C::kGridToggle:
      state->grid = !state->grid;
      return true;
    case C::kHelpToggle:
      state->help = !state->help;
      return true;
    case C::kInstrumentsToggle:
      state->instruments = !state->instruments;
      return true;
    case C::kSkirtCameraToggle:
      state->skirt_camera = !state->skirt_camera;
      return true;
    case C::kCollisionToggle:
      state->collision = !state->collision;
      return true;
    case C::kPauseToggle:
      state->paused = !state->paused;
      return true;
    case C::kTimeScaleUp:
      state->time_scale = std::min(state->time_scale * 2.0, 64.0);
      return true;
    case C::kTimeScaleDown:
      state->time_scale = std::max(state->time_scale * 0.5, 1.0 / 16.0);
      return true;
    case C::kQuit:
      state->quit = true;
      return true;
    default:
      return false;
  }
}

std::string ControlsMarkdownTable() {
  std::ostringstream out;
  out << "| Key | Gamepad | Command | Thesis Table 4 |\n|---|---|---|---|\n";
  for (const ControlBinding& b : kBindings) {
    out << "| " << b.key_label << " | " << (*b.gamepad_label ? b.gamepad_label : "—") << " | "
        << b.description << " | " << (*b.thesis_interface ? b.thesis_interface : "—") << " |\n";
  }
  return out.str();
}

}  // namespace avalon
