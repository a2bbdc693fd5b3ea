// The Bullet contract of the hydrodynamics action: what it does to the body it takes over.
#include "avalon/hydrodynamics_action.h"

#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "avalon/coefficients.h"
#include "avalon/effector.h"
#include "avalon/vehicle_file.h"
#include "internal/compiled_model.h"
#include "support/models.h"
#include "support/test_world.h"

namespace avalon {
namespace {

using testing::kPi;
using testing::kRho;
using testing::SphereModel;
using testing::TestWorld;

TEST(HydrodynamicsAction, TakesOverGravityDampingGyroscopeAndSleep) {
  TestWorld world;
  auto& action = world.AddVehicle(SphereModel(0.5, 1.1, 0.47), Vector3(0, 0, 20));
  btRigidBody* body = action.body();
  EXPECT_TRUE(body->getFlags() & BT_DISABLE_WORLD_GRAVITY);
  EXPECT_EQ(body->getGravity(), btVector3(0, 0, 0));
  EXPECT_EQ(body->getLinearDamping(), btScalar(0));
  EXPECT_EQ(body->getAngularDamping(), btScalar(0));
  EXPECT_FALSE(body->getFlags() & BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
  EXPECT_EQ(body->getActivationState(), DISABLE_DEACTIVATION);
  // Bullet holds the dry mass plus the absorbed added mass (the mean of a sphere's is its own).
  const double m = action.model().mass.mass;
  EXPECT_NEAR(1.0 / body->getInvMass(), m + 2.0 / 3.0 * kPi * kRho * 0.125, 1e-3 * m);
}

TEST(HydrodynamicsAction, GivesGravityBackWhenReleased) {
  TestWorld world;
  btSphereShape shape(0.5);
  btRigidBody body(btRigidBody::btRigidBodyConstructionInfo(100, nullptr, &shape));
  world.world().addRigidBody(&body);
  {
    HydrodynamicsAction action(&body, SphereModel(0.5, 1.0, 0.0), world.water());
    EXPECT_EQ(body.getGravity(), btVector3(0, 0, 0));
    EXPECT_EQ(action.Release(), &body);
  }
  EXPECT_FALSE(body.getFlags() & BT_DISABLE_WORLD_GRAVITY);
  EXPECT_NEAR(body.getGravity().length(), 9.81, 1e-5);
  world.world().removeRigidBody(&body);
}

TEST(HydrodynamicsAction, RejectsStaticBodiesAndNonFiniteControls) {
  TestWorld world;
  btSphereShape shape(0.5);
  btRigidBody fixed(btRigidBody::btRigidBodyConstructionInfo(0, nullptr, &shape));
  EXPECT_THROW(HydrodynamicsAction(&fixed, SphereModel(0.5, 1.0, 0.0), world.water()),
               std::invalid_argument);
  EXPECT_THROW(HydrodynamicsAction(nullptr, SphereModel(0.5, 1.0, 0.0), world.water()),
               std::invalid_argument);
  auto& action = world.AddVehicle(SphereModel(0.5, 1.0, 0.0), Vector3(0, 0, 20));
  EXPECT_THROW(action.SetControl(kRudder, std::nan("")), std::invalid_argument);
}

TEST(HydrodynamicsAction, WakesASleepingBodySoTheCurrentMovesIt) {
  WaterSettings water;
  water.current.velocity_ned = Vector3(0, 0.3, 0);
  TestWorld world({}, water);
  auto& action = world.AddVehicle(SphereModel(0.5, 1.0, 0.47), Vector3(0, 0, 20));
  action.body()->setActivationState(ISLAND_SLEEPING);
  world.Run(2.0);
  EXPECT_GT(action.state().nu[kSway], 0.01);
}

TEST(HydrodynamicsAction, BulletDampingDoesNotDoubleTheDrag) {
  // A user's body may come with Bullet damping set; the action removes it, so a sphere with no
  // drag terms keeps its speed (the drag laws themselves are checked in
  // physics_validation_test.cc).
  TestWorld world;
  btSphereShape shape(0.5);
  btDefaultMotionState motion(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, -20)));
  btRigidBody body(btRigidBody::btRigidBodyConstructionInfo(100, &motion, &shape));
  body.setDamping(0.5, 0.5);
  world.world().addRigidBody(&body);
  HydrodynamicsAction action(&body, SphereModel(0.5, 1.0, 0.0), world.water());
  world.world().addAction(&action);
  EXPECT_EQ(body.getLinearDamping(), btScalar(0));
  EXPECT_EQ(body.getAngularDamping(), btScalar(0));
  Vector6 nu = Vector6::Zero();
  nu[kSurge] = 1.0;
  world.SetBodyVelocity(action, nu);
  world.Run(10.0);
  EXPECT_NEAR(action.state().nu[kSurge], 1.0, 1e-5);
  world.world().removeAction(&action);
  world.world().removeRigidBody(&body);
}

TEST(HydrodynamicsAction, PayloadAddsWeightAtItsPosition) {
  // 50 kg taken aboard a neutral 1 m sphere: it starts sinking at 50 g / (m + 50 + m_a).
  TestWorld world;
  const VehicleModel model = SphereModel(0.5, 1.0, 0.0);
  auto& action = world.AddVehicle(model, Vector3(0, 0, 20));
  action.AddEffector(std::make_unique<Payload>("people", 50.0, Vector3::Zero()));
  const double dt = 1.0 / 240.0;
  world.Run(dt, dt);
  const double expected = 50.0 * 9.81 / (model.mass.mass + 50.0 + model.added_mass.matrix(2, 2));
  EXPECT_NEAR(action.state().nu[kHeave] / dt, expected, 1e-3 * expected);
  EXPECT_NEAR(action.state().mass, model.mass.mass + 50.0, 1e-9);
}

TEST(HydrodynamicsAction, SphereHullSurfacesAndFloatsAtArchimedesDraft) {
  // A sphere of half the water's density floats with half its volume submerged: centre at the
  // surface (the cap formula is exact).
  TestWorld world;
  VehicleModel model = SphereModel(0.5, 0.5, 0.47);
  auto& action = world.AddVehicle(model, Vector3(0, 0, 3));
  action.SetHull(std::make_unique<SphereHull>(0.5, Vector3::Zero()));
  world.Run(120.0);
  EXPECT_NEAR(action.state().depth, 0.0, 0.01);
  EXPECT_NEAR(action.state().wetted_fraction, 0.5, 0.01);
}

TEST(HydrodynamicsAction, ActionsOfOneModelInOneWaterShareOneCompiledModel) {
  // The sharing that keeps a thousand actions' data in cache (docs/integration.md): one compiled
  // model per model and water, a new one for any change of either.
  const VehicleModel model = SphereModel(0.5, 1.0, 0.3);
  const Water water({}, Vector3(0, 0, -9.81));
  const auto shared = internal::SharedModelFor(model, water);
  EXPECT_EQ(internal::SharedModelFor(model, water), shared);
  VehicleModel heavier = model;
  heavier.mass.mass = std::nextafter(model.mass.mass, 2 * model.mass.mass);
  EXPECT_NE(internal::SharedModelFor(heavier, water), shared);
  VehicleModel renamed_term = model;
  ASSERT_FALSE(renamed_term.terms.empty());
  renamed_term.terms[0].name += "'";
  EXPECT_NE(internal::SharedModelFor(renamed_term, water), shared);
  const Water other_water({}, Vector3(0, 0, -9.81));
  EXPECT_NE(internal::SharedModelFor(model, other_water), shared);
}

TEST(HydrodynamicsAction, ActionsSharingAModelMoveAsEachWouldAlone) {
  // Three actions of one model in one world: one plain, one carrying a payload, one on a hull
  // that breaks the surface (the last two step with constants of their own). Each moves bit for
  // bit as the same action alone in its own world: sharing the compiled model changes nothing.
  // Half the water's density, so that the third floats in the surface.
  const VehicleModel model = SphereModel(0.5, 0.5, 0.3);
  const Vector3 start[3] = {Vector3(0, 0, 20), Vector3(5, 0, 20), Vector3(0, 5, 0.2)};
  auto customise = [](int i, HydrodynamicsAction& a) {
    if (i == 1) a.AddEffector(std::make_unique<Payload>("people", 50.0, Vector3(0.1, 0, 0)));
    if (i == 2) a.SetHull(std::make_unique<SphereHull>(0.5, Vector3::Zero()));
    a.SetControl(kRudder, 0.1 * i);
  };
  Vector6 nu;
  nu << 0.5, 0.1, -0.05, 0.02, 0.01, 0.1;
  TestWorld together;
  HydrodynamicsAction* shared[3];
  for (int i = 0; i < 3; ++i) {
    shared[i] = &together.AddVehicle(model, start[i]);
    customise(i, *shared[i]);
    together.SetBodyVelocity(*shared[i], nu);
  }
  together.Run(2.0);
  for (int i = 0; i < 3; ++i) {
    TestWorld alone;
    HydrodynamicsAction& a = alone.AddVehicle(model, start[i]);
    customise(i, a);
    alone.SetBodyVelocity(a, nu);
    alone.Run(2.0);
    const VehicleState &s = shared[i]->state(), &t = a.state();
    for (int j = 0; j < 3; ++j) EXPECT_EQ(s.p_WoO_W[j], t.p_WoO_W[j]) << "vehicle " << i;
    for (int j = 0; j < 6; ++j) EXPECT_EQ(s.nu_r[j], t.nu_r[j]) << "vehicle " << i;
    EXPECT_EQ(s.mass, t.mass) << "vehicle " << i;
    EXPECT_EQ(s.wetted_fraction, t.wetted_fraction) << "vehicle " << i;
  }
  EXPECT_LT(shared[2]->state().wetted_fraction, 1.0);  // the third did break the surface
  EXPECT_GT(shared[1]->state().mass, model.mass.mass);
}

TEST(HydrodynamicsAction, WrenchesStayThoseOfTheLastSubstep) {
  // The diagnostics are evaluated on demand: a control or velocity changed after the substep
  // must not leak into them.
  VehicleModel model = testing::SpheroidModel(1.6, 0.19);
  for (const char* name : {"Yv|v|", "Nr|r|", "Yuudr", "Nuudr"}) {
    ParsedCoefficient p;
    std::string error;
    ASSERT_TRUE(ParseCoefficientName(name, &p, &error)) << error;
    p.term.coefficient = -20.0;
    model.terms.push_back(p.term);
  }
  auto step = [&](bool meddle) {
    TestWorld world;
    auto& action = world.AddVehicle(model, Vector3(0, 0, 20));
    Vector6 nu;
    nu << 1.5, 0.2, 0.0, 0.0, 0.0, 0.1;
    world.SetBodyVelocity(action, nu);
    action.SetControl(kRudder, 0.1);
    world.Run(1.0 / 240.0);
    if (meddle) {
      action.SetControl(kRudder, -0.3);
      world.SetBodyVelocity(action, -nu);
      action.RefreshState();
    }
    return action.wrenches();
  };
  const WrenchBreakdown read_at_once = step(false);
  const WrenchBreakdown read_later = step(true);
  EXPECT_GT(read_at_once.damping.force.norm(), 1.0);
  EXPECT_EQ(read_later.damping.force, read_at_once.damping.force);
  EXPECT_EQ(read_later.damping.moment, read_at_once.damping.moment);
  EXPECT_EQ(read_later.added_mass_coriolis.moment, read_at_once.added_mass_coriolis.moment);
  EXPECT_EQ(read_later.rigid_body_coriolis.force, read_at_once.rigid_body_coriolis.force);
  EXPECT_EQ(read_later.added_mass_inertia.force, read_at_once.added_mass_inertia.force);
}

TEST(HydrodynamicsAction, RemusRudderForceReversesAstern) {
  // REMUS 100's short-form fin terms (Yuudr, Nuudr) at ±1.5 m/s with 0.1 rad of rudder: the sway
  // force and yaw moment of the fin change sign astern (lift goes with u|u|). Everything else in
  // the damping is odd in ν too, so the whole damping wrench flips; the check is on the sign.
  const VehicleModel model =
      LoadVehicleModel(std::string(AVALON_ASSETS_DIR) + "/vehicles/remus100.toml");
  auto fin_wrench = [&](double u) {
    TestWorld world;
    auto& action = world.AddVehicle(model, Vector3(0, 0, 20));
    Vector6 nu = Vector6::Zero();
    nu[kSurge] = u;
    world.SetBodyVelocity(action, nu);
    action.SetControl(kRudder, 0.1);
    world.Run(1.0 / 240.0);
    return action.wrenches().damping;
  };
  const Wrench ahead = fin_wrench(1.5), astern = fin_wrench(-1.5);
  ASSERT_GT(std::abs(ahead.force.y()), 1.0);
  EXPECT_LT(ahead.force.y() * astern.force.y(), 0.0);
  EXPECT_LT(ahead.moment.z() * astern.moment.z(), 0.0);
  // One substep from the same speed: magnitudes agree to the change of velocity over it, < 2 %.
  EXPECT_NEAR(astern.force.y(), -ahead.force.y(), 0.02 * std::abs(ahead.force.y()));
}

TEST(HydrodynamicsAction, ReportsARunawayInsteadOfSilentNonsense) {
  // NPS AUV II with xuu's sign flipped, deliberately allowed: X = +½ρL²·3.85e-3·u|u| drives the
  // vehicle to a blow-up in finite time (u̇ ∝ u²). The state carries a fault once the speed
  // passes the model's declared max_speed, with the time and the speed it was seen at.
  std::ifstream in(std::string(AVALON_ASSETS_DIR) + "/vehicles/nps_auv2.toml");
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  text.replace(text.find("xuu = -3.85e-3"), 14, "xuu = +3.85e-3");
  text.replace(text.find("[vehicle]\n"), 10,
               "[vehicle]\nallow_negative_damping = true\nmax_speed = 20.0\n");
  const VehicleModel model = ParseVehicleModel(text, "typo.toml");
  TestWorld world;
  auto& action = world.AddVehicle(model, Vector3(0, 0, 50));
  Vector6 nu = Vector6::Zero();
  nu[kSurge] = 2.0;
  world.SetBodyVelocity(action, nu);
  world.Run(1.0);
  EXPECT_EQ(action.state().fault, StateFault::kNone);
  for (int i = 0; i < 600 && action.state().fault == StateFault::kNone; ++i)
    world.Run(0.5, 1.0 / 60);
  const VehicleState& s = action.state();
  ASSERT_EQ(s.fault, StateFault::kSpeed) << StateFaultName(s.fault);
  EXPECT_GT(s.fault_value, 20.0);
  EXPECT_LT(s.fault_value, 30.0);  // seen within a substep of crossing, not at 32 km/s
  EXPECT_GT(s.fault_time, 1.0);
  // The correct sign never trips it.
  TestWorld calm;
  auto& good =
      calm.AddVehicle(LoadVehicleModel(std::string(AVALON_ASSETS_DIR) + "/vehicles/nps_auv2.toml"),
                      Vector3(0, 0, 50));
  calm.SetBodyVelocity(good, nu);
  calm.Run(60.0, 1.0 / 60);
  EXPECT_EQ(good.state().fault, StateFault::kNone);
  EXPECT_LT(good.state().SpeedThroughWater(), 2.0);
}

}  // namespace
}  // namespace avalon
