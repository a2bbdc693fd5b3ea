#include "avalon/scenario/runner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include <btBulletDynamicsCommon.h>

#include "avalon/actuators/ballast.h"
#include "avalon/actuators/propulsor.h"
#include "avalon/actuators/thruster.h"
#include "avalon/actuators/trim.h"
#include "avalon/error.h"
#include "avalon/power/battery.h"
#include "avalon/vehicle.h"
#include "avalon/water.h"
#include "scenario/docking_world.h"
#include "scenario/telemetry.h"

namespace avalon {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

btTransform ToTransform(const Matrix3& R, const Vector3& p) {
  return btTransform(ToBullet(R), ToBullet(p));
}

// One hover thruster or the propulsor, as the autopilot drives it.
struct Channel {
  Thruster* thruster = nullptr;
  std::string name;
  double manual = 0;  // normalised shaft speed while the autopilot is off
};

// The operator's commands, resolved to the actuators (OperatorControls).
struct HandShaft {
  Thruster* thruster = nullptr;
  bool toggle = true;
  double value = 0;
};
struct HandTrim {
  TrimSystem* trim = nullptr;
  double forward_fraction = 0;
};

// The scenario's `[dsrv] ballast_volume`: the water in the vehicle's one variable ballast tank at
// the start.
void SetStartBallast(const Scenario& sc, HydrodynamicsAction* action) {
  BallastTank* tank = nullptr;
  for (int i = 0; i < action->effector_count(); ++i) {
    if (auto* t = dynamic_cast<BallastTank*>(&action->effector(i))) {
      if (tank) {
        throw ConfigError(sc.source, sc.dsrv.ballast_volume_line, "dsrv.ballast_volume",
                          "the vehicle has more than one ballast tank");
      }
      tank = t;
    }
  }
  if (!tank) {
    throw ConfigError(sc.source, sc.dsrv.ballast_volume_line, "dsrv.ballast_volume",
                      "the vehicle has no ballast tank");
  }
  if (*sc.dsrv.ballast_volume > tank->settings().capacity) {
    throw ConfigError(
        sc.source, sc.dsrv.ballast_volume_line, "dsrv.ballast_volume",
        "exceeds the tank's capacity, " + std::to_string(tank->settings().capacity) + " m^3");
  }
  tank->SetVolume(*sc.dsrv.ballast_volume);
}

}  // namespace

struct ScenarioRunner::Impl {
  explicit Impl(const Scenario& sc) : world(sc) {}

  internal::DockingWorld world;        // bodies, shapes, contacts, clearance
  internal::DockingContacts contacts;  // of the last substep
  internal::TelemetryWriter telemetry;

  std::vector<Channel> channels;
  Battery* battery = nullptr;  // the DSRV's, if its vehicle file has [battery]
  bool refused = false;
  std::array<char, 240> refusal{};  // why the landing was refused (fixed: Step never allocates)
  bool match_attitude = true;
  bool athwartships = false;

  // The mission's second submarine: the one that is not the target now (sub_body_ and
  // sub_model_ are the target), and whether the target is the mother.
  std::unique_ptr<SubmarineModel> other_model;
  btRigidBody* other_body = nullptr;
  bool target_is_mother = false;
  double shaft_energy = 0;  // [J]

  bool hand_engaged = false;
  std::vector<HandShaft> hand_shafts;
  std::vector<HandTrim> hand_trims;

  // After the runner's controls: the operator's, validated when they were set (never throws).
  void ApplyOperatorControls() const {
    if (!hand_engaged) return;
    for (const HandShaft& h : hand_shafts) {
      if (h.toggle) {
        h.thruster->SetToggle(int(h.value));
      } else {
        h.thruster->SetRpm(h.value);
      }
    }
    for (const HandTrim& h : hand_trims) h.trim->SetForwardFraction(h.forward_fraction);
  }
};

ScenarioRunner::ScenarioRunner(Scenario scenario)
    : scenario_(std::move(scenario)),
      substep_(1.0 / scenario_.substeps_per_second),
      impl_(std::make_unique<Impl>(scenario_)) {
  Impl& m = *impl_;
  const Scenario& sc = scenario_;
  world_ = m.world.world.get();

  WaterSettings water_settings = sc.water;
  water_settings.origin_W = Vector3::Zero();
  water_settings.east_hint_W = Vector3::UnitX();
  water_ = std::make_unique<Water>(water_settings, Vector3(0, 0, -internal::kGravity));
  const NedFrame& ned = water_->ned();
  const Matrix3 R_WN = ned.R_WN();

  // The vehicle first: the DSRV's mesh is placed in its body frame.
  Vehicle vehicle = LoadVehicle(sc.dsrv.vehicle_file, sc.dsrv.configuration);
  m.world.BuildMeshes(sc, vehicle.model, vehicle.geometry ? &*vehicle.geometry : nullptr);
  // The submarine's shape and start, its kinematic model, then its body at the model's pose.
  const SubmarineMotion motion = m.world.BuildSubmarine(sc, ned);
  sub_model_ = std::make_unique<SubmarineModel>(sc.submarine.model, motion);
  const Matrix3 R_WS_sub = R_WN * sub_model_->R_NS();
  const Vector3 p_W_sub = ned.PositionWorld(motion.position_ned);
  m.world.AddSubmarine(sc, R_WS_sub, p_W_sub);
  sub_body_ = m.world.sub_body.get();
  if (sc.mother) {
    if (!m.world.meshes) {
      throw ConfigError(sc.source, 0, "mother", "a mother submarine needs collision = \"meshes\"");
    }
    SubmarineMotion mother;
    mother.position_ned = sc.mother->position_ned;
    mother.attitude = sc.mother->attitude;
    mother.speed = sc.mother->speed;
    mother.yaw_rate = sc.mother->yaw_rate;
    m.other_model = std::make_unique<SubmarineModel>(sc.mother->model, mother);
    m.world.AddMother(R_WN * m.other_model->R_NS(), ned.PositionWorld(mother.position_ned));
    m.other_body = m.world.mother_body.get();
  }

  // DSRV: the vehicle file's model and actuators on its body.
  const DsrvSpec& ds = sc.dsrv;
  dsrv_body_ = m.world.AddDsrv(sc, vehicle.model, ned);
  // Until a landing goal names one, the target seat is the one nearest the rim at the start.
  {
    const Vector3 rim_W =
        ned.PositionWorld(ds.position_ned) + R_WN * RotationFromEuler(ds.attitude) * ds.rim_center;
    double best = 1e300;
    for (size_t i = 0; i < sc.submarine.seats.size(); ++i) {
      const double d = (p_W_sub + R_WS_sub * sc.submarine.seats[i].position - rim_W).norm();
      if (d < best) best = d, target_seat_ = int(i);
    }
  }

  if (ds.battery_capacity > 0) {
    Battery* battery = nullptr;
    for (auto& e : vehicle.effectors)
      if (auto* b = dynamic_cast<Battery*>(e.get())) battery = b;
    if (!battery)
      throw ConfigError(sc.source, 0, "dsrv.battery_capacity_kWh",
                        "the vehicle file " + ds.vehicle_file.string() + " has no [battery]");
    battery->SetCapacity(ds.battery_capacity);
  }
  mating_ = std::make_unique<MatingMonitor>(sc.mating);
  vehicle.effectors.push_back(
      std::make_unique<SkirtHoldDown>(*mating_, ds.rim_center, ds.rim_axis, ds.cabin, ds.ballast));
  dsrv_ = std::make_unique<AttachedVehicle>(AttachVehicle(std::move(vehicle), dsrv_body_, *water_));
  world_->addAction(water_.get());
  world_->addAction(&dsrv_->action());
  if (ds.ballast_volume) SetStartBallast(sc, &dsrv_->action());

  // Allocator channels: every thruster and the propulsor (at zero azimuth and elevation).
  std::vector<ThrusterChannel> channels;
  std::vector<TrimSystem*> trims;
  HydrodynamicsAction& action = dsrv_->action();
  for (int i = 0; i < action.effector_count(); ++i) {
    Effector& e = action.effector(i);
    Thruster* t = dynamic_cast<Thruster*>(&e);
    if (auto* p = dynamic_cast<VectoredPropulsor*>(&e)) t = &p->thruster();
    if (auto* trim = dynamic_cast<TrimSystem*>(&e)) trims.push_back(trim);
    if (auto* battery = dynamic_cast<Battery*>(&e)) m.battery = battery;
    if (!t) continue;
    const ThrusterSettings& ts = t->settings();
    const double t_max =
        std::min(ts.max_thrust,
                 std::abs(PropellerOpenWater(ts, sc.water.density, ts.max_rpm / 60.0, 0.0).thrust));
    if (!(t_max > 0)) continue;
    channels.push_back({ts.position, ts.direction, t_max});
    m.channels.push_back({t, std::string(e.name()), 0});
    channel_names_.push_back(std::string(e.name()));
  }
  if (channels.empty()) {
    throw ConfigError(sc.dsrv.vehicle_file.string(), 0, "actuators",
                      "the DSRV has no thrusters for the autopilot");
  }
  autopilot_ = std::make_unique<Autopilot>(sc.autopilot, ThrustAllocator(channels));
  // The trim's reach needs the vehicle's mass and CG with its liquids aboard: before the first
  // substep, state() holds the dry body only (its CG 0.14 m higher on the DSRV, which made the
  // reach look larger than it is).
  VehicleState loaded = action.state();
  {
    const MassProperties& dry = action.model().mass;
    double mass = dry.mass;
    Vector3 moment = dry.mass * dry.center_of_gravity;
    for (int i = 0; i < action.effector_count(); ++i) {
      const Effector& e = action.effector(i);
      if (auto* trim = dynamic_cast<const TrimSystem*>(&e)) {
        mass += trim->settings().mass;
        moment += trim->MassMoment();
      }
      if (auto* tank = dynamic_cast<const BallastTank*>(&e)) {
        const double water = sc.water.density * tank->volume();
        mass += water;
        moment += water * tank->settings().position;
      }
    }
    loaded.mass = mass;
    loaded.center_of_gravity = moment / mass;
  }
  trim_ = std::make_unique<TrimController>(std::move(trims), loaded);
  console_ = std::make_unique<OperatorConsole>(*dsrv_, *water_, *sub_model_,
                                               sc.submarine.mode == SubmarineMode::kMoving);

  // Timeline names must exist on this vehicle.
  for (const TimelineEntry& e : sc.timeline) {
    if (e.kind == TimelineEntry::Kind::kThruster &&
        std::none_of(m.channels.begin(), m.channels.end(),
                     [&](const Channel& c) { return c.name == e.name; })) {
      throw ConfigError(sc.source, e.line, "timeline.name",
                        "the DSRV has no thruster '" + e.name + "'");
    }
    const bool ballast_command = e.operator_command == OperatorCommand::kBallastPumpToggle ||
                                 e.operator_command == OperatorCommand::kSeaValveToggle;
    if (e.kind == TimelineEntry::Kind::kOperator && ballast_command &&
        dsrv_->Find<BallastTank>("ballast") == nullptr) {
      throw ConfigError(sc.source, e.line, "timeline.input",
                        "the DSRV has no ballast tank named 'ballast'");
    }
    if (e.kind == TimelineEntry::Kind::kTrim && !trim_->Has(e.name)) {
      throw ConfigError(sc.source, e.line, "timeline.name",
                        "the DSRV has no trim system '" + e.name + "'");
    }
  }
  dsrv_->action().RefreshState();
  // A start inside the submarine is a scenario error, not a collision to resolve.
  const double start_clearance = m.world.GjkClearance();
  if (start_clearance <= 0) {
    throw ConfigError(sc.source, 0, "dsrv.position_ned",
                      "the DSRV starts touching or inside the submarine's hull or sail");
  }
  clearance_ = start_clearance;
}

ScenarioRunner::~ScenarioRunner() {
  if (world_) {
    world_->removeAction(&dsrv_->action());
    world_->removeAction(water_.get());
  }
  dsrv_.reset();
}

int ScenarioRunner::rim_contact_points() const { return impl_->contacts.rim_contacts; }

double ScenarioRunner::contact_impulse() const { return impl_->contacts.impulse; }

const VehicleState& ScenarioRunner::dsrv_state() const { return dsrv_->action().state(); }

bool ScenarioRunner::finished() const { return time_ >= scenario_.duration - 0.5 * substep_; }

BodyPose ScenarioRunner::dsrv_pose() const {
  const btTransform& X = dsrv_body_->getWorldTransform();
  return {ToEigen(X.getBasis()), ToEigen(X.getOrigin())};
}

BodyPose ScenarioRunner::TargetPose() const {
  const btTransform& X = sub_body_->getWorldTransform();
  return {ToEigen(X.getBasis()), ToEigen(X.getOrigin())};
}

BodyPose ScenarioRunner::submarine_pose() const {
  const btRigidBody* body = impl_->target_is_mother ? impl_->other_body : sub_body_;
  const btTransform& X = body->getWorldTransform();
  return {ToEigen(X.getBasis()), ToEigen(X.getOrigin())};
}

const SubmarineModel& ScenarioRunner::submarine() const {
  return impl_->target_is_mother ? *impl_->other_model : *sub_model_;
}

btRigidBody* ScenarioRunner::submarine_body() {
  return impl_->target_is_mother ? impl_->other_body : sub_body_;
}

const btRigidBody* ScenarioRunner::submarine_body() const {
  return impl_->target_is_mother ? impl_->other_body : sub_body_;
}

bool ScenarioRunner::has_mother() const { return impl_->other_model != nullptr; }

const SubmarineModel& ScenarioRunner::mother() const {
  return impl_->target_is_mother ? *sub_model_ : *impl_->other_model;
}

const btRigidBody* ScenarioRunner::mother_body() const {
  return impl_->target_is_mother ? sub_body_ : impl_->other_body;
}

BodyPose ScenarioRunner::mother_pose() const {
  const btTransform& X = mother_body()->getWorldTransform();
  return {ToEigen(X.getBasis()), ToEigen(X.getOrigin())};
}

void ScenarioRunner::CommandMother(double speed, double yaw_rate) {
  SubmarineModel& model = impl_->target_is_mother ? *sub_model_ : *impl_->other_model;
  model.Command(speed, yaw_rate);
}

void ScenarioRunner::SetTargetMother(bool mother) {
  Impl& m = *impl_;
  if (mother == m.target_is_mother || !m.other_model) return;
  std::swap(sub_model_, m.other_model);
  std::swap(sub_body_, m.other_body);
  std::swap(m.world.sub_body, m.world.mother_body);
  m.target_is_mother = mother;
}

bool ScenarioRunner::target_is_mother() const { return impl_->target_is_mother; }

void ScenarioRunner::RestartMating(const MatingSettings& settings) {
  mating_->Restart(settings, mating_->rescuees_aboard());
}

double ScenarioRunner::shaft_energy() const { return impl_->shaft_energy; }

Vector3 ScenarioRunner::seat_center_W() const {
  const BodyPose X = TargetPose();
  return X.p_W + X.R_WB * scenario_.submarine.seats[target_seat_].position;
}

Vector3 ScenarioRunner::seat_normal_W() const { return TargetPose().R_WB * Vector3(0, 0, -1); }

SeatTarget ScenarioRunner::CurrentSeat() const {
  const NedFrame& ned = water_->ned();
  SeatTarget seat;
  seat.center_ned = ned.PositionNed(seat_center_W());
  seat.normal_ned = ned.R_WN().transpose() * seat_normal_W();
  seat.velocity_ned = sub_model_->VelocityNed();
  seat.attitude = sub_model_->motion().attitude;
  if (impl_->athwartships) {
    // The DSRV's attitude that puts its skirt axis along −n at heading ψ + 90°: with
    // m = Rz(ψ)ᵀ(−n), R_y(θ) R_x(φ) ẑ = m gives φ = −asin m_y, θ = atan2(m_x, m_z).
    const double yaw = seat.attitude.yaw + 0.5 * M_PI;
    const Vector3 m_yaw = RotationFromEuler({0, 0, yaw}).transpose() * (-seat.normal_ned);
    seat.attitude = {-std::asin(std::clamp(m_yaw.y(), -1.0, 1.0)), std::atan2(m_yaw.x(), m_yaw.z()),
                     std::remainder(yaw, 2 * M_PI)};
  }
  if (!impl_->match_attitude) seat.attitude.roll = seat.attitude.pitch = 0;
  return seat;
}

void ScenarioRunner::SetTelemetry(std::ostream* csv) { impl_->telemetry.Start(csv, *this); }

void ScenarioRunner::SetOperatorControls(const OperatorControls& controls) {
  // Resolve and check everything first, so that a bad command changes nothing.
  std::vector<HandShaft> shafts;
  std::vector<HandTrim> trims;
  for (const OperatorControls::Shaft& s : controls.shafts) {
    Thruster* t = dsrv_->Find<Thruster>(s.name);
    if (auto* p = dsrv_->Find<VectoredPropulsor>(s.name)) t = &p->thruster();
    if (!t)
      throw std::invalid_argument("operator controls: the DSRV has no thruster or propulsor '" +
                                  s.name + "'");
    if (!std::isfinite(s.value))
      throw std::invalid_argument("operator controls: '" + s.name + "': value must be finite");
    if (s.toggle && s.value != -1 && s.value != 0 && s.value != 1)
      throw std::invalid_argument("operator controls: '" + s.name +
                                  "': toggle must be -1, 0 or +1");
    shafts.push_back({t, s.toggle, s.value});
  }
  for (const OperatorControls::Trim& s : controls.trims) {
    TrimSystem* t = dsrv_->Find<TrimSystem>(s.name);
    if (!t)
      throw std::invalid_argument("operator controls: the DSRV has no trim system '" + s.name +
                                  "'");
    if (!std::isfinite(s.forward_fraction))
      throw std::invalid_argument("operator controls: '" + s.name +
                                  "': forward fraction must be finite");
    trims.push_back({t, s.forward_fraction});
  }
  impl_->hand_engaged = controls.engaged;
  impl_->hand_shafts = std::move(shafts);
  impl_->hand_trims = std::move(trims);
}

std::string_view ScenarioRunner::ApplyOperatorCommand(OperatorCommand command) {
  return console_->Apply(command);
}

void ScenarioRunner::SetReplay(std::vector<RecordedInput> inputs) {
  for (size_t i = 0; i < inputs.size(); ++i) {
    if (!IsVehicleCommand(inputs[i].command))
      throw std::invalid_argument(std::string("replay: not a vehicle command: ") +
                                  OperatorCommandName(inputs[i].command));
    if (inputs[i].substep < 0 || (i > 0 && inputs[i].substep < inputs[i - 1].substep))
      throw std::invalid_argument("replay: substeps must be >= 0 and must not decrease");
  }
  replay_ = std::move(inputs);
  next_replay_ = 0;
  // Inputs already due (recorded before a substep that has run) are skipped, as they could not
  // be placed where they were recorded.
  while (next_replay_ < replay_.size() && replay_[next_replay_].substep < step_count_)
    ++next_replay_;
}

void ScenarioRunner::ApplyTimeline() {
  while (next_event_ < scenario_.timeline.size() &&
         scenario_.timeline[next_event_].time <= time_ + 0.5 * substep_) {
    Command(scenario_.timeline[next_event_++]);
  }
}

void ScenarioRunner::Command(const TimelineEntry& e) {
  Impl& m = *impl_;
  {
    switch (e.kind) {
      case TimelineEntry::Kind::kGoalOff:
        autopilot_->SetOff();
        break;
      case TimelineEntry::Kind::kGoalHold:
        autopilot_->SetHold(e.hold);
        break;
      case TimelineEntry::Kind::kGoalStation:
        autopilot_->SetStation(e.position_ned, e.heading);
        break;
      case TimelineEntry::Kind::kGoalLand: {
        for (size_t i = 0; i < scenario_.submarine.seats.size(); ++i) {
          if (scenario_.submarine.seats[i].name == e.seat) target_seat_ = int(i);
        }
        m.match_attitude = e.match_attitude;
        m.athwartships = e.athwartships;
        const SeatTarget seat = CurrentSeat();
        // What the DSRV must match: the seat's tilt as roll and pitch at its landing heading.
        const double list = std::abs(seat.attitude.roll), trim = std::abs(seat.attitude.pitch);
        const double margin = autopilot_->settings().capture_attitude;
        // Listed, the trim reaches less far (TrimController::PitchAuthorityAt); the list within
        // the capture margin is taken at its most favourable.
        const double trim_reach = trim_->PitchAuthorityAt(std::max(0.0, list - margin));
        if (list > trim_->roll_authority() + margin || trim > trim_reach + margin) {
          // Beyond the trim system: do not land on one edge of the skirt; hold over the seat.
          m.refused = true;
          std::snprintf(m.refusal.data(), m.refusal.size(),
                        "landing refused: submarine list %.1f deg, trim %.1f deg exceed the trim "
                        "systems' reach (list %.1f deg; trim %.1f deg at this list)",
                        list * kRadToDeg, trim * kRadToDeg, trim_->roll_authority() * kRadToDeg,
                        trim_reach * kRadToDeg);
          const Vector3 hover =
              seat.center_ned + autopilot_->settings().standoff * 2 * seat.normal_ned;
          const VehicleState& s = dsrv_state();
          autopilot_->SetStation(hover - s.R_NS * scenario_.dsrv.rim_center, seat.attitude.yaw);
        } else {
          autopilot_->SetLanding(seat);
        }
        break;
      }
      case TimelineEntry::Kind::kGoalDepart:
        autopilot_->SetDepart();
        break;
      case TimelineEntry::Kind::kThruster:
        for (Channel& c : m.channels) {
          if (c.name == e.name) c.manual = e.value;
        }
        break;
      case TimelineEntry::Kind::kTrim:
        trim_->SetManual(e.name, e.value);
        break;
      case TimelineEntry::Kind::kMating:
        switch (e.action) {
          case MatingAction::kDewater:
            mating_->RequestDewater(time_);
            break;
          case MatingAction::kTransfer:
            mating_->RequestTransfer(time_);
            break;
          case MatingAction::kFlood:
            mating_->RequestFlood(time_);
            break;
        }
        break;
      case TimelineEntry::Kind::kCurrent: {
        CurrentSettings current = water_->settings().current;
        current.velocity_ned = e.velocity_ned;
        current.profile.clear();
        water_->SetCurrent(current);
        break;
      }
      case TimelineEntry::Kind::kSubmarine:
        sub_model_->Command(e.speed, e.yaw_rate);
        break;
      case TimelineEntry::Kind::kOperator:
        // Checked when the scenario was read and the world built: it acts.
        console_->Apply(e.operator_command);
        break;
    }
  }
}

void ScenarioRunner::MoveSubmarine() {
  // Heun step of the thesis model, then the kinematic body's pose for the end of the substep;
  // Bullet derives its velocity from the change (btRigidBody::saveKinematicState).
  const NedFrame& ned = water_->ned();
  auto move = [&](SubmarineModel& model, btRigidBody* body) {
    model.Step(substep_);
    const Matrix3 R_WS = ned.R_WN() * model.R_NS();
    body->setWorldTransform(ToTransform(R_WS, ned.PositionWorld(model.motion().position_ned)));
  };
  Impl& m = *impl_;
  const bool sub_moving = scenario_.submarine.mode == SubmarineMode::kMoving;
  // The mother always moves; the scenario's submarine when its mode says so.
  if (m.target_is_mother || sub_moving) move(*sub_model_, sub_body_);
  if (m.other_model && (!m.target_is_mother || sub_moving)) move(*m.other_model, m.other_body);
}

void ScenarioRunner::UpdateControls() {
  Impl& m = *impl_;
  const VehicleState& s = dsrv_state();
  AutopilotInputs in;
  in.state = &s;
  in.mass_matrix = dsrv_->action().mass_matrix();
  in.gravity = water_->gravity_magnitude();
  in.density = water_->density();
  in.altitude = scenario_.seabed_depth - s.depth;
  in.rim_S = scenario_.dsrv.rim_center;
  in.rim_contact = m.contacts.rim_contacts > 0;
  const MatingPhase phase = mating_->phase();
  // Thrusters press the skirt on until it is dry; then the sea holds it.
  in.sealed = phase == MatingPhase::kSealed || phase == MatingPhase::kTransfer ||
              phase == MatingPhase::kFlooding;
  if (autopilot_->mode() == GuidanceMode::kLanding) {
    autopilot_->UpdateSeat(CurrentSeat());
    if (phase == MatingPhase::kReleased) autopilot_->SetDepart();
  }
  autopilot_->Update(substep_, in, &controls_);
  const bool manual = autopilot_->mode() == GuidanceMode::kOff;
  for (size_t i = 0; i < m.channels.size(); ++i) {
    // Thrust grows with the square of shaft speed: the normalised command is √|f| sign f.
    const double f = manual ? m.channels[i].manual : controls_.fractions[i];
    m.channels[i].thruster->SetNormalized(manual ? f : std::copysign(std::sqrt(std::abs(f)), f));
  }
  // Trim: the CG where the target attitude is the equilibrium, or the manual split.
  if (manual) {
    trim_->HoldManual();
  } else {
    // On the seat the rim sets the attitude: integrating the error there moved the CG the rim
    // could not follow, and the DSRV crept round the seat's normal until the seal was lost.
    const bool on_seat =
        mating_->phase() != MatingPhase::kFree && mating_->phase() != MatingPhase::kReleased;
    const Eigen::Vector2d held(controls_.desired.moment.x(), controls_.desired.moment.y());
    trim_->Update(substep_, s, controls_.roll_target, controls_.pitch_target, !on_seat, held,
                  water_->gravity_W().norm());
  }
}

void ScenarioRunner::Step() {
  if (finished()) return;
  Impl& m = *impl_;
  // A replayed flight's inputs, where the operator's hand had applied them: before this substep.
  while (next_replay_ < replay_.size() && replay_[next_replay_].substep <= step_count_)
    console_->Apply(replay_[next_replay_++].command);
  ApplyTimeline();
  MoveSubmarine();
  UpdateControls();
  console_->ApplyHandControls();
  m.ApplyOperatorControls();
  DrawPower();
  world_->stepSimulation(btScalar(substep_), 0, btScalar(substep_));
  ++step_count_;
  time_ = double(step_count_) / scenario_.substeps_per_second;
  for (const Channel& c : m.channels)
    m.shaft_energy += std::max(0.0, c.thruster->power()) * substep_;
  m.contacts = m.world.ReadContacts(target_seat_);
  if (m.contacts.hull_contact) hull_contact_ = true;
  peak_impulse_ = std::max(peak_impulse_, m.contacts.impulse);

  // Mating: rim and seat geometry in W.
  const VehicleState& s = dsrv_state();
  MatingGeometry g;
  g.rim_center = s.PointWorld(scenario_.dsrv.rim_center);
  g.rim_axis = s.R_WS * scenario_.dsrv.rim_axis;
  g.seat_center = seat_center_W();
  g.seat_normal = seat_normal_W();
  const Vector3 v_rim = s.R_WS * (s.nu.head<3>() + s.nu.tail<3>().cross(scenario_.dsrv.rim_center));
  const Vector3 r_seat = g.seat_center - ToEigen(sub_body_->getCenterOfMassPosition());
  const Vector3 v_seat = ToEigen(sub_body_->getLinearVelocity()) +
                         ToEigen(sub_body_->getAngularVelocity()).cross(r_seat);
  g.rim_velocity = v_rim - v_seat;
  g.contact_points = m.contacts.rim_contacts;
  g.contact_impulse = m.contacts.rim_impulse;
  g.seat_radius = scenario_.submarine.seats[target_seat_].radius;
  g.water_density = water_->density();
  g.gravity = water_->gravity_magnitude();
  g.sea_pressure =
      std::max(0.0, water_->density() * water_->gravity_magnitude() * water_->Depth(g.seat_center));
  mating_->Update(time_, substep_, g);
  min_rim_height_ = std::min(min_rim_height_, mating_->rim_height());

  double clearance = m.world.GjkClearance();
  if (m.contacts.hull_distance < internal::kContactDistance)
    clearance = std::min(clearance, m.contacts.hull_distance);
  clearance_ = clearance;
  min_clearance_ = std::min(min_clearance_, clearance);

  m.telemetry.Sample(*this, m.contacts);
}

void ScenarioRunner::DrawPower() {
  Battery* battery = impl_->battery;
  if (!battery) return;
  // The skirt's dewatering pump draws from the battery like the ballast pump: Q ΔP over the pump
  // efficiency (the seal state of the last substep).
  const SkirtSealState& seal = mating_->seal();
  battery->SetExternalLoad(seal.pump_rate * seal.pressure_difference /
                           battery->settings().pump_efficiency);
  // A flat battery turns no shaft.
  if (battery->flat()) {
    for (Channel& c : impl_->channels) c.thruster->SetRpm(0);
  }
}

const Battery* ScenarioRunner::battery() const { return impl_->battery; }

void ScenarioRunner::Advance(double until) {
  const double end = std::min(until, scenario_.duration);
  while (time_ < end - 0.5 * substep_) Step();
}

void ScenarioRunner::SetCurrent(const CurrentSettings& current) { water_->SetCurrent(current); }

ScenarioSummary ScenarioRunner::Summary() const {
  ScenarioSummary r;
  const MatingMonitor& mm = *mating_;
  const ScenarioCriteria& c = scenario_.criteria;
  r.name = scenario_.name;
  r.time = time_;
  r.final_phase = mm.phase();
  for (int i = 0; i < kMatingPhaseCount; ++i) r.phase_times[i] = mm.phase_time(MatingPhase(i));
  r.landed = mm.landed();
  r.landing_speed = mm.landing_speed();
  r.hard_landing = mm.hard_landing();
  r.landing_impulse = mm.landing_impulse();
  r.peak_contact_impulse = peak_impulse_;
  r.min_clearance = min_clearance_;
  r.hull_contact = hull_contact_;
  r.min_rim_height = min_rim_height_;
  r.mating_failed = mm.failed() || impl_->refused;
  r.mating_failure = std::string(mm.failure());
  if (impl_->refused) {
    const std::string refusal(impl_->refusal.data());
    r.notes.push_back(refusal);
    r.mating_failure = r.mating_failure.empty() ? refusal : refusal + "; " + r.mating_failure;
  }
  r.lifted_clear = mm.lifted_clear();
  r.rescuees_aboard = mm.rescuees_aboard();
  r.events = mm.events();

  r.failed_criteria = FailedCriteria(c, r, scenario_.mating.rescuees);
  // A faulted state (non-finite, or beyond what the vehicle model declares it is good for) fails
  // the run whatever the criteria: the rest of it is not physics.
  const VehicleState& state = dsrv_state();
  if (state.fault != StateFault::kNone) {
    char text[256];
    std::snprintf(text, sizeof text, "vehicle state fault at %.2f s: %s (%.3g)", state.fault_time,
                  StateFaultName(state.fault), state.fault_value);
    r.failed_criteria.push_back(text);
  }
  if (const Battery* battery = impl_->battery) {
    r.has_battery = true;
    r.battery_capacity = battery->capacity();
    r.battery_energy = battery->energy();
    r.energy_drawn = battery->drawn();
    r.battery_flat_time = battery->flat_time();
    if (battery->flat()) r.failed_criteria.push_back(BatteryFlatReason(r));
  }
  r.passed = r.failed_criteria.empty();
  return r;
}

}  // namespace avalon
