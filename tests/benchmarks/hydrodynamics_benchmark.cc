// Speed of the hydrodynamics action (issue "Hydrodynamics action", Speed). Run from a Release
// build: build/tests/avalon_core_benchmarks.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include "avalon/added_mass.h"
#include "avalon/coefficients.h"
#include "avalon/hydrodynamics_action.h"
#include "avalon/hydrodynamics_fleet.h"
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

// 1000 REMUS 100 spread over a grid, free swimming (no contacts: Bullet has least to do) or each
// resting on a seabed plane (one contact manifold each, as in a docking or landing scene); with
// no hydrodynamics, an action per vehicle, or one HydrodynamicsFleet (on the best instruction set,
// or at the baseline: SSE2 on x86-64).
enum class Hydrodynamics { kNone = 0, kActions = 1, kFleet = 2, kFleetBaseline = 3 };

class FleetWorld {
 public:
  FleetWorld(Hydrodynamics hydrodynamics, bool on_seabed)
      : world_(&dispatcher_, &broadphase_, &solver_, &config_),
        seabed_(btRigidBody::btRigidBodyConstructionInfo(0, nullptr, &seabed_shape_)),
        on_seabed_(on_seabed) {
    // Without the action, a free-swimming body cruises without gravity, as a neutrally buoyant
    // vehicle does; on the seabed it rests under gravity, as a heavy vehicle does.
    const bool with_hydrodynamics = hydrodynamics != Hydrodynamics::kNone;
    const bool gravity = on_seabed || with_hydrodynamics;
    world_.setGravity(btVector3(0, 0, gravity ? btScalar(-9.81) : btScalar(0)));
    water_ = std::make_unique<Water>(WaterSettings{}, Vector3(0, 0, -9.81));
    VehicleModel model = Remus100();
    if (on_seabed) model.mass.mass *= 1.05;  // negatively buoyant: it stays on the seabed
    if (on_seabed) world_.addRigidBody(&seabed_);
    if (hydrodynamics == Hydrodynamics::kFleet || hydrodynamics == Hydrodynamics::kFleetBaseline) {
      fleet_ = std::make_unique<HydrodynamicsFleet>(
          model, *water_,
          hydrodynamics == Hydrodynamics::kFleet ? HydrodynamicsFleet::InstructionSet::kBest
                                                 : HydrodynamicsFleet::InstructionSet::kBaseline);
      world_.addAction(fleet_.get());
    }
    for (int i = 0; i < kVehicles; ++i) {
      btTransform X;
      X.setIdentity();
      X.setOrigin(btVector3(btScalar(4 * (i % 32)), btScalar(4 * (i / 32)),
                            btScalar(on_seabed ? -30 + 0.094 : -20)));
      btVector3 inertia;
      shape_.calculateLocalInertia(30, inertia);
      bodies_.push_back(std::make_unique<btRigidBody>(
          btRigidBody::btRigidBodyConstructionInfo(30, nullptr, &shape_, inertia)));
      bodies_.back()->setWorldTransform(X);
      if (!on_seabed) bodies_.back()->setLinearVelocity(btVector3(0.5, 0.1, 0));
      bodies_.back()->setActivationState(DISABLE_DEACTIVATION);
      world_.addRigidBody(bodies_.back().get());
      if (fleet_) fleet_->Add(bodies_.back().get());
      if (hydrodynamics == Hydrodynamics::kActions) {
        actions_.push_back(
            std::make_unique<HydrodynamicsAction>(bodies_.back().get(), model, *water_));
        world_.addAction(actions_.back().get());
      }
    }
  }
  ~FleetWorld() {
    for (auto& a : actions_) world_.removeAction(a.get());
    if (fleet_) world_.removeAction(fleet_.get());
    for (auto& b : bodies_) world_.removeRigidBody(b.get());
    if (on_seabed_) world_.removeRigidBody(&seabed_);
  }
  static constexpr btScalar kDt = btScalar(1.0 / 240.0);
  void Step() { world_.stepSimulation(kDt, 1, kDt); }
  void UpdateActions() {
    for (auto& a : actions_) a->updateAction(&world_, kDt);
    if (fleet_) fleet_->updateAction(&world_, kDt);
  }

 private:
  static constexpr int kVehicles = 1000;
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_{&config_};
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btDiscreteDynamicsWorld world_;
  std::unique_ptr<Water> water_;
  btCapsuleShapeX shape_{0.095, 1.4};
  btStaticPlaneShape seabed_shape_{btVector3(0, 0, 1), btScalar(-30)};
  btRigidBody seabed_;
  bool on_seabed_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::vector<std::unique_ptr<HydrodynamicsAction>> actions_;
  std::unique_ptr<HydrodynamicsFleet> fleet_;
};

// The world's step with and without the hydrodynamics. Arg 0: hydrodynamics none (0), an action
// per vehicle (1), a fleet (2), a fleet at the baseline instruction set (3); arg 1: free swimming /
// on the seabed.
void BM_WorldStep(benchmark::State& state) {
  FleetWorld fleet(Hydrodynamics(state.range(0)), state.range(1) != 0);
  for (int i = 0; i < 240; ++i) fleet.Step();  // settle: contacts made, velocities steady
  for (auto _ : state) fleet.Step();
}
BENCHMARK(BM_WorldStep)
    ->ArgsProduct({{0, 1, 2, 3}, {0, 1}})
    ->ArgNames({"hydrodynamics", "seabed"})
    ->Unit(benchmark::kMicrosecond);

// The hydrodynamics alone in the same world: the 1000 actions' updates (arg 0 = 1), or the fleet's
// update (2; 3 at the baseline instruction set), of one step, on the settled fleet. Its share of
// the step is this over the BM_WorldStep of the same scene and hydrodynamics.
void BM_WorldHydrodynamicsOnly(benchmark::State& state) {
  FleetWorld fleet(Hydrodynamics(state.range(0)), state.range(1) != 0);
  for (int i = 0; i < 240; ++i) fleet.Step();
  for (auto _ : state) fleet.UpdateActions();
}
BENCHMARK(BM_WorldHydrodynamicsOnly)
    ->ArgsProduct({{1, 2, 3}, {0, 1}})
    ->ArgNames({"hydrodynamics", "seabed"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace avalon

BENCHMARK_MAIN();
