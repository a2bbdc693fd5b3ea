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

}  // namespace
}  // namespace avalon
