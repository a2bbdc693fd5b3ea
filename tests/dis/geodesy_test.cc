#include "avalon/dis/geodesy.h"

#include <cmath>
#include <random>
#include <type_traits>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "avalon/error.h"

namespace avalon {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;
// WGS84 (NIMA TR8350.2): semi-major axis and flattening; the polar radius follows.
constexpr double kA = 6378137.0;
constexpr double kF = 1 / 298.257223563;
constexpr double kB = kA * (1 - kF);  // 6356752.314245 m

// The closed form of NIMA TR8350.2 eq. 4-14, written here independently of GeographicLib.
Vector3 EcefOf(double lat_deg, double lon_deg, double h) {
  const double e2 = kF * (2 - kF);
  const double lat = lat_deg * kDeg, lon = lon_deg * kDeg;
  const double n = kA / std::sqrt(1 - e2 * std::sin(lat) * std::sin(lat));
  return {(n + h) * std::cos(lat) * std::cos(lon), (n + h) * std::cos(lat) * std::sin(lon),
          (n * (1 - e2) + h) * std::sin(lat)};
}

TEST(LocalTangentFrame, PlacesKnownPointsOnTheEllipsoid) {
  EXPECT_LT((LocalTangentFrame({0, 0, 0}).origin_E() - Vector3(kA, 0, 0)).norm(), 1e-6);
  EXPECT_LT((LocalTangentFrame({0, 90, 0}).origin_E() - Vector3(0, kA, 0)).norm(), 1e-6);
  EXPECT_LT((LocalTangentFrame({90, 0, 0}).origin_E() - Vector3(0, 0, kB)).norm(), 1e-6);
  EXPECT_LT((LocalTangentFrame({0, 0, -100}).origin_E() - Vector3(kA - 100, 0, 0)).norm(), 1e-6);
  const Vector3 monterey = LocalTangentFrame({36.6, -121.9, -50}).origin_E();
  EXPECT_LT((monterey - EcefOf(36.6, -121.9, -50)).norm(), 1e-6);
}

TEST(LocalTangentFrame, NedAxesPointNorthEastAndDown) {
  // At lat 0, lon 0: north is ECEF +z, east is +y, down is -x.
  const LocalTangentFrame frame({0, 0, 0});
  EXPECT_LT((frame.R_EN().col(0) - Vector3::UnitZ()).norm(), 1e-12);
  EXPECT_LT((frame.R_EN().col(1) - Vector3::UnitY()).norm(), 1e-12);
  EXPECT_LT((frame.R_EN().col(2) + Vector3::UnitX()).norm(), 1e-12);
  // Anywhere: down is minus the ellipsoid normal, which the closed form gives by differencing h.
  const LocalTangentFrame monterey({36.6, -121.9, 0});
  const Vector3 up = (EcefOf(36.6, -121.9, 1) - EcefOf(36.6, -121.9, 0)).normalized();
  EXPECT_LT((monterey.R_EN().col(2) + up).norm(), 1e-9);
  const Vector3 north = (EcefOf(36.6 + 1e-6, -121.9, 0) - EcefOf(36.6, -121.9, 0)).normalized();
  EXPECT_LT((monterey.R_EN().col(0) - north).norm(), 1e-6);
  EXPECT_NEAR(monterey.R_EN().determinant(), 1.0, 1e-12);
}

TEST(LocalTangentFrame, NedAndEcefAreInverses) {
  const LocalTangentFrame frame({-33.9, 151.2, 12});
  const Vector3 p_N(1234.5, -678.25, 45.0);
  EXPECT_LT((frame.NedFromEcef(frame.EcefFromNed(p_N)) - p_N).norm(), 1e-8);
  // A point straight below the origin is h metres down, on the normal.
  EXPECT_LT((frame.EcefFromNed({0, 0, 100}) - EcefOf(-33.9, 151.2, 12 - 100)).norm(), 1e-6);
}

TEST(LocalTangentFrame, RejectsABadOriginNamingTheField) {
  try {
    LocalTangentFrame frame({91, 0, 0});
    FAIL() << "latitude 91 accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "latitude_deg");
  }
  EXPECT_THROW(LocalTangentFrame({0, std::nan(""), 0}), ConfigError);
  EXPECT_THROW(LocalTangentFrame({0, 0, INFINITY}), ConfigError);
}

TEST(DisEuler, HeadingEastOnTheEquatorIsPsi90Phi90Down) {
  // At lat 0 lon 0 a level vehicle heading east has body x = ECEF +y, y (starboard, south) =
  // ECEF -z, z (down) = ECEF -x. The standard's angles: psi 90°, theta 0, phi -90°.
  const LocalTangentFrame frame({0, 0, 0});
  const Matrix3 R_NS = Eigen::AngleAxisd(kPi / 2, Vector3::UnitZ()).toRotationMatrix();
  const DisEulerAngles a = DisEulerFromRotation(frame.R_EN() * R_NS);
  EXPECT_NEAR(a.psi, 90 * kDeg, 1e-6);
  EXPECT_NEAR(a.theta, 0, 1e-6);
  EXPECT_NEAR(a.phi, -90 * kDeg, 1e-6);
}

TEST(DisEuler, HeadingNorthOnTheEquatorPointsTheBodyAtThePole) {
  // Body x along ECEF +z: theta = -90°, the standard's singular case. The angles must still
  // rebuild the same axes.
  const LocalTangentFrame frame({0, 0, 0});
  const Matrix3 R_ES = frame.R_EN();  // heading north, level
  const DisEulerAngles a = DisEulerFromRotation(R_ES);
  EXPECT_NEAR(a.theta, -90 * kDeg, 1e-6);
  const Matrix3 rebuilt = RotationFromDisEuler(a);
  // float angles near the singularity: 1e-3 rad covers float rounding of asin near -1.
  EXPECT_LT((rebuilt.col(0) - Vector3::UnitZ()).norm(), 1e-3);
  EXPECT_LT((rebuilt.col(1) - Vector3::UnitY()).norm(), 1e-6);
  EXPECT_LT((rebuilt.col(2) + Vector3::UnitX()).norm(), 1e-3);
}

TEST(DisEuler, HeadingEastAtLongitude90IsPsi180) {
  // At lon 90 east is ECEF -x; level and heading east: psi 180°, theta 0, phi -90°.
  const LocalTangentFrame frame({0, 90, 0});
  const Matrix3 R_NS = Eigen::AngleAxisd(kPi / 2, Vector3::UnitZ()).toRotationMatrix();
  const DisEulerAngles a = DisEulerFromRotation(frame.R_EN() * R_NS);
  EXPECT_NEAR(std::fabs(a.psi), 180 * kDeg, 1e-6);
  EXPECT_NEAR(a.theta, 0, 1e-6);
  EXPECT_NEAR(a.phi, -90 * kDeg, 1e-6);
}

TEST(DisEuler, AnglesRebuildAnyOrientationAtAnyOrigin) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> lat(-89, 89), lon(-180, 180), angle(-kPi, kPi);
  for (int i = 0; i < 500; ++i) {
    const LocalTangentFrame frame({lat(rng), lon(rng), 0});
    const Matrix3 R_NS = (Eigen::AngleAxisd(angle(rng), Vector3::UnitZ()) *
                          Eigen::AngleAxisd(angle(rng) / 2.1, Vector3::UnitY()) *
                          Eigen::AngleAxisd(angle(rng), Vector3::UnitX()))
                             .toRotationMatrix();
    const Matrix3 R_ES = frame.R_EN() * R_NS;
    const Matrix3 rebuilt = RotationFromDisEuler(DisEulerFromRotation(R_ES));
    // The angles are float on the wire: ~1e-7 rad each; 1e-5 allows for poles of the angles
    // (theta near ±90° amplifies psi/phi rounding) in the random sample.
    const double angle_error =
        Eigen::AngleAxisd(Eigen::Matrix3d(rebuilt.transpose() * R_ES)).angle();
    EXPECT_LT(angle_error, 1e-5) << i;
  }
}

}  // namespace
}  // namespace avalon
