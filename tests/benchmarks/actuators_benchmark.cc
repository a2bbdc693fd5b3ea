// Speed of the actuators: a full DSRV update (hull terms, propulsor, four thrusters, ballast,
// trim) must take at most 2 µs. Run from a Release build.
#include <benchmark/benchmark.h>

#include <btBulletDynamicsCommon.h>

#include "avalon/actuators/ballast.h"
#include "avalon/actuators/propulsor.h"
#include "avalon/actuators/thruster.h"
#include "avalon/actuators/trim.h"
#include "avalon/docking/vehicle_rig.h"
#include "avalon/vehicle.h"

namespace avalon {
namespace {

// A DSRV underway with every actuator busy: propulsor swivelling, all thrusters running, the sea
// valve open and the pump on, mercury moving.
std::unique_ptr<VehicleRig> BusyDsrv() {
  auto rig = std::make_unique<VehicleRig>(LoadVehicle(AVALON_ASSETS_DIR "/vehicles/dsrv.toml"));
  AttachedVehicle& v = rig->vehicle();
  Vector6 nu = Vector6::Zero();
  nu << 1.5, 0.05, 0.02, 0.01, 0.01, 0.02;
  rig->SetVelocity(nu);
  auto& propulsor = v.Get<VectoredPropulsor>("propulsor");
  propulsor.SetRpm(180);
  propulsor.SetAzimuth(0.3);
  propulsor.SetElevation(-0.2);
  for (const char* name : {"fwd_vertical_thruster", "aft_vertical_thruster",
                           "fwd_transverse_thruster", "aft_transverse_thruster"})
    v.Get<Thruster>(name).SetToggle(+1);
  auto& ballast = v.Get<BallastTank>("ballast");
  ballast.OpenValve();
  ballast.SetPumpSpeed(0.5);
  v.Get<TrimSystem>("trim").SetForwardFraction(1.0);
  return rig;
}

// The hydrodynamics action's substep with the DSRV's effectors: what Bullet calls per substep.
void BM_DsrvFullUpdate(benchmark::State& state) {
  auto rig = BusyDsrv();
  HydrodynamicsAction& action = rig->action();
  const btScalar dt = btScalar(1.0 / 240.0);
  for (auto _ : state) {
    action.updateAction(&rig->world(), dt);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_DsrvFullUpdate);

// The actuators alone: the seven effectors stepped once.
void BM_DsrvEffectorsOnly(benchmark::State& state) {
  auto rig = BusyDsrv();
  HydrodynamicsAction& action = rig->action();
  EffectorOutput out;
  out.point_masses.reserve(16);
  const EffectorContext ctx{1.0 / 240.0, action.state(), rig->water()};
  for (auto _ : state) {
    out.wrench = Wrench{};
    out.point_masses.clear();
    for (int i = 0; i < action.effector_count(); ++i) action.effector(i).Step(ctx, &out);
    benchmark::DoNotOptimize(out.wrench);
  }
}
BENCHMARK(BM_DsrvEffectorsOnly);

// One thruster with the K_T(J) table.
void BM_ThrusterStep(benchmark::State& state) {
  auto rig = BusyDsrv();
  ThrusterSettings s;
  s.thrust_coefficient = {{}, {0.0, 0.4, 0.8, 1.2}, {0.45, 0.35, 0.2, 0.0}};
  s.torque_coefficient = {{}, {0.0, 0.4, 0.8, 1.2}, {0.06, 0.05, 0.035, 0.01}};
  Thruster thruster(s);
  thruster.SetRpm(1200);
  EffectorOutput out;
  const EffectorContext ctx{1.0 / 240.0, rig->action().state(), rig->water()};
  for (auto _ : state) {
    out.wrench = Wrench{};
    thruster.Step(ctx, &out);
    benchmark::DoNotOptimize(out.wrench);
  }
}
BENCHMARK(BM_ThrusterStep);

// A whole Bullet substep of the DSRV (world, collision, action).
void BM_DsrvBulletStep(benchmark::State& state) {
  auto rig = BusyDsrv();
  for (auto _ : state) rig->Step(1.0 / 240.0);
}
BENCHMARK(BM_DsrvBulletStep);

}  // namespace
}  // namespace avalon

BENCHMARK_MAIN();
