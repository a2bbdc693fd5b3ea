// A scripted manual flight through the window's input path: commands at wall-clock times, fed to
// DemoSession::ApplyVehicleCommand between frames of uneven length, as RunWindow does with the
// keys (app_main.cc). The flight recorder's tests fly it and replay the recording.
#pragma once

#include <vector>

#include "demo_session.h"

namespace avalon {

struct ScriptedInput {
  double time = 0;  ///< [s] of simulated time when the "key" is pressed
  OperatorCommand command = OperatorCommand::kPropulsorStop;
};

/// A hand flight of the moving-target scenario: the operator takes the DSRV (propulsor up, rudder
/// and stern plane, a hover thruster, the ballast pump), orders the submarine 10° to starboard
/// and 4 knots, toggles the current, presses keys while paused (several at one substep), gives
/// the controls back to the autopilot and takes them again.
std::vector<ScriptedInput> MovingTargetHandFlight();

/// Flies `script` through `session` to `end` [s]: frames of 13, 21, 17, 9 and 33 ms in turn, the
/// due commands applied before each frame's AdvanceTo.
void FlyScript(DemoSession* session, const std::vector<ScriptedInput>& script, double end);

}  // namespace avalon
