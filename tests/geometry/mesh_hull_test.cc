// Exact partial submersion: the clipped volume and centroid of a box and a sphere against
// analytic values at many orientations and drafts, continuity through the surface, frames.
#include "avalon/geometry/mesh_hull.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "avalon/geometry/mass_properties.h"
#include "avalon/water.h"
#include "geometry/mesh_factory.h"

namespace avalon {
namespace {

using testing::MakeBox;
using testing::MakeUvSphere;

constexpr double kPi = 3.14159265358979323846;

// Submerged part of the box [0,a]×[0,b]×[0,c] below the plane m·y = t (the part with m·y < t),
// all m_i > 0, by inclusion–exclusion over the corners v_ε (a closed form independent of any
// clipping): V = Σ (-1)^|ε| (t - m·v_ε)₊³ / (6 m1 m2 m3). Its first moment follows from
// G(t, m) = ∫ (t - m·y)₊ dy = Σ (-1)^|ε| (t - m·v_ε)₊⁴ / (24 m1 m2 m3), since ∂G/∂m_j = -M_j:
// M_j = Σ (-1)^|ε| (t - m·v_ε)₊³ v_ε,j / (6 m1 m2 m3) + G / m_j.
struct Clipped {
  double volume = 0;
  Vector3 moment = Vector3::Zero();
};

Clipped AnalyticBoxBelowPlane(const Vector3& size, Vector3 m, double t) {
  // Reflect axes with m_i < 0 (y_i → L_i - y_i) so that every m_i > 0.
  Vector3 reflect = Vector3::Ones();
  for (int i = 0; i < 3; ++i) {
    if (m[i] < 0) {
      t -= m[i] * size[i];
      m[i] = -m[i];
      reflect[i] = -1;
    }
  }
  const double P = m.prod();
  double V = 0, G = 0;
  Vector3 S3 = Vector3::Zero();
  for (int e = 0; e < 8; ++e) {
    const Vector3 v((e & 1) ? size.x() : 0, (e & 2) ? size.y() : 0, (e & 4) ? size.z() : 0);
    const double sign = (((e & 1) + ((e >> 1) & 1) + ((e >> 2) & 1)) % 2) ? -1 : 1;
    const double u = std::max(0.0, t - m.dot(v));
    V += sign * u * u * u;
    G += sign * u * u * u * u;
    S3 += sign * u * u * u * v;
  }
  V /= 6 * P;
  G /= 24 * P;
  Clipped out;
  out.volume = V;
  for (int j = 0; j < 3; ++j) {
    const double M = S3[j] / (6 * P) + G / m[j];
    // Undo the reflection: ∫ y_j = ∫ (L_j - y'_j) = L_j V - M'_j.
    out.moment[j] = reflect[j] > 0 ? M : size[j] * V - M;
  }
  return out;
}

Vector3 RandomUnit(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Vector3 v(normal(rng), normal(rng), normal(rng));
  return v.normalized();
}

TEST(MeshHull, BoxMatchesTheAnalyticClipAtManyOrientationsAndDrafts) {
  const Vector3 size(2.0, 1.0, 0.5);
  const Vector3 center_B(0.3, -0.2, 0.1);  // the box's centre is not the body origin
  TriangleMesh box = MakeBox(size);
  TranslateMesh(&box, center_B);
  const MeshHull hull(box);
  EXPECT_NEAR(hull.volume(), 1.0, 1e-12);
  std::mt19937 rng(42);
  const double radius = 0.5 * size.norm();
  int checked = 0, partial = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Vector3 down_B = RandomUnit(rng);
    if (down_B.cwiseAbs().minCoeff() < 0.05) continue;  // the closed form divides by each m_i
    // Drafts from just above to just below the body.
    const double center_depth = std::uniform_real_distribution<double>(-1.1, 1.1)(rng) * radius;
    const double depth_of_origin = center_depth - down_B.dot(center_B);
    const SubmergedVolume got = hull.SubmergedBelowPlane(down_B, depth_of_origin);
    // Submerged where down·x + d0 > 0 with x = y + corner: (-down)·y < d0 + down·corner.
    const Vector3 corner = center_B - 0.5 * size;
    const Clipped want = AnalyticBoxBelowPlane(size, -down_B, depth_of_origin + down_B.dot(corner));
    EXPECT_NEAR(got.volume, want.volume, 1e-9) << "trial " << trial;
    if (want.volume > 1e-6) {
      const Vector3 centroid = corner + want.moment / want.volume;
      EXPECT_LT((got.centroid_B - centroid).norm(), 1e-7) << "trial " << trial;
      ++checked;
      partial += want.volume < hull.volume() - 1e-6;
    }
  }
  EXPECT_GT(checked, 200);
  EXPECT_GT(partial, 150);  // most checks cut through the box
}

TEST(MeshHull, SphereLiesBetweenTheCapsOfItsInscribedAndCircumscribedBalls) {
  // Spherical cap of height h on a ball of radius r: V = π h² (3r - h) / 3, centroid
  // 3 (2r - h)² / (4 (3r - h)) from the centre towards the cap. The tessellated sphere lies
  // between its inscribed ball (radius r_in, the nearest face plane, mesh_factory.h) and the
  // sphere, so its clipped volume lies between the two caps' volumes.
  const double R = 1.0;
  const int rings = 48, segments = 96;
  const double r_in = testing::AnalyzeUvSphere(R, rings, segments).inscribed_radius;
  const Vector3 center_B(-0.4, 0.25, 0.6);
  TriangleMesh sphere = MakeUvSphere(R, rings, segments);
  TranslateMesh(&sphere, center_B);
  const MeshHull hull(sphere);
  auto cap_volume = [](double r, double center_depth) {
    const double h = std::clamp(r + center_depth, 0.0, 2 * r);
    return kPi * h * h * (3 * r - h) / 3;
  };
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const Vector3 down_B = RandomUnit(rng);
    const double center_depth = std::uniform_real_distribution<double>(-1.05, 1.05)(rng);
    const SubmergedVolume got =
        hull.SubmergedBelowPlane(down_B, center_depth - down_B.dot(center_B));
    const double low = cap_volume(r_in, center_depth), high = cap_volume(R, center_depth);
    EXPECT_GE(got.volume, low - 1e-12) << trial;
    EXPECT_LE(got.volume, high + 1e-12) << trial;
    if (high > 0.05) {
      const double h = std::clamp(R + center_depth, 0.0, 2 * R);
      const Vector3 want = center_B + down_B * (3 * (2 * R - h) * (2 * R - h) / (4 * (3 * R - h)));
      EXPECT_LT((got.centroid_B - want).norm(), 0.01 * R) << trial;
    }
  }
}

TEST(MeshHull, IsContinuousAndMonotoneThroughTheSurface) {
  // Lowering a body through the surface in steps Δ can add at most (largest waterplane area)·Δ
  // of volume per step, and never removes any.
  TriangleMesh box = MakeBox(Vector3(2.0, 1.0, 0.5));
  const MeshHull hull(box);
  const Vector3 down_B = Vector3(0.3, -0.5, 0.8).normalized();
  const double step = 1e-3, max_area = 2.0 * 1.0 / std::abs(down_B.z()) + 2.0;
  double previous = 0;
  for (double d = -1.5; d <= 1.5; d += step) {
    const double volume = hull.SubmergedBelowPlane(down_B, d).volume;
    EXPECT_GE(volume, previous - 1e-12) << d;
    EXPECT_LE(volume - previous, max_area * step) << d;
    previous = volume;
  }
  EXPECT_NEAR(previous, hull.volume(), 1e-12);
}

TEST(MeshHull, FastPathsGiveTheFullVolumeOrNothing) {
  const MeshHull hull(MakeUvSphere(1.0, 16, 32));
  const Vector3 down_B = Vector3::UnitZ();
  const SubmergedVolume deep = hull.SubmergedBelowPlane(down_B, 5.0);
  EXPECT_EQ(deep.volume, hull.volume());
  EXPECT_EQ(deep.centroid_B, hull.centroid_B());
  EXPECT_EQ(hull.SubmergedBelowPlane(down_B, -5.0).volume, 0.0);
  // Just past the fast path's sphere the clip agrees with it.
  EXPECT_NEAR(hull.SubmergedBelowPlane(down_B, 1.0 + 1e-9).volume, hull.volume(), 1e-9);
}

TEST(MeshHull, UsesTheWaterAndTheBodyPose) {
  // A z-up world with the surface at z = 2: a 2 × 1 × 0.5 box tipped 90° about x (its 1 m side
  // now vertical) with its centre at z = 2.2 has its lower 0.3 m submerged.
  WaterSettings settings;
  settings.origin_W = Vector3(0, 0, 2);
  const Water water(settings, Vector3(0, 0, -9.81));
  const MeshHull hull(MakeBox(Vector3(2.0, 1.0, 0.5)));
  const Matrix3 R_WB = Eigen::AngleAxisd(kPi / 2, Vector3::UnitX()).toRotationMatrix();
  const SubmergedVolume got = hull.Submerged(R_WB, Vector3(5, -3, 2.2), water);
  EXPECT_NEAR(got.volume, 2.0 * 0.5 * 0.3, 1e-12);
  // Centroid 0.35 m below the centre in the world: in B that is along R_WBᵀ(0, 0, -1) = (0, -1, 0).
  EXPECT_LT((got.centroid_B - Vector3(0, -0.35, 0)).norm(), 1e-12);
}

TEST(MeshHull, RejectsAnEmptyOrInsideOutMesh) {
  EXPECT_THROW(MeshHull(TriangleMesh{}), std::invalid_argument);
  TriangleMesh box = MakeBox(Vector3(1, 1, 1));
  for (auto& t : box.triangles) std::swap(t[1], t[2]);
  EXPECT_THROW(MeshHull{box}, std::invalid_argument);
}

}  // namespace
}  // namespace avalon
