#include "avalon/actuators/thruster.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "actuators/actuator_test_support.h"
#include "avalon/actuators/propulsor.h"

namespace avalon {
namespace {

using testing::EffectorBench;

ThrusterSettings Bollard() {
  ThrusterSettings s;
  s.name = "test";
  s.diameter = 0.3;
  s.thrust_coefficient.polynomial = {0.4};
  s.torque_coefficient.polynomial = {0.05};
  s.dynamics = RotorDynamics::kInstant;
  s.max_rpm = 2000;
  return s;
}

TEST(Thruster, BollardThrustEqualsRhoD4KtNSquared) {
  EffectorBench bench;
  Thruster thruster(Bollard());
  thruster.SetRpm(600);  // n = 10 rev/s
  const EffectorOutput out = bench.Step(thruster, 0.01);
  const double expected = 1025.0 * std::pow(0.3, 4) * 0.4 * 10.0 * 10.0;  // 332.1 N
  EXPECT_NEAR(out.wrench.force.x(), expected, 1e-9 * expected);
  EXPECT_NEAR(out.wrench.force.y(), 0, 1e-12);
  EXPECT_NEAR(thruster.thrust(), expected, 1e-9 * expected);
}

TEST(Thruster, ReactionTorqueOpposesARightHandedPropeller) {
  EffectorBench bench;
  ThrusterSettings s = Bollard();
  s.position = Vector3(-1.0, 0.0, 0.2);
  Thruster thruster(s);
  thruster.SetRpm(600);
  const EffectorOutput out = bench.Step(thruster, 0.01);
  const double thrust = 1025.0 * std::pow(0.3, 4) * 0.4 * 100.0;
  const double torque = 1025.0 * std::pow(0.3, 5) * 0.05 * 100.0;  // 12.45 N·m
  // Moment about O: the thrust's lever arm plus the reaction −Q·x̂ (the hull is driven the
  // opposite way to a propeller turning right-handed about +x, as REMUS's Kprop < 0).
  const Vector3 expected = s.position.cross(Vector3(thrust, 0, 0)) - torque * Vector3::UnitX();
  EXPECT_NEAR((out.wrench.moment - expected).norm(), 0, 1e-9 * torque);
  EXPECT_LT(out.wrench.moment.x(), 0);
  // A left-handed propeller turns the hull the other way; reversing n does too.
  s.handedness = -1;
  Thruster left(s);
  left.SetRpm(600);
  EXPECT_NEAR(bench.Step(left, 0.01).wrench.moment.x(), +torque, 1e-9 * torque);
  thruster.SetRpm(-600);
  EXPECT_NEAR(bench.Step(thruster, 0.01).wrench.moment.x(), +torque, 1e-9 * torque);
}

TEST(Thruster, FirstOrderStepResponseHasTheStatedTimeConstant) {
  for (double dt : {0.001, 0.01, 0.05}) {
    EffectorBench bench;
    ThrusterSettings s = Bollard();
    s.dynamics = RotorDynamics::kFirstOrder;
    s.time_constant = 0.5;
    Thruster thruster(s);
    thruster.SetRpm(1000);
    bench.Run(thruster, 0.5, dt);
    // Exact discretisation: 1 − e^{−1} of the step after one time constant, whatever dt.
    EXPECT_NEAR(thruster.rpm(), 1000 * (1 - std::exp(-1.0)), 1e-6) << "dt " << dt;
    bench.Run(thruster, 1.0, dt);
    EXPECT_NEAR(thruster.rpm(), 1000 * (1 - std::exp(-3.0)), 1e-6) << "dt " << dt;
  }
}

TEST(Thruster, MotorSettlesOnTheCommandAndStaysStableAtLargeSteps) {
  for (double dt : {0.001, 0.1, 1.0}) {
    EffectorBench bench;
    ThrusterSettings s = Bollard();
    s.dynamics = RotorDynamics::kMotor;
    s.motor.inertia = 0.02;
    s.motor.torque_constant = 0.2;
    s.motor.back_emf_constant = 0.2;
    s.motor.resistance = 0.5;
    s.motor.max_voltage = 200;
    Thruster thruster(s);
    thruster.SetRpm(900);
    double previous = 0;
    bool monotonic = true;
    for (int i = 0; i < int(20.0 / dt); ++i) {
      bench.Step(thruster, dt);
      monotonic = monotonic && thruster.rpm() >= previous - 1e-9;
      previous = thruster.rpm();
    }
    EXPECT_TRUE(monotonic) << "dt " << dt;
    EXPECT_NEAR(thruster.rpm(), 900, 0.5) << "dt " << dt;
  }
}

ThrusterSettings Motor() {
  ThrusterSettings s = Bollard();
  s.dynamics = RotorDynamics::kMotor;
  s.motor.inertia = 0.02;
  s.motor.torque_constant = 0.2;
  s.motor.back_emf_constant = 0.2;
  s.motor.resistance = 0.5;
  s.motor.max_voltage = 200;
  return s;
}

TEST(Thruster, MotorAsternCarriesTheReverseTorqueCurve) {
  // Steady running astern: the motor's torque balances the water's torque of the reverse curve,
  // τ_m = ρD⁵K_Q,rev n² (analytic, at J = 0), and the hull takes it with the astern sign.
  EffectorBench bench;
  ThrusterSettings s = Motor();
  s.reverse_thrust_coefficient.polynomial = {0.3};
  s.reverse_torque_coefficient.polynomial = {0.08};  // forward 0.05
  Thruster thruster(s);
  thruster.SetRpm(-900);  // n = −15 rev/s
  const EffectorOutput out = bench.Run(thruster, 20.0, 0.01);
  const double q = 1025.0 * std::pow(0.3, 5) * 0.08 * 15.0 * 15.0;  // 44.8 N·m
  EXPECT_NEAR(thruster.rpm(), -900, 1e-6);
  EXPECT_NEAR(thruster.torque(), -q, 1e-9 * q);
  EXPECT_NEAR(thruster.motor_torque(), -q, 1e-6 * q);
  EXPECT_NEAR(out.wrench.moment.x(), +q, 1e-6 * q);  // right-handed astern: hull turns about +x
}

TEST(Thruster, MotorWindmillsWhenTheFlowDrivesThePropeller) {
  // K_Q = 0.05 − 0.1 J is negative beyond J = 0.5: at 300 rpm (n = 5 rev/s) with 1.2 m/s of
  // advance, J = 0.8 and the water drives the propeller. In steady running the motor brakes it
  // (a generator: negative torque and current), the hull is pushed about +x, the opposite of
  // driving, and the shaft power 2πnQ is negative (the flow does work on the shaft).
  EffectorBench bench;
  ThrusterSettings s = Motor();
  s.torque_coefficient.polynomial = {0.05, -0.1};
  Thruster thruster(s);
  bench.state.nu(0) = 1.2;
  thruster.SetRpm(300);
  const EffectorOutput out = bench.Run(thruster, 20.0, 0.01);
  const double q = 1025.0 * std::pow(0.3, 5) * (0.05 - 0.1 * 0.8) * 25.0;  // −1.87 N·m
  ASSERT_LT(q, 0);
  EXPECT_NEAR(thruster.rpm(), 300, 1e-6);
  EXPECT_NEAR(thruster.motor_torque(), q, 1e-6 * std::abs(q));
  EXPECT_NEAR(out.wrench.moment.x(), -q, 1e-6 * std::abs(q));
  EXPECT_LT(thruster.power(), 0);
}

TEST(Thruster, MotorExchangesAngularMomentumWithTheHullExactly) {
  // Spin-up from rest and a reversal: the hull's angular impulse about the axis plus the rotor's
  // change of angular momentum J Δω equals the water's angular impulse on the propeller, −∫Q dt
  // (the motor's torque is internal). Rounding only: 1e-9 of the largest term.
  for (double dt : {0.001, 0.05}) {
    EffectorBench bench;
    ThrusterSettings s = Motor();
    Thruster thruster(s);
    bench.state.nu(0) = 0.5;
    double hull = 0, water = 0, scale = 0;
    auto run = [&](double rpm, double seconds) {
      thruster.SetRpm(rpm);
      for (int i = 0; i < int(seconds / dt + 0.5); ++i) {
        hull += bench.Step(thruster, dt).wrench.moment.x() * dt;
        water -= thruster.torque() * dt;
        scale = std::max(scale, std::abs(thruster.motor_torque()) * dt);
      }
    };
    run(1200, 1.0);
    const double omega_1 = thruster.rpm() * 2 * M_PI / 60;
    // While spinning up the motor's torque exceeds the load by J ω̇: the hull feels more than Q.
    EXPECT_GT(std::abs(thruster.motor_torque()), 0);
    run(-800, 2.0);
    const double rotor = s.motor.inertia * thruster.rpm() * 2 * M_PI / 60;
    EXPECT_GT(omega_1, 0);
    EXPECT_NEAR(hull + rotor, water, 1e-9 * std::max(scale, std::abs(rotor))) << "dt " << dt;
    // Q alone would miss the rotor's angular momentum: the test can tell the difference.
    EXPECT_GT(std::abs(rotor), 1e3 * 1e-9 * std::max(scale, std::abs(rotor)));
  }
}

TEST(Thruster, MotorReactionExceedsTheLoadWhileSpinningUp) {
  // First substep from rest at full voltage: the rotor barely turns, Q ≈ 0, but the motor's
  // torque k_t·i is nearly the stall torque k_t V/R; the hull takes that, not Q.
  EffectorBench bench;
  ThrusterSettings s = Motor();
  Thruster thruster(s);
  thruster.SetRpm(1200);
  const EffectorOutput out = bench.Step(thruster, 1e-4);
  EXPECT_GT(thruster.motor_torque(), 100 * std::abs(thruster.torque()));
  EXPECT_NEAR(out.wrench.moment.x(), -thruster.motor_torque(), 1e-12);
}

TEST(Thruster, MotorVoltageLimitCapsTheSpeed) {
  EffectorBench bench;
  ThrusterSettings s = Bollard();
  s.dynamics = RotorDynamics::kMotor;
  s.motor.max_voltage = 10;  // no-load ceiling: ω = V/k_e = 100 rad/s = 955 rpm
  s.motor.back_emf_constant = 0.1;
  Thruster thruster(s);
  thruster.SetRpm(2000);
  bench.Run(thruster, 30, 0.01);
  EXPECT_LT(thruster.rpm(), 955.0);
  EXPECT_GT(thruster.rpm(), 0.0);
}

TEST(Thruster, AdvanceRatioUsesTheAxialInflowThroughTheWater) {
  EffectorBench bench;
  ThrusterSettings s = Bollard();
  s.thrust_coefficient.polynomial = {0.4, -0.3};  // K_T = 0.4 − 0.3 J
  s.wake_fraction = 0.2;
  Thruster thruster(s);
  thruster.SetRpm(600);
  bench.state.nu(0) = 1.25;  // V_a = (1 − 0.2)·1.25 = 1 m/s, J = 1/(10·0.3)
  const double j = 1.0 / 3.0;
  EXPECT_NEAR(bench.Step(thruster, 0.01).wrench.force.x(),
              1025.0 * std::pow(0.3, 4) * (0.4 - 0.3 * j) * 100.0, 1e-9);
  EXPECT_NEAR(thruster.advance_ratio(), j, 1e-12);
  // A current from ahead at the same speed, with the vehicle held, is the same inflow.
  bench.state.nu.setZero();
  bench.state.current_S = Vector3(-1.25, 0, 0);
  bench.Step(thruster, 0.01);
  EXPECT_NEAR(thruster.advance_ratio(), j, 1e-12);
}

TEST(Thruster, StaysFiniteAsTheShaftStopsInAStream) {
  // A cubic K_T(J) times n² would grow like V_a³/n as n → 0; the curve is held at |J| ≤ 5.
  EffectorBench bench;
  ThrusterSettings s = Bollard();
  s.thrust_coefficient.polynomial = {0.4, -0.3, 0.0, -0.05};
  s.dynamics = RotorDynamics::kFirstOrder;
  s.time_constant = 0.1;
  Thruster thruster(s);
  thruster.SetRpm(600);
  bench.Run(thruster, 1.0, 0.01);
  thruster.SetRpm(0);
  bench.state.nu(0) = 2.0;
  double largest = 0;
  for (int i = 0; i < 2000; ++i)
    largest = std::max(largest, std::abs(bench.Step(thruster, 0.01).wrench.force.x()));
  EXPECT_TRUE(std::isfinite(largest));
  EXPECT_LT(largest, 1000.0);
}

TEST(Thruster, TableCurveInterpolatesLinearlyAndHoldsItsEnds) {
  PropellerCurve curve;
  curve.table_j = {0.0, 0.5, 1.0};
  curve.table_value = {0.4, 0.3, 0.0};
  EXPECT_DOUBLE_EQ(curve.Evaluate(0.25), 0.35);
  EXPECT_DOUBLE_EQ(curve.Evaluate(0.75), 0.15);
  EXPECT_DOUBLE_EQ(curve.Evaluate(-1.0), 0.4);
  EXPECT_DOUBLE_EQ(curve.Evaluate(2.0), 0.0);
  curve.table_value = {0.4, 0.3};
  EXPECT_THROW(curve.Validate("kt"), std::invalid_argument);
}

TEST(Thruster, ReverseUsesItsOwnCurve) {
  EffectorBench bench;
  ThrusterSettings s = Bollard();
  s.reverse_thrust_coefficient.polynomial = {0.25};
  Thruster thruster(s);
  thruster.SetRpm(-600);
  EXPECT_NEAR(bench.Step(thruster, 0.01).wrench.force.x(),
              -1025.0 * std::pow(0.3, 4) * 0.25 * 100.0, 1e-9);
}

TEST(Thruster, DeadBandAndLimitsAreApplied) {
  EffectorBench bench;
  ThrusterSettings s = Bollard();
  s.dead_band_rpm = 50;
  s.max_rpm = 1000;
  s.max_thrust = 100;
  Thruster thruster(s);
  thruster.SetRpm(40);
  EXPECT_EQ(bench.Step(thruster, 0.01).wrench.force.norm(), 0.0);
  thruster.SetRpm(5000);
  EXPECT_EQ(thruster.rpm_command(), 1000);
  EXPECT_NEAR(bench.Step(thruster, 0.01).wrench.force.x(), 100.0, 1e-9);
  thruster.SetNormalized(-3);
  bench.Step(thruster, 0.01);
  EXPECT_EQ(thruster.rpm(), -1000);
}

TEST(Thruster, ThrustFadesAsTheThrusterLeavesTheWater) {
  Thruster thruster(Bollard());
  thruster.SetRpm(600);
  const double full = 1025.0 * std::pow(0.3, 4) * 0.4 * 100.0;
  EffectorBench deep(5.0), awash(0.0), dry(-1.0);
  EXPECT_NEAR(deep.Step(thruster, 0.01).wrench.force.x(), full, 1e-9);
  EXPECT_NEAR(awash.Step(thruster, 0.01).wrench.force.x(), 0.5 * full, 1e-9);
  EXPECT_EQ(dry.Step(thruster, 0.01).wrench.force.norm(), 0.0);
  EXPECT_EQ(dry.Step(thruster, 0.01).wrench.moment.norm(), 0.0);
}

TEST(Thruster, ThreeStateTogglesAsInTheThesis) {
  EffectorBench bench;
  ThrusterSettings s = Bollard();
  s.toggle_rpm = 500;
  Thruster thruster(s);
  thruster.SetToggle(+1);
  EXPECT_EQ(thruster.rpm_command(), 500);
  thruster.SetToggle(-1);
  EXPECT_EQ(thruster.rpm_command(), -500);
  thruster.SetToggle(0);
  EXPECT_EQ(thruster.rpm_command(), 0);
  EXPECT_THROW(thruster.SetToggle(2), std::invalid_argument);
}

TEST(Thruster, RejectsNonFiniteCommandsAndBadSettings) {
  Thruster thruster(Bollard());
  EXPECT_THROW(thruster.SetRpm(std::nan("")), std::invalid_argument);
  EXPECT_THROW(thruster.SetNormalized(INFINITY), std::invalid_argument);
  ThrusterSettings bad = Bollard();
  bad.diameter = 0;
  EXPECT_THROW(Thruster{bad}, std::invalid_argument);
  bad = Bollard();
  bad.direction = Vector3::Zero();
  EXPECT_THROW(Thruster{bad}, std::invalid_argument);
}

TEST(VectoredPropulsor, AzimuthSwingsThrustToStarboardAndYawsTheBowToPort) {
  EffectorBench bench;
  VectoredPropulsorSettings s;
  s.thruster = Bollard();
  s.thruster.position = Vector3(-7.6, 0, 0);
  s.azimuth.limit = 0.5;
  s.azimuth.rate_limit = 0.1;  // rad/s
  s.elevation.limit = 0.5;
  VectoredPropulsor propulsor(s);
  propulsor.SetRpm(600);
  propulsor.SetAzimuth(1.0);  // beyond the limit
  bench.Run(propulsor, 2.0, 0.01);
  EXPECT_NEAR(propulsor.azimuth(), 0.2, 1e-9);  // slew-rate limited
  bench.Run(propulsor, 10.0, 0.01);
  EXPECT_NEAR(propulsor.azimuth(), 0.5, 1e-12);  // angle limited
  const EffectorOutput out = bench.Step(propulsor, 0.01);
  const double thrust = 1025.0 * std::pow(0.3, 4) * 0.4 * 100.0;
  EXPECT_NEAR(out.wrench.force.y(), thrust * std::sin(0.5), 1e-9);
  EXPECT_LT(out.wrench.moment.z(), 0);  // N < 0: bow to port, as a positive rudder
  propulsor.SetAzimuth(0);
  propulsor.SetElevation(0.3);
  bench.Run(propulsor, 1.0, 0.01);
  const EffectorOutput up = bench.Step(propulsor, 0.01);
  EXPECT_LT(up.wrench.force.z(), 0);   // thrust tilted up
  EXPECT_LT(up.wrench.moment.y(), 0);  // M < 0: bow down, as a positive stern plane
}

}  // namespace
}  // namespace avalon
