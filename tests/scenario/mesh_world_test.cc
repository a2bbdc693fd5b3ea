// Issue 12's checks of the docking world made of the meshes: the run depends on the mesh (a seat
// ring raised 0.3 m in a copy of the assets is met earlier by the time the descent rate gives),
// a sealed DSRV stays put on the mesh seat for 60 s, rams into the hull, the sail and a stern plane
// are stopped without rebound or penetration, and the mesh shapes are what the design says.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <unistd.h>

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include "avalon/geometry/mesh_parts.h"
#include "avalon/geometry/triangle_mesh.h"
#include "avalon/scenario/mesh_world.h"
#include "avalon/scenario/runner.h"
#include "avalon/scenario/scenario.h"

namespace avalon {
namespace {

const std::string kAssets = AVALON_ASSETS_DIR;

// The first time the telemetry's phase column says CONTACT, and the rim's descent rate [m/s]
// over the 0.5 s before it (from the rim_height column).
struct Touchdown {
  double time = -1;
  double descent_rate = 0;
};

Touchdown FirstContact(const Scenario& s) {
  ScenarioRunner runner(s);
  double last_time = 0, last_height = 0;
  std::vector<std::pair<double, double>> history;  // (time, rim height)
  while (!runner.finished()) {
    runner.Step();
    history.emplace_back(runner.time(), runner.mating().rim_height());
    if (runner.mating().phase() != MatingPhase::kFree) break;
    last_time = runner.time();
    last_height = runner.mating().rim_height();
  }
  Touchdown t;
  t.time = runner.Summary().phase_times[int(MatingPhase::kContact)];
  const int back = std::min<int>(int(history.size()) - 1, s.substeps_per_second / 2);
  const auto& before = history[history.size() - 1 - back];
  t.descent_rate = (before.second - last_height) / (last_time - before.first);
  return t;
}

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

TEST(MeshWorld, RaisingTheAftSeatRingMakesContactEarlierByTheDescentTime) {
  const Scenario original = LoadScenario(kAssets + "/scenarios/aligned_approach.toml");
  ASSERT_EQ(original.collision, CollisionModel::kMeshes);
  // A temporary copy of the meshes with the aft seat's shell 0.3 m higher (FLU z up); the
  // features file, which the guidance aims at, is unchanged.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("avalon_raised_seat_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(kAssets + "/meshes/features.toml", dir / "features.toml",
                             std::filesystem::copy_options::overwrite_existing);
  MeshImport import;
  import.path = kAssets + "/meshes/submarine.off";
  std::vector<TriangleMesh> shells = SplitShells(LoadMesh(import).mesh);
  const Vector3 aft_seat_flu(-10.0, 0.0, 5.18);  // features.toml
  TriangleMesh* seat = nullptr;
  double nearest = 1e300;
  for (TriangleMesh& m : shells) {
    const double d = (0.5 * (m.BoundsMin() + m.BoundsMax()) - aft_seat_flu).norm();
    if (d < nearest) nearest = d, seat = &m;
  }
  ASSERT_LT(nearest, 0.2);
  constexpr double kRaise = 0.3;
  TranslateMesh(seat, Vector3(0, 0, kRaise));
  WriteOff(dir / "submarine.off", shells);

  Scenario raised = original;
  raised.submarine.mesh = dir / "submarine.off";
  const Touchdown a = FirstContact(original);
  const Touchdown b = FirstContact(raised);
  std::filesystem::remove_all(dir);
  ASSERT_GT(a.time, 0);
  ASSERT_GT(b.time, 0);
  ASSERT_GT(a.descent_rate, 0.01);
  // The raised ring is met earlier, by 0.3 m at the descent rate (within a fifth: the rate is
  // that of the original's last half second).
  const double predicted = kRaise / a.descent_rate;
  EXPECT_LT(b.time, a.time);
  EXPECT_NEAR(a.time - b.time, predicted, 0.2 * predicted)
      << "contact at " << a.time << " s and " << b.time << " s, descent " << a.descent_rate;
}

// A sealed DSRV stays put: the rim no deeper than 5 mm into the seat face, under 1 mm/s after the
// first 5 s, and the rim touching the seat in every substep. The speed is the action's state at O:
// it read 0.44 m/s while Bullet's body stood still, because the seal's 2 MN went into the body with
// Bullet's mass and its return by the contact was credited through the full mass (docs/
// integration.md); then 1.5 mm/s from the dry skirt's 12 kN, an ordinary force the contact held;
// then 1.8 mm/s of real rocking on the rim, from the solver's partial warm start.
TEST(MeshWorld, SealedDsrvStaysPutOnTheMeshSeatForSixtySeconds) {
  Scenario s = LoadScenario(kAssets + "/scenarios/aligned_approach.toml");
  s.mating.rescuees = 0;
  s.mating.hatch_time = 1e4;  // the hatch stays shut: SEALED holds
  s.duration = 1e4;
  ScenarioRunner runner(s);
  while (runner.time() < 200 && runner.mating().phase() != MatingPhase::kSealed) runner.Step();
  ASSERT_EQ(runner.mating().phase(), MatingPhase::kSealed);
  const double start = runner.time();
  double lowest = 1e300, fastest = 0;
  int flickers = 0;
  bool touching = true;
  while (runner.time() < start + 60) {
    runner.Step();
    ASSERT_EQ(runner.mating().phase(), MatingPhase::kSealed) << runner.time();
    lowest = std::min(lowest, runner.mating().rim_height());
    const Vector3 v = runner.dsrv_state().nu.head<3>();
    if (runner.time() > start + 5) fastest = std::max(fastest, v.norm());
    const bool now = runner.rim_contact_points() > 0;
    flickers += now != touching;
    touching = now;
  }
  EXPECT_GT(lowest, -0.005);  // penetration of the rim into the seat face [m]
  EXPECT_LT(fastest, 0.001);  // [m/s]
  EXPECT_EQ(flickers, 0);     // the rim never leaves the seat
}

// The deepest point of any contact between the DSRV and the submarine in the last substep [m]
// (negative: penetration), whatever part of either it is on.
double DeepestDsrvSubmarineContact(ScenarioRunner& runner) {
  btDispatcher* d = runner.world().getDispatcher();
  double deepest = 1e300;
  for (int i = 0; i < d->getNumManifolds(); ++i) {
    const btPersistentManifold* pm = d->getManifoldByIndexInternal(i);
    const bool pair =
        (pm->getBody0() == runner.dsrv_body() && pm->getBody1() == runner.submarine_body()) ||
        (pm->getBody1() == runner.dsrv_body() && pm->getBody0() == runner.submarine_body());
    if (!pair) continue;
    for (int j = 0; j < pm->getNumContacts(); ++j) {
      deepest = std::min(deepest, double(pm->getContactPoint(j).getDistance()));
    }
  }
  return deepest;
}

TEST(MeshWorld, SkirtHalfOnTheSeatEdgeCannotDewaterAndSaysWhyWithoutInterpenetrating) {
  // assets/scenarios/half_on_seat_edge.toml: the rim is flown down 0.5 m to starboard of the aft
  // seat's centre, so half of it hangs beyond the seat face's 0.85 m radius.
  ScenarioRunner runner(LoadScenario(kAssets + "/scenarios/half_on_seat_edge.toml"));
  double deepest = 1e300, touch_offset = -1;
  bool touched = false;
  while (!runner.finished()) {
    runner.Step();
    deepest = std::min(deepest, DeepestDsrvSubmarineContact(runner));
    if (!touched && runner.mating().phase() == MatingPhase::kContact) {
      touched = true;
      touch_offset = runner.mating().offset();
    }
  }
  const ScenarioSummary r = runner.Summary();
  for (const std::string& why : r.failed_criteria) ADD_FAILURE() << why;
  ASSERT_TRUE(touched) << "the rim never met the seat";
  EXPECT_NEAR(touch_offset, 0.5, 0.1);  // it landed where it was flown
  // Never seated, so never dewatered; the failure says why: the offset against its limit.
  EXPECT_LT(r.phase_times[int(MatingPhase::kSeated)], 0);
  EXPECT_LT(r.phase_times[int(MatingPhase::kDewatering)], 0);
  EXPECT_NE(r.mating_failure.find("cannot dewater: not seated"), std::string::npos)
      << r.mating_failure;
  EXPECT_NE(r.mating_failure.find("(limit 0.100)"), std::string::npos) << r.mating_failure;
  // About half the rim hangs beyond the face's edge (RimOverhang: 49 % at 0.506 m).
  EXPECT_NE(r.mating_failure.find("of the rim lies beyond the seat face's 0.850 m edge"),
            std::string::npos)
      << r.mating_failure;
  // Nothing interpenetrates: no DSRV–submarine contact point (rim on the seat, rim on the hull
  // beyond the seat's edge, hull on hull) deeper than 2 cm (the rams' bound, issue 12), and the
  // rim's centre never below the seat plane.
  EXPECT_GT(deepest, -0.02);
  EXPECT_GT(r.min_clearance, -0.02);
  EXPECT_GT(r.min_rim_height, -0.005);
}

struct Ram {
  const char* name;
  Vector3 start_ned;  // DSRV O relative to the submarine's O, NED [m] (heading 0 submarine)
  double heading_deg;
};

class MeshRam : public ::testing::TestWithParam<std::tuple<Ram, double>> {};

TEST_P(MeshRam, IsStoppedWithoutReboundOrPenetration) {
  const auto [ram, speed] = GetParam();
  std::string text =
      "name = \"ram\"\nduration = 12.0\ncollision = \"meshes\"\n"
      "[seabed]\ndepth = 150.0\n"
      "[submarine]\nmesh = \"" +
      kAssets +
      "/meshes/submarine.off\"\n"
      "[dsrv]\nvehicle = \"" +
      kAssets +
      "/vehicles/dsrv.toml\"\n"
      "mesh = \"" +
      kAssets + "/meshes/dsrv_hull.off\"\n";
  std::ostringstream pose;
  // The resting submarine's O is 5.03 m above the bed (its hull radius).
  const Vector3 p = ram.start_ned + Vector3(0, 0, 150.0 - 5.03);
  pose << "position_ned = [" << p.x() << ", " << p.y() << ", " << p.z() << "]\n"
       << "attitude_deg = [0.0, 0.0, " << ram.heading_deg << "]\n"
       << "velocity = [" << speed << ", 0.0, 0.0]\n";
  text += pose.str() + "[[timeline]]\ntime = 0.0\ngoal = \"off\"\n";
  ScenarioRunner runner(ParseScenario(text, "ram.toml"));
  double rebound = 0;
  bool hit = false;
  while (!runner.finished()) {
    runner.Step();
    hit = hit || runner.Summary().hull_contact;
    if (hit) rebound = std::max(rebound, -runner.dsrv_state().nu(0));  // backwards, S
  }
  const ScenarioSummary r = runner.Summary();
  EXPECT_TRUE(r.hull_contact) << ram.name;
  EXPECT_GT(r.min_clearance, -0.02) << ram.name;           // penetration [m]
  EXPECT_LT(rebound, 0.2) << ram.name;                     // [m/s]
  EXPECT_LT(runner.dsrv_state().nu(0), 0.05) << ram.name;  // stopped
}

// Starts 3 to 4 m short of the target, bow first. Submarine frame (features.toml, FLU → NED):
// hull side at 5.03 m beam-wise; sail side y = ±1.3 for x in [14, 27], top 11.13 m; stern
// planes x in [−50.5, −47], y 1.0 to 6.5 to port, on the axis plane.
const Ram kRams[] = {
    {"hull", Vector3(0.0, -(5.03 + 7.5 + 3.0), 0.0), 90.0},
    {"sail", Vector3(20.5, -(1.3 + 7.5 + 3.0), -8.0), 90.0},
    {"stern_plane", Vector3(-50.5 - 7.5 - 3.0, -4.5, 0.0), 0.0},
};

INSTANTIATE_TEST_SUITE_P(Targets, MeshRam,
                         ::testing::Combine(::testing::ValuesIn(kRams),
                                            ::testing::Values(1.0, 2.0)),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param).name) + "_at_" +
                                  std::to_string(int(std::get<1>(info.param))) + "_m_s";
                         });

TEST(MeshWorld, ShapesAreFewConvexPiecesWithTheRimFaceMeasuredFromTheMesh) {
  MeshImport import;
  import.body_axes = "FRD";
  import.path = kAssets + "/meshes/dsrv_hull.off";
  const TriangleMesh dsrv = LoadMesh(import).mesh;
  import.path = kAssets + "/meshes/submarine.off";
  const TriangleMesh sub = LoadMesh(import).mesh;
  const DockingShapes shapes =
      BuildDockingShapes(dsrv, Matrix3::Identity(), Vector3(0, 0, 0.2), Vector3(0, 0, 1.8),
                         Vector3(0, 0, 1), sub, {Vector3(-10, 0, -5.18), Vector3(38.5, 0, -5.18)});
  // features.toml: rim face at z = 1.8 (S), radii 0.675 and 0.775.
  EXPECT_NEAR(shapes.rim.center_S.z(), 1.8, 1e-6);
  EXPECT_NEAR(shapes.rim.inner_radius, 0.675, 1e-3);
  EXPECT_NEAR(shapes.rim.outer_radius, 0.775, 1e-3);
  EXPECT_EQ(shapes.dsrv_skirt_count, MeshWorldSettings{}.skirt_sectors);
  EXPECT_EQ(shapes.submarine_pieces, 10);  // hull, sail, 2 sail planes, 4 tail fins, 2 seats
  EXPECT_EQ(shapes.submarine_clearance.size(), 8u);
  ASSERT_EQ(shapes.seat_faces_S.size(), 2u);
  EXPECT_NEAR(shapes.seat_faces_S[0].z(), -5.18, 1e-6);
}

}  // namespace
}  // namespace avalon
