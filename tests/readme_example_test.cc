// The README's "add the action to an existing world" lines, compiled and run as they are written.
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <string>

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

namespace {

TEST(ReadmeExample, TurnsAnOrdinaryRigidBodyIntoASinkingSphere) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, 0, -9.81));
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

}  // namespace
