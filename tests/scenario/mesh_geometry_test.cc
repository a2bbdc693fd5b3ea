// Issue 12's vehicle and seabed geometry in the docking world: the DSRV's shape comes from its
// vehicle file's [geometry] (the scenario's `[dsrv] mesh` overrides it), a mesh without the skirt
// or a seat is an error naming file and line, and `[seabed] mesh` gives a heightfield or BVH bed
// on which the DSRV rests on a 10° slope without sliding or jitter.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "avalon/error.h"
#include "avalon/geometry/mesh_parts.h"
#include "avalon/geometry/triangle_mesh.h"
#include "avalon/scenario/runner.h"
#include "avalon/scenario/scenario.h"
#include "avalon/vehicle.h"

namespace avalon {
namespace {

const std::string kAssets = AVALON_ASSETS_DIR;

// A short ram-free scenario on the meshes; `dsrv_extra` and `seabed_extra` are added to their
// tables.
std::string ScenarioText(const std::string& vehicle, const std::string& submarine_mesh,
                         const std::string& dsrv_extra = "", const std::string& seabed_extra = "") {
  return "name = \"geometry\"\nduration = 2.0\n"
         "[seabed]\ndepth = 150.0\n" +
         seabed_extra +
         "[submarine]\n"
         "mesh = \"" +
         submarine_mesh +
         "\"\n"
         "features = \"" +
         kAssets +
         "/meshes/features.toml\"\n"
         "[dsrv]\n"
         "vehicle = \"" +
         vehicle + "\"\nposition_ned = [-25.0, 0.0, 131.0]\n" + dsrv_extra +
         "[[timeline]]\ntime = 0.0\ngoal = \"off\"\n";
}

// An OFF file of the given shells.
void WriteOff(const std::filesystem::path& path, const std::vector<TriangleMesh>& shells) {
  std::ofstream out(path);
  int vertices = 0, triangles = 0;
  for (const TriangleMesh& m : shells) {
    vertices += int(m.vertices.size());
    triangles += int(m.triangles.size());
  }
  out << "OFF\n" << vertices << " " << triangles << " 0\n";
  out.precision(17);
  for (const TriangleMesh& m : shells) {
    for (const Vector3& v : m.vertices) out << v.x() << " " << v.y() << " " << v.z() << "\n";
  }
  int base = 0;
  for (const TriangleMesh& m : shells) {
    for (const auto& t : m.triangles) {
      out << "3 " << base + t[0] << " " << base + t[1] << " " << base + t[2] << "\n";
    }
    base += int(m.vertices.size());
  }
}

std::vector<TriangleMesh> Shells(const std::string& name) {
  MeshImport import;
  import.path = kAssets + "/meshes/" + name;
  return SplitShells(LoadMesh(import).mesh);
}

// Removes the shell whose bounding-box centre is nearest p (FLU, the file's frame).
void RemoveShellNear(std::vector<TriangleMesh>* shells, const Vector3& p) {
  auto nearest =
      std::min_element(shells->begin(), shells->end(), [&](const auto& a, const auto& b) {
        return (0.5 * (a.BoundsMin() + a.BoundsMax()) - p).norm() <
               (0.5 * (b.BoundsMin() + b.BoundsMax()) - p).norm();
      });
  shells->erase(nearest);
}

struct TempDir {
  TempDir()
      : path(std::filesystem::temp_directory_path() /
             ("avalon_mesh_geometry_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  std::filesystem::path path;
};

TEST(MeshGeometry, TheDsrvShapeComesFromTheVehicleFileAndTheScenarioMeshOverridesIt) {
  const std::string vehicle = kAssets + "/vehicles/dsrv.toml";
  const std::string sub = kAssets + "/meshes/submarine.off";
  const Scenario from_vehicle = ParseScenario(ScenarioText(vehicle, sub), "a.toml");
  EXPECT_EQ(from_vehicle.collision, CollisionModel::kMeshes);  // no [dsrv] mesh needed
  EXPECT_TRUE(from_vehicle.dsrv.mesh.empty());
  const Scenario overridden = ParseScenario(
      ScenarioText(vehicle, sub, "mesh = \"" + kAssets + "/meshes/dsrv_hull.off\"\n"), "b.toml");
  // The same mesh either way: the runs are the same to the bit.
  ScenarioRunner a(from_vehicle), b(overridden);
  for (int i = 0; i < 240; ++i) {
    a.Step();
    b.Step();
  }
  EXPECT_EQ(a.dsrv_pose().p_W, b.dsrv_pose().p_W);
  // A vehicle with no [geometry] and no [dsrv] mesh stays on the primitives; asking for the
  // meshes is then an error at the `collision` line.
  const std::string plain = kAssets + "/vehicles/remus100.toml";
  EXPECT_EQ(ParseScenario(ScenarioText(plain, sub), "c.toml").collision,
            CollisionModel::kPrimitives);
  try {
    ParseScenario("collision = \"meshes\"\n" + ScenarioText(plain, sub), "d.toml");
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 1) << e.what();
    EXPECT_EQ(e.field(), "collision") << e.what();
  }
}

TEST(MeshGeometry, ADsrvMeshWithoutItsSkirtNamesTheVehicleFileLine) {
  TempDir dir;
  std::vector<TriangleMesh> shells = Shells("dsrv_hull.off");
  ASSERT_EQ(shells.size(), 3u);                   // hull, skirt, shroud
  RemoveShellNear(&shells, Vector3(0, 0, -1.5));  // the skirt (FLU: under the hull)
  WriteOff(dir.path / "no_skirt.off", shells);
  // The DSRV's vehicle file with its mesh replaced (and the volume check still passing: the
  // skirt ring is small, so free_flooding_volume drops by its volume).
  std::ifstream in(kAssets + "/vehicles/dsrv.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string old_mesh = "mesh = \"../meshes/dsrv_hull.off\"";
  const size_t at = text.find(old_mesh);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, old_mesh.size(), "mesh = \"" + (dir.path / "no_skirt.off").string() + "\"");
  const int mesh_line = int(std::count(text.begin(), text.begin() + long(at), '\n')) + 1;
  // The skirt ring's volume: the whole mesh's less the two shells left.
  double left = 0;
  for (const TriangleMesh& m : shells) {
    double v = 0;
    for (const auto& t : m.triangles) {
      v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6;
    }
    left += v;
  }
  const std::string old_flood = "free_flooding_volume = 23.104";
  const size_t flood = text.find(old_flood);
  ASSERT_NE(flood, std::string::npos);
  text.replace(flood, old_flood.size(),
               "free_flooding_volume = " + std::to_string(left - 36.09756));
  const std::filesystem::path vehicle = dir.path / "dsrv.toml";
  std::ofstream(vehicle) << text;
  try {
    ScenarioRunner runner(ParseScenario(
        ScenarioText(vehicle.string(), kAssets + "/meshes/submarine.off"), "skirtless.toml"));
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), vehicle.string()) << e.what();
    EXPECT_EQ(e.line(), mesh_line) << e.what();
    EXPECT_EQ(e.field(), "geometry.mesh") << e.what();
    EXPECT_NE(std::string(e.what()).find("skirt"), std::string::npos) << e.what();
  }
}

TEST(MeshGeometry, ASubmarineMeshWithoutASeatNamesTheScenarioLine) {
  TempDir dir;
  std::vector<TriangleMesh> shells = Shells("submarine.off");
  ASSERT_EQ(shells.size(), 10u);
  RemoveShellNear(&shells, Vector3(-10.0, 0.0, 5.1));  // the aft seat (features.toml, FLU)
  WriteOff(dir.path / "no_seat.off", shells);
  const std::string text =
      ScenarioText(kAssets + "/vehicles/dsrv.toml", (dir.path / "no_seat.off").string());
  try {
    ScenarioRunner runner(ParseScenario(text, "seatless.toml"));
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "seatless.toml") << e.what();
    EXPECT_EQ(e.line(), 6) << e.what();  // [submarine] mesh
    EXPECT_EQ(e.field(), "submarine.mesh") << e.what();
    EXPECT_NE(std::string(e.what()).find("seat"), std::string::npos) << e.what();
  }
}

TEST(MeshGeometry, BadSeabedFieldsNameTheirLine) {
  const std::string vehicle = kAssets + "/vehicles/dsrv.toml";
  const std::string sub = kAssets + "/meshes/submarine.off";
  auto error_of = [&](const std::string& seabed) {
    try {
      ParseScenario(ScenarioText(vehicle, sub, "", seabed), "bed.toml");
    } catch (const ConfigError& e) {
      return std::string(e.field()) + ":" + std::to_string(e.line());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("mesh = \"x.off\"\nshape = \"cone\"\n"), "seabed.shape:6");
  EXPECT_EQ(error_of("mesh = \"x.off\"\nspacing = 0.0\n"), "seabed.spacing:6");
  EXPECT_EQ(error_of("spacing = 2.0\n"), "seabed.spacing:5");  // no mesh to sample
  // A resting submarine with no seabed mesh below it.
  try {
    Scenario far =
        ParseScenario(ScenarioText(vehicle, sub, "",
                                   "mesh = \"" + kAssets + "/meshes/seabed_slope_10deg.off\"\n"),
                      "bed.toml");
    far.submarine.position_ned = Vector3(500, 0, 0);  // the slope is 200 m square
    ScenarioRunner runner(far);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "seabed.mesh") << e.what();
    EXPECT_EQ(e.line(), 5) << e.what();
  }
}

// The DSRV, ballast full and trimmed to the slope, on the 10° slope: once it has settled (the
// trim takes 24 s to move, and the rocking it leaves, damped only by quadratic drag, has died
// out by 100 s on the heightfield and by 160 s on the BVH: 160 s is waited), over 60 s it neither
// slides nor jitters. Its speed is how far it moved in each substep
// over each quarter second: the body's velocity after a step is not its motion, since the
// action's impulses (the net weight among them) come after Bullet's contact solve and are
// cancelled by the next one (it reads a steady 1.1 mm/s into the bed here while the body stays
// put), and one substep's move at 148 m depth is below single precision's 15 µm resolution
// (3.7 mm/s over 1/240 s). Bounds: speed <= 1 mm/s (the bound for a DSRV at rest on the
// seat), rotation <= 1 mrad/s, and the origin at every substep within 5 mm of where the 60 s
// began (which catches a jitter faster than the quarter second).
class SlopeRest : public testing::TestWithParam<const char*> {};

TEST_P(SlopeRest, TheDsrvRestsOnTheTenDegreeSlopeWithoutSlidingOrJitter) {
  Scenario s = LoadScenario(kAssets + "/scenarios/slope_10deg_rest.toml");
  ASSERT_FALSE(s.seabed_mesh.path.empty());
  s.seabed_mesh.shape = std::string(GetParam()) == "bvh" ? SeabedMeshSpec::Shape::kBvh
                                                         : SeabedMeshSpec::Shape::kHeightfield;
  s.duration = 220.0;
  ScenarioRunner runner(s);
  while (runner.time() < s.duration - 60.0) runner.Step();  // settle
  const Vector3 start = runner.dsrv_pose().p_W;
  // It rests on the slope, pitched nose up with it: the rim lies flat on the bed.
  const double pitch = runner.dsrv_state().attitude().pitch;
  const int window = s.substeps_per_second / 4;
  const double dt = double(window) / s.substeps_per_second;
  BodyPose last = runner.dsrv_pose();
  double fastest = 0, farthest = 0, spin = 0;
  for (int i = 1; !runner.finished(); ++i) {
    runner.Step();
    const BodyPose now = runner.dsrv_pose();
    farthest = std::max(farthest, (now.p_W - start).norm());
    if (i % window != 0) continue;
    fastest = std::max(fastest, (now.p_W - last.p_W).norm() / dt);
    spin = std::max(spin, Eigen::AngleAxisd(last.R_WB.transpose() * now.R_WB).angle() / dt);
    last = now;
  }
  std::printf("%s: pitch %.3f deg, speed <= %.3g m/s, rotation <= %.3g rad/s, moved %.3g m\n",
              GetParam(), pitch * 180 / M_PI, fastest, spin, farthest);
  EXPECT_NEAR(pitch, 10.0 * M_PI / 180, 0.5 * M_PI / 180) << pitch * 180 / M_PI << " deg";
  EXPECT_LT(fastest, 1e-3) << GetParam();
  EXPECT_LT(spin, 1e-3) << GetParam();
  EXPECT_LT(farthest, 5e-3) << GetParam();
  EXPECT_TRUE(runner.Summary().passed) << GetParam();
}

// Both beds, in both precisions, since the docking worlds solve two friction directions per
// contact (docking_world.cc). Before, with Bullet's one: on the heightfield 6.6 mm in the 60 s
// (30 iterations, full warm start); on the BVH in double precision 35 mm (20 iterations, warm
// start 0.85), so that case was disabled. With two: 0.21 mm and 6.5 um (single), 0.085 mm and
// 0.14 mm (double).
INSTANTIATE_TEST_SUITE_P(Beds, SlopeRest, testing::Values("heightfield", "bvh"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace avalon
