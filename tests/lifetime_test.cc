// The lifetime contract of HydrodynamicsAction and HydrodynamicsFleet (hydrodynamics_action.h):
// the world, the bodies, the water and the action or fleet torn down in every order, with and
// without an explicit release first. A destructor that touched a body or water already gone is a
// heap-use-after-free that the sanitizer build (scripts/sanitize) reports and fails on; in every
// build the tests check what a release gives back and that destruction leaves a live body alone.
#include <algorithm>
#include <array>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include "avalon/hydrodynamics_action.h"
#include "avalon/hydrodynamics_fleet.h"
#include "avalon/water.h"
#include "support/models.h"

namespace avalon {
namespace {

using testing::SphereModel;

// What a user's program holds, each on the heap so that each can go at any time.
enum Part { kWorld, kBodies, kWater, kHydrodynamics };
constexpr int kParts = 4;

std::string OrderName(const std::array<int, kParts>& order) {
  static const char* const kNames[] = {"world", "bodies", "water", "hydrodynamics"};
  std::string name;
  for (int part : order) name += std::string(name.empty() ? "" : ", ") + kNames[part];
  return name;
}

struct Scene {
  explicit Scene(int body_count) {
    world = std::make_unique<btDiscreteDynamicsWorld>(&dispatcher, &broadphase, &solver, &config);
    world->setGravity(btVector3(0, 0, -9.81));
    water = std::make_unique<Water>(WaterSettings{}, ToEigen(world->getGravity()));
    world->addAction(water.get());
    for (int i = 0; i < body_count; ++i) {
      btRigidBody::btRigidBodyConstructionInfo info(1, nullptr, &shape);
      info.m_startWorldTransform.setOrigin(btVector3(btScalar(3 * i), 0, -20));
      bodies.push_back(std::make_unique<btRigidBody>(info));
      world->addRigidBody(bodies.back().get());
    }
  }

  // Destroys one part as a program would: out of the world first while the world is there (Bullet
  // requires it of bodies; an action must be out before the world steps again).
  void Destroy(int part, btActionInterface* hydrodynamics, const std::function<void()>& reset) {
    switch (part) {
      case kWorld:
        world.reset();
        break;
      case kBodies:
        for (auto& body : bodies) {
          if (world) world->removeRigidBody(body.get());
        }
        bodies.clear();
        break;
      case kWater:
        if (world) world->removeAction(water.get());
        water.reset();
        break;
      case kHydrodynamics:
        if (world) world->removeAction(hydrodynamics);
        reset();
        break;
    }
  }

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btSphereShape shape{0.5};
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  std::unique_ptr<Water> water;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
};

void Step(btDiscreteDynamicsWorld& world) {
  for (int i = 0; i < 24; ++i) world.stepSimulation(btScalar(1.0 / 240), 1, btScalar(1.0 / 240));
}

TEST(Lifetime, AnActionAndItsBodyWorldAndWaterGoInEveryOrder) {
  std::array<int, kParts> order = {kWorld, kBodies, kWater, kHydrodynamics};
  int orders = 0;
  do {
    for (bool release_first : {false, true}) {
      SCOPED_TRACE(OrderName(order) + (release_first ? ", released first" : ""));
      Scene scene(1);
      btRigidBody* body = scene.bodies[0].get();
      auto action =
          std::make_unique<HydrodynamicsAction>(body, SphereModel(0.5, 1.05, 0.47), *scene.water);
      scene.world->addAction(action.get());
      Step(*scene.world);
      if (release_first) {
        EXPECT_EQ(action->Release(), body);
        EXPECT_EQ(action->body(), nullptr);
        EXPECT_FALSE(body->getFlags() & BT_DISABLE_WORLD_GRAVITY);
        EXPECT_NEAR(body->getGravity().z(), -9.81, 1e-5);
      }
      bool body_alive = true;
      for (int part : order) {
        btActionInterface* raw = action.get();
        scene.Destroy(part, raw, [&] { action.reset(); });
        if (part == kBodies) body_alive = false;
        // A live body keeps what it had when the action went: released or still taken over.
        if (part == kHydrodynamics && body_alive) {
          EXPECT_EQ(bool(body->getFlags() & BT_DISABLE_WORLD_GRAVITY), !release_first);
        }
      }
      ++orders;
    }
  } while (std::next_permutation(order.begin(), order.end()));
  EXPECT_EQ(orders, 48);
}

TEST(Lifetime, AFleetAndItsBodiesWorldAndWaterGoInEveryOrder) {
  std::array<int, kParts> order = {kWorld, kBodies, kWater, kHydrodynamics};
  int orders = 0;
  do {
    for (bool remove_first : {false, true}) {
      SCOPED_TRACE(OrderName(order) + (remove_first ? ", removed first" : ""));
      Scene scene(5);  // a full group of four lanes and a partial one
      auto fleet = std::make_unique<HydrodynamicsFleet>(SphereModel(0.5, 1.05, 0.47), *scene.water);
      for (auto& body : scene.bodies) fleet->Add(body.get());
      scene.world->addAction(fleet.get());
      Step(*scene.world);
      std::vector<btRigidBody*> bodies;
      for (auto& body : scene.bodies) bodies.push_back(body.get());
      if (remove_first) {
        while (fleet->size() > 0) {
          btRigidBody* body = fleet->Remove(fleet->size() - 1);
          EXPECT_EQ(body, bodies[size_t(fleet->size())]);
          EXPECT_FALSE(body->getFlags() & BT_DISABLE_WORLD_GRAVITY);
          EXPECT_NEAR(body->getGravity().z(), -9.81, 1e-5);
        }
      }
      bool bodies_alive = true;
      for (int part : order) {
        btActionInterface* raw = fleet.get();
        scene.Destroy(part, raw, [&] { fleet.reset(); });
        if (part == kBodies) bodies_alive = false;
        if (part == kHydrodynamics && bodies_alive) {
          for (btRigidBody* body : bodies) {
            EXPECT_EQ(bool(body->getFlags() & BT_DISABLE_WORLD_GRAVITY), !remove_first);
          }
        }
      }
      ++orders;
    }
  } while (std::next_permutation(order.begin(), order.end()));
  EXPECT_EQ(orders, 48);
}

TEST(Lifetime, AReleasedActionDoesNothingAndSaysSo) {
  Scene scene(1);
  btRigidBody* body = scene.bodies[0].get();
  HydrodynamicsAction action(body, SphereModel(0.5, 1.05, 0.47), *scene.water);
  scene.world->addAction(&action);
  Step(*scene.world);
  const VehicleState before = action.state();
  EXPECT_EQ(action.Release(), body);
  EXPECT_EQ(action.Release(), nullptr);  // once only
  // Still in the world, it leaves the body to Bullet: a free fall from rest under 9.81 m/s².
  const double v0 = double(body->getLinearVelocity().z());
  Step(*scene.world);
  EXPECT_NEAR(double(body->getLinearVelocity().z()) - v0, -9.81 * 0.1, 1e-3);
  EXPECT_EQ(action.state().time, before.time);
  EXPECT_THROW(action.RefreshState(), std::logic_error);
  action.debugDraw(nullptr);
  scene.world->removeAction(&action);
  scene.world->removeRigidBody(body);
}

}  // namespace
}  // namespace avalon
