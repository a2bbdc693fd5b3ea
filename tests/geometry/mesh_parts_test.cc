// SplitShells and RingSectorPieces (plugin/include/avalon/geometry/mesh_parts.h): shells are found
// whole and in order, and a ring's sectors cover every vertex and share their boundary angles.
#include "avalon/geometry/mesh_parts.h"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "avalon/geometry/mass_properties.h"
#include "geometry/mesh_factory.h"

namespace avalon {
namespace {

TriangleMesh Join(const TriangleMesh& a, TriangleMesh b, const Vector3& offset) {
  TriangleMesh m = a;
  TranslateMesh(&b, offset);
  const int base = int(m.vertices.size());
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto t : b.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  return m;
}

TEST(MeshParts, SplitShellsFindsEachClosedPartWholeAndInOrder) {
  const TriangleMesh box = testing::MakeBox(Vector3(1, 2, 3));
  const TriangleMesh sphere = testing::MakeUvSphere(0.5, 8, 12);
  const std::vector<TriangleMesh> shells = SplitShells(Join(box, sphere, Vector3(5, 0, 0)));
  ASSERT_EQ(shells.size(), 2u);
  EXPECT_EQ(shells[0].triangles.size(), box.triangles.size());
  EXPECT_EQ(shells[1].triangles.size(), sphere.triangles.size());
  EXPECT_NEAR(ComputeSolidProperties(shells[0]).volume, 6.0, 1e-9);
  EXPECT_NEAR(ComputeSolidProperties(shells[1]).centroid.x(), 5.0, 1e-9);
}

TEST(MeshParts, RingSectorsCoverEveryVertexAndShareTheirBoundaries) {
  // A tube about z: 24 segments, so 24 distinct angles.
  const TriangleMesh tube = testing::MakeCylinder(0.8, 0.5, 24);
  for (int sectors : {3, 4, 8, 24}) {
    const auto pieces = RingSectorPieces(tube, Vector3::Zero(), Vector3::UnitZ(), sectors);
    ASSERT_EQ(int(pieces.size()), sectors);
    std::set<std::pair<long, long>> seen;
    size_t total = 0;
    for (const auto& piece : pieces) {
      total += piece.size();
      for (const Vector3& v : piece)
        seen.insert({std::lround(v.x() * 1e6), std::lround(v.y() * 1e6)});
    }
    // Every rim vertex (the caps' centres too, if any) is in some piece; each boundary angle is
    // in two pieces.
    std::set<std::pair<long, long>> all;
    for (const Vector3& v : tube.vertices)
      all.insert({std::lround(v.x() * 1e6), std::lround(v.y() * 1e6)});
    EXPECT_EQ(seen, all) << sectors;
    EXPECT_GT(total, tube.vertices.size()) << sectors;
  }
  EXPECT_THROW(RingSectorPieces(tube, Vector3::Zero(), Vector3::UnitZ(), 2), std::invalid_argument);
  EXPECT_THROW(RingSectorPieces(tube, Vector3::Zero(), Vector3::UnitZ(), 200),
               std::invalid_argument);
}

}  // namespace
}  // namespace avalon
