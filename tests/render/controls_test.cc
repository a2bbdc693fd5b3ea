// The operator controls: each command of the thesis's Table 4 (Zehner 1993, p. 52) has a key that
// reaches the right abstract command, and the gamepad fires the same commands.
#include <set>
#include <string>
#include <vector>

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include "render/controls.h"

namespace avalon {
namespace {

using C = OperatorCommand;

// Table 4, transcribed from the thesis text (interface, function) with the command each row must
// reach. This list is the oracle: it is written from the thesis, not from controls.cc.
struct Table4Row {
  const char* interface;
  const char* function;
  OperatorCommand command;
};
const Table4Row kTable4[] = {
    {"SpaceBall Forward", "Increase propulsor RPM", C::kPropulsorRpmUp},
    {"SpaceBall Back", "Decrease propulsor RPM", C::kPropulsorRpmDown},
    {"Keyboard \"S\" Key", "Stop propulsor", C::kPropulsorStop},
    {"SpaceBall Rotate Left", "Rudder angle causes a turn to the left", C::kRudderLeft},
    {"SpaceBall Rotate Right", "Rudder angle causes a turn to the right", C::kRudderRight},
    {"SpaceBall Button 1", "Forward transverse thruster pushes left", C::kForwardTransverseLeft},
    {"SpaceBall Button 4", "Forward transverse thruster pushes right", C::kForwardTransverseRight},
    {"SpaceBall Button 5", "Aft transverse thruster pushes left", C::kAftTransverseLeft},
    {"SpaceBall Button 8", "Aft transverse thruster pushes right", C::kAftTransverseRight},
    {"SpaceBall Button 3", "Forward vertical thruster pushes up", C::kForwardVerticalUp},
    {"SpaceBall Button 7", "Forward vertical thruster pushes down", C::kForwardVerticalDown},
    {"SpaceBall Button 2", "Aft vertical thruster pushes up", C::kAftVerticalUp},
    {"SpaceBall Button 6", "Aft vertical thruster pushes down", C::kAftVerticalDown},
    {"Keyboard \"P\" Key", "Start/stop ballast pump", C::kBallastPumpToggle},
    {"Keyboard \"F\" Key", "Open/shut sea valve", C::kSeaValveToggle},
    {"Keyboard Up arrow", "Increase pump rate or flood rate", C::kBallastRateUp},
    {"Keyboard Down Arrow", "Decrease pump rate or flood rate", C::kBallastRateDown},
    {"Menu \"Toggle Current\"", "Starts/stops a preset ocean current", C::kCurrentToggle},
    {"Menu \"Reference Grid\"", "Engages/disengages reference grid", C::kGridToggle},
    {"Keyboard \"Esc\"", "Stop the simulation", C::kQuit},
};

const ControlBinding* FindByInterface(const std::string& interface) {
  for (const ControlBinding& b : ControlBindings()) {
    if (interface == b.thesis_interface) return &b;
  }
  return nullptr;
}

TEST(Controls, EveryTable4CommandHasAKeyThatReachesIt) {
  for (const Table4Row& row : kTable4) {
    const ControlBinding* binding = FindByInterface(row.interface);
    ASSERT_NE(binding, nullptr) << row.interface;
    EXPECT_EQ(binding->command, row.command) << row.interface;
    EXPECT_STREQ(binding->description, row.function) << row.interface;
    OperatorCommand pressed;
    ASSERT_TRUE(CommandForKey(binding->key, GLFW_PRESS, &pressed)) << row.interface;
    EXPECT_EQ(pressed, row.command) << row.interface << " key " << binding->key_label;
  }
}

TEST(Controls, ThesisKeyboardKeysKeepTheirThesisLetters) {
  // Where Table 4 names a key, the demo uses that key.
  const std::pair<int, OperatorCommand> keys[] = {
      {GLFW_KEY_S, C::kPropulsorStop},          {GLFW_KEY_P, C::kBallastPumpToggle},
      {GLFW_KEY_F, C::kSeaValveToggle},         {GLFW_KEY_UP, C::kBallastRateUp},
      {GLFW_KEY_DOWN, C::kBallastRateDown},     {GLFW_KEY_ESCAPE, C::kQuit},
      {GLFW_KEY_Q, C::kSubmarineAhead},         {GLFW_KEY_A, C::kSubmarineStop},
      {GLFW_KEY_LEFT, C::kSubmarineCourseLeft}, {GLFW_KEY_RIGHT, C::kSubmarineCourseRight}};
  for (const auto& [key, command] : keys) {
    OperatorCommand pressed;
    ASSERT_TRUE(CommandForKey(key, GLFW_PRESS, &pressed));
    EXPECT_EQ(pressed, command) << OperatorCommandName(command);
  }
}

TEST(Controls, SpaceBallButtonsMapToTheNumberKeysOfTheSameButton) {
  // Figure 19's button numbers are the number keys, so the thesis's figure still applies.
  for (int button = 1; button <= 8; ++button) {
    const ControlBinding* b = FindByInterface("SpaceBall Button " + std::to_string(button));
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(b->key, GLFW_KEY_0 + button);
  }
}

TEST(Controls, EveryCommandHasExactlyOneBindingAndKeysAreUnique) {
  std::multiset<int> commands;
  std::set<int> keys;
  std::set<int> buttons;
  for (const ControlBinding& b : ControlBindings()) {
    commands.insert(static_cast<int>(b.command));
    EXPECT_TRUE(keys.insert(b.key).second) << "key bound twice: " << b.key_label;
    if (b.gamepad_button >= 0) {
      EXPECT_TRUE(buttons.insert(b.gamepad_button).second) << b.gamepad_label;
    }
  }
  for (int c = 0; c < kOperatorCommandCount; ++c) {
    EXPECT_EQ(commands.count(c), 1u) << OperatorCommandName(static_cast<C>(c));
    EXPECT_STRNE(OperatorCommandName(static_cast<C>(c)), "unknown");
  }
}

TEST(Controls, KeyRepeatStepsRatesButDoesNotToggleTwice) {
  OperatorCommand command;
  EXPECT_TRUE(CommandForKey(GLFW_KEY_W, GLFW_REPEAT, &command));
  EXPECT_EQ(command, C::kPropulsorRpmUp);
  EXPECT_FALSE(CommandForKey(GLFW_KEY_P, GLFW_REPEAT, &command));
  EXPECT_FALSE(CommandForKey(GLFW_KEY_P, GLFW_RELEASE, &command));
  EXPECT_FALSE(CommandForKey(GLFW_KEY_Z, GLFW_PRESS, &command));
}

TEST(Controls, GamepadButtonFiresOnceOnPress) {
  GamepadMapper mapper;
  GamepadSnapshot pad;
  std::vector<OperatorCommand> out;
  mapper.Update(pad, 0.016, &out);
  pad.buttons[GLFW_GAMEPAD_BUTTON_DPAD_UP] = true;
  mapper.Update(pad, 0.016, &out);
  mapper.Update(pad, 0.016, &out);  // still held: no second command
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], C::kForwardVerticalUp);
}

TEST(Controls, GamepadStickFiresThenRepeatsWhileHeld) {
  GamepadMapper mapper;
  GamepadSnapshot pad;
  std::vector<OperatorCommand> out;
  mapper.Update(pad, 0.0, &out);
  pad.axes[GLFW_GAMEPAD_AXIS_LEFT_Y] = -0.9f;  // pushed forward (GLFW's y is down)
  mapper.Update(pad, 0.01, &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], C::kPropulsorRpmUp);
  // Held for 1 s in 0.01 s polls: one repeat every kRepeatPeriod.
  for (int i = 0; i < 100; ++i) mapper.Update(pad, 0.01, &out);
  const int expected = 1 + int(1.0 / GamepadMapper::kRepeatPeriod);
  EXPECT_NEAR(int(out.size()), expected, 1);
  pad.axes[GLFW_GAMEPAD_AXIS_LEFT_Y] = 0.0f;
  const std::size_t before = out.size();
  mapper.Update(pad, 0.5, &out);
  EXPECT_EQ(out.size(), before);
}

TEST(Controls, GamepadIgnoresNanAxesAndButtonsHeldAtConnection) {
  GamepadMapper mapper;
  GamepadSnapshot pad;
  pad.buttons[GLFW_GAMEPAD_BUTTON_START] = true;
  pad.axes[GLFW_GAMEPAD_AXIS_LEFT_X] = std::numeric_limits<float>::quiet_NaN();
  std::vector<OperatorCommand> out;
  mapper.Update(pad, std::numeric_limits<double>::quiet_NaN(), &out);
  mapper.Update(pad, 0.1, &out);
  EXPECT_TRUE(out.empty());
}

TEST(Controls, TriggersFireTheBallastRateCommands) {
  GamepadMapper mapper;
  GamepadSnapshot pad;  // triggers rest at -1
  std::vector<OperatorCommand> out;
  mapper.Update(pad, 0.0, &out);
  EXPECT_TRUE(out.empty());
  pad.axes[GLFW_GAMEPAD_AXIS_RIGHT_TRIGGER] = 1.0f;
  mapper.Update(pad, 0.01, &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], C::kBallastRateUp);
}

TEST(Controls, MarkdownTableListsEveryBinding) {
  const std::string table = ControlsMarkdownTable();
  std::size_t rows = 0;
  for (char c : table) rows += c == '\n' ? 1 : 0;
  EXPECT_EQ(rows, ControlBindings().size() + 2);  // header and separator
  for (const Table4Row& row : kTable4) {
    EXPECT_NE(table.find(row.function), std::string::npos) << row.function;
  }
}

}  // namespace
}  // namespace avalon

namespace avalon {
namespace {

TEST(Controls, DisplayCommandsChangeTheUiAndVehicleCommandsDoNot) {
  UiState ui;
  EXPECT_TRUE(ApplyUiCommand(OperatorCommand::kViewTop, &ui));
  EXPECT_EQ(ui.view, ViewMode::kTop);
  EXPECT_TRUE(ApplyUiCommand(OperatorCommand::kViewNext, &ui));
  EXPECT_EQ(ui.view, ViewMode::kSide);
  EXPECT_TRUE(ApplyUiCommand(OperatorCommand::kGridToggle, &ui));
  EXPECT_TRUE(ui.grid);
  for (int i = 0; i < 20; ++i) ApplyUiCommand(OperatorCommand::kTimeScaleUp, &ui);
  EXPECT_EQ(ui.time_scale, 64.0);
  EXPECT_TRUE(ApplyUiCommand(OperatorCommand::kQuit, &ui));
  EXPECT_TRUE(ui.quit);
  // Every Table 4 vehicle command goes to the simulation untouched.
  const UiState before = ui;
  for (OperatorCommand c : {OperatorCommand::kPropulsorRpmUp, OperatorCommand::kForwardVerticalUp,
                            OperatorCommand::kBallastPumpToggle, OperatorCommand::kSeaValveToggle,
                            OperatorCommand::kCurrentToggle, OperatorCommand::kAutopilotToggle}) {
    EXPECT_FALSE(ApplyUiCommand(c, &ui)) << OperatorCommandName(c);
  }
  EXPECT_EQ(ui.view, before.view);
  EXPECT_EQ(ui.grid, before.grid);
}

TEST(Controls, EveryCommandIsEitherTheDisplaysOrTheVehiclesAndItsNameParsesBack) {
  // The flight recorder and scenario timelines name commands; the window splits them with
  // ApplyUiCommand, the runner with IsVehicleCommand: the two must agree on every command.
  for (int i = 0; i < kOperatorCommandCount; ++i) {
    const auto c = static_cast<OperatorCommand>(i);
    UiState ui;
    EXPECT_NE(ApplyUiCommand(c, &ui), IsVehicleCommand(c)) << OperatorCommandName(c);
    EXPECT_EQ(ParseOperatorCommand(OperatorCommandName(c)), c) << OperatorCommandName(c);
  }
  EXPECT_FALSE(ParseOperatorCommand("unknown").has_value());
  EXPECT_FALSE(ParseOperatorCommand("").has_value());
}

}  // namespace
}  // namespace avalon
