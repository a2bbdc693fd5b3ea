// The README's examples, compiled and run as they are written: the embedding example is a whole
// program (its main() is renamed here so that a test can run it), the fleet example a function.
// Docs.ReadmeShowsTheTestedExamples checks that the README shows these lines verbatim, and the
// install test (scripts/test-install) builds the first against the installed package.
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <memory>
#include <sstream>
#include <string>
#include <vector>

#define main ReadmeExampleMain
// README example begins
#include <btBulletDynamicsCommon.h>

#include <cstdio>
#include <exception>

#include <avalon/hydrodynamics_action.h>
#include <avalon/vehicle_file.h>
#include <avalon/water.h>

int main(int argc, char** argv) {
  // An ordinary Bullet world, z up, and a body whose origin is the vehicle's centre of gravity.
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

  // The water: density 1025 kg/m³, "down" from the world's gravity, NED origin at the world origin.
  avalon::Water water({}, avalon::ToEigen(world.getGravity()));
  avalon::VehicleModel model;
  try {
    model = avalon::LoadVehicleModel(argc > 1 ? argv[1] : "assets/vehicles/sphere.toml");
  } catch (const std::exception& e) {  // names the file, line and field that is wrong
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  // The action sets the body's mass and inertia from the model, and takes over its dynamics.
  avalon::HydrodynamicsAction action(&body, model, water);
  world.addAction(&water);   // advances the current's variation (optional for a steady current)
  world.addAction(&action);  // buoyancy, added mass, damping, Coriolis: every substep

  for (int i = 0; i < 600; ++i) world.stepSimulation(1.0f / 60, 10, 1.0f / 240);
  std::printf("after 10 s the body sinks at %.3f m/s\n", double(-body.getLinearVelocity().z()));

  // Out of the world before the world goes. The action never touches the body when destroyed, so
  // the objects may go in any order; action.Release() hands the body back to Bullet's gravity.
  world.removeAction(&action);
  world.removeAction(&water);
  world.removeRigidBody(&body);
  return 0;
}
// README example ends
#undef main

// README fleet example begins
#include <avalon/hydrodynamics_fleet.h>

// The caller keeps the fleet while the world steps, and removes it from the world before either
// goes; as an action, a fleet never touches its bodies when destroyed.
std::unique_ptr<avalon::HydrodynamicsFleet> AddSchool(btDiscreteDynamicsWorld* world,
                                                      const std::vector<btRigidBody*>& bodies,
                                                      const avalon::Water& water,
                                                      const std::string& vehicle_file) {
  auto fleet =
      std::make_unique<avalon::HydrodynamicsFleet>(avalon::LoadVehicleModel(vehicle_file), water);
  for (btRigidBody* body : bodies) fleet->Add(body);
  world->addAction(fleet.get());
  // Per vehicle, the model's control inputs (SetControl) and a wrench held until changed, about O
  // in SNAME axes (z down): here 100 N down on vehicle 0.
  fleet->SetWrench(0, {avalon::Vector3(0, 0, 100), avalon::Vector3::Zero()});
  return fleet;
}
// README fleet example ends

namespace {

std::string SphereFile() { return std::string(AVALON_ASSETS_DIR) + "/vehicles/sphere.toml"; }

int RunExample(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
  return ReadmeExampleMain(int(argv.size()), argv.data());
}

TEST(ReadmeExample, TurnsAnOrdinaryRigidBodyIntoASinkingSphere) {
  ::testing::internal::CaptureStdout();
  const int status = RunExample({"readme_example", SphereFile()});
  const std::string out = ::testing::internal::GetCapturedStdout();
  ASSERT_EQ(status, 0) << out;
  // 5 % heavier than water, after 10 s it sinks at its terminal velocity
  // √(2(W − B)/(ρ C_d A)) = 1.180 m/s, where in air it would fall at 98 m/s.
  const std::string prefix = "after 10 s the body sinks at ";
  ASSERT_EQ(out.rfind(prefix, 0), 0u) << out;
  double sink_speed = 0;
  std::istringstream(out.substr(prefix.size())) >> sink_speed;
  EXPECT_NEAR(sink_speed, 1.180, 0.02) << out;
}

TEST(ReadmeExample, ReportsAVehicleFileItCannotReadWithStatus2) {
  ::testing::internal::CaptureStderr();
  const int status = RunExample({"readme_example", "no/such/vehicle.toml"});
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(status, 2);
  EXPECT_NE(err.find("no/such/vehicle.toml"), std::string::npos) << err;
}

// A plain Bullet world, z up, as a user has one.
struct BareWorld {
  BareWorld() { world.setGravity(btVector3(0, 0, -9.81)); }
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
};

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
  std::unique_ptr<avalon::HydrodynamicsFleet> fleet =
      AddSchool(&world, bodies, water, SphereFile());
  for (int i = 0; i < 600; ++i) world.stepSimulation(1.0f / 60, 10, 1.0f / 240);

  // After 10 s they sink at √(2(W − B)/(ρ C_d A)) = 1.180 m/s; vehicle 0, 100 N heavier, at
  // √(2(W − B + 100 N)/(ρ C_d A)) = 1.386 m/s.
  EXPECT_NEAR(-bodies[0]->getLinearVelocity().z(), 1.386, 0.02);
  for (int i = 1; i < 5; ++i) EXPECT_NEAR(-bodies[i]->getLinearVelocity().z(), 1.180, 0.02) << i;
  world.removeAction(fleet.get());
  for (btRigidBody* body : bodies) world.removeRigidBody(body);
}

}  // namespace
