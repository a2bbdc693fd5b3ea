// Speed of the hydrodynamics action (issue "Hydrodynamics action", Speed). Run from a Release
// build: build/tests/avalon_core_benchmarks.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include "avalon/added_mass.h"
#include "avalon/coefficients.h"
#include "avalon/hydrodynamics_action.h"
#include "avalon/vehicle_file.h"
#include "avalon/water.h"
#include "support/models.h"
#include "support/test_world.h"

namespace avalon {
namespace {

// The coefficient-based vehicle of the issue: REMUS 100 as Prestero (2001) published it — 6×6
// added mass with its couplings, 40 coefficient terms (assets/vehicles/remus100.toml).
VehicleModel Remus100() {
  return LoadVehicleModel(std::string(AVALON_ASSETS_DIR) + "/vehicles/remus100.toml");
}

// A heavier case: the added mass about a point away from the CG, computed C_A, 18 terms and 15
// cross-flow stations (Zehner's strip drag).
VehicleModel StripTheoryVehicle() {
  VehicleModel model = testing::SpheroidModel(1.6, 0.19, 0.02);
  model.mass.center_of_gravity = Vector3(0.05, 0.0, 0.02);
  model.added_mass.reference_point = Vector3(-0.3, 0.0, 0.0);
  model.added_mass.matrix = ProlateSpheroidAddedMass(1.6, 0.19, 1025.0);
  model.added_mass.matrix(1, 5) = model.added_mass.matrix(5, 1) = 1.93;
  model.added_mass.matrix(2, 4) = model.added_mass.matrix(4, 2) = -1.93;
  for (const char* name :
       {"Xu|u|", "Yv|v|", "Zw|w|", "Kp|p|", "Mq|q|", "Nr|r|", "Yuv", "Zuw", "Muw", "Nuv", "Yur",
        "Zuq", "Muq", "Nur", "Yuudr", "Zuuds", "Muuds", "Nuudr"}) {
    ParsedCoefficient p;
    std::string error;
    ParseCoefficientName(name, &p, &error);
    p.term.coefficient = -1.0;
    model.terms.push_back(p.term);
  }
  for (int i = 0; i < 15; ++i) {
    const double x = -0.8 + 1.6 * i / 14.0;
    const double r = 0.095 * std::sqrt(std::max(0.0, 1.0 - x * x / 0.64));
    model.cross_flow.stations.push_back({x, 2 * r, 2 * r});
  }
  return model;
}

void ActionUpdate(benchmark::State& state, const VehicleModel& model) {
  testing::TestWorld world;
  auto& action = world.AddVehicle(model, Vector3(0, 0, 20));
  Vector6 nu;
  nu << 1.5, 0.1, 0.05, 0.1, 0.05, 0.2;
  world.SetBodyVelocity(action, nu);
  btDynamicsWorld* w = &world.world();
  for (auto _ : state) {
    action.updateAction(w, btScalar(1.0 / 240.0));
    benchmark::ClobberMemory();
  }
}
void BM_ActionUpdate_Remus100(benchmark::State& state) { ActionUpdate(state, Remus100()); }
void BM_ActionUpdate_StripTheory(benchmark::State& state) {
  ActionUpdate(state, StripTheoryVehicle());
}
BENCHMARK(BM_ActionUpdate_Remus100);
BENCHMARK(BM_ActionUpdate_StripTheory);

// 1000 vehicles spread over a grid: the world's step with and without the hydrodynamics, so the
// share of hydrodynamics in the step is the difference over the total. Arg 0: hydrodynamics off/on;
// arg 1: 0 = free swimming (no contacts, Bullet has least to do), 1 = every vehicle resting on a
// seabed plane (one contact manifold each, as in a docking or landing scene).
void BM_WorldStep(benchmark::State& state) {
  const bool with_hydrodynamics = state.range(0) != 0;
  const bool on_seabed = state.range(1) != 0;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, 0, -9.81));
  Water water({}, ToEigen(world.getGravity()));
  VehicleModel model = Remus100();
  if (on_seabed) model.mass.mass *= 1.05;  // negatively buoyant: it stays on the seabed
  btCapsuleShapeX shape(0.095, 1.4);
  btStaticPlaneShape seabed_shape(btVector3(0, 0, 1), btScalar(-30));
  btRigidBody seabed(btRigidBody::btRigidBodyConstructionInfo(0, nullptr, &seabed_shape));
  if (on_seabed) world.addRigidBody(&seabed);
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<std::unique_ptr<HydrodynamicsAction>> actions;
  for (int i = 0; i < 1000; ++i) {
    btTransform X;
    X.setIdentity();
    X.setOrigin(btVector3(btScalar(4 * (i % 32)), btScalar(4 * (i / 32)),
                          btScalar(on_seabed ? -30 + 0.094 : -20)));
    btVector3 inertia;
    shape.calculateLocalInertia(30, inertia);
    bodies.push_back(std::make_unique<btRigidBody>(
        btRigidBody::btRigidBodyConstructionInfo(30, nullptr, &shape, inertia)));
    bodies.back()->setWorldTransform(X);
    if (!on_seabed) bodies.back()->setLinearVelocity(btVector3(0.5, 0.1, 0));
    bodies.back()->setActivationState(DISABLE_DEACTIVATION);
    world.addRigidBody(bodies.back().get());
    if (with_hydrodynamics) {
      actions.push_back(std::make_unique<HydrodynamicsAction>(bodies.back().get(), model, water));
      world.addAction(actions.back().get());
    }
  }
  for (auto _ : state) world.stepSimulation(btScalar(1.0 / 240.0), 1, btScalar(1.0 / 240.0));
  for (auto& a : actions) world.removeAction(a.get());
  for (auto& b : bodies) world.removeRigidBody(b.get());
  if (on_seabed) world.removeRigidBody(&seabed);
}
BENCHMARK(BM_WorldStep)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"hydrodynamics", "seabed"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace avalon

BENCHMARK_MAIN();
