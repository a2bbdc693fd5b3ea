// Physics of the hydrodynamics action checked against nature: analytic solutions and invariants
// (issue "Hydrodynamics action", Checks). Every oracle here is a formula from outside the code.
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "avalon/added_mass.h"
#include "avalon/effector.h"
#include "avalon/frames.h"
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
using testing::WorldFrame;

constexpr double kG = 9.81;

// A linear spring pulling O towards a fixed NED point: F = −k (p − p0), applied through the
// action like any hydrodynamic force.
class NedSpring final : public Effector {
 public:
  NedSpring(double stiffness, const Vector3& anchor_ned) : k_(stiffness), anchor_(anchor_ned) {}
  std::string_view name() const override { return "spring"; }
  void Step(const EffectorContext& ctx, EffectorOutput* out) override {
    const Vector3 force_ned = -k_ * (ctx.state.position_ned - anchor_);
    out->AddForceAt(ctx.state.R_NS.transpose() * force_ned, Vector3::Zero());
  }

 private:
  double k_;
  Vector3 anchor_;
};

// Times of upward zero crossings of a sampled signal, linearly interpolated.
std::vector<double> UpwardCrossings(const std::vector<double>& t, const std::vector<double>& x) {
  std::vector<double> out;
  for (size_t i = 1; i < x.size(); ++i) {
    if (x[i - 1] < 0 && x[i] >= 0)
      out.push_back(t[i - 1] + (t[i] - t[i - 1]) * -x[i - 1] / (x[i] - x[i - 1]));
  }
  return out;
}

double MeanPeriod(const std::vector<double>& crossings) {
  return (crossings.back() - crossings.front()) / double(crossings.size() - 1);
}

TEST(Hydrostatics, NeutralBodyWithCbAboveCgStaysPut) {
  // Released at rest, weight and buoyancy cancel and are colinear: nothing may move it.
  TestWorld world;
  VehicleModel model = SpheroidModel(2.0, 0.5, 0.05);
  auto& action = world.AddVehicle(model, Vector3(3, -2, 40), {0, 0, 0.7});
  const Vector3 start = action.state().position_ned;
  world.Run(60.0);
  EXPECT_LT((action.state().position_ned - start).norm(), 1e-3);
  EXPECT_LT(std::abs(action.state().attitude().roll), 1e-4);
}

TEST(Hydrostatics, SinkingSphereStartsWithTheAddedMassAcceleration) {
  // a0 = (W − B) / (m + ⅔πρR³): the entrained water slows the start (Newman 1977 §4.13).
  const double R = 0.5;
  const VehicleModel model = SphereModel(R, 1.2, 0.47);
  TestWorld world;
  auto& action = world.AddVehicle(model, Vector3(0, 0, 50));
  const double dt = 1.0 / 240.0;
  world.Run(dt, dt);
  const double m = model.mass.mass, m_a = 2.0 / 3.0 * kPi * kRho * R * R * R;
  const double expected = (m - kRho * model.hydrostatics.displaced_volume) * kG / (m + m_a);
  EXPECT_NEAR(action.state().nu[kHeave] / dt, expected, 0.01 * expected);
}

TEST(Hydrostatics, SinkingSphereReachesTheAnalyticTerminalVelocity) {
  // v_t = √(2 (W − B) / (ρ C_d A)).
  const double R = 0.5, cd = 0.47;
  const VehicleModel model = SphereModel(R, 1.2, cd);
  TestWorld world;
  auto& action = world.AddVehicle(model, Vector3(0, 0, 50));
  world.Run(60.0);
  const double w_minus_b = (model.mass.mass - kRho * model.hydrostatics.displaced_volume) * kG;
  const double v_t = std::sqrt(2 * w_minus_b / (kRho * cd * kPi * R * R));
  EXPECT_NEAR(action.state().nu[kHeave], v_t, 0.01 * v_t);
  EXPECT_NEAR(action.state().nu[kSurge], 0.0, 1e-6);
}

class AddedMassOscillation : public ::testing::TestWithParam<double> {};

TEST_P(AddedMassOscillation, PeriodIncludesTheAddedMass) {
  // A sphere on a linear spring: T = 2π √((m + m_a)/k), for m_a/m from 0.1 to 10. Explicit added
  // mass with a measured acceleration blows up past m_a/m = 1 (gz-sim #1923); ours must not.
  const double ratio = GetParam();
  VehicleModel model = SphereModel(0.5, 1.0, 0.0);
  const double m = model.mass.mass;
  model.added_mass.matrix = Matrix6::Zero();
  model.added_mass.matrix.diagonal().head<3>().setConstant(ratio * m);
  const double k = 400.0;
  TestWorld world;
  auto& action = world.AddVehicle(model, Vector3(0.2, 0, 30));
  action.AddEffector(std::make_unique<NedSpring>(k, Vector3(0, 0, 30)));
  const double expected = 2 * kPi * std::sqrt((m + ratio * m) / k);
  std::vector<double> t, x;
  const double dt = 1.0 / 240.0;
  for (int i = 0; i < int(6 * expected / dt); ++i) {
    world.Run(dt, dt);
    t.push_back((i + 1) * dt);
    x.push_back(action.state().position_ned.x());
    ASSERT_LT(std::abs(x.back()), 0.21) << "oscillation grew at t = " << t.back();
  }
  const std::vector<double> crossings = UpwardCrossings(t, x);
  ASSERT_GE(crossings.size(), 4u);
  EXPECT_NEAR(MeanPeriod(crossings), expected, 0.005 * expected);
}

INSTANTIATE_TEST_SUITE_P(MassRatios, AddedMassOscillation,
                         ::testing::Values(0.1, 0.5, 1.0, 2.0, 5.0, 10.0));

TEST(Hydrostatics, RollPeriodIsTheMetacentricPendulum) {
  // T = 2π √((I_xx + A_44) / (W · BG)) at small angles; the added mass is stated about the CG so
  // roll does not couple into sway.
  const double bg = 0.05;
  VehicleModel model = SpheroidModel(3.0, 0.6, bg);
  model.added_mass.matrix(3, 3) = 0.3 * model.mass.inertia(0, 0);
  TestWorld world;
  auto& action = world.AddVehicle(model, Vector3(0, 0, 30), {2.0 * kPi / 180, 0, 0});
  const double W = model.mass.mass * kG;
  const double expected =
      2 * kPi * std::sqrt((model.mass.inertia(0, 0) + model.added_mass.matrix(3, 3)) / (W * bg));
  std::vector<double> t, x;
  const double dt = 1.0 / 240.0;
  for (int i = 0; i < int(5 * expected / dt); ++i) {
    world.Run(dt, dt);
    t.push_back((i + 1) * dt);
    x.push_back(action.state().attitude().roll);
  }
  const std::vector<double> crossings = UpwardCrossings(t, x);
  ASSERT_GE(crossings.size(), 3u);
  EXPECT_NEAR(MeanPeriod(crossings), expected, 0.01 * expected);
}

TEST(Damping, QuadraticDecayFollowsTheAnalyticLaw) {
  // m_t u̇ = −k u|u|  ⇒  u(t) = u0 / (1 + k u0 t / m_t), m_t = m + m_a.
  const double R = 0.5, cd = 0.47;
  VehicleModel model = SphereModel(R, 1.0, cd);
  TestWorld world;
  auto& action = world.AddVehicle(model, Vector3(0, 0, 30));
  const double u0 = 2.0;
  Vector6 nu = Vector6::Zero();
  nu[kSurge] = u0;
  world.SetBodyVelocity(action, nu);
  const double k = 0.5 * kRho * cd * kPi * R * R;
  const double m_t = model.mass.mass + model.added_mass.matrix(0, 0);
  for (double t : {1.0, 5.0, 20.0, 60.0}) {
    world.Run(t - action.state().time);
    const double expected = u0 / (1 + k * u0 * t / m_t);
    EXPECT_NEAR(action.state().nu[kSurge], expected, 0.005 * expected) << "t = " << t;
  }
}

TEST(AddedMass, MunkMomentOfASpheroidAtAYawAngle) {
  // N = (Y_v̇ − X_u̇) u v = (A11 − A22) u v, destabilising (turns the nose away from the flow).
  // A11 and A22 from Lamb's table for L/D = 5: k1 = 0.059121, k2 = 0.894261.
  const double L = 5.0, D = 1.0;
  VehicleModel model = SpheroidModel(L, D);
  TestWorld world;
  auto& action = world.AddVehicle(model, Vector3(0, 0, 30));
  const double u = 2.0, v = 0.4;
  Vector6 nu = Vector6::Zero();
  nu[kSurge] = u;
  nu[kSway] = v;
  world.SetBodyVelocity(action, nu);
  world.Run(1.0 / 1000.0, 1.0 / 1000.0);
  const double m_disp = kRho * 4.0 / 3.0 * kPi * (L / 2) * (D / 2) * (D / 2);
  const double expected = (0.059121 - 0.894261) * m_disp * u * v;
  EXPECT_NEAR(action.wrenches().added_mass_coriolis.moment.z(), expected,
              0.01 * std::abs(expected));
  EXPECT_LT(expected, 0.0);  // positive v (flow from starboard) gives a moment to port: unstable
}

TEST(Energy, KineticEnergyNeverIncreasesWithoutDampingOrActuators) {
  // The Coriolis terms of rigid body and added mass are skew-symmetric: they exchange energy
  // between the degrees of freedom but add none. 1000 s of tumbling, anisotropic added mass.
  VehicleModel model = SpheroidModel(4.0, 0.8);
  model.mass.center_of_gravity = Vector3(0.1, 0, 0.05);
  model.hydrostatics.center_of_buoyancy = model.mass.center_of_gravity;  // no restoring moment
  TestWorld world;
  auto& action = world.AddVehicle(model, Vector3(0, 0, 100));
  Vector6 nu;
  nu << 1.0, 0.3, -0.2, 0.4, 0.25, -0.3;
  world.SetBodyVelocity(action, nu);
  // From the end of the first substep: the velocity set in the world frame rides Bullet's first
  // rotation of the body before the action first acts.
  world.Run(1.0 / 240.0);
  const double e0 = action.KineticEnergy();
  // The step keeps ½νᵀMν to rounding (trapezoidal C, velocities kept in double in the body
  // frame): 240,000 substeps of 1e-16 rounding stay far below 1e-9 in either precision.
  const double tolerance = 1e-9;
  double e_max = e0;
  for (int second = 0; second < 1000; ++second) {
    world.Run(1.0);
    e_max = std::max(e_max, action.KineticEnergy());
  }
  EXPECT_LE(e_max, e0 * (1 + tolerance));
  EXPECT_NEAR(action.KineticEnergy(), e0, tolerance * e0) << "nor should it dissipate";
}

TEST(Current, CarriesANeutralBodyWithTheWater) {
  // Released at rest in a 0.5 m/s current, the sphere meets the water at u_r = −0.5 m/s, and
  // quadratic drag brings it to the water's speed as u_r(t) = u_r0 / (1 + k |u_r0| t / (m + m_a)).
  WaterSettings water;
  water.current.velocity_ned = Vector3(0.5, 0.0, 0.0);
  TestWorld world({}, water);
  const double R = 0.5, cd = 0.47;
  const VehicleModel model = SphereModel(R, 1.0, cd);
  auto& action = world.AddVehicle(model, Vector3(0, 0, 30));
  const double k = 0.5 * kRho * cd * kPi * R * R;
  const double m_t = model.mass.mass + model.added_mass.matrix(0, 0);
  for (double t : {10.0, 100.0, 1000.0}) {
    world.Run(t - action.state().time);
    const double expected = -0.5 / (1 + k * 0.5 * t / m_t);
    EXPECT_NEAR(action.state().nu_r[kSurge], expected, 0.01 * std::abs(expected)) << "t = " << t;
  }
  EXPECT_NEAR(action.state().nu[kSurge], 0.5, 0.005);  // moving with the water
  EXPECT_NEAR(action.state().nu[kSway], 0.0, 1e-6);
}

TEST(Current, ABodyHeldStillFeelsItsDrag) {
  // Held by a constraint at its centre, the sphere meets the current at 0.5 m/s: ½ρC_dA·0.5².
  WaterSettings water;
  water.current.velocity_ned = Vector3(0.5, 0.0, 0.0);
  TestWorld world({}, water);
  const double R = 0.5, cd = 0.47;
  auto& action = world.AddVehicle(SphereModel(R, 1.0, cd), Vector3(0, 0, 30));
  btPoint2PointConstraint hold(*action.body(), btVector3(0, 0, 0));
  world.world().addConstraint(&hold);
  world.Run(5.0);
  world.world().removeConstraint(&hold);
  const double drag = 0.5 * kRho * cd * kPi * R * R * 0.25;
  EXPECT_NEAR(action.wrenches().damping.force.x(), drag, 0.01 * drag);  // pushes it north
  EXPECT_LT(action.state().Speed(), 1e-3);
}

// A manoeuvring hull for the stepping and frame checks: heavy, damped, CB above CG, turning.
struct Manoeuvre {
  VehicleModel model;
  Vector3 start_ned{10, -5, 40};
  EulerAngles attitude{0.2, -0.1, 0.8};
  Vector6 nu = (Vector6() << 1.5, 0.2, -0.1, 0.3, -0.2, 0.25).finished();
  WaterSettings water;

  Manoeuvre() {
    model = SpheroidModel(4.0, 0.8, 0.04);
    model.mass.mass *= 1.01;
    auto add = [&](const char* name, double c) {
      ParsedCoefficient p;
      std::string error;
      ParseCoefficientName(name, &p, &error);
      p.term.coefficient = c;
      model.terms.push_back(p.term);
    };
    add("Xu|u|", -30);
    add("Yv|v|", -600);
    add("Zw|w|", -600);
    add("Kp|p|", -20);
    add("Mq|q|", -400);
    add("Nr|r|", -400);
    add("Yuv", -150);
    add("Nuv", -60);
    water.current.velocity_ned = Vector3(0.2, -0.1, 0.0);
  }
};

struct Sample {
  Vector3 position_ned;
  EulerAngles attitude;
};

Sample RunManoeuvre(const Manoeuvre& m, const WorldFrame& frame, double seconds, double substep,
                    int substeps_per_call) {
  TestWorld world(frame, m.water);
  auto& action = world.AddVehicle(m.model, m.start_ned, m.attitude);
  world.SetBodyVelocity(action, m.nu);
  const long calls = std::lround(seconds / (substep * substeps_per_call));
  for (long i = 0; i < calls; ++i) {
    world.world().stepSimulation(btScalar(substep * substeps_per_call), substeps_per_call,
                                 btScalar(substep));
  }
  return {action.state().position_ned, action.state().attitude()};
}

TEST(Stepping, TrajectoryDoesNotDependOnHowStepsAreChunked) {
  // Forces applied in updateAction would accumulate across substeps; impulses do not.
  const Manoeuvre m;
  const double h = 1.0 / 240.0;
  const Sample reference = RunManoeuvre(m, {}, 5.0, h, 1);
  for (int k : {2, 4, 8}) {
    const Sample s = RunManoeuvre(m, {}, 5.0, h, k);
    EXPECT_EQ(s.position_ned, reference.position_ned) << k << " substeps per call";
    EXPECT_EQ(s.attitude.yaw, reference.attitude.yaw) << k << " substeps per call";
  }
  // stepSimulation(1/60, 10, 1/240): four substeps per call, chosen by Bullet's clock.
  TestWorld world({}, m.water);
  auto& action = world.AddVehicle(m.model, m.start_ned, m.attitude);
  world.SetBodyVelocity(action, m.nu);
  for (int i = 0; i < 300; ++i) world.world().stepSimulation(btScalar(1.0 / 60.0), 10, btScalar(h));
  EXPECT_NEAR((action.state().position_ned - reference.position_ned).norm(), 0.0,
              kSinglePrecision ? 1e-4 : 1e-9);
}

TEST(Frames, NedTrajectoryIsTheSameInZUpYUpAndRotatedWorlds) {
  const Manoeuvre m;
  const double h = 1.0 / 240.0;
  const Sample z_up = RunManoeuvre(m, {WorldFrame::Up::kZ, 0.0}, 10.0, h, 1);
  // Tolerances: float rounding of positions near 40 m and of velocities, over 2400 substeps.
  const double tol = kSinglePrecision ? 2e-3 : 1e-8;
  for (const WorldFrame frame :
       {WorldFrame{WorldFrame::Up::kY, 0.0}, WorldFrame{WorldFrame::Up::kZ, kPi / 6},
        WorldFrame{WorldFrame::Up::kY, kPi / 6}}) {
    const Sample s = RunManoeuvre(m, frame, 10.0, h, 1);
    EXPECT_NEAR((s.position_ned - z_up.position_ned).norm(), 0.0, tol);
    EXPECT_NEAR(s.attitude.roll, z_up.attitude.roll, tol);
    EXPECT_NEAR(s.attitude.pitch, z_up.attitude.pitch, tol);
    EXPECT_NEAR(s.attitude.yaw, z_up.attitude.yaw, tol);
  }
}

TEST(Stepping, ErrorShrinksAtFirstOrderWithTheSubstep) {
  // Bullet's semi-implicit Euler and our linearly implicit velocity step are both first order:
  // halving the substep should halve the error against a fine reference.
  const Manoeuvre m;
  const double T = 10.0;
  const Sample reference = RunManoeuvre(m, {}, T, 1.0 / 3840.0, 1);
  std::vector<double> errors;
  for (double h : {1.0 / 30, 1.0 / 60, 1.0 / 120, 1.0 / 240}) {
    errors.push_back((RunManoeuvre(m, {}, T, h, 1).position_ned - reference.position_ned).norm());
  }
  for (size_t i = 0; i + 1 < errors.size(); ++i) {
    const double order = std::log2(errors[i] / errors[i + 1]);
    EXPECT_GT(order, 0.8) << "h = 1/" << 30 * (1 << i) << " error " << errors[i];
    EXPECT_LT(order, 1.3) << "h = 1/" << 30 * (1 << i) << " error " << errors[i];
  }
}

}  // namespace
}  // namespace avalon
