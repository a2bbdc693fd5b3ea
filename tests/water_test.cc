#include "avalon/water.h"

#include <cmath>

#include <gtest/gtest.h>

namespace avalon {
namespace {

const Vector3 kGravity(0, 0, -9.81);

TEST(Water, InterpolatesTheCurrentProfileLinearlyInDepth) {
  WaterSettings s;
  s.current.profile = {{10, Vector3(0.2, 0, 0)}, {30, Vector3(0.6, 0.2, 0)}};
  const Water water(s, kGravity);
  EXPECT_TRUE(water.CurrentNed(0).isApprox(Vector3(0.2, 0, 0)));
  EXPECT_TRUE(water.CurrentNed(20).isApprox(Vector3(0.4, 0.1, 0)));
  EXPECT_TRUE(water.CurrentNed(100).isApprox(Vector3(0.6, 0.2, 0)));
  // In a z-up world with x east, NED north is world +y.
  EXPECT_TRUE(water.Current_W(Vector3(0, 0, -20)).isApprox(Vector3(0.1, 0.4, 0)));
}

TEST(Water, VariationKeepsTheMeanAndItsStatedSpread) {
  // UUV Simulator's Gauss-Markov process decays to zero; ours varies about the mean with the
  // stated stationary standard deviation, whatever the step.
  WaterSettings s;
  s.current.velocity_ned = Vector3(0.5, 0, 0);
  s.current.variation = {true, 20.0, Vector3(0.1, 0.05, 0.0), 42};
  Water water(s, kGravity);
  const double dt = 0.5;
  const int n = 400000;  // 10,000 time constants: a sample error of about 1 % in σ
  double sum = 0, sum_sq = 0;
  for (int i = 0; i < n; ++i) {
    water.Advance(dt);
    const double u = water.CurrentNed(0).x();
    sum += u;
    sum_sq += u * u;
  }
  const double mean = sum / n;
  const double sigma = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.5, 0.005);
  EXPECT_NEAR(sigma, 0.1, 0.005);
  EXPECT_EQ(water.CurrentNed(0).z(), 0.0);
}

TEST(Water, SameSeedGivesTheSameCurrent) {
  WaterSettings s;
  s.current.variation = {true, 10.0, Vector3(0.1, 0.1, 0.1), 7};
  Water a(s, kGravity), b(s, kGravity);
  for (int i = 0; i < 1000; ++i) {
    a.Advance(0.01);
    b.Advance(0.01);
  }
  EXPECT_EQ(a.CurrentNed(5), b.CurrentNed(5));
}

TEST(Water, RejectsBadSettings) {
  WaterSettings s;
  s.density = -1;
  EXPECT_THROW(Water(s, kGravity), std::invalid_argument);
  s = {};
  s.current.profile = {{10, Vector3::Zero()}, {5, Vector3::Zero()}};
  EXPECT_THROW(Water(s, kGravity), std::invalid_argument);
  s = {};
  s.current.velocity_ned = Vector3(NAN, 0, 0);
  EXPECT_THROW(Water(s, kGravity), std::invalid_argument);
}

}  // namespace
}  // namespace avalon
