#include "avalon/scenario/operator_console.h"

#include <algorithm>
#include <cmath>

#include "avalon/actuators/ballast.h"
#include "avalon/actuators/propulsor.h"
#include "avalon/actuators/thruster.h"
#include "avalon/actuators/trim.h"
#include "avalon/docking/submarine_model.h"
#include "avalon/vehicle.h"

namespace avalon {
namespace {

// One key press: a tenth of the propulsor's range, 2° of rudder or plane, a tenth of the pump.
constexpr double kRpmStepFraction = 0.1;
constexpr double kAngleStep = 2.0 * M_PI / 180.0;
constexpr double kRateStep = 0.1;

}  // namespace

OperatorConsole::OperatorConsole(AttachedVehicle& dsrv, Water& water, SubmarineModel& submarine,
                                 bool submarine_moving)
    : dsrv_(dsrv), water_(water), submarine_(submarine), submarine_moving_(submarine_moving) {
  preset_current_ = water_.settings().current;
  const bool has_current =
      preset_current_.velocity_ned.norm() > 1e-6 || !preset_current_.profile.empty();
  if (!has_current)
    preset_current_.velocity_ned = Vector3(0.0, -0.257, 0.0);  // 0.5 kn, to the west
  for (std::size_t i = 0; i < kOperatorThrusterNames.size(); ++i) {
    thrusters_[i] = dsrv.Find<Thruster>(kOperatorThrusterNames[i]);
  }
  const std::string& propulsion = dsrv.roles().propulsion;
  if (auto* propulsor = dsrv.Find<VectoredPropulsor>(propulsion)) {
    propulsion_ = &propulsor->thruster();
  } else {
    propulsion_ = dsrv.Find<Thruster>(propulsion);
  }
  ballast_ = dsrv.Find<BallastTank>("ballast");
  trim_ = dsrv.Find<TrimSystem>("trim");
  if (trim_ != nullptr) settings_.trim_hold = trim_->forward_fraction();
}

void OperatorConsole::ApplyHandControls() const {
  if (settings_.autopilot) return;
  for (std::size_t i = 0; i < thrusters_.size(); ++i) {
    if (thrusters_[i] != nullptr) thrusters_[i]->SetToggle(settings_.thrusters[i]);
  }
  if (propulsion_ != nullptr) propulsion_->SetRpm(settings_.propulsor_rpm);
  if (trim_ != nullptr) trim_->SetForwardFraction(settings_.trim_hold);
}

void OperatorConsole::SetAutopilot(bool on) {
  if (on == settings_.autopilot) return;
  settings_.autopilot = on;
  if (on) {
    // The autopilot's thrust allocation assumes the propulsor straight aft.
    settings_.rudder = settings_.stern_plane = 0;
    dsrv_.SetRudder(0);
    dsrv_.SetSternPlane(0);
  } else {
    // Take over from where the autopilot left things.
    settings_.thrusters.fill(0);
    settings_.propulsor_rpm = propulsion_ != nullptr ? propulsion_->rpm_command() : 0.0;
    if (trim_ != nullptr) settings_.trim_hold = trim_->forward_fraction();
  }
}

void OperatorConsole::ToggleThruster(int index, int direction) {
  int& state = settings_.thrusters[std::size_t(index)];
  state = state == direction ? 0 : direction;
}

std::string_view OperatorConsole::Apply(OperatorCommand command) {
  using C = OperatorCommand;
  switch (command) {
    case C::kAutopilotToggle:
      SetAutopilot(!settings_.autopilot);
      return {};
    case C::kCurrentToggle: {
      // Zehner's menu "Toggle Current": start or stop a preset current.
      const bool flowing = water_.CurrentNed(dsrv_.action().state().depth).norm() > 1e-6;
      water_.SetCurrent(flowing ? CurrentSettings{} : preset_current_);
      return {};
    }
    case C::kSubmarineCourseLeft:
    case C::kSubmarineCourseRight:
    case C::kSubmarineAhead:
    case C::kSubmarineStop:
      if (!submarine_moving_) {
        return "submarine orders need a moving submarine: this scenario's submarine rests on the "
               "seabed (its [submarine] mode is \"resting\")";
      }
      // §VII.A.2: the arrows step the ordered course by 10° from the last order (from the
      // present heading when none is standing); "Q" orders 4 knots, "A" all stop.
      if (command == C::kSubmarineCourseLeft || command == C::kSubmarineCourseRight) {
        const double step =
            command == C::kSubmarineCourseLeft ? -kSubmarineCourseStep : kSubmarineCourseStep;
        submarine_.OrderCourse(submarine_.ordered_course() + step);
      } else {
        submarine_.OrderSpeed(command == C::kSubmarineAhead ? kSubmarineAheadSpeed : 0.0);
      }
      return {};
    default:
      break;
  }
  if (!IsVehicleCommand(command)) return "not a vehicle command (a display command)";
  SetAutopilot(false);
  const double max_rpm = propulsion_ != nullptr ? propulsion_->settings().max_rpm : 0.0;
  switch (command) {
    case C::kPropulsorRpmUp:
      settings_.propulsor_rpm =
          std::min(max_rpm, settings_.propulsor_rpm + kRpmStepFraction * max_rpm);
      break;
    case C::kPropulsorRpmDown:
      settings_.propulsor_rpm =
          std::max(-max_rpm, settings_.propulsor_rpm - kRpmStepFraction * max_rpm);
      break;
    case C::kPropulsorStop:
      settings_.propulsor_rpm = 0;
      break;
    case C::kRudderLeft:
    case C::kRudderRight: {
      const double step = command == C::kRudderLeft ? kAngleStep : -kAngleStep;
      const double limit = dsrv_.rudder_limit();
      settings_.rudder = std::clamp(settings_.rudder + step, -limit, limit);
      dsrv_.SetRudder(settings_.rudder);
      break;
    }
    case C::kSternPlaneDive:
    case C::kSternPlaneRise: {
      const double step = command == C::kSternPlaneDive ? kAngleStep : -kAngleStep;
      const double limit = dsrv_.stern_plane_limit();
      settings_.stern_plane = std::clamp(settings_.stern_plane + step, -limit, limit);
      dsrv_.SetSternPlane(settings_.stern_plane);
      break;
    }
    // Transverse thrusters push along +y (starboard): left is −1. Vertical ones push up: +1.
    case C::kForwardTransverseLeft:
      ToggleThruster(0, -1);
      break;
    case C::kForwardTransverseRight:
      ToggleThruster(0, +1);
      break;
    case C::kAftTransverseLeft:
      ToggleThruster(1, -1);
      break;
    case C::kAftTransverseRight:
      ToggleThruster(1, +1);
      break;
    case C::kForwardVerticalUp:
      ToggleThruster(2, +1);
      break;
    case C::kForwardVerticalDown:
      ToggleThruster(2, -1);
      break;
    case C::kAftVerticalUp:
      ToggleThruster(3, +1);
      break;
    case C::kAftVerticalDown:
      ToggleThruster(3, -1);
      break;
    case C::kBallastPumpToggle:
      settings_.pump_running = !settings_.pump_running;
      if (settings_.pump_running) settings_.sea_valve_open = false;
      break;
    case C::kSeaValveToggle:
      settings_.sea_valve_open = !settings_.sea_valve_open;
      if (settings_.sea_valve_open) settings_.pump_running = false;
      break;
    case C::kBallastRateUp:
      settings_.ballast_rate = std::min(1.0, settings_.ballast_rate + kRateStep);
      break;
    case C::kBallastRateDown:
      settings_.ballast_rate = std::max(kRateStep, settings_.ballast_rate - kRateStep);
      break;
    default:
      break;
  }
  if (ballast_ != nullptr) {
    ballast_->SetPumpSpeed(settings_.pump_running ? settings_.ballast_rate : 0.0);
    ballast_->SetValveOpening(settings_.sea_valve_open ? settings_.ballast_rate : 0.0);
  } else if (command == C::kBallastPumpToggle || command == C::kSeaValveToggle) {
    return "this vehicle has no ballast tank named 'ballast'";
  }
  return {};
}

}  // namespace avalon
