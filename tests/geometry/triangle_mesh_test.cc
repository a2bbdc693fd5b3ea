// Loading, scale and axis mapping, validation and repair of meshes.
#include "avalon/geometry/triangle_mesh.h"

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "avalon/error.h"
#include "avalon/geometry/mass_properties.h"
#include "geometry/mesh_factory.h"

namespace avalon {
namespace {

using testing::FreshTempDir;
using testing::MakeBox;
using testing::WriteOff;
using testing::WriteText;

// A unit tetrahedron with outward faces, as OFF text; line numbers below refer to this layout.
constexpr const char* kTetraOff =
    "OFF\n"  // line 1
    "# a tetrahedron\n"
    "4 4 0\n"     // line 3
    "0 0 0\n"     // line 4: vertex 0
    "1 0 0\n"     // line 5: vertex 1
    "0 1 0\n"     // line 6
    "0 0 1\n"     // line 7
    "3 0 2 1\n"   // line 8: face 0
    "3 0 1 3\n"   // line 9
    "3 0 3 2\n"   // line 10
    "3 1 2 3\n";  // line 11

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// Expects LoadMesh to throw a ConfigError naming the file, the line and a phrase of the message.
void ExpectLoadError(const std::filesystem::path& path, int line, const std::string& phrase,
                     const MeshImport& base = {}) {
  MeshImport import = base;
  import.path = path;
  try {
    LoadMesh(import);
    ADD_FAILURE() << "no error for " << path;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(phrase), std::string::npos) << e.what();
  }
}

class MeshLoading : public ::testing::Test {
 protected:
  std::filesystem::path dir_ =
      FreshTempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
};

TEST_F(MeshLoading, ReadsAValidOffFileWithoutRepairs) {
  const LoadedMesh loaded = LoadMesh({WriteText(kTetraOff, dir_ / "tetra.off")});
  EXPECT_EQ(loaded.mesh.vertices.size(), 4u);
  EXPECT_EQ(loaded.mesh.triangles.size(), 4u);
  EXPECT_TRUE(loaded.repairs.empty());
  EXPECT_NEAR(ComputeSolidProperties(loaded.mesh).volume, 1.0 / 6.0, 1e-15);
}

TEST_F(MeshLoading, TriangulatesPolygonFaces) {
  // A unit cube written with quads: 6 faces become 12 triangles, volume 1.
  const std::string cube =
      "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
      "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
  const LoadedMesh loaded = LoadMesh({WriteText(cube, dir_ / "cube.off")});
  EXPECT_EQ(loaded.mesh.triangles.size(), 12u);
  EXPECT_NEAR(ComputeSolidProperties(loaded.mesh).volume, 1.0, 1e-12);
}

TEST_F(MeshLoading, AppliesScaleAndAxisMapping) {
  // A box 4 × 2 × 1 file units in a file whose axes are right-forward-up ("RFU"), loaded in
  // millimetres into FLU: file x (right) becomes -y, file y (forward) x, file z (up) z.
  TriangleMesh box = MakeBox(Vector3(4, 2, 1));
  TranslateMesh(&box, Vector3(10, 20, 30));
  MeshImport import{WriteOff(box, dir_ / "box.off"), 0.001, "RFU", "FLU"};
  const LoadedMesh loaded = LoadMesh(import, MeshValidation{});
  const Vector3 extent = loaded.mesh.BoundsMax() - loaded.mesh.BoundsMin();
  EXPECT_NEAR(extent.x(), 0.002, 1e-12);
  EXPECT_NEAR(extent.y(), 0.004, 1e-12);
  EXPECT_NEAR(extent.z(), 0.001, 1e-12);
  const SolidProperties solid = ComputeSolidProperties(loaded.mesh);
  EXPECT_NEAR(solid.volume, 8e-9, 1e-20);  // a proper rotation keeps the volume positive
  EXPECT_TRUE(solid.centroid.isApprox(Vector3(0.020, -0.010, 0.030), 1e-12));
}

TEST_F(MeshLoading, ReadsOtherFormatsThroughAssimp) {
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  const LoadedMesh loaded = LoadMesh({WriteText(obj, dir_ / "tetra.obj")});
  EXPECT_NEAR(ComputeSolidProperties(loaded.mesh).volume, 1.0 / 6.0, 1e-12);
}

TEST_F(MeshLoading, MergesDuplicateVerticesAndSaysSo) {
  // Vertex 4 repeats vertex 1 within 1e-12 m; face 3 uses it.
  const std::string text =
      Replace(Replace(kTetraOff, "4 4 0", "5 4 0"), "0 0 1\n", "0 0 1\n1.000000000001 0 0\n");
  const LoadedMesh loaded =
      LoadMesh({WriteText(Replace(text, "3 1 2 3", "3 4 2 3"), dir_ / "dup.off")});
  EXPECT_EQ(loaded.mesh.vertices.size(), 4u);
  ASSERT_EQ(loaded.repairs.size(), 1u);
  EXPECT_NE(loaded.repairs[0].find("merged 1 duplicate"), std::string::npos) << loaded.repairs[0];
}

TEST_F(MeshLoading, FixesInconsistentWindingAndSaysSo) {
  const LoadedMesh loaded =
      LoadMesh({WriteText(Replace(kTetraOff, "3 0 1 3", "3 0 3 1"), dir_ / "wound.off")});
  ASSERT_EQ(loaded.repairs.size(), 1u);
  EXPECT_NE(loaded.repairs[0].find("flipped 1 triangles wound"), std::string::npos);
  EXPECT_NEAR(ComputeSolidProperties(loaded.mesh).volume, 1.0 / 6.0, 1e-15);
}

TEST_F(MeshLoading, FixesWindingWhateverTriangleComesFirst) {
  // Three of four faces reversed: the outward orientation (positive volume) is the one kept.
  std::string text = Replace(kTetraOff, "3 0 2 1", "3 0 1 2");
  text = Replace(text, "3 0 1 3", "3 0 3 1");
  text = Replace(text, "3 0 3 2", "3 0 2 3");
  const LoadedMesh loaded = LoadMesh({WriteText(text, dir_ / "mostly_reversed.off")});
  ASSERT_EQ(loaded.repairs.size(), 1u);
  EXPECT_NE(loaded.repairs[0].find("flipped 3 triangles"), std::string::npos) << loaded.repairs[0];
  EXPECT_NEAR(ComputeSolidProperties(loaded.mesh).volume, 1.0 / 6.0, 1e-15);
}

TEST_F(MeshLoading, RejectsAnOpenMeshNamingTheFace) {
  // Three faces listed, the fourth missing: the count says 3, so the file is consistent but open.
  std::string text = Replace(kTetraOff, "4 4 0", "4 3 0");
  text = Replace(text, "3 1 2 3\n", "");
  ExpectLoadError(WriteText(text, dir_ / "open.off"), 8, "surface is open");
}

TEST_F(MeshLoading, RejectsAnInsideOutMesh) {
  std::string text = kTetraOff;
  text = Replace(text, "3 0 2 1", "3 0 1 2");
  text = Replace(text, "3 0 1 3", "3 0 3 1");
  text = Replace(text, "3 0 3 2", "3 0 2 3");
  text = Replace(text, "3 1 2 3", "3 1 3 2");
  const auto path = WriteText(text, dir_ / "inside_out.off");
  ExpectLoadError(path, 8, "inside-out");
  // ... and flips it when asked to.
  MeshValidation flip;
  flip.fix_inside_out = true;
  const LoadedMesh loaded = LoadMesh({path}, flip);
  ASSERT_EQ(loaded.repairs.size(), 1u);
  EXPECT_NE(loaded.repairs[0].find("inside-out"), std::string::npos);
  EXPECT_NEAR(ComputeSolidProperties(loaded.mesh).volume, 1.0 / 6.0, 1e-15);
}

TEST_F(MeshLoading, RejectsNaNCoordinatesNamingTheLine) {
  ExpectLoadError(WriteText(Replace(kTetraOff, "1 0 0\n", "nan 0 0\n"), dir_ / "nan.off"), 5,
                  "vertex 1: coordinate 'nan' is not a finite number");
  ExpectLoadError(WriteText(Replace(kTetraOff, "0 1 0\n", "0 inf 0\n"), dir_ / "inf.off"), 6,
                  "not a finite number");
}

TEST_F(MeshLoading, RejectsEmptyFiles) {
  ExpectLoadError(WriteText("", dir_ / "zero_bytes.off"), 0, "empty");
  ExpectLoadError(WriteText("OFF\n0 0 0\n", dir_ / "no_vertices.off"), 2, "no vertices");
  ExpectLoadError(WriteText("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", dir_ / "no_faces.off"), 2,
                  "no faces");
}

TEST_F(MeshLoading, RejectsATruncatedFileNamingWhereItEnds) {
  // Cut after the second face: assimp itself would abort the process on this file.
  const std::string text = kTetraOff;
  const std::string cut = text.substr(0, text.find("3 0 3 2"));
  ExpectLoadError(WriteText(cut, dir_ / "truncated.off"), 10, "file ends after 2 of 4 faces");
  const std::string in_vertices = text.substr(0, text.find("0 1 0"));
  ExpectLoadError(WriteText(in_vertices, dir_ / "truncated_vertices.off"), 6,
                  "file ends after 2 of 4 vertices");
}

TEST_F(MeshLoading, RejectsIndicesOutOfRangeAndShortFaces) {
  ExpectLoadError(WriteText(Replace(kTetraOff, "3 1 2 3", "3 1 2 9"), dir_ / "index.off"), 11,
                  "vertex index '9' is not in [0, 4)");
  ExpectLoadError(WriteText(Replace(kTetraOff, "3 1 2 3", "3 1 2"), dir_ / "short.off"), 11,
                  "lists 2 of its 3 vertex indices");
  ExpectLoadError(WriteText(Replace(kTetraOff, "3 1 2 3", "2 1 2"), dir_ / "two.off"), 11,
                  "is not an integer >= 3");
}

TEST_F(MeshLoading, RejectsAMissingOrForeignHeader) {
  ExpectLoadError(WriteText(Replace(kTetraOff, "OFF", "PLY"), dir_ / "header.off"), 1,
                  "expected 'OFF'");
  ExpectLoadError(dir_ / "does_not_exist.off", 0, "cannot open");
}

TEST_F(MeshLoading, RejectsDegenerateTriangles) {
  // Four corners of a flat "tetrahedron": every face has zero area or the volume is zero.
  const std::string flat = Replace(kTetraOff, "0 0 1\n", "0.5 0.5 0\n");
  ExpectLoadError(WriteText(flat, dir_ / "flat.off"), 11, "degenerate");
}

TEST_F(MeshLoading, RejectsAnInsaneSize) {
  ExpectLoadError(WriteText(kTetraOff, dir_ / "huge.off"), 0, "outside the sane range",
                  MeshImport{{}, 1e6, "FLU", "FLU"});
}

TEST_F(MeshLoading, RejectsBadScaleAndAxes) {
  const auto path = WriteText(kTetraOff, dir_ / "tetra.off");
  try {
    LoadMesh({path, -1.0});
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "scale");
  }
  try {
    LoadMesh({path, 1.0, "FLD"});
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "axes");
  }
}

TEST(MeshValidation, RejectsAnOpenMeshMadeInCode) {
  TriangleMesh box = MakeBox(Vector3(1, 1, 1));
  box.triangles.pop_back();
  try {
    ValidateMesh(&box, "code box");
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "code box");
    EXPECT_NE(std::string(e.what()).find("surface is open"), std::string::npos);
  }
}

TEST(MeshValidation, RejectsNonManifoldEdges) {
  // Two boxes sharing an edge: that edge is used by four triangles.
  TriangleMesh a = MakeBox(Vector3(1, 1, 1));
  TriangleMesh b = MakeBox(Vector3(1, 1, 1));
  TranslateMesh(&b, Vector3(1, 1, 0));
  const int base = int(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  EXPECT_THROW(ValidateMesh(&a, "two boxes"), ConfigError);
}

TEST(MeshValidation, AcceptsSeparateShells) {
  TriangleMesh a = MakeBox(Vector3(1, 1, 1));
  TriangleMesh b = MakeBox(Vector3(1, 2, 3));
  TranslateMesh(&b, Vector3(5, 0, 0));
  const int base = int(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  EXPECT_TRUE(ValidateMesh(&a, "two boxes").empty());
  EXPECT_NEAR(ComputeSolidProperties(a).volume, 7.0, 1e-12);
}

}  // namespace
}  // namespace avalon
