// Volume, centroid and inertia from geometry against analytic values; the equivalent ellipsoid
// and its added mass; cross-flow stations.
#include "avalon/geometry/mass_properties.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "geometry/mesh_factory.h"

namespace avalon {
namespace {

using testing::AnalyzeUvSphere;
using testing::MakeBox;
using testing::MakeCylinder;
using testing::MakeUvSphere;

constexpr double kPi = 3.14159265358979323846;
// The tolerance for volume, centroid and inertia against analytic values.
constexpr double kAnalyticTolerance = 0.005;

Matrix3 SomeRotation() {
  return (Eigen::AngleAxisd(0.7, Vector3(1, 2, 3).normalized()) *
          Eigen::AngleAxisd(-1.1, Vector3::UnitX()))
      .toRotationMatrix();
}

TEST(SolidProperties, BoxMatchesAnalyticVolumeCentroidAndInertia) {
  const Vector3 size(3, 2, 0.5);
  TriangleMesh box = MakeBox(size);
  TranslateMesh(&box, Vector3(10, -4, 2));
  const SolidProperties solid = ComputeSolidProperties(box);
  const double V = size.prod();
  EXPECT_NEAR(solid.volume, V, 1e-12 * V);
  EXPECT_LT((solid.centroid - Vector3(10, -4, 2)).norm(), 1e-12);
  const RigidMass body = solid.Solid(500);
  const double m = 500 * V;
  const Vector3 s2 = size.cwiseAbs2();
  const Matrix3 expected =
      Vector3(m / 12 * (s2.y() + s2.z()), m / 12 * (s2.x() + s2.z()), m / 12 * (s2.x() + s2.y()))
          .asDiagonal();
  EXPECT_NEAR(body.mass, m, 1e-9 * m);
  EXPECT_LT((body.inertia - expected).norm(), 1e-9 * expected.norm());
}

TEST(SolidProperties, RotatedAndMovedBoxTransformsAsATensor) {
  // Drake's check: the same body rotated and translated gives R I Rᵀ about the moved centroid.
  const TriangleMesh box = MakeBox(Vector3(3, 2, 0.5));
  TriangleMesh moved = box;
  const Matrix3 R = SomeRotation();
  RotateMesh(&moved, R);
  TranslateMesh(&moved, Vector3(-7, 3, 100));
  const SolidProperties a = ComputeSolidProperties(box), b = ComputeSolidProperties(moved);
  EXPECT_NEAR(b.volume, a.volume, 1e-12);
  EXPECT_LT((b.centroid - Vector3(-7, 3, 100)).norm(), 1e-10);
  EXPECT_LT((b.second_moment - R * a.second_moment * R.transpose()).norm(),
            1e-10 * a.second_moment.norm());
}

TEST(SolidProperties, SphereIsWithinItsAnalyticTessellationError) {
  const double R = 1.2;
  const int rings = 48, segments = 96;
  const SolidProperties solid = ComputeSolidProperties(MakeUvSphere(R, rings, segments));
  const testing::UvSphereTessellation tess = AnalyzeUvSphere(R, rings, segments);
  // The polyhedron's own volume, exactly.
  EXPECT_NEAR(solid.volume, tess.volume, 1e-12 * tess.volume);
  // The tessellation error against the sphere, stated: for 48 × 96 it is 1 - V_poly / V_sphere
  // ≈ 0.19 %, inside the 0.5 %.
  const double sphere_volume = 4.0 / 3.0 * kPi * R * R * R;
  const double tessellation_error = 1 - tess.volume / sphere_volume;
  EXPECT_GT(tessellation_error, 0);
  EXPECT_LT(tessellation_error, kAnalyticTolerance);
  EXPECT_NEAR(solid.volume, sphere_volume, kAnalyticTolerance * sphere_volume);
  EXPECT_LT(solid.centroid.norm(), 1e-12);
  // Inertia about the centre grows with the body (the integrand is non-negative), so it lies
  // between the inscribed and the circumscribed balls': (8/15)π ρ r^5.
  const Matrix3 I = solid.Solid(1.0).inertia;
  const double I_outer = 8.0 / 15.0 * kPi * std::pow(R, 5);
  const double I_inner = 8.0 / 15.0 * kPi * std::pow(tess.inscribed_radius, 5);
  for (int k = 0; k < 3; ++k) {
    EXPECT_GE(I(k, k), I_inner);
    EXPECT_LE(I(k, k), I_outer);
    EXPECT_NEAR(I(k, k), I_outer, kAnalyticTolerance * I_outer);
  }
  EXPECT_LT(std::abs(I(0, 1)) + std::abs(I(0, 2)) + std::abs(I(1, 2)), 1e-12 * I_outer);
}

TEST(SolidProperties, CylinderMatchesAnalyticValues) {
  // A 512-gon prism: its volume is πr²L · sin(2π/n)/(2π/n), 2.5e-5 below the cylinder's.
  const double r = 1.2, L = 15;
  const SolidProperties solid = ComputeSolidProperties(MakeCylinder(r, L, 512));
  const double V = kPi * r * r * L;
  EXPECT_NEAR(solid.volume, V, kAnalyticTolerance * V);
  EXPECT_NEAR(solid.volume, V * std::sin(2 * kPi / 512) / (2 * kPi / 512), 1e-10 * V);
  EXPECT_LT(solid.centroid.norm(), 1e-10);
  const double m = 1025 * V;
  const Matrix3 I = solid.Solid(1025).inertia;
  EXPECT_NEAR(I(0, 0), m * r * r / 2, kAnalyticTolerance * m * r * r / 2);
  EXPECT_NEAR(I(1, 1), m * (3 * r * r + L * L) / 12, kAnalyticTolerance * m * L * L / 12);
  EXPECT_NEAR(I(2, 2), m * (3 * r * r + L * L) / 12, kAnalyticTolerance * m * L * L / 12);
}

TEST(ShellProperties, BoxShellMatchesPlateSums) {
  // Six plates: the pair normal to z (area ab at z = ±c/2) adds per plate m(a²+b²)/12 about z,
  // m(b²/12 + c²/4) about x and m(a²/12 + c²/4) about y; likewise the other pairs.
  const double a = 3, b = 2, c = 0.5, sigma = 40;
  const ShellProperties shell = ComputeShellProperties(MakeBox(Vector3(a, b, c)));
  EXPECT_NEAR(shell.area, 2 * (a * b + b * c + a * c), 1e-12);
  const double mz = sigma * a * b, my = sigma * a * c, mx = sigma * b * c;
  const double Ixx = 2 * (mz * (b * b / 12 + c * c / 4) + my * (c * c / 12 + b * b / 4) +
                          mx * (b * b + c * c) / 12);
  const double Iyy = 2 * (mz * (a * a / 12 + c * c / 4) + mx * (c * c / 12 + a * a / 4) +
                          my * (a * a + c * c) / 12);
  const double Izz = 2 * (mz * (a * a + b * b) / 12 + my * (a * a / 12 + b * b / 4) +
                          mx * (b * b / 12 + a * a / 4));
  const Matrix3 I = shell.Shell(sigma).inertia;
  EXPECT_NEAR(I(0, 0), Ixx, 1e-9 * Ixx);
  EXPECT_NEAR(I(1, 1), Iyy, 1e-9 * Iyy);
  EXPECT_NEAR(I(2, 2), Izz, 1e-9 * Izz);
}

TEST(ShellProperties, SphericalShellHasTwoThirdsMR2) {
  const double R = 1.2, m = 1000;
  const RigidMass shell = ComputeShellProperties(MakeUvSphere(R, 48, 96)).ShellOfMass(m);
  EXPECT_NEAR(shell.mass, m, 1e-9);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(shell.inertia(k, k), 2.0 / 3.0 * m * R * R, kAnalyticTolerance * m * R * R);
  }
}

TEST(CombineMasses, ShellPlusPayloadFollowsTheParallelAxisTheorem) {
  const double R = 1.0;
  const RigidMass shell =
      ComputeShellProperties(MakeUvSphere(R, 24, 48)).ShellOfMass(600);  // centred at 0
  const RigidMass payload = PointMassAt(200, Vector3(0, 0, -0.6));
  const RigidMass total = CombineMasses({shell, payload});
  EXPECT_NEAR(total.mass, 800, 1e-9);
  EXPECT_LT((total.center - Vector3(0, 0, -0.15)).norm(), 1e-12);
  // About the combined centre: shell moved by 0.15, payload at 0.45 from it.
  const double extra_x = 600 * 0.15 * 0.15 + 200 * 0.45 * 0.45;
  EXPECT_NEAR(total.inertia(0, 0), shell.inertia(0, 0) + extra_x, 1e-9);
  EXPECT_NEAR(total.inertia(1, 1), shell.inertia(1, 1) + extra_x, 1e-9);
  EXPECT_NEAR(total.inertia(2, 2), shell.inertia(2, 2), 1e-9);
  EXPECT_THROW(CombineMasses({}), std::invalid_argument);
}

TEST(EquivalentEllipsoid, ReproducesAnEllipsoidMesh) {
  // A UV sphere stretched to semi-axes (4, 1.5, 1): same volume and second moments as the
  // ellipsoid up to the tessellation error (0.19 % in volume at 48 × 96, see above).
  TriangleMesh mesh = MakeUvSphere(1.0, 48, 96);
  for (Vector3& v : mesh.vertices) v = v.cwiseProduct(Vector3(4, 1.5, 1));
  const EquivalentEllipsoid e = ComputeEquivalentEllipsoid(ComputeSolidProperties(mesh));
  EXPECT_NEAR(e.semi_axes.x(), 4.0, kAnalyticTolerance * 4.0);
  EXPECT_NEAR(e.semi_axes.y(), 1.5, kAnalyticTolerance * 1.5);
  EXPECT_NEAR(e.semi_axes.z(), 1.0, kAnalyticTolerance * 1.0);
  EXPECT_LT((e.axes - Matrix3::Identity()).norm(), 1e-9);
}

TEST(EquivalentEllipsoid, FollowsARotatedBoxAndKeepsItsVolume) {
  // Box L×W×H: second moments give semi-axes ∝ √(5/12)·(L, W, H), scaled to the box's volume.
  TriangleMesh box = MakeBox(Vector3(6, 2, 1));
  const Matrix3 R = Eigen::AngleAxisd(0.3, Vector3::UnitZ()).toRotationMatrix();
  RotateMesh(&box, R);
  const EquivalentEllipsoid e = ComputeEquivalentEllipsoid(ComputeSolidProperties(box));
  const double k = std::cbrt(3.0 / (4.0 * kPi));  // 4/3 π (kL)(kW)(kH) = LWH
  EXPECT_NEAR(e.semi_axes.x(), 6 * k, 1e-9);
  EXPECT_NEAR(e.semi_axes.y(), 2 * k, 1e-9);
  EXPECT_NEAR(e.semi_axes.z(), 1 * k, 1e-9);
  EXPECT_NEAR(4.0 / 3.0 * kPi * e.semi_axes.prod(), 12.0, 1e-9);
  EXPECT_LT((e.axes - R).norm(), 1e-9);
}

TEST(EquivalentEllipsoid, SphereAddedMassIsHalfTheDisplacedMass) {
  const double R = 1.2, rho = 1025;
  const TriangleMesh sphere = MakeUvSphere(R, 48, 96);
  const EquivalentEllipsoid e = ComputeEquivalentEllipsoid(ComputeSolidProperties(sphere));
  const Matrix6 M = EllipsoidAddedMassOf(e, rho);
  const double expected = 2.0 / 3.0 * kPi * rho * R * R * R;  // Lamb §92
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(M(k, k), expected, 2 * kAnalyticTolerance * expected);
  for (int k = 3; k < 6; ++k) EXPECT_NEAR(M(k, k), 0, 1e-3 * expected);
}

TEST(EquivalentEllipsoid, SpheroidAddedMassIsLambsWhateverTheSize) {
  // A 5:1 prolate spheroid has Lamb's k1 = 0.059 (axial added mass over displaced mass), at any
  // absolute size (Stonefish's factor varies with size: docs/references.md §6.1).
  for (double scale : {0.2, 1.0, 30.0}) {
    TriangleMesh mesh = MakeUvSphere(1.0, 48, 96);
    for (Vector3& v : mesh.vertices) v = scale * Vector3(5 * v.z(), v.x(), v.y());
    ValidateMesh(&mesh, "spheroid");
    const SolidProperties solid = ComputeSolidProperties(mesh);
    const Matrix6 M = EllipsoidAddedMassOf(ComputeEquivalentEllipsoid(solid), 1000);
    const double k1 = M(0, 0) / (1000 * solid.volume);
    EXPECT_NEAR(k1, 0.0591, 0.002) << "scale " << scale;
  }
}

TEST(RotateSixByAxes, MapsFluToSnameAxes) {
  Matrix6 M = Matrix6::Zero();
  M(0, 0) = 1, M(1, 1) = 2, M(2, 2) = 3, M(1, 5) = M(5, 1) = 7;  // a sway–yaw coupling
  const Matrix3 R_SB = Vector3(1, -1, -1).asDiagonal();          // FLU → FRD
  const Matrix6 S = RotateSixByAxes(M, R_SB);
  EXPECT_EQ(S(1, 1), 2);
  EXPECT_EQ(S(1, 5), 7);  // both axes flip: the coupling keeps its sign
  EXPECT_EQ(S.diagonal(), M.diagonal());
}

TEST(CrossFlowStations, CylinderHasItsDiameterEverywhere) {
  const double r = 1.2, L = 15;
  const auto stations = ComputeCrossFlowStations(MakeCylinder(r, L, 64), 11);
  ASSERT_EQ(stations.size(), 11u);
  EXPECT_DOUBLE_EQ(stations.front().x, -L / 2);
  EXPECT_DOUBLE_EQ(stations.back().x, L / 2);
  for (const auto& s : stations) {
    EXPECT_NEAR(s.breadth, 2 * r, 1e-9) << s.x;  // 64-gon: vertices at 0°, 90°, 180°, 270°
    EXPECT_NEAR(s.height, 2 * r, 1e-9) << s.x;
  }
}

TEST(CrossFlowStations, SphereSectionsFollowTheCircle) {
  const double R = 1.0;
  TriangleMesh sphere = MakeUvSphere(R, 64, 128);
  const auto stations = ComputeCrossFlowStations(sphere, 21);
  for (const auto& s : stations) {
    const double chord = 2 * std::sqrt(std::max(0.0, R * R - s.x * s.x));
    // Inscribed polyhedron: sections lie between the inscribed and circumscribed spheres'.
    EXPECT_LE(s.breadth, chord + 1e-9);
    EXPECT_NEAR(s.breadth, chord, 0.02) << s.x;
    EXPECT_NEAR(s.height, chord, 0.02) << s.x;
  }
  EXPECT_THROW(ComputeCrossFlowStations(sphere, 1), std::invalid_argument);
}

}  // namespace
}  // namespace avalon
