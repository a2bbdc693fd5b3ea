#include "avalon/scenario/runner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>

#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <btBulletDynamicsCommon.h>

#include "avalon/actuators/propulsor.h"
#include "avalon/actuators/thruster.h"
#include "avalon/actuators/trim.h"
#include "avalon/error.h"
#include "avalon/geometry/triangle_mesh.h"
#include "avalon/scenario/mesh_world.h"
#include "avalon/vehicle.h"
#include "avalon/water.h"

namespace avalon {
namespace {

constexpr double kGravity = 9.80665;       // standard gravity [m/s^2]
constexpr double kContactDistance = 0.01;  // a manifold point closer than this is a contact [m]
constexpr double kRadToDeg = 180.0 / M_PI;
// A mesh contact point within this of the rim face or a seat face (along its axis) lies on it:
// the collision margin and the solver's slop, with room [m].
constexpr double kFaceTolerance = 0.03;

// A mesh in the SNAME frame S (FRD) of its body, from the file's axes.
TriangleMesh LoadMeshS(const std::filesystem::path& path, const std::string& axes) {
  MeshImport import;
  import.path = path;
  import.axes = axes;
  import.body_axes = "FRD";
  return LoadMesh(import).mesh;
}

btTransform ToTransform(const Matrix3& R, const Vector3& p) {
  return btTransform(ToBullet(R), ToBullet(p));
}

// One hover thruster or the propulsor, as the autopilot drives it.
struct Channel {
  Thruster* thruster = nullptr;
  std::string name;
  double manual = 0;  // normalised shaft speed while the autopilot is off
};

}  // namespace

struct ScenarioRunner::Impl {
  btDefaultCollisionConfiguration collision_configuration;
  btCollisionDispatcher dispatcher{&collision_configuration};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;

  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::unique_ptr<btCompoundShape> dsrv_shape;
  std::unique_ptr<btCompoundShape> sub_shape;
  std::unique_ptr<btStaticPlaneShape> seabed_shape;
  std::unique_ptr<btDefaultMotionState> dsrv_motion;
  std::unique_ptr<btRigidBody> dsrv_body;
  std::unique_ptr<btRigidBody> sub_body;
  std::unique_ptr<btRigidBody> seabed_body;

  // Child indices: DSRV hull 0, rim spheres [1, 1 + n); submarine hull 0, sail 1, seats [2, ...).
  int rim_first = 1;
  int rim_count = 0;
  int seat_first = 2;
  btConvexShape* dsrv_hull = nullptr;
  btConvexShape* sub_hull = nullptr;
  btConvexShape* sub_sail = nullptr;
  btVoronoiSimplexSolver simplex;

  // The mesh world (collision = "meshes"): shapes, the rim face, and one GJK detector per
  // submarine piece kept from substep to substep (its cached axis makes the next query short).
  bool meshes = false;
  DockingShapes mesh_shapes;
  std::vector<std::unique_ptr<btGjkPairDetector>> gjk;

  std::vector<Channel> channels;
  std::vector<TrimSystem*> trims;
  std::vector<double> trim_manual;
  double roll_authority = 0;   // largest list the trim can hold [rad]
  double pitch_authority = 0;  // largest trim angle [rad]
  Matrix3 R_BS = Matrix3::Identity();
  Vector3 p_BoO_B = Vector3::Zero();
  Eigen::Vector2d trim_integral = Eigen::Vector2d::Zero();
  int rim_contacts = 0;
  double rim_impulse = 0;
  double hull_distance = 1e300;  // deepest hull-hull manifold point this substep [m]
  bool refused = false;
  std::array<char, 240> refusal{};  // why the landing was refused (fixed: Step never allocates)
  bool match_attitude = true;
  bool athwartships = false;
};

ScenarioRunner::ScenarioRunner(Scenario scenario)
    : scenario_(std::move(scenario)),
      substep_(1.0 / scenario_.substeps_per_second),
      impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  const Scenario& sc = scenario_;
  m.world = std::make_unique<btDiscreteDynamicsWorld>(&m.dispatcher, &m.broadphase, &m.solver,
                                                      &m.collision_configuration);
  world_ = m.world.get();
  world_->setGravity(btVector3(0, 0, btScalar(-kGravity)));
  // Deterministic solver order (no randomisation), as for every run of the same scenario.
  world_->getSolverInfo().m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
  world_->getSolverInfo().m_numIterations = 20;

  WaterSettings water_settings = sc.water;
  water_settings.origin_W = Vector3::Zero();
  water_settings.east_hint_W = Vector3::UnitX();
  water_ = std::make_unique<Water>(water_settings, Vector3(0, 0, -kGravity));
  const NedFrame& ned = water_->ned();
  const Matrix3 R_WN = ned.R_WN();

  // Seabed: a plane at the scenario's depth.
  m.seabed_shape =
      std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), btScalar(-sc.seabed_depth));
  m.seabed_body = std::make_unique<btRigidBody>(
      btRigidBody::btRigidBodyConstructionInfo(0, nullptr, m.seabed_shape.get()));
  m.seabed_body->setFriction(btScalar(sc.seabed_friction));
  world_->addRigidBody(m.seabed_body.get());

  // Vehicle first: the DSRV mesh is placed in its body frame.
  Vehicle vehicle = LoadVehicle(sc.dsrv.vehicle_file, sc.dsrv.configuration);
  const SubmarineSpec& ss = sc.submarine;
  const double radius = 0.5 * ss.diameter;
  m.meshes = sc.collision == CollisionModel::kMeshes;
  TriangleMesh sub_mesh_S;
  if (m.meshes) {
    // The meshes (mesh_world.h): DSRV hull, skirt sectors and shroud; the submarine's shells.
    sub_mesh_S = LoadMeshS(ss.mesh, ss.mesh_axes);
    std::vector<Vector3> seats;
    for (const SeatSpec& seat : ss.seats) seats.push_back(seat.position);
    m.mesh_shapes = BuildDockingShapes(LoadMeshS(sc.dsrv.mesh, sc.dsrv.mesh_axes),
                                       vehicle.model.R_BS, vehicle.model.mass.center_of_gravity,
                                       sc.dsrv.rim_center, sc.dsrv.rim_axis, sub_mesh_S, seats);
  }
  // Submarine (primitives): capsule hull, sail box and seat discs, in its SNAME frame (the body
  // frame).
  m.sub_shape = std::make_unique<btCompoundShape>(false);
  auto hull = std::make_unique<btCapsuleShapeX>(btScalar(radius), btScalar(ss.length - 2 * radius));
  m.sub_hull = hull.get();
  m.sub_shape->addChildShape(btTransform::getIdentity(), hull.get());
  m.shapes.push_back(std::move(hull));
  auto sail = std::make_unique<btBoxShape>(ToBullet(Vector3(0.5 * ss.sail_size.cwiseMax(0.02))));
  m.sub_sail = sail.get();
  m.sub_shape->addChildShape(ToTransform(Matrix3::Identity(), ss.sail_position), sail.get());
  m.shapes.push_back(std::move(sail));
  constexpr double kSeatThickness = 0.2;
  for (const SeatSpec& seat : ss.seats) {
    // A disc whose face (its −z side in S, "up") is at the seat position.
    auto disc = std::make_unique<btCylinderShapeZ>(
        btVector3(btScalar(seat.radius), btScalar(seat.radius), btScalar(0.5 * kSeatThickness)));
    const Vector3 c = seat.position + Vector3(0, 0, 0.5 * kSeatThickness);
    m.sub_shape->addChildShape(ToTransform(Matrix3::Identity(), c), disc.get());
    m.shapes.push_back(std::move(disc));
  }
  SubmarineMotion motion;
  motion.position_ned = ss.position_ned;
  motion.attitude = ss.attitude;
  motion.speed = ss.speed;
  motion.yaw_rate = ss.yaw_rate;
  if (ss.mode == "resting") {
    // On the bed: the lowest point of the listed, trimmed capsule touches the seabed.
    const Matrix3 R_NS = RotationFromEuler(ss.attitude);
    const Vector3 axis_ned = R_NS.col(0);
    const double half = 0.5 * ss.length - radius;
    motion.position_ned.z() = sc.seabed_depth - radius - half * std::abs(axis_ned.z());
    if (m.meshes) {
      // The hull's lowest point on the bed (mesh_world.h: appendages below it are dug in).
      double lowest = -1e300;
      for (const Vector3& v : m.mesh_shapes.submarine_hull_points)
        lowest = std::max(lowest, (R_NS * v).z());
      motion.position_ned.z() = sc.seabed_depth - lowest;
    }
    motion.speed = 0;
    motion.yaw_rate = 0;
  }
  sub_model_ = std::make_unique<SubmarineModel>(ss.model, motion);
  const Matrix3 R_WS_sub = R_WN * sub_model_->R_NS();
  const Vector3 p_W_sub = ned.PositionWorld(motion.position_ned);
  btRigidBody::btRigidBodyConstructionInfo sub_info(
      0, nullptr,
      m.meshes ? m.mesh_shapes.submarine.get() : static_cast<btCollisionShape*>(m.sub_shape.get()));
  sub_info.m_startWorldTransform = ToTransform(R_WS_sub, p_W_sub);
  sub_info.m_friction = btScalar(0.8);
  m.sub_body = std::make_unique<btRigidBody>(sub_info);
  if (ss.mode == "moving") {
    m.sub_body->setCollisionFlags(m.sub_body->getCollisionFlags() |
                                  btCollisionObject::CF_KINEMATIC_OBJECT);
    m.sub_body->setActivationState(DISABLE_DEACTIVATION);
  }
  sub_body_ = m.sub_body.get();
  world_->addRigidBody(sub_body_);

  // DSRV: the vehicle file's model and actuators on its mesh's pieces, or (primitives) on a
  // compound of a capsule and the rim spheres.
  const DsrvSpec& ds = sc.dsrv;
  m.R_BS = vehicle.model.R_BS;
  m.p_BoO_B = vehicle.model.p_BoO_B();
  auto to_B = [&](const Vector3& p_S) { return Vector3(m.p_BoO_B + m.R_BS * p_S); };
  m.dsrv_shape = std::make_unique<btCompoundShape>(false);
  const double r_hull = 0.5 * ds.hull_diameter;
  auto dsrv_hull =
      std::make_unique<btCapsuleShapeX>(btScalar(r_hull), btScalar(ds.hull_length - 2 * r_hull));
  m.dsrv_hull = dsrv_hull.get();
  // The capsule's axis is x in S; in B it is R_BS x.
  Matrix3 R_B_capsule = m.R_BS;
  m.dsrv_shape->addChildShape(ToTransform(R_B_capsule, to_B(ds.hull_center)), dsrv_hull.get());
  m.shapes.push_back(std::move(dsrv_hull));
  // Rim: spheres around the rim circle, their lowest points on the rim face.
  const Vector3 axis = ds.rim_axis;
  const Vector3 e1 = axis.unitOrthogonal();
  const Vector3 e2 = axis.cross(e1);
  const double rim_r = sc.mating.skirt.rim_radius;
  m.rim_count = ds.rim_spheres;
  for (int i = 0; i < ds.rim_spheres; ++i) {
    const double phi = 2.0 * M_PI * i / ds.rim_spheres;
    const Vector3 p_S = ds.rim_center + rim_r * (std::cos(phi) * e1 + std::sin(phi) * e2) -
                        ds.rim_sphere_radius * axis;
    auto sphere = std::make_unique<btSphereShape>(btScalar(ds.rim_sphere_radius));
    m.dsrv_shape->addChildShape(ToTransform(Matrix3::Identity(), to_B(p_S)), sphere.get());
    m.shapes.push_back(std::move(sphere));
  }
  const EulerAngles& a0 = ds.attitude;
  const Matrix3 R_WS = R_WN * RotationFromEuler(a0);
  const Matrix3 R_WB = R_WS * m.R_BS.transpose();
  const Vector3 p_WO = ned.PositionWorld(ds.position_ned);
  const Vector3 p_WB = p_WO - R_WB * m.p_BoO_B;
  m.dsrv_motion = std::make_unique<btDefaultMotionState>(ToTransform(R_WB, p_WB));
  btVector3 inertia(1, 1, 1);
  btCompoundShape* dsrv_shape = m.meshes ? m.mesh_shapes.dsrv.get() : m.dsrv_shape.get();
  dsrv_shape->calculateLocalInertia(btScalar(vehicle.model.mass.mass), inertia);
  btRigidBody::btRigidBodyConstructionInfo dsrv_info(btScalar(vehicle.model.mass.mass),
                                                     m.dsrv_motion.get(), dsrv_shape, inertia);
  dsrv_info.m_friction = btScalar(ds.friction);
  m.dsrv_body = std::make_unique<btRigidBody>(dsrv_info);
  dsrv_body_ = m.dsrv_body.get();
  dsrv_body_->setLinearVelocity(ToBullet(Vector3(R_WS * ds.velocity)));
  world_->addRigidBody(dsrv_body_);

  mating_ = std::make_unique<MatingMonitor>(sc.mating);
  vehicle.effectors.push_back(
      std::make_unique<SkirtHoldDown>(*mating_, ds.rim_center, ds.rim_axis, ds.cabin, ds.ballast));
  dsrv_ = std::make_unique<AttachedVehicle>(AttachVehicle(std::move(vehicle), dsrv_body_, *water_));
  world_->addAction(water_.get());
  world_->addAction(&dsrv_->action());

  // Allocator channels: every thruster and the propulsor (at zero azimuth and elevation).
  std::vector<ThrusterChannel> channels;
  HydrodynamicsAction& action = dsrv_->action();
  for (int i = 0; i < action.effector_count(); ++i) {
    Effector& e = action.effector(i);
    Thruster* t = dynamic_cast<Thruster*>(&e);
    if (auto* p = dynamic_cast<VectoredPropulsor*>(&e)) t = &p->thruster();
    if (auto* trim = dynamic_cast<TrimSystem*>(&e)) {
      m.trims.push_back(trim);
      m.trim_manual.push_back(trim->forward_fraction());
    }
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

  // Trim authority: the largest CG shift across and along the hull, against the righting arm.
  const VehicleState& s0 = action.state();
  const double bg = (s0.center_of_gravity - s0.center_of_buoyancy).z();
  double dy = 0, dx = 0;
  for (const TrimSystem* trim : m.trims) {
    const Vector3 span = trim->settings().forward_position - trim->settings().aft_position;
    dy += 0.5 * trim->settings().mass * std::abs(span.y());
    dx += 0.5 * trim->settings().mass * std::abs(span.x());
  }
  const double mass0 = std::max(1.0, s0.mass);
  m.roll_authority = bg > 0 ? std::atan(dy / mass0 / bg) : 0.5 * M_PI;
  m.pitch_authority = bg > 0 ? std::atan(dx / mass0 / bg) : 0.5 * M_PI;

  // Timeline names must exist on this vehicle.
  for (const TimelineEntry& e : sc.timeline) {
    if (e.kind == TimelineEntry::Kind::kThruster &&
        std::none_of(m.channels.begin(), m.channels.end(),
                     [&](const Channel& c) { return c.name == e.name; })) {
      throw ConfigError(sc.source, e.line, "timeline.name",
                        "the DSRV has no thruster '" + e.name + "'");
    }
    if (e.kind == TimelineEntry::Kind::kTrim &&
        std::none_of(m.trims.begin(), m.trims.end(),
                     [&](const TrimSystem* t) { return t->name() == e.name; })) {
      throw ConfigError(sc.source, e.line, "timeline.name",
                        "the DSRV has no trim system '" + e.name + "'");
    }
  }
  // Until a landing goal names one, the target seat is the one nearest the rim at the start.
  {
    const BodyPose sub = submarine_pose();
    const Vector3 rim_W = p_WO + R_WS * ds.rim_center;
    double best = 1e300;
    for (size_t i = 0; i < ss.seats.size(); ++i) {
      const double d = (sub.p_W + sub.R_WB * ss.seats[i].position - rim_W).norm();
      if (d < best) best = d, target_seat_ = int(i);
    }
  }
  if (m.meshes) {
    btConvexShape* hull = static_cast<btConvexShape*>(
        m.mesh_shapes.dsrv->getChildShape(m.mesh_shapes.dsrv_hull_child));
    for (btConvexShape* piece : m.mesh_shapes.submarine_clearance) {
      m.gjk.push_back(std::make_unique<btGjkPairDetector>(hull, piece, &m.simplex, nullptr));
    }
  }
  dsrv_->action().RefreshState();
  // A start inside the submarine is a scenario error, not a collision to resolve.
  const double start_clearance = GjkClearance();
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
    world_->removeRigidBody(dsrv_body_);
    world_->removeRigidBody(sub_body_);
    world_->removeRigidBody(impl_->seabed_body.get());
  }
  dsrv_.reset();
}

const VehicleState& ScenarioRunner::dsrv_state() const { return dsrv_->action().state(); }

bool ScenarioRunner::finished() const { return time_ >= scenario_.duration - 0.5 * substep_; }

BodyPose ScenarioRunner::dsrv_pose() const {
  const btTransform& X = dsrv_body_->getWorldTransform();
  return {ToEigen(X.getBasis()), ToEigen(X.getOrigin())};
}

BodyPose ScenarioRunner::submarine_pose() const {
  const btTransform& X = sub_body_->getWorldTransform();
  return {ToEigen(X.getBasis()), ToEigen(X.getOrigin())};
}

Vector3 ScenarioRunner::seat_center_W() const {
  const BodyPose X = submarine_pose();
  return X.p_W + X.R_WB * scenario_.submarine.seats[target_seat_].position;
}

Vector3 ScenarioRunner::seat_normal_W() const { return submarine_pose().R_WB * Vector3(0, 0, -1); }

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

void ScenarioRunner::SetTelemetry(std::ostream* csv) {
  telemetry_ = csv;
  if (telemetry_) WriteTelemetryHeader();
}

void ScenarioRunner::ApplyTimeline() {
  Impl& m = *impl_;
  while (next_event_ < scenario_.timeline.size() &&
         scenario_.timeline[next_event_].time <= time_ + 0.5 * substep_) {
    const TimelineEntry& e = scenario_.timeline[next_event_++];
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
        if (list > m.roll_authority + margin || trim > m.pitch_authority + margin) {
          // Beyond the trim system: do not land on one edge of the skirt; hold over the seat.
          m.refused = true;
          std::snprintf(m.refusal.data(), m.refusal.size(),
                        "landing refused: submarine list %.1f deg, trim %.1f deg exceed the trim "
                        "system's reach (list %.1f deg, trim %.1f deg)",
                        list * kRadToDeg, trim * kRadToDeg, m.roll_authority * kRadToDeg,
                        m.pitch_authority * kRadToDeg);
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
        for (size_t i = 0; i < m.trims.size(); ++i) {
          if (m.trims[i]->name() == e.name) m.trim_manual[i] = e.value;
        }
        break;
      case TimelineEntry::Kind::kMating:
        if (e.action == "dewater") mating_->RequestDewater(time_);
        if (e.action == "transfer") mating_->RequestTransfer(time_);
        if (e.action == "flood") mating_->RequestFlood(time_);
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
    }
  }
}

void ScenarioRunner::MoveSubmarine() {
  if (scenario_.submarine.mode != "moving") return;
  // Heun step of the thesis model, then the kinematic body's pose for the end of the substep;
  // Bullet derives its velocity from the change (btRigidBody::saveKinematicState).
  sub_model_->Step(substep_);
  const NedFrame& ned = water_->ned();
  const Matrix3 R_WS = ned.R_WN() * sub_model_->R_NS();
  sub_body_->setWorldTransform(
      ToTransform(R_WS, ned.PositionWorld(sub_model_->motion().position_ned)));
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
  in.rim_contact = m.rim_contacts > 0;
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
  // Trim: move the CG to where the target attitude is the equilibrium (TrimFeedForward), with
  // integral action on the attitude error for what the feed-forward does not know.
  if (m.trims.empty()) return;
  if (manual) {
    for (size_t i = 0; i < m.trims.size(); ++i) m.trims[i]->SetForwardFraction(m.trim_manual[i]);
    return;
  }
  const Vector3 gb = s.center_of_gravity - s.center_of_buoyancy;
  const double bg = std::max(0.0, gb.z());
  const double e_roll = controls_.roll_target - s.attitude().roll;
  const double e_pitch = controls_.pitch_target - s.attitude().pitch;
  // Slow next to the trim's transfer rate and the roll period, so the loop does not hunt.
  constexpr double kTrimIntegralTime = 60.0;  // [s]
  constexpr double kTrimIntegralLimit = 0.1;  // [rad]
  m.trim_integral += substep_ / kTrimIntegralTime * Eigen::Vector2d(e_roll, e_pitch);
  m.trim_integral = m.trim_integral.cwiseMax(-kTrimIntegralLimit).cwiseMin(kTrimIntegralLimit);
  const Eigen::Vector2d want = TrimFeedForward(bg, controls_.roll_target + m.trim_integral.x(),
                                               controls_.pitch_target + m.trim_integral.y());
  // Required shift of the CG in S (x, y) and the trim moment that gives it.
  const Vector3 shift(want.y() - gb.x(), want.x() - gb.y(), 0);
  const Vector3 moment = s.mass * shift;
  for (TrimSystem* trim : m.trims) {
    const Vector3 span = trim->settings().forward_position - trim->settings().aft_position;
    const double reach = trim->settings().mass * span.squaredNorm();
    if (!(reach > 0)) continue;
    trim->SetForwardFraction(trim->forward_fraction() + moment.dot(span) / reach);
  }
}

void ScenarioRunner::ReadContacts() {
  Impl& m = *impl_;
  m.rim_contacts = 0;
  m.rim_impulse = 0;
  m.hull_distance = 1e300;
  double impulse = 0;
  const int seat_child = m.seat_first + target_seat_;
  btDispatcher* dispatcher = world_->getDispatcher();
  for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
    const btPersistentManifold* pm = dispatcher->getManifoldByIndexInternal(i);
    const bool dsrv0 = pm->getBody0() == dsrv_body_;
    const bool dsrv1 = pm->getBody1() == dsrv_body_;
    if (!dsrv0 && !dsrv1) continue;
    const btCollisionObject* other = dsrv0 ? pm->getBody1() : pm->getBody0();
    const bool with_sub = other == sub_body_;
    for (int j = 0; j < pm->getNumContacts(); ++j) {
      const btManifoldPoint& pt = pm->getContactPoint(j);
      if (pt.getDistance() > kContactDistance) continue;
      impulse += double(pt.getAppliedImpulse());
      if (!with_sub) continue;
      if (m.meshes) {
        // Where the points lie: on the rim face (DSRV S) and on a seat face (submarine S).
        const Vector3 p_dsrv = ToEigen(dsrv0 ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB());
        const Vector3 p_sub = ToEigen(dsrv0 ? pt.getPositionWorldOnB() : pt.getPositionWorldOnA());
        const Vector3 p_B = ToEigen(dsrv_body_->getWorldTransform().invXform(ToBullet(p_dsrv)));
        const Vector3 p_S = m.R_BS.transpose() * (p_B - m.p_BoO_B);
        const RimGeometry& rim = m.mesh_shapes.rim;
        const Vector3 d = p_S - rim.center_S;
        const double axial = d.dot(rim.axis_S);
        const bool on_rim = std::abs(axial) <= kFaceTolerance &&
                            (d - axial * rim.axis_S).norm() <= rim.outer_radius + kFaceTolerance;
        const Vector3 q_S = ToEigen(sub_body_->getWorldTransform().invXform(ToBullet(p_sub)));
        int seat_hit = -1;
        const std::vector<SeatSpec>& seats = scenario_.submarine.seats;
        for (int k = 0; k < int(seats.size()); ++k) {
          const Vector3 e = q_S - seats[k].position;
          if (std::abs(e.z()) <= kFaceTolerance &&
              e.head<2>().norm() <= seats[k].radius + kFaceTolerance) {
            seat_hit = k;
          }
        }
        if (on_rim && seat_hit == target_seat_) {
          ++m.rim_contacts;
          m.rim_impulse += double(pt.getAppliedImpulse());
        } else if (!on_rim && seat_hit < 0) {
          hull_contact_ = true;
          m.hull_distance = std::min(m.hull_distance, double(pt.getDistance()));
        }
        continue;
      }
      const int dsrv_child = dsrv0 ? pt.m_index0 : pt.m_index1;
      const int sub_child = dsrv0 ? pt.m_index1 : pt.m_index0;
      const bool rim = dsrv_child >= m.rim_first && dsrv_child < m.rim_first + m.rim_count;
      if (rim && sub_child == seat_child) {
        ++m.rim_contacts;
        m.rim_impulse += double(pt.getAppliedImpulse());
      }
      if (dsrv_child == 0 && sub_child < m.seat_first) {
        hull_contact_ = true;
        m.hull_distance = std::min(m.hull_distance, double(pt.getDistance()));
      }
    }
  }
  peak_impulse_ = std::max(peak_impulse_, impulse);
}

double ScenarioRunner::GjkClearance() {
  Impl& m = *impl_;
  if (m.meshes) {
    // GJK between the DSRV's hull piece and every submarine piece but the seats.
    btGjkPairDetector::ClosestPointInput input;
    input.m_transformA = dsrv_body_->getWorldTransform();
    input.m_transformB = sub_body_->getWorldTransform();
    double clearance = 1e300;
    for (const std::unique_ptr<btGjkPairDetector>& gjk : m.gjk) {
      btPointCollector result;
      gjk->getClosestPoints(input, result, nullptr);
      if (result.m_hasResult)
        clearance = std::min(clearance, std::max(0.0, double(result.m_distance)));
    }
    return clearance;
  }
  // Hull clearance: GJK between the DSRV's hull capsule and the submarine's hull and sail while
  // apart; once they touch, the deepest contact point (negative: penetration).
  const btTransform X_dsrv =
      dsrv_body_->getWorldTransform() * impl_->dsrv_shape->getChildTransform(0);
  double clearance = 1e300;
  for (int child = 0; child < 2; ++child) {
    btConvexShape* shape = child == 0 ? m.sub_hull : m.sub_sail;
    btGjkPairDetector gjk(m.dsrv_hull, shape, &m.simplex, nullptr);
    btGjkPairDetector::ClosestPointInput input;
    input.m_transformA = X_dsrv;
    input.m_transformB = sub_body_->getWorldTransform() * m.sub_shape->getChildTransform(child);
    btPointCollector result;
    gjk.getClosestPoints(input, result, nullptr);
    if (result.m_hasResult)
      clearance = std::min(clearance, std::max(0.0, double(result.m_distance)));
  }
  return clearance;
}

void ScenarioRunner::Step() {
  if (finished()) return;
  Impl& m = *impl_;
  ApplyTimeline();
  MoveSubmarine();
  UpdateControls();
  world_->stepSimulation(btScalar(substep_), 0, btScalar(substep_));
  ++step_count_;
  time_ = double(step_count_) / scenario_.substeps_per_second;
  ReadContacts();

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
  g.contact_points = m.rim_contacts;
  g.contact_impulse = m.rim_impulse;
  g.water_density = water_->density();
  g.sea_pressure =
      std::max(0.0, water_->density() * water_->gravity_magnitude() * water_->Depth(g.seat_center));
  mating_->Update(time_, substep_, g);
  min_rim_height_ = std::min(min_rim_height_, mating_->rim_height());

  double clearance = GjkClearance();
  if (m.hull_distance < kContactDistance) clearance = std::min(clearance, m.hull_distance);
  clearance_ = clearance;
  min_clearance_ = std::min(min_clearance_, clearance);

  if (telemetry_ && time_ + 0.5 * substep_ >= next_telemetry_) {
    WriteTelemetryRow();
    next_telemetry_ += std::max(scenario_.telemetry_interval, substep_);
  }
}

void ScenarioRunner::Advance(double until) {
  const double end = std::min(until, scenario_.duration);
  while (time_ < end - 0.5 * substep_) Step();
}

void ScenarioRunner::WriteTelemetryHeader() {
  std::ostream& o = *telemetry_;
  o << "time,phase,guidance,stage,north,east,down,roll,pitch,yaw,u,v,w,p,q,r,u_r,v_r,w_r,"
       "mass,sub_north,sub_east,sub_down,sub_yaw,sub_speed,rim_height,tilt,offset,"
       "rim_contacts,rim_impulse,skirt_water,skirt_dp,hold_down,leak,clearance,"
       "tau_x,tau_y,tau_z,tau_k,tau_m,tau_n";
  for (const std::string& name : channel_names_) o << ",f_" << name;
  for (const TrimSystem* t : impl_->trims) o << ",trim_" << t->name();
  o << "\n";
  next_telemetry_ = 0;
}

void ScenarioRunner::WriteTelemetryRow() {
  // %.17g: every double in full, so equal runs give byte-equal files. snprintf into a fixed
  // buffer keeps the row free of allocation.
  char buffer[4096];
  int n = 0;
  auto put = [&](double v) { n += std::snprintf(buffer + n, sizeof buffer - n, ",%.17g", v); };
  const VehicleState& s = dsrv_state();
  const SubmarineMotion& sub = sub_model_->motion();
  const NedFrame& ned = water_->ned();
  const Vector3 sub_ned = ned.PositionNed(submarine_pose().p_W);
  n += std::snprintf(buffer, sizeof buffer, "%.17g,%s,%s,%d", time_,
                     MatingPhaseName(mating_->phase()).data(),
                     GuidanceModeName(autopilot_->mode()).data(), autopilot_->landing_stage());
  for (int i = 0; i < 3; ++i) put(s.position_ned(i));
  put(s.attitude().roll);
  put(s.attitude().pitch);
  put(s.attitude().yaw);
  for (int i = 0; i < 6; ++i) put(s.nu(i));
  for (int i = 0; i < 3; ++i) put(s.nu_r(i));
  put(s.mass);
  for (int i = 0; i < 3; ++i) put(sub_ned(i));
  put(sub.attitude.yaw);
  put(sub.speed);
  put(mating_->rim_height());
  put(mating_->tilt());
  put(mating_->offset());
  put(impl_->rim_contacts);
  put(impl_->rim_impulse);
  put(mating_->seal().water_volume);
  put(mating_->seal().pressure_difference);
  put(mating_->HoldDownForce());
  put(mating_->seal().leak_rate);
  put(clearance_);
  for (int i = 0; i < 3; ++i) put(controls_.desired.force(i));
  for (int i = 0; i < 3; ++i) put(controls_.desired.moment(i));
  for (size_t i = 0; i < channel_names_.size() && n < 3800; ++i) put(controls_.fractions[i]);
  for (const TrimSystem* t : impl_->trims) {
    if (n < 3800) put(t->forward_fraction());
  }
  n += std::snprintf(buffer + n, sizeof buffer - n, "\n");
  telemetry_->write(buffer, std::min<int>(n, int(sizeof buffer) - 1));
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

  auto fail = [&](const std::string& why) { r.failed_criteria.push_back(why); };
  char text[256];
  if (c.reach) {
    const double t = mm.phase_time(*c.reach);
    if (t < 0) {
      std::snprintf(text, sizeof text, "never reached %s", MatingPhaseName(*c.reach).data());
      fail(text);
    } else if (t > c.within) {
      std::snprintf(text, sizeof text, "reached %s at %.1f s, later than %.1f s",
                    MatingPhaseName(*c.reach).data(), t, c.within);
      fail(text);
    }
  }
  if (c.avoid && mm.phase_time(*c.avoid) >= 0) {
    std::snprintf(text, sizeof text, "entered %s at %.1f s", MatingPhaseName(*c.avoid).data(),
                  mm.phase_time(*c.avoid));
    fail(text);
  }
  if (c.hard_landing && *c.hard_landing != r.hard_landing) {
    fail(*c.hard_landing ? "expected a hard landing" : "hard landing");
  }
  if (c.mating_failure && *c.mating_failure != r.mating_failed) {
    fail(*c.mating_failure ? "expected the mating to fail" : "mating failed: " + r.mating_failure);
  }
  if (!c.failure_contains.empty() &&
      r.mating_failure.find(c.failure_contains) == std::string::npos) {
    fail("failure reason does not mention '" + c.failure_contains + "'");
  }
  if (c.lift_clear && *c.lift_clear != r.lifted_clear) {
    fail(*c.lift_clear ? "did not lift clear of the seat" : "lifted clear of the seat");
  }
  if (c.min_clearance && r.min_clearance < *c.min_clearance) {
    std::snprintf(text, sizeof text, "hull clearance %.3f m below %.3f m", r.min_clearance,
                  *c.min_clearance);
    fail(text);
  }
  if (c.contact && *c.contact != r.hull_contact) {
    fail(*c.contact ? "the hull never touched the submarine" : "the hull touched the submarine");
  }
  if (c.max_rescuees_short &&
      scenario_.mating.rescuees - r.rescuees_aboard > *c.max_rescuees_short) {
    std::snprintf(text, sizeof text, "only %d of %d rescuees aboard", r.rescuees_aboard,
                  scenario_.mating.rescuees);
    fail(text);
  }
  r.passed = r.failed_criteria.empty();
  return r;
}

void WriteSummary(const ScenarioSummary& r, std::ostream& out) {
  char line[512];
  std::snprintf(line, sizeof line, "scenario: %s\noutcome: %s\n", r.name.c_str(),
                r.passed ? "PASS" : "FAIL");
  out << line;
  for (const std::string& why : r.failed_criteria) out << "  failed: " << why << "\n";
  std::snprintf(line, sizeof line, "simulated: %.2f s\nfinal phase: %s\n", r.time,
                MatingPhaseName(r.final_phase).data());
  out << line << "phase times:\n";
  for (int i = 0; i < kMatingPhaseCount; ++i) {
    if (r.phase_times[i] < 0) {
      std::snprintf(line, sizeof line, "  %-11s -\n", MatingPhaseName(MatingPhase(i)).data());
    } else {
      std::snprintf(line, sizeof line, "  %-11s %8.2f s\n", MatingPhaseName(MatingPhase(i)).data(),
                    r.phase_times[i]);
    }
    out << line;
  }
  if (r.landed) {
    std::snprintf(line, sizeof line, "landing: %.3f m/s%s, impulse %.1f N*s\n", r.landing_speed,
                  r.hard_landing ? " (HARD LANDING)" : "", r.landing_impulse);
  } else {
    std::snprintf(line, sizeof line, "landing: none\n");
  }
  out << line;
  std::snprintf(line, sizeof line,
                "peak contact impulse: %.1f N*s\nminimum clearance: %.3f m%s\n"
                "rescuees aboard: %d\nlifted clear: %s\n",
                r.peak_contact_impulse, r.min_clearance, r.hull_contact ? " (hull contact)" : "",
                r.rescuees_aboard, r.lifted_clear ? "yes" : "no");
  out << line;
  if (r.mating_failed) out << "mating failure: " << r.mating_failure << "\n";
  out << "events:\n";
  for (const MatingEvent& e : r.events) {
    std::snprintf(line, sizeof line, "  %8.2f s  %-10s -> %-10s  ", e.time,
                  MatingPhaseName(e.from).data(), MatingPhaseName(e.to).data());
    out << line << e.Reason() << "\n";
  }
  for (const std::string& note : r.notes) out << "  note: " << note << "\n";
}

}  // namespace avalon
