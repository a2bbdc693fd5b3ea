// Mass changes against Newton: a transfer inside the vehicle conserves its momentum, water taken
// in from the sea arrives at rest (the vehicle feels −ṁ·v_r at the tank), water pumped out leaves
// with the vehicle. Velocities travel in double through the action's shadow, so the tolerances are
// the same in both precisions.
#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "avalon/actuators/ballast.h"
#include "avalon/actuators/trim.h"
#include "avalon/hydrodynamics_action.h"
#include "avalon/vehicle_file.h"
#include "support/models.h"
#include "support/test_world.h"

namespace avalon {
namespace {

using testing::TestWorld;

// Linear momentum of body and entrained water in W, R_WS (M ν_r)_lin, in still water.
Vector3 LinearMomentum_W(const HydrodynamicsAction& action) {
  const Vector6 p_S = action.mass_matrix() * action.state().nu_r;
  return action.state().R_WS * p_S.head<3>();
}

// A trim system of `mass` between `first` and `second` on the DSRV's dry body, its whole liquid
// moved to `first` in one substep.
void ExpectTrimTransferKeepsLinearMomentum(const Vector3& first, const Vector3& second,
                                           double mass) {
  // The DSRV without damping, neutrally buoyant with the buoyancy at the mean CG, tumbling and
  // moving: a free body. Half the liquid goes to the first tank in one substep, moving the CG by
  // more than 0.2 m. No outside force acts, so p = m(v_O + ω × r_g) + p_A must not change; keeping
  // ν instead would change it by m ω × Δr_g (a few % of p). The substep is 1 ns so
  // that the weight–buoyancy couple and the rotation over it change p by < 1e-12 of itself: what
  // is left is the transfer. Tolerance 1e-9 of |p|.
  VehicleModel model = LoadVehicleModel(std::string(AVALON_ASSETS_DIR) + "/vehicles/dsrv.toml");
  model.terms.clear();
  model.cross_flow.stations.clear();
  TrimSystemSettings trim_settings;
  trim_settings.forward_position = first;
  trim_settings.aft_position = second;
  trim_settings.mass = mass;
  trim_settings.max_transfer_rate = 1e15;  // the whole transfer in one substep
  const double total = model.mass.mass + trim_settings.mass;
  model.hydrostatics.displaced_volume = total / testing::kRho;
  model.hydrostatics.center_of_buoyancy = (model.mass.mass * model.mass.center_of_gravity +
                                           trim_settings.mass * 0.5 * (first + second)) /
                                          total;

  TestWorld world;
  auto& action = world.AddVehicle(model, Vector3(0, 0, 100), {}, 3.0);
  auto& trim = *action.AddEffector(std::make_unique<TrimSystem>(trim_settings));
  Vector6 nu;
  nu << 1.0, 0.2, -0.1, 0.05, 0.1, 0.3;
  world.SetBodyVelocity(action, nu);
  const double dt = 1e-9;
  world.Run(dt, dt);  // the first substep establishes the payloads
  const Vector3 before = LinearMomentum_W(action);
  const Vector3 cg_before = action.state().center_of_gravity;
  trim.SetForwardFraction(1.0);
  world.Run(dt, dt);
  ASSERT_EQ(trim.forward_fraction(), 1.0);
  ASSERT_GT((action.state().center_of_gravity - cg_before).norm(), 0.2);
  const Vector3 after = LinearMomentum_W(action);
  EXPECT_LT((after - before).norm(), 1e-9 * before.norm())
      << "before " << before.transpose() << ", after " << after.transpose();
  // The angular velocity took up the change: the body turns about its new CG.
  EXPECT_GT((action.state().nu_r.tail<3>() - nu.tail<3>()).norm(), 1e-3);
}

TEST(MassChange, TrimTransferOnAFreeFloatingDsrvKeepsItsLinearMomentum) {
  // The fore-and-aft system (dsrv.toml, "trim"): 750 kg moved 12 m forward, the CG 0.29 m.
  ExpectTrimTransferKeepsLinearMomentum(Vector3(6.0, 0.0, 0.9), Vector3(-6.0, 0.0, 0.9), 1500.0);
}

TEST(MassChange, ListTransferOnAFreeFloatingDsrvKeepsItsLinearMomentum) {
  // The athwartships system (dsrv.toml, "list"): 2500 kg moved 3.2 m to starboard, the CG 0.23 m.
  ExpectTrimTransferKeepsLinearMomentum(Vector3(0.0, 1.6, 0.6), Vector3(0.0, -1.6, 0.6), 5000.0);
}

// A neutral sphere of 0.5 m without drag, a tank at its centre: nothing but the flooding acts on
// the horizontal motion. The sphere's Munk moment is zero, so C_A is left out (exact for it).
struct FloodingSphere {
  explicit FloodingSphere(double capacity) {
    VehicleModel model = testing::SphereModel(0.5, 1.0, 0.0);
    model.added_mass.coriolis = false;
    action = &world.AddVehicle(model, Vector3(0, 0, 50));
    BallastTankSettings s;
    s.position = Vector3::Zero();
    s.capacity = capacity;
    s.initial_volume = 0;
    s.valve_area = 1e-3;  // 0.019 m³/s at 50 m
    s.pump_max_flow = 0.01;
    tank = action->AddEffector(std::make_unique<BallastTank>(s));
    Vector6 nu = Vector6::Zero();
    nu[kSurge] = 2.0;
    world.SetBodyVelocity(*action, nu);
    world.Run(kDt, kDt);
  }
  double HorizontalMomentum() const {
    return action->mass_matrix()(0, 0) * action->state().nu_r.head<2>().norm();
  }
  double HorizontalKineticEnergy() const {
    const double u = action->state().nu_r.head<2>().norm();
    return 0.5 * action->mass_matrix()(0, 0) * u * u;
  }
  static constexpr double kDt = 1.0 / 240.0;
  TestWorld world;
  HydrodynamicsAction* action = nullptr;
  BallastTank* tank = nullptr;
};

TEST(MassChange, FloodingWaterArrivesAtRestAndNeverRaisesKineticEnergy) {
  // Sea water enters at rest and is carried at the sphere's speed: (M11 + ρV(t))·u(t) stays
  // M11·u0 (the reaction −ṁ·u at the tank), and the horizontal kinetic energy P²/2M falls.
  // Keeping u instead would raise it by ½ρV·u² (41 J for the 0.05 m³ here).
  FloodingSphere sphere(0.05);
  const double p0 = sphere.HorizontalMomentum();
  double energy = sphere.HorizontalKineticEnergy();
  const double energy0 = energy;
  bool never_rises = true;
  sphere.tank->OpenValve();
  for (int i = 0; i < int(4.0 / FloodingSphere::kDt); ++i) {
    sphere.world.Run(FloodingSphere::kDt, FloodingSphere::kDt);
    const double e = sphere.HorizontalKineticEnergy();
    never_rises = never_rises && e <= energy * (1 + 1e-12);
    energy = e;
    ASSERT_NEAR(sphere.HorizontalMomentum(), p0, 1e-9 * p0) << "t " << i * FloodingSphere::kDt;
  }
  EXPECT_TRUE(never_rises);
  EXPECT_NEAR(sphere.tank->volume(), 0.05, 1e-12);  // full
  const double m0 = sphere.action->mass_matrix()(0, 0) - 1025.0 * 0.05;
  EXPECT_NEAR(energy, energy0 * m0 / (m0 + 1025.0 * 0.05), 1e-9 * energy0);
}

TEST(MassChange, PumpedOutWaterLeavesWithTheVehicle) {
  // Water pumped out carries its own momentum away: the speed stays (the discharge's own jet is
  // not modelled), to rounding.
  FloodingSphere sphere(0.05);
  sphere.tank->SetVolume(0.05);
  sphere.world.Run(FloodingSphere::kDt, FloodingSphere::kDt);
  const double u0 = sphere.action->state().nu_r.head<2>().norm();
  sphere.tank->StartPump();
  sphere.world.Run(2.0, FloodingSphere::kDt);
  EXPECT_LT(sphere.tank->volume(), 0.05 - 0.015);
  EXPECT_NEAR(sphere.action->state().nu_r.head<2>().norm(), u0, 1e-12 * u0);
}

}  // namespace
}  // namespace avalon
