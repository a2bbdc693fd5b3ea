#include "demo_session.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <btBulletDynamicsCommon.h>

#include "avalon/actuators/ballast.h"
#include "avalon/actuators/propulsor.h"
#include "avalon/actuators/thruster.h"
#include "avalon/actuators/trim.h"
#include "avalon/vehicle.h"
#include "avalon/water.h"

namespace avalon {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kDegToRad = M_PI / 180.0;
constexpr double kAtmosphere = 101325.0;  // [Pa]
// One key press: a tenth of the propulsor's range, 2° of rudder or plane, a tenth of the pump.
constexpr double kRpmStepFraction = 0.1;
constexpr double kAngleStep = 2.0 * kDegToRad;
constexpr double kRateStep = 0.1;

// The DSRV vehicle file's hover thrusters, in InstrumentPanel order.
constexpr std::array<const char*, 4> kThrusterNames{
    "fwd_transverse_thruster", "aft_transverse_thruster", "fwd_vertical_thruster",
    "aft_vertical_thruster"};

}  // namespace

Eigen::Isometry3d MeshPoseFromSname(const Matrix3& R_WS, const Vector3& p_WoO_W) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R_WS * Eigen::Vector3d(1, -1, -1).asDiagonal();
  X.translation() = p_WoO_W;
  return X;
}

DemoSession::DemoSession(Scenario scenario)
    : runner_(scenario.mission ? MissionStart(std::move(scenario)) : std::move(scenario)) {
  if (runner_.scenario().mission) mission_ = std::make_unique<MissionRunner>(runner_);
  preset_current_ = runner_.water().settings().current;
  const bool has_current =
      preset_current_.velocity_ned.norm() > 1e-6 || !preset_current_.profile.empty();
  if (!has_current)
    preset_current_.velocity_ned = Vector3(0.0, -0.257, 0.0);  // 0.5 kn, to the west
  AttachedVehicle& dsrv = runner_.dsrv();
  for (std::size_t i = 0; i < kThrusterNames.size(); ++i) {
    thrusters_[i] = dsrv.Find<Thruster>(kThrusterNames[i]);
  }
  const std::string& propulsion = dsrv.roles().propulsion;
  if (auto* propulsor = dsrv.Find<VectoredPropulsor>(propulsion)) {
    propulsion_ = &propulsor->thruster();
  } else {
    propulsion_ = dsrv.Find<Thruster>(propulsion);
  }
  ballast_ = dsrv.Find<BallastTank>("ballast");
  trim_ = dsrv.Find<TrimSystem>("trim");
  if (trim_ != nullptr) operator_.trim_hold = trim_->forward_fraction();
}

void DemoSession::PushOperatorControls() {
  OperatorControls controls;
  controls.engaged = !operator_.autopilot;
  if (controls.engaged) {
    for (std::size_t i = 0; i < thrusters_.size(); ++i) {
      if (thrusters_[i] != nullptr)
        controls.shafts.push_back({kThrusterNames[i], true, double(operator_.thrusters[i])});
    }
    if (propulsion_ != nullptr)
      controls.shafts.push_back(
          {runner_.dsrv().roles().propulsion, false, operator_.propulsor_rpm});
    if (trim_ != nullptr)
      controls.trims.push_back({std::string(trim_->name()), operator_.trim_hold});
  }
  runner_.SetOperatorControls(controls);
}

void DemoSession::SetAutopilot(bool on) {
  if (on == operator_.autopilot) return;
  operator_.autopilot = on;
  AttachedVehicle& dsrv = runner_.dsrv();
  if (on) {
    // The autopilot's thrust allocation assumes the propulsor straight aft.
    operator_.rudder = operator_.stern_plane = 0;
    dsrv.SetRudder(0);
    dsrv.SetSternPlane(0);
  } else {
    // Take over from where the autopilot left things.
    for (std::size_t i = 0; i < thrusters_.size(); ++i) operator_.thrusters[i] = 0;
    operator_.propulsor_rpm = propulsion_ != nullptr ? propulsion_->rpm_command() : 0.0;
    if (trim_ != nullptr) operator_.trim_hold = trim_->forward_fraction();
  }
  PushOperatorControls();
}

void DemoSession::ToggleThruster(int index, int direction) {
  int& state = operator_.thrusters[std::size_t(index)];
  state = state == direction ? 0 : direction;
}

std::string DemoSession::ApplyVehicleCommand(OperatorCommand command) {
  using C = OperatorCommand;
  AttachedVehicle& dsrv = runner_.dsrv();
  switch (command) {
    case C::kAutopilotToggle:
      SetAutopilot(!operator_.autopilot);
      return {};
    case C::kCurrentToggle: {
      // Zehner's menu "Toggle Current": start or stop a preset current.
      const bool flowing = runner_.water().CurrentNed(runner_.dsrv_state().depth).norm() > 1e-6;
      runner_.SetCurrent(flowing ? CurrentSettings{} : preset_current_);
      return {};
    }
    case C::kSubmarineCourseLeft:
    case C::kSubmarineCourseRight:
    case C::kSubmarineAhead:
    case C::kSubmarineStop:
      return "submarine orders need a moving submarine; this scenario's is set by its timeline";
    default:
      break;
  }
  SetAutopilot(false);
  const double max_rpm = propulsion_ != nullptr ? propulsion_->settings().max_rpm : 0.0;
  switch (command) {
    case C::kPropulsorRpmUp:
      operator_.propulsor_rpm =
          std::min(max_rpm, operator_.propulsor_rpm + kRpmStepFraction * max_rpm);
      break;
    case C::kPropulsorRpmDown:
      operator_.propulsor_rpm =
          std::max(-max_rpm, operator_.propulsor_rpm - kRpmStepFraction * max_rpm);
      break;
    case C::kPropulsorStop:
      operator_.propulsor_rpm = 0;
      break;
    case C::kRudderLeft:
    case C::kRudderRight: {
      const double step = command == C::kRudderLeft ? kAngleStep : -kAngleStep;
      const double limit = dsrv.rudder_limit();
      operator_.rudder = std::clamp(operator_.rudder + step, -limit, limit);
      dsrv.SetRudder(operator_.rudder);
      break;
    }
    case C::kSternPlaneDive:
    case C::kSternPlaneRise: {
      const double step = command == C::kSternPlaneDive ? kAngleStep : -kAngleStep;
      const double limit = dsrv.stern_plane_limit();
      operator_.stern_plane = std::clamp(operator_.stern_plane + step, -limit, limit);
      dsrv.SetSternPlane(operator_.stern_plane);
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
      operator_.pump_running = !operator_.pump_running;
      if (operator_.pump_running) operator_.sea_valve_open = false;
      break;
    case C::kSeaValveToggle:
      operator_.sea_valve_open = !operator_.sea_valve_open;
      if (operator_.sea_valve_open) operator_.pump_running = false;
      break;
    case C::kBallastRateUp:
      operator_.ballast_rate = std::min(1.0, operator_.ballast_rate + kRateStep);
      break;
    case C::kBallastRateDown:
      operator_.ballast_rate = std::max(kRateStep, operator_.ballast_rate - kRateStep);
      break;
    default:
      return std::string("not a vehicle command: ") + OperatorCommandName(command);
  }
  PushOperatorControls();
  if (ballast_ != nullptr) {
    ballast_->SetPumpSpeed(operator_.pump_running ? operator_.ballast_rate : 0.0);
    ballast_->SetValveOpening(operator_.sea_valve_open ? operator_.ballast_rate : 0.0);
  } else if (command == C::kBallastPumpToggle || command == C::kSeaValveToggle) {
    return "this vehicle has no ballast tank named 'ballast'";
  }
  return {};
}

void DemoSession::FillPanel(InstrumentPanel* panel) const {
  const VehicleState& s = runner_.dsrv_state();
  const Scenario& sc = runner_.scenario();
  panel->depth = s.depth;
  panel->altitude = sc.seabed_depth - s.depth;
  // In [0, 360); a heading a hair west of north would print as "360.0" at the panel's 0.1 deg.
  double heading = std::fmod(s.attitude().yaw * kRadToDeg + 360.0, 360.0);
  if (heading >= 359.95) heading = 0;
  panel->heading_deg = heading;
  panel->pitch_deg = s.attitude().pitch * kRadToDeg;
  panel->roll_deg = s.attitude().roll * kRadToDeg;
  panel->speed = s.SpeedThroughWater();
  if (propulsion_ != nullptr) panel->propulsor_rpm = propulsion_->rpm();
  if (auto* propulsor = runner_.dsrv().Find<VectoredPropulsor>(runner_.dsrv().roles().propulsion)) {
    panel->rudder_deg = propulsor->azimuth() * kRadToDeg;
    panel->stern_plane_deg = propulsor->elevation() * kRadToDeg;
  } else {
    panel->rudder_deg = operator_.rudder * kRadToDeg;
    panel->stern_plane_deg = operator_.stern_plane * kRadToDeg;
  }
  for (std::size_t i = 0; i < thrusters_.size(); ++i) {
    const Thruster* t = thrusters_[i];
    panel->thrusters[i].command =
        t != nullptr ? float(t->rpm_command() / t->settings().max_rpm) : 0;
  }
  if (ballast_ != nullptr) {
    panel->ballast_level = ballast_->volume() / ballast_->settings().capacity;
    panel->ballast_pump_running = ballast_->pump_speed() > 0;
    panel->sea_valve_open = ballast_->valve_opening() > 0;
  }
  panel->ballast_rate = operator_.ballast_rate;
  const MatingMonitor& mating = runner_.mating();
  panel->mating_state = std::string(MatingPhaseName(mating.phase()));
  if (mission_) panel->mating_state += " | " + mission_->Caption();
  // Absolute pressure in the skirt: one atmosphere plus the sea's gauge pressure at the seat,
  // less what the dewatering pump has taken out (ΔP).
  const Water& water = runner_.water();
  const double seat_depth = std::max(0.0, water.ned().Depth(runner_.seat_center_W()));
  panel->skirt_pressure = kAtmosphere + water.density() * water.gravity_magnitude() * seat_depth -
                          mating.seal().pressure_difference;
  panel->sim_time = runner_.time();
  panel->autopilot = operator_.autopilot;
  panel->current_on = water.CurrentNed(s.depth).norm() > 1e-6;
  panel->depth_history.Push(float(s.depth));
  panel->pitch_history.Push(float(panel->pitch_deg));
}

Eigen::Isometry3d DemoSession::DsrvMeshPose() const {
  const VehicleState& s = runner_.dsrv_state();
  return MeshPoseFromSname(s.R_WS, s.p_WoO_W);
}

Eigen::Isometry3d DemoSession::SubmarineMeshPose() const {
  // The submarine's body frame is its SNAME frame at O (runner.h).
  const BodyPose pose = runner_.submarine_pose();
  return MeshPoseFromSname(pose.R_WB, pose.p_W);
}

std::optional<Eigen::Isometry3d> DemoSession::MotherMeshPose() const {
  if (!runner_.has_mother()) return std::nullopt;
  const BodyPose pose = runner_.mother_pose();
  return MeshPoseFromSname(pose.R_WB, pose.p_W);
}

VehicleState DemoSession::SubmarineState() const {
  const BodyPose pose = runner_.submarine_pose();
  const NedFrame& ned = runner_.water().ned();
  VehicleState s;
  s.time = runner_.time();
  s.R_WS = pose.R_WB;
  s.p_WoO_W = pose.p_W;
  s.R_NS = ned.R_WN().transpose() * pose.R_WB;
  s.position_ned = ned.PositionNed(pose.p_W);
  s.depth = s.position_ned.z();
  const btRigidBody* body = runner_.submarine_body();
  const Matrix3 R_SW = pose.R_WB.transpose();
  s.nu.head<3>() = R_SW * ToEigen(body->getLinearVelocity());
  s.nu.tail<3>() = R_SW * ToEigen(body->getAngularVelocity());
  s.nu_r = s.nu;
  return s;
}

}  // namespace avalon
