// The README's "add the action to an existing world" lines, compiled and run as they are written.
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

// README example begins
#include <avalon/hydrodynamics_action.h>
#include <avalon/vehicle_file.h>
#include <avalon/water.h>

void AddUnderwaterPhysics(btDiscreteDynamicsWorld* world, btRigidBody* body,
                          const std::string& vehicle_file) {
  // The water: density 1025 kg/m³, "down" from the world's gravity, NED origin at the world origin.
  static avalon::Water water({}, avalon::ToEigen(world->getGravity()));
  // The vehicle's coefficients; the body's origin must be at the vehicle's centre of gravity.
  static avalon::HydrodynamicsAction action(body, avalon::LoadVehicleModel(vehicle_file), water);
  world->addAction(&water);   // advances the current's variation (optional for a steady current)
  world->addAction(&action);  // buoyancy, added mass, damping, Coriolis: every substep
}
// README example ends

// README fleet example begins
#include <avalon/hydrodynamics_fleet.h>

void AddSchool(btDiscreteDynamicsWorld* world, const std::vector<btRigidBody*>& bodies,
               const avalon::Water& water, const std::string& vehicle_file) {
  static avalon::HydrodynamicsFleet fleet(avalon::LoadVehicleModel(vehicle_file), water);
  for (btRigidBody* body : bodies) fleet.Add(body);
  world->addAction(&fleet);
  // Per vehicle, the model's control inputs (SetControl) and a wrench held until changed, about O
  // in SNAME axes (z down): here 100 N down on vehicle 0.
  fleet.SetWrench(0, {avalon::Vector3(0, 0, 100), avalon::Vector3::Zero()});
}
// README fleet example ends

namespace {

// A plain Bullet world, z up, as a user has one.
struct BareWorld {
  BareWorld() { world.setGravity(btVector3(0, 0, -9.81)); }
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
};

TEST(ReadmeExample, TurnsAnOrdinaryRigidBodyIntoASinkingSphere) {
  BareWorld bare;
  btDiscreteDynamicsWorld& world = bare.world;
  btSphereShape shape(0.5);
  btDefaultMotionState motion(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, -50)));
  btRigidBody body(btRigidBody::btRigidBodyConstructionInfo(1, &motion, &shape));
  world.addRigidBody(&body);

  AddUnderwaterPhysics(&world, &body, std::string(AVALON_ASSETS_DIR) + "/vehicles/sphere.toml");
  for (int i = 0; i < 600; ++i) world.stepSimulation(1.0f / 60, 10, 1.0f / 240);

  // 5 % heavier than water, after 10 s it sinks at its terminal velocity
  // √(2(W − B)/(ρ C_d A)) = 1.180 m/s, where in air it would fall at 98 m/s.
  const double sink_speed = -body.getLinearVelocity().z();
  EXPECT_NEAR(sink_speed, 1.180, 0.02);
  world.removeRigidBody(&body);
}

TEST(ReadmeExample, ASchoolOfSpheresSinksAtItsTerminalVelocities) {
  BareWorld bare;
  btDiscreteDynamicsWorld& world = bare.world;
  avalon::Water water({}, avalon::ToEigen(world.getGravity()));
  btSphereShape shape(0.5);
  std::vector<std::unique_ptr<btRigidBody>> owned;
  std::vector<btRigidBody*> bodies;
  for (int i = 0; i < 5; ++i) {  // 50 m deep, 5 m apart, body z down (the file's "FRD")
    btRigidBody::btRigidBodyConstructionInfo info(1, nullptr, &shape);
    info.m_startWorldTransform.setBasis(btMatrix3x3(1, 0, 0, 0, -1, 0, 0, 0, -1));
    info.m_startWorldTransform.setOrigin(btVector3(0, btScalar(5 * i), -50));
    owned.push_back(std::make_unique<btRigidBody>(info));
    bodies.push_back(owned.back().get());
    world.addRigidBody(bodies.back());
  }
  AddSchool(&world, bodies, water, std::string(AVALON_ASSETS_DIR) + "/vehicles/sphere.toml");
  for (int i = 0; i < 600; ++i) world.stepSimulation(1.0f / 60, 10, 1.0f / 240);

  // After 10 s they sink at √(2(W − B)/(ρ C_d A)) = 1.180 m/s; vehicle 0, 100 N heavier, at
  // √(2(W − B + 100 N)/(ρ C_d A)) = 1.386 m/s.
  EXPECT_NEAR(-bodies[0]->getLinearVelocity().z(), 1.386, 0.02);
  for (int i = 1; i < 5; ++i) EXPECT_NEAR(-bodies[i]->getLinearVelocity().z(), 1.180, 0.02) << i;
  for (btRigidBody* body : bodies) world.removeRigidBody(body);
}

}  // namespace
