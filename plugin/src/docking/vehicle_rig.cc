#include "avalon/docking/vehicle_rig.h"

#include <cmath>

#include <btBulletDynamicsCommon.h>

namespace avalon {

struct VehicleRig::Bullet {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::unique_ptr<btSphereShape> shape;
  std::unique_ptr<btDefaultMotionState> motion_state;
  std::unique_ptr<btRigidBody> body;
};

VehicleRig::VehicleRig(Vehicle vehicle, const VehicleRigSettings& settings)
    : bullet_(std::make_unique<Bullet>()) {
  world_ = &bullet_->world;
  // ENU world: x east, y north, z up; gravity along −z.
  world_->setGravity(btVector3(0, 0, btScalar(-settings.gravity)));
  WaterSettings water = settings.water;
  water.east_hint_W = Vector3(1, 0, 0);
  water_ = std::make_unique<Water>(water, Vector3(0, 0, -settings.gravity));
  world_->addAction(water_.get());

  const VehicleModel& model = vehicle.model;
  const NedFrame& ned = water_->ned();
  const Matrix3 R_WS = ned.R_WN() * RotationFromEuler(settings.attitude);
  const Matrix3 R_WB = R_WS * model.R_BS.transpose();
  const Vector3 p_WB = ned.PositionWorld(settings.position_ned) - R_WB * model.p_BoO_B();
  btTransform X_WB;
  X_WB.setBasis(ToBullet(R_WB));
  X_WB.setOrigin(ToBullet(p_WB));
  bullet_->shape = std::make_unique<btSphereShape>(btScalar(settings.collision_radius));
  bullet_->motion_state = std::make_unique<btDefaultMotionState>(X_WB);
  btRigidBody::btRigidBodyConstructionInfo info(btScalar(model.mass.mass),
                                                bullet_->motion_state.get(), bullet_->shape.get(),
                                                btVector3(1, 1, 1));
  bullet_->body = std::make_unique<btRigidBody>(info);
  body_ = bullet_->body.get();
  world_->addRigidBody(body_);
  vehicle_ = std::make_unique<AttachedVehicle>(
      AttachVehicle(std::move(vehicle), body_, *water_, settings.hydrodynamics));
  world_->addAction(&vehicle_->action());
}

VehicleRig::~VehicleRig() {
  world_->removeAction(&vehicle_->action());
  vehicle_.reset();
  world_->removeRigidBody(body_);
  world_->removeAction(water_.get());
}

void VehicleRig::SetVelocity(const Vector6& nu) {
  const HydrodynamicsAction& action = vehicle_->action();
  const Matrix3 R_WB = ToEigen(body_->getWorldTransform().getBasis());
  const Matrix3 R_WS = R_WB * action.model().R_BS;
  const Vector3 w_W = R_WS * nu.tail<3>();
  // The body origin is the CG: v_B = v_O + ω × (p_B − p_O) = v_O − ω × (R_WB p_BoO_B).
  const Vector3 v_B_W = R_WS * nu.head<3>() - w_W.cross(R_WB * action.model().p_BoO_B());
  body_->setLinearVelocity(ToBullet(v_B_W));
  body_->setAngularVelocity(ToBullet(w_W));
  vehicle_->action().RefreshState();
}

void VehicleRig::SetPose(const Vector3& position_ned, const EulerAngles& attitude) {
  const HydrodynamicsAction& action = vehicle_->action();
  const Vector6 nu = action.state().nu;
  const NedFrame& ned = water_->ned();
  const Matrix3 R_WB = ned.R_WN() * RotationFromEuler(attitude) * action.model().R_BS.transpose();
  btTransform X_WB;
  X_WB.setBasis(ToBullet(R_WB));
  const Vector3 p_WB = ned.PositionWorld(position_ned) - R_WB * action.model().p_BoO_B();
  X_WB.setOrigin(ToBullet(p_WB));
  body_->setWorldTransform(X_WB);
  body_->getMotionState()->setWorldTransform(X_WB);
  SetVelocity(nu);
}

void VehicleRig::Step(double dt) { world_->stepSimulation(btScalar(dt), 1, btScalar(dt)); }

void VehicleRig::Run(double seconds, double dt) {
  const long steps = std::lround(seconds / dt);
  for (long i = 0; i < steps; ++i) Step(dt);
}

}  // namespace avalon
