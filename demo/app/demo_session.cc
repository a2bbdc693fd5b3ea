#include "demo_session.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <btBulletDynamicsCommon.h>

#include "avalon/actuators/ballast.h"
#include "avalon/actuators/propulsor.h"
#include "avalon/actuators/thruster.h"
#include "avalon/vehicle.h"
#include "avalon/water.h"

namespace avalon {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kAtmosphere = 101325.0;  // [Pa]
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
}

std::string DemoSession::ApplyVehicleCommand(OperatorCommand command) {
  if (replaying_) return "replaying a flight recording: the controls are the recording's";
  if (!IsVehicleCommand(command))
    return std::string("not a vehicle command: ") + OperatorCommandName(command);
  // Recorded whether it acts or not: the replay meets the same state and answers the same.
  recorded_.push_back({runner_.step_count(), command});
  return std::string(runner_.ApplyOperatorCommand(command));
}

FlightRecording DemoSession::Recording(const std::filesystem::path& scenario_file) const {
  FlightRecording r;
  r.scenario = std::filesystem::absolute(scenario_file);
  r.scenario_fingerprint = ScenarioFingerprint(scenario_file);
  r.substeps_per_second = runner_.scenario().substeps_per_second;
  r.inputs = recorded_;
  r.end_substep = runner_.step_count();
  return r;
}

void DemoSession::StartReplay(const FlightRecording& recording) {
  runner_.SetReplay(recording.inputs);
  replaying_ = true;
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
  // The actuators the operator console drives (found once, by the console).
  const OperatorConsole& console = runner_.operator_console();
  if (const Thruster* propulsion = console.propulsion()) panel->propulsor_rpm = propulsion->rpm();
  if (auto* propulsor = runner_.dsrv().Find<VectoredPropulsor>(runner_.dsrv().roles().propulsion)) {
    panel->rudder_deg = propulsor->azimuth() * kRadToDeg;
    panel->stern_plane_deg = propulsor->elevation() * kRadToDeg;
  } else {
    panel->rudder_deg = runner_.operator_settings().rudder * kRadToDeg;
    panel->stern_plane_deg = runner_.operator_settings().stern_plane * kRadToDeg;
  }
  for (std::size_t i = 0; i < console.thrusters().size(); ++i) {
    const Thruster* t = console.thrusters()[i];
    panel->thrusters[i].command =
        t != nullptr ? float(t->rpm_command() / t->settings().max_rpm) : 0;
  }
  if (const BallastTank* ballast = console.ballast()) {
    panel->ballast_level = ballast->volume() / ballast->settings().capacity;
    panel->ballast_pump_running = ballast->pump_speed() > 0;
    panel->sea_valve_open = ballast->valve_opening() > 0;
  }
  const OperatorSettings& hand = runner_.operator_settings();
  panel->ballast_rate = hand.ballast_rate;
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
  panel->autopilot = hand.autopilot;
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
