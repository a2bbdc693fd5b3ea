// Operator controls: the thesis's Table 4 (Zehner 1993, "User interface commands") and the demo's
// own commands, mapped to the keyboard and to a gamepad (GLFW's standard gamepad layout). Input
// becomes abstract OperatorCommands (avalon/scenario/operator_command.h); the runner maps the
// vehicle commands to actuators.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "avalon/scenario/operator_command.h"
#include "render/camera.h"

namespace avalon {

/// GLFW's standard gamepad layout (GLFW_GAMEPAD_BUTTON_*, GLFW_GAMEPAD_AXIS_*).
inline constexpr int kGamepadButtonCount = 15;
inline constexpr int kGamepadAxisCount = 6;

/// One command's bindings. key is a GLFW_KEY_* code; gamepad_button a GLFW_GAMEPAD_BUTTON_*
/// code or -1; gamepad_axis a GLFW_GAMEPAD_AXIS_* code or -1, with axis_sign (+1 or -1) the
/// direction of the stick (or trigger) that fires the command.
struct ControlBinding {
  OperatorCommand command;
  int key;
  const char* key_label;  ///< how the key reads on the keyboard ("P", "Up arrow")
  int gamepad_button;
  int gamepad_axis;
  int axis_sign;
  const char* gamepad_label;     ///< "" when there is no gamepad binding
  const char* thesis_interface;  ///< Table 4's "Interface" column, or "" for new commands
  const char* description;       ///< what the command does, in Table 4's words where it has them
};

/// Every binding, in Table 4's order followed by the demo's own commands; one entry a command.
const std::vector<ControlBinding>& ControlBindings();
/// The binding of a command (every command has one).
const ControlBinding& BindingFor(OperatorCommand command);

/// Maps a GLFW key press (action GLFW_PRESS or GLFW_REPEAT) to a command; false if unbound.
/// Repeats fire only for the rate commands (RPM, rudder, stern plane, ballast rate, time scale).
bool CommandForKey(int key, int action, OperatorCommand* command);

/// A gamepad snapshot in GLFW's layout: buttons pressed, axes in [-1, 1] (triggers rest at -1).
struct GamepadSnapshot {
  std::array<bool, kGamepadButtonCount> buttons{};
  std::array<float, kGamepadAxisCount> axes{0, 0, 0, 0, -1, -1};
};

/// Turns gamepad snapshots into commands: a button fires on press; a stick or trigger fires when
/// pushed past the threshold and then repeats while held, like a key's auto-repeat.
class GamepadMapper {
 public:
  static constexpr float kThreshold = 0.5f;      ///< stick deflection that counts as pushed
  static constexpr double kRepeatPeriod = 0.15;  ///< [s] between repeats while held

  /// Compares with the previous snapshot and appends the commands that fire to *commands.
  /// dt is the time since the last call [s]. Non-finite axes count as centred.
  void Update(const GamepadSnapshot& snapshot, double dt, std::vector<OperatorCommand>* commands);

 private:
  std::array<bool, kGamepadButtonCount> previous_buttons_{};
  std::array<double, 2 * kGamepadAxisCount> held_time_{};  // per axis direction; < 0 idle
  bool first_ = true;
};

/// The display side of the app's state: what the commands that do not reach the vehicles change.
struct UiState {
  ViewMode view = ViewMode::kChase;
  bool grid = false;         ///< the reference grid
  bool help = false;         ///< the controls help overlay
  bool instruments = true;   ///< the instrument panel
  bool skirt_camera = true;  ///< the skirt camera inset, shown during the landing
  bool collision = false;    ///< the collision overlay (render/collision_overlay.h)
  /// The instructor station's tactical view (ShadingStyle::kTactical) instead of the underwater
  /// look.
  bool tactical = false;
  bool paused = false;
  double time_scale = 1.0;  ///< simulated seconds per wall-clock second, in [1/16, 64]
  bool quit = false;
};

/// Applies a display command (views, grid, help, instruments, pause, time scale, quit) and returns
/// true; returns false, changing nothing, for commands meant for the simulation (propulsor,
/// rudder, stern plane, thrusters, ballast, current, autopilot, submarine).
bool ApplyUiCommand(OperatorCommand command, UiState* state);

/// The controls as a Markdown table (for the README and docs/demo.md).
std::string ControlsMarkdownTable();

}  // namespace avalon
