#include "scripted_flight.h"

#include <algorithm>
#include <array>

namespace avalon {

std::vector<ScriptedInput> MovingTargetHandFlight() {
  using C = OperatorCommand;
  return {
      {0.50, C::kPropulsorRpmUp},       {0.50, C::kPropulsorRpmUp},
      {1.20, C::kSubmarineCourseRight}, {1.20, C::kSubmarineAhead},
      {2.00, C::kRudderLeft},           {2.40, C::kSternPlaneDive},
      {3.10, C::kForwardVerticalUp},    {4.00, C::kBallastPumpToggle},
      {4.30, C::kBallastRateUp},        {5.00, C::kCurrentToggle},
      {6.25, C::kForwardVerticalUp},    {7.00, C::kAutopilotToggle},
      {9.00, C::kAftTransverseRight},   {9.00, C::kPropulsorRpmDown},
      {9.00, C::kSubmarineCourseLeft},  {10.5, C::kSubmarineStop},
      {11.0, C::kRudderRight},          {11.0, C::kRudderRight},
      {12.0, C::kBallastPumpToggle},    {13.0, C::kPropulsorStop},
  };
}

void FlyScript(DemoSession* session, const std::vector<ScriptedInput>& script, double end) {
  constexpr std::array<double, 5> kFrames{0.013, 0.021, 0.017, 0.009, 0.033};
  std::size_t next = 0;
  for (int frame = 0; session->runner().time() < end && !session->finished(); ++frame) {
    const double now = session->runner().time();
    // The keys pressed since the last frame (RunWindow applies them before advancing).
    while (next < script.size() && script[next].time <= now) {
      session->ApplyVehicleCommand(script[next++].command);
    }
    session->AdvanceTo(std::min(end, now + kFrames[std::size_t(frame) % kFrames.size()]));
  }
}

}  // namespace avalon
