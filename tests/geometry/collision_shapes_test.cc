// Collision shapes: convex hulls, HACD compounds and their cache, static triangle meshes,
// heightfields, and recentring on the centre of mass. Checked with Bullet's own ray tests.
#include "avalon/geometry/collision_shapes.h"

#include <cmath>
#include <fstream>
#include <type_traits>

#include <btBulletCollisionCommon.h>
#include <gtest/gtest.h>

#include "avalon/error.h"
#include "avalon/frames.h"
#include "avalon/geometry/mass_properties.h"
#include "geometry/mesh_factory.h"

namespace avalon {
namespace {

using testing::FreshTempDir;
using testing::MakeBox;
using testing::MakeCylinder;

// Positions come back through btScalar: float keeps ~7 digits of metre-scale coordinates.
constexpr double kPositionTolerance = std::is_same_v<btScalar, float> ? 1e-4 : 1e-9;

// A U-shaped prism: outline in the x-z plane (3 wide, 2 high, a notch 1 wide and 1 deep from the
// top), extruded 1 along y. The notch is what a convex hull fills and a decomposition keeps open.
TriangleMesh MakeUShape() {
  const double outline[10][2] = {{0, 0}, {3, 0}, {3, 1}, {3, 2}, {2, 2},
                                 {2, 1}, {1, 1}, {1, 2}, {0, 2}, {0, 1}};
  const int cap[8][3] = {{0, 1, 2}, {0, 2, 5}, {0, 5, 6}, {0, 6, 9},
                         {9, 6, 7}, {9, 7, 8}, {5, 2, 3}, {5, 3, 4}};
  TriangleMesh mesh;
  for (int side = 0; side < 2; ++side)
    for (const auto& p : outline) mesh.vertices.emplace_back(p[0], side, p[1]);
  for (const auto& t : cap) {
    mesh.triangles.push_back({t[0], t[1], t[2]});
    mesh.triangles.push_back({10 + t[0], 10 + t[2], 10 + t[1]});
  }
  for (int i = 0; i < 10; ++i) {
    const int j = (i + 1) % 10;
    mesh.triangles.push_back({i, 10 + i, 10 + j});
    mesh.triangles.push_back({i, 10 + j, j});
  }
  MeshValidation validation;
  validation.fix_inside_out = true;  // the winding above is not the point of these tests
  ValidateMesh(&mesh, "U shape", validation);
  return mesh;
}

// Casts a ray against one static shape placed at X_WB; returns the hit point or NaN.
Vector3 RayHit(btCollisionShape* shape, const btTransform& X_WB, const Vector3& from,
               const Vector3& to) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btCollisionWorld world(&dispatcher, &broadphase, &config);
  btCollisionObject object;
  object.setCollisionShape(shape);
  object.setWorldTransform(X_WB);
  world.addCollisionObject(&object);
  world.updateAabbs();
  btCollisionWorld::ClosestRayResultCallback hit(ToBullet(from), ToBullet(to));
  world.rayTest(ToBullet(from), ToBullet(to), hit);
  world.removeCollisionObject(&object);
  if (!hit.hasHit()) return Vector3::Constant(std::nan(""));
  return ToEigen(hit.m_hitPointWorld);
}

btTransform Identity() {
  btTransform X;
  X.setIdentity();
  return X;
}

TEST(ConvexHullShape, WrapsTheMeshWithinItsMargin) {
  const TriangleMesh cylinder = MakeCylinder(1.2, 15, 64);
  ConvexHullSettings settings;
  settings.margin = 0.02;
  const OwnedShape hull = MakeConvexHullShape(cylinder, settings);
  ASSERT_NE(hull.shape(), nullptr);
  btVector3 low, high;
  hull.shape()->getAabb(Identity(), low, high);
  // Bullet's AABB of a convex hull includes the margin (and its own small slack).
  EXPECT_NEAR(high.x(), 7.5 + 0.02, 0.02 + kPositionTolerance);
  EXPECT_GE(high.x(), 7.5 + 0.02 - kPositionTolerance);
  EXPECT_LE(low.y(), -1.2);
  // A ray along -z from above the axis hits the top of the hull within the margin.
  const Vector3 hit = RayHit(hull.shape(), Identity(), Vector3(0, 0, 5), Vector3(0, 0, -5));
  EXPECT_NEAR(hit.z(), 1.2 + 0.02, 2e-3);
}

TEST(ConvexHullShape, ReducesPointsBeyondTheLimit) {
  ConvexHullSettings settings;
  settings.max_points = 40;
  const OwnedShape hull = MakeConvexHullShape(MakeCylinder(1.0, 2.0, 200), settings);
  EXPECT_LE(static_cast<btConvexHullShape*>(hull.shape())->getNumPoints(), 64);
  EXPECT_THROW(MakeConvexHullShape(TriangleMesh{}), std::invalid_argument);
}

class Decomposition : public ::testing::Test {
 protected:
  ConvexDecompositionSettings Settings() const {
    ConvexDecompositionSettings settings;
    settings.cache_directory = dir_;
    return settings;
  }
  std::filesystem::path dir_ =
      FreshTempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
};

TEST_F(Decomposition, KeepsTheNotchOfAConcaveShapeOpen) {
  const TriangleMesh u = MakeUShape();
  const ConvexDecomposition pieces = DecomposeConvex(u, Settings());
  EXPECT_GE(pieces.pieces.size(), 2u);
  const OwnedShape compound = MakeCompoundShape(pieces);
  EXPECT_EQ(compound.part_count(), int(pieces.pieces.size()));
  // Down into the notch: the compound lets the ray reach the notch's floor at z = 1, where a
  // convex hull stops it at the top, z = 2.
  const Vector3 from(1.5, 0.5, 5), to(1.5, 0.5, -5);
  EXPECT_NEAR(RayHit(compound.shape(), Identity(), from, to).z(), 1.0, 0.05);
  const OwnedShape hull = MakeConvexHullShape(u);
  EXPECT_NEAR(RayHit(hull.shape(), Identity(), from, to).z(), 2.0, 0.05);
  // And a ray onto a post still hits the post's top.
  EXPECT_NEAR(RayHit(compound.shape(), Identity(), Vector3(0.5, 0.5, 5), Vector3(0.5, 0.5, -5)).z(),
              2.0, 0.05);
}

TEST_F(Decomposition, IsCachedOnDiskAndRecomputedWhenTheEntryIsDamaged) {
  const TriangleMesh u = MakeUShape();
  const ConvexDecomposition first = DecomposeConvex(u, Settings());
  EXPECT_FALSE(first.from_cache);
  const auto entry =
      dir_ / ("hacd-" + [&] {
        char text[17];
        std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(first.key));
        return std::string(text);
      }() + ".txt");
  ASSERT_TRUE(std::filesystem::exists(entry));

  const ConvexDecomposition second = DecomposeConvex(u, Settings());
  EXPECT_TRUE(second.from_cache);
  ASSERT_EQ(second.pieces.size(), first.pieces.size());
  for (std::size_t i = 0; i < first.pieces.size(); ++i) {
    ASSERT_EQ(second.pieces[i].size(), first.pieces[i].size());
    for (std::size_t k = 0; k < first.pieces[i].size(); ++k) {
      EXPECT_EQ(second.pieces[i][k], first.pieces[i][k]);  // %.17g round-trips doubles exactly
    }
  }

  // A truncated entry is not trusted: the decomposition is recomputed and the entry rewritten.
  std::filesystem::resize_file(entry, std::filesystem::file_size(entry) / 2);
  const ConvexDecomposition third = DecomposeConvex(u, Settings());
  EXPECT_FALSE(third.from_cache);
  EXPECT_EQ(third.pieces.size(), first.pieces.size());
  EXPECT_TRUE(DecomposeConvex(u, Settings()).from_cache);
}

TEST_F(Decomposition, KeyChangesWithTheMeshAndTheSettings) {
  const TriangleMesh u = MakeUShape();
  ConvexDecompositionSettings other = Settings();
  other.concavity *= 2;
  EXPECT_NE(ConvexDecompositionKey(u, Settings()), ConvexDecompositionKey(u, other));
  TriangleMesh moved = u;
  TranslateMesh(&moved, Vector3(0, 0, 1e-6));
  EXPECT_NE(ConvexDecompositionKey(u, Settings()), ConvexDecompositionKey(moved, Settings()));
  other = Settings();
  other.cache_directory = dir_ / "elsewhere";  // where the cache lives is not part of the key
  EXPECT_EQ(ConvexDecompositionKey(u, Settings()), ConvexDecompositionKey(u, other));
}

TEST_F(Decomposition, RejectsInvalidSettings) {
  ConvexDecompositionSettings bad = Settings();
  bad.concavity = 0;
  EXPECT_THROW(DecomposeConvex(MakeUShape(), bad), std::invalid_argument);
}

TEST(TriangleMeshShape, IsTheExactConcaveSurface) {
  // The notch of the U shape exists in the static triangle mesh, at its exact height.
  OwnedShape shape = MakeTriangleMeshShape(MakeUShape());
  OwnedShape moved = std::move(shape);  // the owner can move; the shape stays valid
  EXPECT_EQ(shape.shape(), nullptr);
  btTransform X_WB = Identity();
  X_WB.setOrigin(btVector3(10, 0, -3));
  const Vector3 hit = RayHit(moved.shape(), X_WB, Vector3(11.5, 0.5, 5), Vector3(11.5, 0.5, -5));
  EXPECT_NEAR(hit.z(), 1.0 - 3.0, kPositionTolerance);
}

TEST(Heightfield, SampledFromATerrainMeshReproducesItsHeights) {
  // A terrain slab 20 × 10 m with a sloping top z = 0.1 x + 0.05 y - 2 (planar, so exact at any
  // sample point), bottom at z = -5.
  TriangleMesh terrain = MakeBox(Vector3(20, 10, 1));
  for (Vector3& v : terrain.vertices) {
    v.x() += 10, v.y() += 5;
    v.z() = v.z() > 0 ? 0.1 * v.x() + 0.05 * v.y() - 2 : -5;
  }
  const HeightGrid grid = SampleHeightGrid(terrain, 0.5, "terrain");
  EXPECT_EQ(grid.columns, 41);
  EXPECT_EQ(grid.rows, 21);
  for (int j = 0; j < grid.rows; j += 5)
    for (int i = 0; i < grid.columns; i += 5) {
      const double x = i * 0.5, y = j * 0.5;
      EXPECT_NEAR(grid.heights[j * grid.columns + i], 0.1 * x + 0.05 * y - 2, 1e-12);
    }

  Vector3 center;
  const OwnedShape field = MakeHeightfieldShape(grid, &center);
  btTransform X_WB = Identity();
  X_WB.setOrigin(ToBullet(center));  // the grid frame is the world here
  for (const Vector3& p : {Vector3(3.0, 4.0, 0), Vector3(17.5, 9.5, 0), Vector3(0.25, 0.25, 0)}) {
    const Vector3 hit = RayHit(field.shape(), X_WB, p + Vector3(0, 0, 10), p - Vector3(0, 0, 10));
    EXPECT_NEAR(hit.z(), 0.1 * p.x() + 0.05 * p.y() - 2, 10 * kPositionTolerance) << p.transpose();
  }
}

TEST(Heightfield, RejectsATerrainWithHoles) {
  // Two separate slabs leave grid points with no surface.
  TriangleMesh a = MakeBox(Vector3(2, 2, 1));
  TriangleMesh b = MakeBox(Vector3(2, 2, 1));
  TranslateMesh(&b, Vector3(10, 0, 0));
  const int base = int(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  EXPECT_THROW(SampleHeightGrid(a, 0.5, "holes"), ConfigError);
  HeightGrid bad;
  EXPECT_THROW(MakeHeightfieldShape(bad, nullptr), std::invalid_argument);
}

TEST(RecenterShape, PutsTheCentreOfMassAtTheBodyOrigin) {
  // A box spanning x in [0, 4]: its centre of mass is at x = 2, so in the body frame it spans
  // [-2, 2].
  TriangleMesh box = MakeBox(Vector3(4, 1, 1));
  TranslateMesh(&box, Vector3(2, 0, 0));
  const Vector3 cg = ComputeSolidProperties(box).centroid;
  const OwnedShape body = RecenterShape(MakeConvexHullShape(box), cg);
  btVector3 low, high;
  body.shape()->getAabb(Identity(), low, high);
  EXPECT_NEAR(0.5 * (low.x() + high.x()), 0.0, 1e-3);
  EXPECT_NEAR(high.x(), 2.0, 0.05);
  EXPECT_EQ(body.part_count(), 1);
}

}  // namespace
}  // namespace avalon
