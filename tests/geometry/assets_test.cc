// The committed meshes (assets/meshes, made by tools/make_assets) through the geometry subsystem:
// they load and validate, have the published sizes, and their collision shapes keep what matters.
#include <cmath>
#include <string>

#include <btBulletCollisionCommon.h>
#include <gtest/gtest.h>

#include "avalon/frames.h"
#include "avalon/geometry/collision_shapes.h"
#include "avalon/geometry/mass_properties.h"
#include "avalon/geometry/triangle_mesh.h"

namespace avalon {
namespace {

std::string MeshPath(const std::string& name) {
  return std::string(AVALON_ASSETS_DIR) + "/meshes/" + name + ".off";
}

TEST(Assets, EveryCommittedMeshLoadsWithoutRepairs) {
  for (const char* name :
       {"dsrv_hull", "dsrv_render", "submarine", "submarine_render", "seabed", "tower", "light"}) {
    const LoadedMesh loaded = LoadMesh({MeshPath(name)});
    EXPECT_TRUE(loaded.repairs.empty()) << name << ": " << loaded.repairs.front();
    EXPECT_GT(ComputeSolidProperties(loaded.mesh).volume, 0) << name;
  }
}

TEST(Assets, DsrvHullHasThePublishedSize) {
  // docs/references.md: 49 ft 2 in (15.0 m) long, 8 ft (2.4 m) diameter.
  const TriangleMesh dsrv = LoadMesh({MeshPath("dsrv_hull")}).mesh;
  const Vector3 extent = dsrv.BoundsMax() - dsrv.BoundsMin();
  EXPECT_NEAR(extent.x(), 15.0, 0.05);
  EXPECT_NEAR(extent.y(), 2.4, 0.05);
  // The cross-flow stations see the hull's 2.4 m breadth amidships, and no more anywhere (to
  // within the single precision assimp reads coordinates in).
  for (const CrossFlowStation& s : ComputeCrossFlowStations(dsrv, 31)) {
    EXPECT_LE(s.breadth, 2.4 + 1e-6) << s.x;
    if (std::abs(s.x) < 3) {
      EXPECT_NEAR(s.breadth, 2.4, 0.01) << s.x;
    }
  }
}

TEST(Assets, SubmarineHasThePublishedLength) {
  // docs/references.md: 688 class, 362 ft (110.3 m) long.
  const TriangleMesh submarine = LoadMesh({MeshPath("submarine")}).mesh;
  EXPECT_NEAR(submarine.BoundsMax().x() - submarine.BoundsMin().x(), 110.3, 0.2);
}

TEST(Assets, DsrvDecompositionKeepsTheSkirtOpen) {
  // A ray up the skirt's axis from below: the convex hull stops it at the rim plane (z = -1.8,
  // features.toml), the decomposition lets it through the 1.35 m opening to the hull's keel
  // (z = -1.2), so the skirt can sit over a hatch seat.
  const TriangleMesh dsrv = LoadMesh({MeshPath("dsrv_hull")}).mesh;
  ConvexDecompositionSettings settings;
  settings.cache_directory = std::filesystem::temp_directory_path() / "avalon_hacd_cache";
  const OwnedShape compound = MakeCompoundShape(DecomposeConvex(dsrv, settings));
  const OwnedShape hull = MakeConvexHullShape(dsrv);
  auto hit_z = [](btCollisionShape* shape) {
    btDefaultCollisionConfiguration config;
    btCollisionDispatcher dispatcher(&config);
    btDbvtBroadphase broadphase;
    btCollisionWorld world(&dispatcher, &broadphase, &config);
    btCollisionObject object;
    object.setCollisionShape(shape);
    world.addCollisionObject(&object);
    world.updateAabbs();
    const btVector3 from(0, 0, -5), to(0, 0, 0);
    btCollisionWorld::ClosestRayResultCallback hit(from, to);
    world.rayTest(from, to, hit);
    world.removeCollisionObject(&object);
    return hit.hasHit() ? double(hit.m_hitPointWorld.z()) : 0.0;
  };
  EXPECT_NEAR(hit_z(hull.shape()), -1.8, 0.05);
  EXPECT_NEAR(hit_z(compound.shape()), -1.2, 0.1);
}

}  // namespace
}  // namespace avalon
