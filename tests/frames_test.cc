#include "avalon/frames.h"

#include <gtest/gtest.h>

namespace avalon {
namespace {

TEST(BodyAxes, FrdIsTheSnameFrameAndFluFlipsYAndZ) {
  EXPECT_TRUE(RotationFromBodyAxes("FRD").isApprox(Matrix3::Identity()));
  EXPECT_TRUE(
      RotationFromBodyAxes("FLU").isApprox(Vector3(1, -1, -1).asDiagonal().toDenseMatrix()));
  // A mesh whose x points to starboard and y forward, z up: S's forward axis is B's y.
  const Matrix3 R_BS = RotationFromBodyAxes("RFU");
  EXPECT_TRUE((R_BS * Vector3::UnitX()).isApprox(Vector3::UnitY()));
}

TEST(BodyAxes, RejectLeftHandedOrRepeatedAxes) {
  EXPECT_THROW(RotationFromBodyAxes("FRU"), std::invalid_argument);  // left-handed
  EXPECT_THROW(RotationFromBodyAxes("FFD"), std::invalid_argument);
  EXPECT_THROW(RotationFromBodyAxes("FR"), std::invalid_argument);
  EXPECT_THROW(RotationFromBodyAxes("XYZ"), std::invalid_argument);
}

TEST(Euler, RoundTripsAwayFromGimbalLock) {
  const EulerAngles e{0.3, -0.7, 2.5};
  const EulerAngles back = EulerFromRotation(RotationFromEuler(e));
  EXPECT_NEAR(back.roll, e.roll, 1e-12);
  EXPECT_NEAR(back.pitch, e.pitch, 1e-12);
  EXPECT_NEAR(back.yaw, e.yaw, 1e-12);
}

TEST(Euler, PositivePitchRaisesTheBow) {
  // Fossen's convention: θ > 0 is bow up, i.e. the body x axis gets a negative down component.
  const Matrix3 R_NS = RotationFromEuler({0, 0.2, 0});
  EXPECT_LT(R_NS(2, 0), 0.0);
}

TEST(NedFrame, FollowsGravityInAZUpWorld) {
  const NedFrame ned(Vector3(0, 0, -9.81), Vector3(1, 0, 0), Vector3(0, 0, 5));
  EXPECT_TRUE(ned.down_W().isApprox(Vector3(0, 0, -1)));
  EXPECT_TRUE(ned.R_WN().col(0).isApprox(Vector3(0, 1, 0)));  // x east ⇒ y north
  EXPECT_NEAR(ned.Depth(Vector3(3, 4, -15)), 20.0, 1e-12);
  EXPECT_TRUE(ned.PositionWorld(ned.PositionNed(Vector3(1, 2, 3))).isApprox(Vector3(1, 2, 3)));
}

TEST(NedFrame, FollowsGravityInAYUpWorld) {
  const NedFrame ned(Vector3(0, -9.81, 0), Vector3(1, 0, 0), Vector3::Zero());
  EXPECT_TRUE(ned.R_WN().col(0).isApprox(Vector3(0, 0, -1)));
  EXPECT_NEAR(ned.R_WN().determinant(), 1.0, 1e-12);
}

TEST(NedFrame, RejectsZeroGravityAndAVerticalEastHint) {
  EXPECT_THROW(NedFrame(Vector3::Zero(), Vector3::UnitX(), Vector3::Zero()), std::invalid_argument);
  EXPECT_THROW(NedFrame(Vector3(0, 0, -9.81), Vector3(0, 0, 2), Vector3::Zero()),
               std::invalid_argument);
}

}  // namespace
}  // namespace avalon
