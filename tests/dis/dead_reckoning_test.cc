#include "avalon/dis/dead_reckoning.h"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace avalon {
namespace {

constexpr double kPi = 3.14159265358979323846;
using A = DeadReckoningAlgorithm;

DeadReckoningState State(A algorithm) {
  DeadReckoningState s;
  s.algorithm = algorithm;
  s.location_E = {6378137.0, 10.0, -20.0};
  s.R_ES = Eigen::AngleAxisd(0.3, Vector3(1, 2, 3).normalized()).toRotationMatrix();
  s.linear_velocity = {1.5, -0.5, 0.25};
  s.linear_acceleration = {0.1, 0.2, -0.05};
  s.angular_velocity_S = {0.01, -0.02, 0.05};
  return s;
}

TEST(DeadReckoning, StaticAndOtherAndUnknownAlgorithmsHoldThePose) {
  for (A a : {A::kStatic, A::kOther, A(10), A(255)}) {
    const DeadReckoningState s = State(a);
    const DeadReckonedPose p = DeadReckon(s, 7.0);
    EXPECT_EQ(p.location_E, s.location_E) << ToString(a);
    EXPECT_EQ(p.R_ES, s.R_ES) << ToString(a);
  }
}

TEST(DeadReckoning, WorldFirstOrderMovesInAStraightLine) {
  for (A a : {A::kFpw, A::kRpw}) {
    const DeadReckoningState s = State(a);
    const double t = 4.0;
    EXPECT_LT((DeadReckon(s, t).location_E - (s.location_E + s.linear_velocity * t)).norm(), 1e-9);
  }
}

TEST(DeadReckoning, WorldSecondOrderAddsHalfATSquared) {
  for (A a : {A::kFvw, A::kRvw}) {
    const DeadReckoningState s = State(a);
    const double t = 4.0;
    const Vector3 expected =
        s.location_E + s.linear_velocity * t + 0.5 * s.linear_acceleration * t * t;
    EXPECT_LT((DeadReckon(s, t).location_E - expected).norm(), 1e-9);
    EXPECT_LT(
        (DeadReckon(s, t).velocity_E - (s.linear_velocity + s.linear_acceleration * t)).norm(),
        1e-12);
  }
}

TEST(DeadReckoning, FixedAlgorithmsKeepOrientationAndRotatingOnesTurnAtTheBodyRate) {
  for (A a : {A::kFpw, A::kFvw, A::kFpb, A::kFvb}) {
    const DeadReckoningState s = State(a);
    EXPECT_EQ(DeadReckon(s, 3.0).R_ES, s.R_ES) << ToString(a);
  }
  for (A a : {A::kRpw, A::kRvw, A::kRpb, A::kRvb}) {
    const DeadReckoningState s = State(a);
    const double t = 3.0;
    const Vector3 w = s.angular_velocity_S;
    // Constant body rate: R(t) = R0 · rotation of |w| t about w (expressed in the body).
    const Matrix3 expected = s.R_ES * Eigen::AngleAxisd(w.norm() * t, w.normalized()).matrix();
    EXPECT_LT((DeadReckon(s, t).R_ES - expected).norm(), 1e-12) << ToString(a);
  }
}

TEST(DeadReckoning, BodyAxisFirstOrderTracesTheTurningCircle) {
  // Surge u with yaw rate r (z down: positive r turns to starboard) draws a circle of radius
  // u / r. After half a turn the vehicle is 2u/r to starboard of where it began, heading back.
  DeadReckoningState s;
  s.algorithm = A::kRpb;
  const double u = 2.0, r = 0.1;
  s.linear_velocity = {u, 0, 0};
  s.angular_velocity_S = {0, 0, r};
  const double t = kPi / r;
  const DeadReckonedPose p = DeadReckon(s, t);
  EXPECT_LT((p.location_E - Vector3(0, 2 * u / r, 0)).norm(), 1e-9);
  EXPECT_LT((p.R_ES.col(0) - Vector3(-1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((p.velocity_E - Vector3(-u, 0, 0)).norm(), 1e-9);
  // A quarter turn: (r_c, r_c) from the start.
  EXPECT_LT((DeadReckon(s, t / 2).location_E - Vector3(u / r, u / r, 0)).norm(), 1e-9);
}

// ∫0^t R0 exp([w]× τ) (v + a τ) dτ by composite Simpson's rule, an oracle independent of the
// closed-form R1 and R2.
Vector3 BodyPathByQuadrature(const DeadReckoningState& s, double t, bool second_order) {
  const int n = 2000;
  const double h = t / n;
  Vector3 sum = Vector3::Zero();
  for (int i = 0; i <= n; ++i) {
    const double tau = i * h;
    const Vector3 v =
        s.linear_velocity + (second_order ? Vector3(s.linear_acceleration * tau) : Vector3::Zero());
    const Matrix3 R = s.R_ES * RotationFromAngularVelocity(s.angular_velocity_S, tau);
    const double weight = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    sum += weight * (R * v);
  }
  return s.location_E + sum * h / 3;
}

TEST(DeadReckoning, BodyAxisPathsMatchQuadratureOfTheRotatingVelocity) {
  for (A a : {A::kFpb, A::kRpb, A::kRvb, A::kFvb}) {
    const bool second = a == A::kRvb || a == A::kFvb;
    for (double t : {0.5, 5.0, 40.0}) {
      const DeadReckoningState s = State(a);
      const Vector3 expected = BodyPathByQuadrature(s, t, second);
      EXPECT_LT((DeadReckon(s, t).location_E - expected).norm(), 1e-7) << ToString(a) << " t=" << t;
    }
  }
}

TEST(DeadReckoning, BodyAxisSeriesAndClosedFormAgreeAtTheirBoundary) {
  // |w| t just below and above the switch (1e-3) must give the same path to rounding.
  DeadReckoningState s = State(A::kRvb);
  const double t = 1.0;
  s.angular_velocity_S = Vector3(0, 0, 1) * (1e-3 * (1 - 1e-9));
  const Vector3 below = DeadReckon(s, t).location_E;
  s.angular_velocity_S = Vector3(0, 0, 1) * (1e-3 * (1 + 1e-9));
  const Vector3 above = DeadReckon(s, t).location_E;
  EXPECT_LT((below - above).norm(), 1e-9);
  s.angular_velocity_S.setZero();
  const Vector3 still = DeadReckon(s, t).location_E;
  const Vector3 straight =
      s.location_E + s.R_ES * (s.linear_velocity * t + 0.5 * s.linear_acceleration * t * t);
  EXPECT_LT((still - straight).norm(), 1e-12);
}

TEST(DeadReckoning, BodyStateOfASteadyTurnHasNoBodyAcceleration) {
  // Steady turn: constant body velocity; the world acceleration is all centripetal (ω × v).
  EntityMotion m;
  m.R_ES = Eigen::AngleAxisd(0.7, Vector3::UnitZ()).toRotationMatrix();
  const Vector3 v_S(2, 0.1, 0), w_S(0, 0, 0.05);
  m.velocity_E = m.R_ES * v_S;
  m.acceleration_E = m.R_ES * w_S.cross(v_S);
  m.angular_velocity_S = w_S;
  const DeadReckoningState s = MakeDeadReckoningState(A::kRvb, m);
  EXPECT_LT((s.linear_velocity - v_S).norm(), 1e-12);
  EXPECT_LT(s.linear_acceleration.norm(), 1e-12);
  const DeadReckoningState w = MakeDeadReckoningState(A::kRvw, m);
  EXPECT_LT((w.linear_acceleration - m.acceleration_E).norm(), 1e-12);
  EXPECT_EQ(MakeDeadReckoningState(A::kFpw, m).linear_acceleration, Vector3::Zero());
  EXPECT_EQ(MakeDeadReckoningState(A::kStatic, m).linear_velocity, Vector3::Zero());
}

TEST(DeadReckoning, PduFieldsCarryTheStateThroughFloatRounding) {
  const DeadReckoningState s = State(A::kRvw);
  EntityStatePdu pdu;
  WriteDeadReckoningState(s, &pdu);
  const DeadReckoningState back = DeadReckoningStateFromPdu(pdu);
  EXPECT_EQ(back.algorithm, s.algorithm);
  EXPECT_EQ(back.location_E, s.location_E) << "location is double on the wire";
  EXPECT_LT((back.linear_velocity - s.linear_velocity).norm(), 1e-6);
  EXPECT_LT((back.R_ES - s.R_ES).norm(), 1e-6);
}

}  // namespace
}  // namespace avalon
