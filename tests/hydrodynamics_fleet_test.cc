// HydrodynamicsFleet: each vehicle of a fleet moves exactly as it would under its own
// HydrodynamicsAction (the oracle: the action, validated against nature in
// physics_validation_test.cc), bit for bit, on both instruction sets; and the fleet's own contract.
#include "avalon/hydrodynamics_fleet.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <LinearMath/btIDebugDraw.h>
#include <gtest/gtest.h>

#include "avalon/effector.h"
#include "avalon/frames.h"
#include "avalon/hydrodynamics_action.h"
#include "avalon/vehicle_file.h"
#include "support/models.h"
#include "support/test_world.h"

namespace avalon {
namespace {

using testing::TestWorld;

VehicleModel Asset(const std::string& name) {
  return LoadVehicleModel(std::string(AVALON_ASSETS_DIR) + "/vehicles/" + name + ".toml");
}

// The wrench an action's effector adds, as a fleet's SetWrench holds it.
class ConstantWrench final : public Effector {
 public:
  explicit ConstantWrench(const Wrench& wrench) : wrench_(wrench) {}
  std::string_view name() const override { return "constant_wrench"; }
  void Step(const EffectorContext&, EffectorOutput* out) override { out->wrench += wrench_; }

 private:
  Wrench wrench_;
};

struct FleetCase {
  std::string name;
  VehicleModel model;
};

// A current with a depth profile and a Gauss-Markov variation, so every vehicle sees its own.
WaterSettings StirredWater() {
  WaterSettings w;
  w.current.profile = {{0.0, Vector3(0.4, 0.1, 0.0)}, {60.0, Vector3(-0.1, 0.2, 0.02)}};
  w.current.variation.enabled = true;
  w.current.variation.sigma_ned = Vector3(0.05, 0.05, 0.01);
  w.current.variation.time_constant = 20.0;
  return w;
}

// The same vehicles in two worlds: world `actions` gives each its own action, world `fleet`
// puts them all in one fleet.
class TwinWorlds {
 public:
  TwinWorlds(const VehicleModel& model, int count, HydrodynamicsFleet::InstructionSet set)
      : actions_(testing::WorldFrame{}, StirredWater()),
        fleet_world_(testing::WorldFrame{}, StirredWater()) {
    fleet_ = std::make_unique<HydrodynamicsFleet>(model, fleet_world_.water(), set);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < count; ++i) {
      const Vector3 position_ned(12.0 * (i % 4), 12.0 * (i / 4), 10 + 4 * i);
      const EulerAngles attitude{0.3 * u(rng), 0.4 * u(rng), 3.0 * u(rng)};
      HydrodynamicsAction& action = actions_.AddVehicle(model, position_ned, attitude);
      Vector6 nu;
      nu << 1.5 * (1 + u(rng)), 0.3 * u(rng), 0.2 * u(rng), 0.2 * u(rng), 0.1 * u(rng),
          0.3 * u(rng);
      actions_.SetBodyVelocity(action, nu);
      const Wrench wrench{Vector3(20 * u(rng), 5 * u(rng), 5 * u(rng)),
                          Vector3(u(rng), 2 * u(rng), 2 * u(rng))};
      action.AddEffector(std::make_unique<ConstantWrench>(wrench));
      const double rudder = 0.2 * u(rng), stern = 0.2 * u(rng);
      action.SetControl(kRudder, rudder);
      action.SetControl(kSternPlane, stern);

      // The twin: the same body, in the other world, in the fleet.
      const btRigidBody& a = *action.body();
      shapes_.push_back(std::make_unique<btSphereShape>(btScalar(0.5)));
      btRigidBody::btRigidBodyConstructionInfo info(btScalar(model.mass.mass), nullptr,
                                                    shapes_.back().get(), btVector3(1, 1, 1));
      info.m_startWorldTransform = a.getWorldTransform();
      bodies_.push_back(std::make_unique<btRigidBody>(info));
      btRigidBody* b = bodies_.back().get();
      b->setLinearVelocity(a.getLinearVelocity());
      b->setAngularVelocity(a.getAngularVelocity());
      fleet_world_.world().addRigidBody(b);
      const int index = fleet_->Add(b);
      fleet_->SetWrench(index, wrench);
      fleet_->SetControl(index, kRudder, rudder);
      fleet_->SetControl(index, kSternPlane, stern);
      action_list_.push_back(&action);
    }
    fleet_world_.world().addAction(fleet_.get());
  }
  ~TwinWorlds() {
    fleet_world_.world().removeAction(fleet_.get());
    fleet_.reset();
    for (auto& b : bodies_) fleet_world_.world().removeRigidBody(b.get());
  }

  void Step(double dt, int max_substeps, double substep) {
    actions_.world().stepSimulation(btScalar(dt), max_substeps, btScalar(substep));
    fleet_world_.world().stepSimulation(btScalar(dt), max_substeps, btScalar(substep));
  }

  HydrodynamicsFleet& fleet() { return *fleet_; }
  HydrodynamicsAction& action(int i) { return *action_list_[size_t(i)]; }
  const btRigidBody& fleet_body(int i) { return *bodies_[size_t(i)]; }

 private:
  TestWorld actions_;
  TestWorld fleet_world_;
  std::unique_ptr<HydrodynamicsFleet> fleet_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::vector<HydrodynamicsAction*> action_list_;
};

void ExpectSameBits(const btTransform& a, const btTransform& b, const std::string& where) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) ASSERT_EQ(a.getBasis()[i][j], b.getBasis()[i][j]) << where;
    ASSERT_EQ(a.getOrigin()[i], b.getOrigin()[i]) << where;
  }
}

class FleetMatchesActions
    : public ::testing::TestWithParam<std::tuple<const char*, HydrodynamicsFleet::InstructionSet>> {
};

VehicleModel ModelFor(const std::string& name) {
  if (name == "dsrv_axes_flu") {
    // The DSRV's model in a body frame that is not SNAME's (B: x forward, y port, z up).
    VehicleModel model = Asset("dsrv");
    model.R_BS = RotationFromBodyAxes("FLU");
    return model;
  }
  return Asset(name);
}

TEST_P(FleetMatchesActions, BitForBit) {
  const auto [name, set] = GetParam();
  // Seven vehicles: one full group of four lanes and a partial group of three.
  const int kCount = 7;
  TwinWorlds twins(ModelFor(name), kCount, set);
  for (int step = 0; step < 240; ++step) {
    // Chunked as a game loop chunks it: 1/60 s in four substeps.
    twins.Step(1.0 / 60.0, 4, 1.0 / 240.0);
    if (step % 40 != 0) continue;
    for (int i = 0; i < kCount; ++i) {
      const std::string where = std::string(name) + " vehicle " + std::to_string(i) +
                                " after step " + std::to_string(step);
      const btRigidBody& a = *twins.action(i).body();
      const btRigidBody& b = twins.fleet_body(i);
      ExpectSameBits(a.getWorldTransform(), b.getWorldTransform(), where);
      ASSERT_EQ(a.getLinearVelocity(), b.getLinearVelocity()) << where;
      ASSERT_EQ(a.getAngularVelocity(), b.getAngularVelocity()) << where;
      const VehicleState& sa = twins.action(i).state();
      const VehicleState sb = twins.fleet().state(i);
      ASSERT_EQ(sa.nu_r, sb.nu_r) << where;
      ASSERT_EQ(sa.nu, sb.nu) << where;
      ASSERT_EQ(sa.current_S, sb.current_S) << where;
      ASSERT_EQ(sa.R_WS, sb.R_WS) << where;
      ASSERT_EQ(sa.R_NS, sb.R_NS) << where;
      ASSERT_EQ(sa.position_ned, sb.position_ned) << where;
      ASSERT_EQ(sa.time, sb.time) << where;
      ASSERT_EQ(twins.action(i).KineticEnergy(), twins.fleet().KineticEnergy(i)) << where;
    }
  }
  // The vehicles did move: the comparison is not of bodies at rest.
  EXPECT_GT(twins.fleet().state(0).Speed(), 0.1);
}

INSTANTIATE_TEST_SUITE_P(
    Models, FleetMatchesActions,
    ::testing::Combine(::testing::Values("remus100", "dsrv", "nps_auv2", "dsrv_axes_flu"),
                       ::testing::Values(HydrodynamicsFleet::InstructionSet::kBest,
                                         HydrodynamicsFleet::InstructionSet::kBaseline)),
    [](const auto& info) {
      return std::string(std::get<0>(info.param)) +
             (std::get<1>(info.param) == HydrodynamicsFleet::InstructionSet::kBest ? "_Best"
                                                                                   : "_Baseline");
    });

TEST(HydrodynamicsFleet, SinkingSpheresReachTheAnalyticTerminalVelocities) {
  // v_t = √(2 (W − B) / (ρ C_d A)) down, whatever the start; √(2 (W − B + F) / (ρ C_d A)) with a
  // force F held down on one of them.
  const double R = 0.5, cd = 0.47, F = 500.0;
  const VehicleModel model = testing::SphereModel(R, 1.2, cd);
  TestWorld world;
  HydrodynamicsFleet fleet(model, world.water());
  btSphereShape shape{btScalar(R)};
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  for (int i = 0; i < 3; ++i) {
    btRigidBody::btRigidBodyConstructionInfo info(btScalar(model.mass.mass), nullptr, &shape);
    // Level, heading north: S is NED (the test world is z up, y north).
    info.m_startWorldTransform.setBasis(ToBullet(testing::WorldFromNed({})));
    info.m_startWorldTransform.setOrigin(btVector3(btScalar(5 * i), 0, -50));  // 50 m deep
    bodies.push_back(std::make_unique<btRigidBody>(info));
    world.world().addRigidBody(bodies.back().get());
    fleet.Add(bodies.back().get());
  }
  bodies[1]->setLinearVelocity(btVector3(0, 0, 2));  // launched upward
  fleet.SetWrench(2, {Vector3(0, 0, F), Vector3::Zero()});
  world.world().addAction(&fleet);
  world.Run(60.0);
  world.world().removeAction(&fleet);
  const double area = testing::kPi * R * R;
  const double w_minus_b = (model.mass.mass - testing::kRho * model.hydrostatics.displaced_volume) *
                           world.water().gravity_magnitude();
  for (int i = 0; i < 3; ++i) {
    const double v_t =
        std::sqrt(2 * (w_minus_b + (i == 2 ? F : 0.0)) / (testing::kRho * cd * area));
    const VehicleState s = fleet.state(i);
    EXPECT_NEAR(s.nu[kHeave], v_t, 0.01 * v_t) << "sphere " << i;
    EXPECT_NEAR(s.nu[kSurge], 0.0, 1e-6) << "sphere " << i;
  }
  for (auto& b : bodies) world.world().removeRigidBody(b.get());
}

TEST(HydrodynamicsFleet, ReportsARunawayAsTheActionDoes) {
  // The action's run-time fault check (HydrodynamicsAction.ReportsARunawayInsteadOfSilentNonsense)
  // in a fleet: NPS AUV II with xuu's sign flipped and allowed accelerates to a blow-up from 2 m/s,
  // and stays at rest from rest. The faulty one is flagged as the action flags it, the other never.
  std::ifstream in(std::string(AVALON_ASSETS_DIR) + "/vehicles/nps_auv2.toml");
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  text.replace(text.find("xuu = -3.85e-3"), 14, "xuu = +3.85e-3");
  text.replace(text.find("[vehicle]\n"), 10,
               "[vehicle]\nallow_negative_damping = true\nmax_speed = 20.0\n");
  const VehicleModel model = ParseVehicleModel(text, "typo.toml");
  TestWorld world;
  HydrodynamicsFleet fleet(model, world.water());
  btSphereShape shape(0.5);
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  for (int i = 0; i < 2; ++i) {
    btRigidBody::btRigidBodyConstructionInfo info(btScalar(model.mass.mass), nullptr, &shape);
    info.m_startWorldTransform.setBasis(ToBullet(testing::WorldFromNed({})));
    info.m_startWorldTransform.setOrigin(btVector3(btScalar(10 * i), 0, -50));
    bodies.push_back(std::make_unique<btRigidBody>(info));
    world.world().addRigidBody(bodies.back().get());
    fleet.Add(bodies.back().get());
  }
  bodies[0]->setLinearVelocity(btVector3(0, 2, 0));  // 2 m/s north: ahead
  world.world().addAction(&fleet);
  world.Run(1.0);
  EXPECT_EQ(fleet.state(0).fault, StateFault::kNone);
  for (int i = 0; i < 600 && fleet.state(0).fault == StateFault::kNone; ++i)
    world.Run(0.5, 1.0 / 60);
  world.world().removeAction(&fleet);
  const VehicleState s = fleet.state(0);
  ASSERT_EQ(s.fault, StateFault::kSpeed) << StateFaultName(s.fault);
  EXPECT_GT(s.fault_value, 20.0);
  EXPECT_LT(s.fault_value, 30.0);  // seen within a substep of crossing
  EXPECT_GT(s.fault_time, 1.0);
  EXPECT_EQ(fleet.state(1).fault, StateFault::kNone);
  for (auto& b : bodies) world.world().removeRigidBody(b.get());
}

TEST(HydrodynamicsFleet, TakesOverAndGivesBackItsBodies) {
  TestWorld world;
  btSphereShape shape(0.5);
  btRigidBody a(btRigidBody::btRigidBodyConstructionInfo(30, nullptr, &shape));
  btRigidBody b(btRigidBody::btRigidBodyConstructionInfo(30, nullptr, &shape));
  btRigidBody fixed(btRigidBody::btRigidBodyConstructionInfo(0, nullptr, &shape));
  world.world().addRigidBody(&a);
  world.world().addRigidBody(&b);
  {
    HydrodynamicsFleet fleet(Asset("remus100"), world.water());
    EXPECT_EQ(fleet.Add(&a), 0);
    EXPECT_EQ(fleet.Add(&b), 1);
    EXPECT_THROW(fleet.Add(&a), std::invalid_argument);
    EXPECT_THROW(fleet.Add(nullptr), std::invalid_argument);
    EXPECT_THROW(fleet.Add(&fixed), std::invalid_argument);
    EXPECT_EQ(fleet.size(), 2);
    for (btRigidBody* body : {&a, &b}) {
      EXPECT_TRUE(body->getFlags() & BT_DISABLE_WORLD_GRAVITY);
      EXPECT_EQ(body->getGravity(), btVector3(0, 0, 0));
      EXPECT_EQ(body->getLinearDamping(), btScalar(0));
      EXPECT_EQ(body->getActivationState(), DISABLE_DEACTIVATION);
    }
    // Removing vehicle 0 gives its body back; the last vehicle takes its index.
    EXPECT_EQ(fleet.Remove(0), &a);
    EXPECT_EQ(fleet.size(), 1);
    EXPECT_EQ(fleet.body(0), &b);
    EXPECT_FALSE(a.getFlags() & BT_DISABLE_WORLD_GRAVITY);
    EXPECT_NEAR(a.getGravity().length(), 9.81, 1e-5);
    EXPECT_THROW(fleet.Remove(1), std::out_of_range);
    EXPECT_EQ(fleet.Remove(0), &b);
  }
  EXPECT_FALSE(b.getFlags() & BT_DISABLE_WORLD_GRAVITY);
  EXPECT_NEAR(b.getGravity().length(), 9.81, 1e-5);
  world.world().removeRigidBody(&a);
  world.world().removeRigidBody(&b);
}

TEST(HydrodynamicsFleet, RejectsBadCommands) {
  TestWorld world;
  btSphereShape shape(0.5);
  btRigidBody a(btRigidBody::btRigidBodyConstructionInfo(30, nullptr, &shape));
  world.world().addRigidBody(&a);
  {
    HydrodynamicsFleet fleet(Asset("remus100"), world.water());
    fleet.Add(&a);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(fleet.SetControl(0, kRudder, nan), std::invalid_argument);
    EXPECT_THROW(fleet.SetControl(0, ControlSlot(7), 0.1), std::invalid_argument);
    EXPECT_THROW(fleet.SetControl(1, kRudder, 0.1), std::out_of_range);
    EXPECT_THROW(fleet.SetWrench(0, Wrench{Vector3(nan, 0, 0), Vector3::Zero()}),
                 std::invalid_argument);
    EXPECT_THROW(fleet.state(-1), std::out_of_range);
    fleet.SetControl(0, kRudder, 0.1);
    EXPECT_EQ(fleet.control(0, kRudder), 0.1);
    EXPECT_EQ(fleet.wrench(0).force, Vector3::Zero());
  }
  world.world().removeRigidBody(&a);
}

// Records the spheres a debugDraw draws.
class SphereRecorder : public btIDebugDraw {
 public:
  void drawSphere(const btVector3& p, btScalar, const btVector3& color) override {
    centers.push_back(p);
    colors.push_back(color);
  }
  void drawLine(const btVector3&, const btVector3&, const btVector3&) override {}
  void drawContactPoint(const btVector3&, const btVector3&, btScalar, int,
                        const btVector3&) override {}
  void reportErrorWarning(const char*) override {}
  void draw3dText(const btVector3&, const char*) override {}
  void setDebugMode(int) override {}
  int getDebugMode() const override { return DBG_DrawWireframe; }
  std::vector<btVector3> centers, colors;
};

TEST(HydrodynamicsFleet, DebugDrawShowsEachCentreOfGravityAndBuoyancy) {
  TestWorld world;
  const VehicleModel model = Asset("remus100");
  btSphereShape shape(0.1);
  btRigidBody a(btRigidBody::btRigidBodyConstructionInfo(30, nullptr, &shape));
  btRigidBody b(btRigidBody::btRigidBodyConstructionInfo(30, nullptr, &shape));
  b.getWorldTransform().setOrigin(btVector3(5, 0, -3));
  world.world().addRigidBody(&a);
  world.world().addRigidBody(&b);
  {
    HydrodynamicsFleet fleet(model, world.water());
    fleet.Add(&a);
    fleet.Add(&b);
    SphereRecorder recorder;
    fleet.debugDraw(&recorder);
    fleet.debugDraw(nullptr);  // allowed, draws nothing
    ASSERT_EQ(recorder.centers.size(), 4u);
    // The body origin is the nominal CG (frames.h); the CB sits at r_OB − r_OG from it.
    const Vector3 cg_to_cb = model.hydrostatics.center_of_buoyancy - model.mass.center_of_gravity;
    for (int i = 0; i < 2; ++i) {
      const btRigidBody& body = i == 0 ? a : b;
      const Vector3 origin = ToEigen(body.getWorldTransform().getOrigin());
      const Matrix3 R_WS = fleet.state(i).R_WS;
      EXPECT_LT((ToEigen(recorder.centers[2 * i]) - origin).norm(), 1e-5);
      EXPECT_LT((ToEigen(recorder.centers[2 * i + 1]) - (origin + R_WS * cg_to_cb)).norm(), 1e-5);
    }
  }
  world.world().removeRigidBody(&a);
  world.world().removeRigidBody(&b);
}

TEST(HydrodynamicsFleet, NamesTheInstructionSetItRuns) {
  TestWorld world;
  HydrodynamicsFleet baseline(Asset("remus100"), world.water(),
                              HydrodynamicsFleet::InstructionSet::kBaseline);
  EXPECT_STREQ(baseline.instruction_set(), "baseline");
  HydrodynamicsFleet best(Asset("remus100"), world.water());
  const std::string set = best.instruction_set();
  EXPECT_TRUE(set == "AVX" || set == "baseline") << set;
}

}  // namespace
}  // namespace avalon
