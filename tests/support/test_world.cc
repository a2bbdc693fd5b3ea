#include "support/test_world.h"

#include <cmath>

#include "avalon/frames.h"

namespace avalon::testing {

Matrix3 WorldFromNed(const WorldFrame& frame) {
  // Columns are north, east, down in the world.
  Matrix3 R;
  if (frame.up == WorldFrame::Up::kZ) {
    R.col(0) = Vector3(0, 1, 0);   // ENU world: y north
    R.col(1) = Vector3(1, 0, 0);   // x east
    R.col(2) = Vector3(0, 0, -1);  // z up
  } else {
    R.col(0) = Vector3(0, 0, -1);  // y-up world with x east: north is −z
    R.col(1) = Vector3(1, 0, 0);
    R.col(2) = Vector3(0, -1, 0);
  }
  const Vector3 up = -R.col(2);
  return Eigen::AngleAxisd(frame.yaw_about_vertical, up).toRotationMatrix() * R;
}

TestWorld::TestWorld(const WorldFrame& frame, const WaterSettings& water_settings) {
  config_ = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher_ = std::make_unique<btCollisionDispatcher>(config_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
  world_ = std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                     solver_.get(), config_.get());
  const Matrix3 R_WN = WorldFromNed(frame);
  world_->setGravity(ToBullet(Vector3(R_WN.col(2) * 9.81)));
  WaterSettings settings = water_settings;
  settings.east_hint_W = R_WN.col(1);
  water_ = std::make_unique<Water>(settings, ToEigen(world_->getGravity()));
  world_->addAction(water_.get());
}

TestWorld::~TestWorld() {
  for (auto& action : actions_) world_->removeAction(action.get());
  actions_.clear();
  for (auto& body : bodies_) world_->removeRigidBody(body.get());
  world_->removeAction(water_.get());
}

HydrodynamicsAction& TestWorld::AddVehicle(const VehicleModel& model, const Vector3& position_ned,
                                           const EulerAngles& attitude, double collision_radius,
                                           const HydrodynamicsSettings& settings) {
  const NedFrame& ned = water_->ned();
  const Matrix3 R_WS = ned.R_WN() * RotationFromEuler(attitude);
  const Matrix3 R_WB = R_WS * model.R_BS.transpose();
  const Vector3 p_WO = ned.PositionWorld(position_ned);
  const Vector3 p_WB = p_WO - R_WB * model.p_BoO_B();
  btTransform X_WB;
  X_WB.setBasis(ToBullet(R_WB));
  X_WB.setOrigin(ToBullet(p_WB));

  shapes_.push_back(std::make_unique<btSphereShape>(btScalar(collision_radius)));
  motion_states_.push_back(std::make_unique<btDefaultMotionState>(X_WB));
  btVector3 inertia(1, 1, 1);
  btRigidBody::btRigidBodyConstructionInfo info(
      btScalar(model.mass.mass), motion_states_.back().get(), shapes_.back().get(), inertia);
  bodies_.push_back(std::make_unique<btRigidBody>(info));
  btRigidBody* body = bodies_.back().get();
  world_->addRigidBody(body);
  actions_.push_back(std::make_unique<HydrodynamicsAction>(body, model, *water_, settings));
  world_->addAction(actions_.back().get());
  return *actions_.back();
}

void TestWorld::SetBodyVelocity(HydrodynamicsAction& action, const Vector6& nu) {
  btRigidBody* body = action.body();
  const Matrix3 R_WB = ToEigen(body->getWorldTransform().getBasis());
  const Matrix3 R_WS = R_WB * action.model().R_BS;
  const Vector3 w_W = R_WS * nu.tail<3>();
  const Vector3 v_O_W = R_WS * nu.head<3>();
  const Vector3 v_B_W = v_O_W - w_W.cross(R_WB * action.model().p_BoO_B());
  body->setLinearVelocity(ToBullet(v_B_W));
  body->setAngularVelocity(ToBullet(w_W));
  action.RefreshState();
}

void TestWorld::Run(double seconds, double substep) {
  const long steps = std::lround(seconds / substep);
  for (long i = 0; i < steps; ++i) world_->stepSimulation(btScalar(substep), 1, btScalar(substep));
}

}  // namespace avalon::testing
