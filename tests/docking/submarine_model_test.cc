// The thesis's submarine model (Zehner 1993 Eq 21-22, Heun integration) against its analytic
// solution: first-order responses and straight and circular tracks.
#include "avalon/docking/submarine_model.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

namespace avalon {
namespace {

SubmarineModel MakeModel(double time_constant, const SubmarineMotion& initial = {}) {
  SubmarineModelSettings settings;
  settings.time_constant = time_constant;
  settings.max_speed = 20;
  settings.max_yaw_rate = 0.1;
  return SubmarineModel(settings, initial);
}

TEST(SubmarineModel, SpeedFollowsTheFirstOrderResponseOfEq21) {
  SubmarineModel sub = MakeModel(10.0);
  sub.Command(5.0, 0.0);
  const double dt = 0.1;
  for (int i = 0; i < 300; ++i) sub.Step(dt);
  const double t = 30.0;
  // u(t) = u_c (1 − e^{−t/T}); Heun is second order, its error here is far below 1e-3.
  EXPECT_NEAR(sub.motion().speed, 5.0 * (1 - std::exp(-t / 10.0)), 1e-3);
  // Distance run: ∫u = u_c (t − T (1 − e^{−t/T})), heading north.
  EXPECT_NEAR(sub.motion().position_ned.x(), 5.0 * (t - 10.0 * (1 - std::exp(-t / 10.0))), 1e-2);
  EXPECT_NEAR(sub.motion().position_ned.y(), 0.0, 1e-12);
}

TEST(SubmarineModel, HeunErrorFallsWithTheSquareOfTheStep) {
  auto error = [](double dt) {
    SubmarineModel sub = MakeModel(5.0);
    sub.Command(2.0, 0.0);
    const int n = int(std::lround(10.0 / dt));
    for (int i = 0; i < n; ++i) sub.Step(dt);
    return std::abs(sub.motion().speed - 2.0 * (1 - std::exp(-10.0 / 5.0)));
  };
  const double ratio = error(0.2) / error(0.1);
  EXPECT_GT(ratio, 3.5);  // 4 for a second-order method
  EXPECT_LT(ratio, 4.5);
}

TEST(SubmarineModel, SteadyTurnTracesACircleOfRadiusSpeedOverYawRate) {
  SubmarineMotion start;
  start.speed = 4.0;
  start.yaw_rate = 0.02;
  SubmarineModel sub = MakeModel(20.0, start);
  sub.Command(4.0, 0.02);
  const double dt = 0.05;
  // A full circle takes 2π/r; the boat comes back to where it started.
  const int n = int(std::lround(2 * M_PI / 0.02 / dt));
  double max_radius_error = 0;
  const Vector3 center(0, 4.0 / 0.02, 0);  // to starboard of a boat heading north, turning right
  for (int i = 0; i < n; ++i) {
    sub.Step(dt);
    const double radius = (sub.motion().position_ned - center).head<2>().norm();
    max_radius_error = std::max(max_radius_error, std::abs(radius - 200.0));
  }
  EXPECT_LT(max_radius_error, 0.05);
  EXPECT_LT(sub.motion().position_ned.head<2>().norm(), 0.5);
}

TEST(SubmarineModel, ListAndTrimStayWhileTheBoatTurns) {
  SubmarineMotion start;
  start.attitude = {0.2, 0.05, 0.0};
  SubmarineModel sub = MakeModel(10.0, start);
  sub.Command(3.0, 0.05);
  for (int i = 0; i < 1000; ++i) sub.Step(0.05);
  EXPECT_DOUBLE_EQ(sub.motion().attitude.roll, 0.2);
  EXPECT_DOUBLE_EQ(sub.motion().attitude.pitch, 0.05);
  // Trimmed bow-up and moving ahead, it climbs: ḋ = −u sin θ.
  EXPECT_LT(sub.motion().position_ned.z(), 0.0);
}

TEST(SubmarineModel, CommandsAreClampedAndNonFiniteOnesRejected) {
  SubmarineModel sub = MakeModel(10.0);
  sub.Command(100.0, -1.0);
  EXPECT_DOUBLE_EQ(sub.commanded_speed(), 20.0);
  EXPECT_DOUBLE_EQ(sub.commanded_yaw_rate(), -0.1);
  EXPECT_THROW(sub.Command(std::numeric_limits<double>::quiet_NaN(), 0), std::invalid_argument);
  EXPECT_THROW(sub.Command(0, std::numeric_limits<double>::infinity()), std::invalid_argument);
  SubmarineModelSettings bad;
  bad.time_constant = 0;
  EXPECT_THROW(SubmarineModel(bad, {}), std::invalid_argument);
}

// §VII.A.2's orders through the course law of submarine_model.h: a 10° ordered course from rest
// follows the critically damped response e(t) = e₀ (1 + t/2T) e^(−t/2T), r(t) = e₀ t/(4T²)
// e^(−t/2T), with T = T_a the thesis's time constant, for several time constants.
class SubmarineOrderedCourse : public ::testing::TestWithParam<double> {};

TEST_P(SubmarineOrderedCourse, HeadingAndYawRateFollowTheAnalyticSolution) {
  const double T = GetParam();
  SubmarineMotion start;
  start.speed = 2.0;
  start.attitude.yaw = 0.3;
  SubmarineModel sub = MakeModel(T, start);
  sub.Command(2.0, 0.0);
  const double e0 = 10.0 * M_PI / 180;
  sub.OrderCourse(0.3 + e0);
  ASSERT_TRUE(sub.course_ordered());
  EXPECT_DOUBLE_EQ(sub.course_gain(), 1 / (4 * T));
  const double dt = 1.0 / 240;
  double max_heading_error = 0, max_rate_error = 0, min_error = e0;
  const int n = int(std::lround(10 * T / dt));
  for (int i = 1; i <= n; ++i) {
    sub.Step(dt);
    const double t = i * dt;
    const double decay = std::exp(-t / (2 * T));
    const double e = e0 * (1 + t / (2 * T)) * decay;
    const double r = e0 * t / (4 * T * T) * decay;
    max_heading_error =
        std::max(max_heading_error, std::abs(0.3 + e0 - e - sub.motion().attitude.yaw));
    max_rate_error = std::max(max_rate_error, std::abs(r - sub.motion().yaw_rate));
    min_error = std::min(min_error, 0.3 + e0 - sub.motion().attitude.yaw);
  }
  // Heun's error at dt = 1/240 s over these seconds is below 1e-9 rad; 1e-7 leaves room for
  // rounding. The response never overshoots (critical damping).
  EXPECT_LT(max_heading_error, 1e-7);
  EXPECT_LT(max_rate_error, 1e-9);
  EXPECT_GT(min_error, 0.0);
  // After 10 T the error is e₀ · 6 e^(−5) = 4 % of the order.
  EXPECT_NEAR(0.3 + e0 - sub.motion().attitude.yaw, e0 * 6 * std::exp(-5.0), 1e-7);
}

INSTANTIATE_TEST_SUITE_P(TimeConstants, SubmarineOrderedCourse,
                         ::testing::Values(10.0, 30.0, 60.0));

TEST(SubmarineModel, OrderedSpeedsFollowEq21AndKeepTheOrderedCourse) {
  // "Q": 4 knots from 1 m/s, then "A": all stop; u(t) = u_c + (u₀ − u_c) e^(−t/T_a) each time.
  const double T = 30.0, four_knots = 4 * 1852.0 / 3600;
  SubmarineMotion start;
  start.speed = 1.0;
  SubmarineModel sub = MakeModel(T, start);
  sub.OrderCourse(0.0);
  sub.OrderSpeed(four_knots);
  const double dt = 1.0 / 240;
  for (int i = 0; i < 240 * 45; ++i) sub.Step(dt);
  const double u45 = four_knots + (1.0 - four_knots) * std::exp(-45.0 / T);
  // Heun's global error on Eq 21 is about t h² |Δu| / (6 T³): 5e-9 m/s here.
  EXPECT_NEAR(sub.motion().speed, u45, 1e-8);
  EXPECT_TRUE(sub.course_ordered()) << "a speed order keeps the course";
  sub.OrderSpeed(0.0);
  for (int i = 0; i < 240 * 60; ++i) sub.Step(dt);
  EXPECT_NEAR(sub.motion().speed, u45 * std::exp(-60.0 / T), 1e-8);
  EXPECT_NEAR(sub.motion().attitude.yaw, 0.0, 1e-12);
  EXPECT_THROW(sub.OrderSpeed(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(sub.OrderCourse(std::numeric_limits<double>::infinity()), std::invalid_argument);
}

TEST(SubmarineModel, AnOrderedCourseAcrossNorthTurnsTheShortWay) {
  SubmarineMotion start;
  start.attitude.yaw = 5 * M_PI / 180;
  SubmarineModel sub = MakeModel(20.0, start);
  sub.OrderCourse(-5 * M_PI / 180 + 2 * M_PI);  // 355°: 10° to port, not 350° to starboard
  for (int i = 0; i < 240 * 10; ++i) {
    sub.Step(1.0 / 240);
    ASSERT_LE(sub.motion().yaw_rate, 0.0);
  }
  EXPECT_LT(sub.motion().attitude.yaw, 5 * M_PI / 180);
  sub.Command(0.0, 0.0);
  EXPECT_FALSE(sub.course_ordered()) << "a yaw-rate command ends the ordered course";
}

}  // namespace
}  // namespace avalon
