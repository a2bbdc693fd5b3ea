// Physics fidelity checks of issue #13 against nature: exact isotropic Coriolis terms, the energy
// of a free tumble, outside forces meeting the full mass matrix, added mass through the surface,
// and the Froude–Krylov force of an accelerating current. Every oracle is an analytic case or an
// invariant; each runs in both Bullet precisions with its tolerance stated.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <BulletDynamics/ConstraintSolver/btGeneric6DofSpring2Constraint.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include "avalon/effector.h"
#include "avalon/frames.h"
#include "avalon/hull.h"
#include "avalon/water.h"
#include "support/models.h"
#include "support/test_world.h"

namespace avalon {
namespace {

using testing::kPi;
using testing::kRho;
using testing::kSinglePrecision;
using testing::SphereModel;
using testing::SpheroidModel;
using testing::TestWorld;

// A constant wrench (S, about O) applied through the action.
class ConstantWrench final : public Effector {
 public:
  explicit ConstantWrench(const Wrench& wrench) : wrench_(wrench) {}
  std::string_view name() const override { return "constant wrench"; }
  void Step(const EffectorContext&, EffectorOutput* out) override {
    out->wrench.force += wrench_.force;
    out->wrench.moment += wrench_.moment;
  }

 private:
  Wrench wrench_;
};

// Issue #13 defect 1: a sphere's Munk moment is exactly zero (isotropic M_A), and so is the
// gyroscopic moment of an isotropic inertia. A sphere moving sideways and pushed forward must never
// rotate, whatever the force and velocity; the linearly implicit step once spun it up to 0.049
// rad/s in 20 s.
TEST(IsotropicBodies, ASpherePushedAcrossItsMotionNeverRotates) {
  TestWorld world;
  auto& action = world.AddVehicle(SphereModel(0.5, 1.0, 0.47), Vector3(0, 0, 50));
  action.AddEffector(
      std::make_unique<ConstantWrench>(Wrench{Vector3(500, -120, 80), Vector3::Zero()}));
  Vector6 nu = Vector6::Zero();
  nu[kSway] = 1.0;
  nu[kHeave] = -0.3;
  world.SetBodyVelocity(action, nu);
  double w_max = 0;
  for (int i = 0; i < 20 * 60; ++i) {
    world.Run(1.0 / 60, 1.0 / 60);
    w_max = std::max(w_max, action.state().nu.tail<3>().norm());
  }
  // The moment is zero in exact arithmetic and in floating point (every isotropic product
  // cancels exactly), in both precisions.
  EXPECT_LT(w_max, 1e-9);
  EXPECT_GT(action.state().nu[kSurge], 1.0);  // it did accelerate forward
}

TEST(IsotropicBodies, ASpinningSphereUnderATorqueAcrossItsSpinDoesNotPrecess) {
  // Euler's equations with I = ī·1: ī ω̇ = τ, no ω × Iω. Spun about x, torqued about z: ω_y stays 0
  // and ω_z grows as τ t / ī (ī the rigid inertia; the sphere has no rotational added mass).
  TestWorld world;
  const VehicleModel model = SphereModel(0.5, 1.0, 0.0);
  auto& action = world.AddVehicle(model, Vector3(0, 0, 50));
  const double torque = 40;
  action.AddEffector(
      std::make_unique<ConstantWrench>(Wrench{Vector3::Zero(), Vector3(0, 0, torque)}));
  Vector6 nu = Vector6::Zero();
  nu[kRoll] = 2.0;
  world.SetBodyVelocity(action, nu);
  const double T = 10;
  world.Run(T, 1.0 / 60);
  EXPECT_LT(std::abs(action.state().nu[kPitch]), 1e-9);
  EXPECT_NEAR(action.state().nu[kRoll], 2.0, 1e-9);
  const double expected = torque * T / model.mass.inertia(2, 2);
  EXPECT_NEAR(action.state().nu[kYaw], expected, 1e-6 * expected);
}

// Issue #13 defect 2: a torque-free, drag-free tumbling 6:1 spheroid keeps its kinetic energy. The
// Coriolis matrices are skew-symmetric, so the exact motion conserves ½νᵀMν; the trapezoidal
// treatment of C conserves it to rounding at any substep.
class TumblingSpheroid : public ::testing::TestWithParam<int> {};

TEST_P(TumblingSpheroid, KeepsItsKineticEnergy) {
  const double rate = GetParam();
  VehicleModel model = SpheroidModel(6.0, 1.0);
  TestWorld world;
  auto& action = world.AddVehicle(model, Vector3(0, 0, 100));
  Vector6 nu;
  nu << 1.0, 0.3, -0.2, 0.4, 0.25, -0.3;
  world.SetBodyVelocity(action, nu);
  // The reference is the energy after the first substep: the velocity set in the world frame is
  // carried unchanged through Bullet's first rotation of the body, before the action first acts.
  world.Run(1.0 / rate, 1.0 / rate);
  const double e0 = action.KineticEnergy();
  double e_max = e0;
  for (long step = 1, steps = std::lround(100 * rate); step < steps; ++step) {
    world.Run(1.0 / rate, 1.0 / rate);
    e_max = std::max(e_max, action.KineticEnergy());
  }
  // Issue #13's bound, in both precisions (measured: below 1e-12; backward Euler kept 0.688 of
  // the energy at 30 Hz, 0.815 at 60 Hz, 0.895 at 120 Hz and 0.942 at 240 Hz).
  EXPECT_NEAR(action.KineticEnergy() / e0, 1.0, 1e-6);
  EXPECT_LE(e_max, e0 * (1 + 1e-6));
}

INSTANTIATE_TEST_SUITE_P(Rates, TumblingSpheroid, ::testing::Values(30, 60, 120, 240),
                         [](const auto& info) { return std::to_string(info.param) + "Hz"; });

// Issue #13 defect 3: what others do to the body meets M_RB + M_A, not Bullet's mass.

// A user's own action pushing the body with a constant force F (W), as F·dt impulses.
class PlainPush final : public btActionInterface {
 public:
  PlainPush(btRigidBody* body, const btVector3& force_W) : body_(body), force_W_(force_W) {}
  void updateAction(btCollisionWorld*, btScalar dt) override {
    body_->applyCentralImpulse(force_W_ * dt);
  }
  void debugDraw(btIDebugDraw*) override {}

 private:
  btRigidBody* body_;
  btVector3 force_W_;
};

TEST(OutsideForces, AConstantForceFromAPlainActionAcceleratesTheFullSurgeMass) {
  // A neutral, undamped 4:1 spheroid pushed along its axis: u = F t / M11, M11 = m + A11 (and
  // Bullet's absorbed mass is something else: the mean of the translational added masses).
  const VehicleModel model = SpheroidModel(4.0, 1.0);
  TestWorld world;
  auto& action = world.AddVehicle(model, Vector3(0, 0, 50));
  const double F = 500;
  const Vector3 axis_W = action.state().R_WS.col(0);
  PlainPush push(action.body(), ToBullet(Vector3(F * axis_W)));
  world.world().addAction(&push);
  const double T = 10;
  world.Run(T, 1.0 / 60);
  world.world().removeAction(&push);
  const double M11 = action.mass_matrix()(0, 0);
  ASSERT_GT(std::abs(M11 - action.body()->getMass()), 0.05 * M11)
      << "the test must tell them apart";
  // 1 %: the bound; the velocity is exact to rounding, the position one substep behind.
  EXPECT_NEAR(action.state().nu[kSurge], F * T / M11, 0.01 * F * T / M11);
  EXPECT_LT(action.state().nu.tail<5>().norm(), 1e-6);
}

// Upward zero crossings of x(t), linearly interpolated.
std::vector<double> UpwardCrossings(const std::vector<double>& t, const std::vector<double>& x) {
  std::vector<double> crossings;
  for (size_t i = 1; i < x.size(); ++i) {
    if (x[i - 1] < 0 && x[i] >= 0) {
      crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-x[i - 1]) / (x[i] - x[i - 1]));
    }
  }
  return crossings;
}

TEST(OutsideForces, ASpringConstraintOscillatesWithTheAddedMass) {
  // A neutral sphere with M_A = 10 M_RB (its added mass scaled up) on a Bullet spring along
  // north: T = 2π √((m + m_a) / k).
  VehicleModel model = SphereModel(0.5, 1.0, 0.0);
  model.added_mass.matrix *= 10 * model.mass.mass / model.added_mass.matrix(0, 0);
  TestWorld world;
  auto& action = world.AddVehicle(model, Vector3(0, 0, 50));
  btRigidBody* body = action.body();
  const double m_total = model.mass.mass + model.added_mass.matrix(0, 0);
  const double expected = 4.0;  // [s]
  const double k = m_total * std::pow(2 * kPi / expected, 2);
  const btTransform anchor = body->getWorldTransform();
  btTransform frame_in_body;
  frame_in_body.setIdentity();
  btGeneric6DofSpring2Constraint spring(*body, frame_in_body);
  spring.setLinearLowerLimit(btVector3(1, 0, 0));  // free along x (lower > upper), fixed across
  spring.setLinearUpperLimit(btVector3(-1, 0, 0));
  spring.setAngularLowerLimit(btVector3(0, 0, 0));
  spring.setAngularUpperLimit(btVector3(0, 0, 0));
  spring.enableSpring(0, true);
  spring.setStiffness(0, btScalar(k), false);
  spring.setDamping(0, 0, false);
  spring.setEquilibriumPoint(0, 0);
  world.world().addConstraint(&spring);
  // Displace it 0.2 m along the spring (the body's x axis) and let go.
  const btVector3 axis_W = anchor.getBasis().getColumn(0);
  btTransform start = anchor;
  start.getOrigin() += btScalar(0.2) * axis_W;
  body->setWorldTransform(start);
  action.RefreshState();
  std::vector<double> t, x;
  const double h = 1.0 / 240;
  for (int i = 0; i < int(5 * expected / h); ++i) {
    world.Run(h, h);
    t.push_back((i + 1) * h);
    x.push_back(double((body->getWorldTransform().getOrigin() - anchor.getOrigin()).dot(axis_W)));
  }
  world.world().removeConstraint(&spring);
  const std::vector<double> up = UpwardCrossings(t, x);
  ASSERT_GE(up.size(), 3u);
  const double period = (up.back() - up.front()) / double(up.size() - 1);
  // 1 %: the bound (with Bullet's mass, 1/11 of the total, the period would be 3.3 times
  // shorter).
  EXPECT_NEAR(period, expected, 0.01 * expected);
}

TEST(OutsideForces, AContactCarriesTheNetWeightOfABodyWithItsAddedMass) {
  // Contacts are re-mapped too (docs/integration.md): the floor under a heavy spheroid must carry
  // its weight less buoyancy, (m − ρ∇) g. Solved with Bullet's mass alone, the contact would carry
  // M_bt/M33 of it (here 0.91), since the action's velocity change per substep is set by M33.
  TestWorld world;
  VehicleModel model = SpheroidModel(4.0, 1.0);
  model.mass.mass *= 2;
  model.mass.inertia *= 2;
  const double R = 0.5;  // the collision sphere about O
  auto& action = world.AddVehicle(model, Vector3(0, 0, 50 - R - 0.002), {}, R);
  ASSERT_GT(std::abs(action.mass_matrix()(2, 2) - action.body()->getMass()),
            0.05 * action.mass_matrix()(2, 2))
      << "the test must tell them apart";
  btBoxShape floor_shape(btVector3(10, 10, 1));
  btRigidBody floor(btRigidBody::btRigidBodyConstructionInfo(0, nullptr, &floor_shape));
  btTransform floor_pose;
  floor_pose.setIdentity();
  floor_pose.setOrigin(btVector3(0, 0, -51));  // z up: its top face at NED depth 50
  floor.setWorldTransform(floor_pose);
  world.world().addRigidBody(&floor);
  const double h = 1.0 / 240;
  world.Run(5.0, h);
  const double depth_0 = action.state().position_ned.z();
  double impulse = 0;
  const int steps = 2400;
  for (int i = 0; i < steps; ++i) {
    world.Run(h, h);
    btDispatcher* dispatcher = world.world().getDispatcher();
    for (int k = 0; k < dispatcher->getNumManifolds(); ++k) {
      const btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(k);
      for (int p = 0; p < m->getNumContacts(); ++p)
        impulse += m->getContactPoint(p).m_appliedImpulse;
    }
  }
  world.world().removeRigidBody(&floor);
  const double net_weight = (model.mass.mass - kRho * model.hydrostatics.displaced_volume) * 9.81;
  // 1 %: the contact force averaged over 10 s at rest.
  EXPECT_NEAR(impulse / (steps * h), net_weight, 0.01 * net_weight);
  // At rest, within Bullet's slop: no creep into the floor over 10 s.
  EXPECT_NEAR(action.state().position_ned.z(), depth_0, 1e-3);
  EXPECT_NEAR(action.state().position_ned.z(), 50 - R, 0.02);
}

// Issue #13 defect 9: the Froude–Krylov force of an accelerating current.

// Ramps the current north at a constant acceleration from a start time (a user's timeline).
class CurrentRamp final : public btActionInterface {
 public:
  CurrentRamp(Water* water, double acceleration, double start)
      : water_(water), acceleration_(acceleration), start_(start) {}
  void updateAction(btCollisionWorld*, btScalar) override {
    CurrentSettings current = water_->settings().current;
    current.velocity_ned = Vector3(acceleration_ * std::max(0.0, water_->time() - start_), 0, 0);
    water_->SetCurrent(current);
  }
  void debugDraw(btIDebugDraw*) override {}

 private:
  Water* water_;
  double acceleration_, start_;
};

TEST(AcceleratingCurrent, CarriesANeutrallyBuoyantSphereWithTheWater) {
  // (m + m_a) dv/dt = (ρ∇ + m_a) a_c with m = ρ∇: the sphere accelerates with the water exactly
  // and never meets a relative flow, so its drag stays zero. Without the Froude–Krylov and
  // added-mass force it would lag the water by its drag.
  TestWorld world;
  auto& action = world.AddVehicle(SphereModel(0.5, 1.0, 0.47), Vector3(0, 0, 50));
  const double a = 0.05, start = 1.0;
  CurrentRamp ramp(&world.water(), a, start);
  world.world().addAction(&ramp);
  world.Run(21.0, 1.0 / 60);
  world.world().removeAction(&ramp);
  const double u = a * (world.water().time() - start);
  ASSERT_GT(u, 0.9);
  // The sphere never meets a relative flow: rounding only, in both precisions (the velocity is
  // kept in double). It has the speed of the water it last read, one substep of the ramp behind.
  EXPECT_LT(action.state().nu_r.norm(), 1e-9);
  EXPECT_NEAR(action.state().nu[kSurge], u - a / 60, 1e-9);
}

TEST(AcceleratingCurrent, TheDiagnosticsShowTheForceOfTheAcceleratingWater) {
  // wrenches().current_acceleration is (ρ∇ + m_a)·a_c along the ramp while it ramps, 0 before.
  TestWorld world;
  const VehicleModel model = SphereModel(0.5, 1.0, 0.47);
  auto& action = world.AddVehicle(model, Vector3(0, 0, 50));
  const double a = 0.05, start = 1.0;
  CurrentRamp ramp(&world.water(), a, start);
  world.world().addAction(&ramp);
  world.Run(0.5, 1.0 / 60);
  EXPECT_EQ(action.wrenches().current_acceleration.force.norm(), 0.0);
  world.Run(5.0, 1.0 / 60);
  world.world().removeAction(&ramp);
  const double expected =
      (kRho * model.hydrostatics.displaced_volume + model.added_mass.matrix(0, 0)) * a;
  const Wrench& w = action.wrenches().current_acceleration;
  // The sphere sits level, heading north: the ramp is along surge. The diagnostic is τ less the
  // effectors' wrench (none here): rounding only.
  EXPECT_NEAR(w.force[kSurge], expected, 1e-6 * expected);
  EXPECT_NEAR(w.force.tail<2>().norm(), 0.0, 1e-9 * expected);
}

TEST(AcceleratingCurrent, PushesAHeavySphereWithTheDisplacedAndEntrainedWater) {
  // Without drag, a sphere of relative density 3 in a current accelerating at a_c accelerates at
  // (ρ∇ + m_a) a_c / (m + m_a) = (1 + ½) / (3 + ½) a_c (its weight is held by a vertical Bullet
  // slider, which acts across the current only).
  TestWorld world;
  VehicleModel model = SphereModel(0.5, 3.0, 0.0);
  auto& action = world.AddVehicle(model, Vector3(0, 0, 50));
  btRigidBody* body = action.body();
  const double a = 0.05, start = 1.0;
  // Holding the depth: a plain upward force cancels the net weight (both meet M33).
  const Vector3 up_W = -world.water().gravity_W().normalized();
  const double net_weight = (model.mass.mass - kRho * model.hydrostatics.displaced_volume) *
                            world.water().gravity_magnitude();
  PlainPush hold(body, ToBullet(Vector3(net_weight * up_W)));
  world.world().addAction(&hold);
  CurrentRamp ramp(&world.water(), a, start);
  world.world().addAction(&ramp);
  const Vector3 p0 = action.state().position_ned;
  world.Run(21.0, 1.0 / 60);
  world.world().removeAction(&ramp);
  world.world().removeAction(&hold);
  const double expected = 1.5 / 3.5 * a * (world.water().time() - start);
  // 1 %: one substep of lag at each end of the ramp.
  EXPECT_NEAR(action.state().nu[kSurge], expected, 0.01 * expected);
  // The hold kept its depth (1 mm: one substep of Bullet-mass position at the start).
  EXPECT_NEAR(action.state().position_ned.z(), p0.z(), 1e-3);
}

// Issue #13 defect 8: added mass through the surface. The added mass is the deep value times the
// submerged fraction f of the hull (docs/integration.md): none in air, continuous through the
// surface. A sphere of radius R, relative density s, held at rest with its centre at depth d
// accelerates downward at (m − ρ∇f) g / (m + f m_a), f the spherical cap's fraction of the volume.
double SphereSubmergedFraction(double depth, double radius) {
  const double h = std::clamp(depth + radius, 0.0, 2.0 * radius);  // the cap's height
  return h * h * (3 * radius - h) / (4 * radius * radius * radius);
}

TEST(AddedMassThroughTheSurface, ASphereDroppedInAirFallsAtG) {
  // Before issue #13 item 8 it kept M_A and C_A in air and fell at 1.1 / 1.6 g = 0.69 g.
  const double R = 0.5;
  const VehicleModel model = SphereModel(R, 1.1, 0.47);
  TestWorld world;
  auto& action = world.AddVehicle(model, Vector3(0, 0, -20));  // centre 20 m above the surface
  action.SetHull(std::make_unique<SphereHull>(R, Vector3::Zero()));
  EXPECT_EQ(action.state().wetted_fraction, 0.0);
  // Bullet holds the dry mass: no added mass is left for a contact in air either.
  EXPECT_NEAR(1.0 / double(action.body()->getInvMass()), model.mass.mass,
              (kSinglePrecision ? 1e-6 : 1e-12) * model.mass.mass);
  const double T = 1.0;
  world.Run(T, 1.0 / 240);
  const double g = world.water().gravity_magnitude();
  EXPECT_NEAR(action.state().nu[kHeave], g * T, 1e-3 * g * T);
  EXPECT_NEAR(action.mass_matrix()(kHeave, kHeave), model.mass.mass, 1e-9 * model.mass.mass);
  EXPECT_LT(action.state().depth, -10);  // still in the air
}

TEST(AddedMassThroughTheSurface, TheAccelerationIsContinuousThroughTheSurface) {
  const double R = 0.5, dt = 1.0 / 240;
  const VehicleModel model = SphereModel(R, 1.1, 0.47);
  const double m = model.mass.mass, V = model.hydrostatics.displaced_volume;
  const double m_a = model.added_mass.matrix(0, 0);
  double g = 0, previous = 0, largest_jump = 0;
  const double step = 0.01;
  for (int i = 0; i <= 140; ++i) {
    const double depth = -0.7 + step * i;
    TestWorld world;
    g = world.water().gravity_magnitude();
    auto& action = world.AddVehicle(model, Vector3(0, 0, depth));
    action.SetHull(std::make_unique<SphereHull>(R, Vector3::Zero()));
    world.Run(dt, dt);  // one substep from rest: no drag, no Coriolis, only weight and buoyancy
    const double a = action.state().nu[kHeave] / dt;
    const double f = SphereSubmergedFraction(depth, R);
    const double expected = (m - kRho * V * f) * g / (m + f * m_a);
    // The action's state is the double solve; single precision only rounds the depth Bullet holds
    // (1e-7 m), which moves f by less than 1e-6.
    EXPECT_NEAR(a, expected, (kSinglePrecision ? 1e-5 : 1e-9) * g) << "depth " << depth;
    if (i > 0) largest_jump = std::max(largest_jump, std::abs(a - previous));
    previous = a;
  }
  // Continuous: between samples 1 cm apart it moves by at most |da/dd| · 1 cm. |da/dd| peaks at
  // mid-depth at about 3.3 g/m for this sphere (the derivative of the expression above, with
  // df/dd ≤ 3/(4R)), so no jump exceeds 0.05 g; the whole change is 1.3 g.
  EXPECT_LT(largest_jump, 0.05 * g);
}

TEST(AddedMassThroughTheSurface, ALightSphereBobbingThroughTheSurfaceNeverGainsEnergy) {
  // Released deep, a drag-free sphere of relative density 0.5 rises, leaves the water and falls
  // back, again and again. Its energy, kinetic (½ ν_rᵀ M(f) ν_r) plus the potentials of weight and
  // buoyancy, has no source: leaving, the body keeps its velocity (the water left behind keeps its
  // momentum); entering, body and newly entrained water share the momentum. Keeping the momentum
  // when leaving would double the kinetic energy at each exit (m_a = m).
  const double R = 0.5, depth0 = 1.5;
  const VehicleModel model = SphereModel(R, 0.5, 0.0);
  const double m = model.mass.mass, V = model.hydrostatics.displaced_volume;
  TestWorld world;
  const double g = world.water().gravity_magnitude();
  auto& action = world.AddVehicle(model, Vector3(0, 0, depth0));
  action.SetHull(std::make_unique<SphereHull>(R, Vector3::Zero()));
  // U(d) = −m g d + ρ g ∫ V_sub: ∫₀ʰ π s²(3R − s)/3 ds = π(R h³/3 − h⁴/12) for the cap height
  // h ≤ 2R, then V per metre.
  auto energy = [&](const VehicleState& s) {
    const double h = s.depth + R;
    const double cap = std::clamp(h, 0.0, 2 * R);
    double integral = kPi * (R * cap * cap * cap / 3 - cap * cap * cap * cap / 12);
    if (h > 2 * R) integral += V * (h - 2 * R);
    return action.KineticEnergy() - m * g * s.depth + kRho * g * integral;
  };
  const double e0 = energy(action.state());
  const double reservoir = (kRho * V - m) * g * depth0;  // what the rise to the surface releases
  double e_max = e0, highest = depth0;
  for (int i = 0; i < 20 * 240; ++i) {
    world.Run(1.0 / 240, 1.0 / 240);
    e_max = std::max(e_max, energy(action.state()));
    highest = std::min(highest, action.state().depth);
  }
  ASSERT_LT(highest, -R);  // it did leave the water completely
  // The step is symplectic Euler in position (Bullet moves the body, then the action sets its
  // velocity), whose energy oscillates by O(dt) without drifting: 1 % of the reservoir bounds it.
  EXPECT_LT(e_max - e0, 0.01 * reservoir);
  // Each entry gives up energy to the newly entrained water: the bobbing decays.
  EXPECT_LT(energy(action.state()), e0 - 0.1 * reservoir);
}

}  // namespace
}  // namespace avalon
