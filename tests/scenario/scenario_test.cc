// Scenario files and the runner: bad input is reported with file, line and field; each scenario
// of assets/scenarios meets its own pass/fail criteria; and the checks are asserted on
// the summaries directly, so a change to a criterion in a file cannot hide a regression.
#include "avalon/scenario/scenario.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "avalon/actuators/propulsor.h"
#include "avalon/actuators/thruster.h"
#include "avalon/actuators/trim.h"
#include "avalon/error.h"
#include "avalon/scenario/runner.h"
#include "avalon/vehicle.h"

namespace avalon {
namespace {

const std::string kScenarios = AVALON_ASSETS_DIR "/scenarios/";
const std::string kVehicle = AVALON_ASSETS_DIR "/vehicles/dsrv.toml";

ScenarioSummary RunScenario(const std::string& file, std::string* telemetry = nullptr) {
  ScenarioRunner runner(LoadScenario(kScenarios + file));
  std::ostringstream csv;
  if (telemetry) runner.SetTelemetry(&csv);
  runner.Run();
  if (telemetry) *telemetry = csv.str();
  return runner.Summary();
}

std::string Minimal(const std::string& extra) {
  return "name = \"t\"\nduration = 1.0\n[dsrv]\nvehicle = \"" + kVehicle + "\"\n" + extra;
}

void ExpectConfigError(const std::string& text, int line, const std::string& field) {
  try {
    ParseScenario(text, "test.toml");
    FAIL() << "no error for field " << field;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "test.toml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.field().find(field), std::string::npos) << e.what();
  }
}

TEST(ScenarioFile, RejectsAMisspeltFieldWithFileLineAndField) {
  ExpectConfigError(Minimal("hull_lenght = 15.0\n"), 5, "hull_lenght");
}

TEST(ScenarioFile, RejectsAnUnknownGoalAndAnUnknownSeat) {
  ExpectConfigError(Minimal("[[timeline]]\ntime = 0.0\ngoal = \"fly\"\n"), 7, "goal");
  ExpectConfigError(Minimal("[[timeline]]\ntime = 0.0\ngoal = \"land\"\nseat = \"bow\"\n"), 8,
                    "seat");
}

TEST(ScenarioFile, RejectsNonsenseNumbers) {
  ExpectConfigError(Minimal("[mating]\nimposed_gap = -0.01\n"), 6, "imposed_gap");
  ExpectConfigError("name = \"t\"\nduration = -1.0\n[dsrv]\nvehicle = \"x\"\n", 2, "duration");
  ExpectConfigError(Minimal("[criteria]\nreach = \"DOCKED\"\n"), 6, "reach");
  ExpectConfigError(Minimal("[[timeline]]\ntime = 0.0\ncommand = \"thruster\"\nname = \"a\"\n"
                            "value = nan\n"),
                    9, "value");
}

TEST(ScenarioFile, MatingLimitsAreTheMonitorsAtTheFilesLineAndField) {
  // The file and the MatingMonitor share one statement of each limit (CheckMatingSettings): what
  // one rejects the other rejects, and the file names its line and key.
  ExpectConfigError(Minimal("[mating]\nrescuees = 1001\n"), 6, "mating.rescuees");
  ExpectConfigError(Minimal("[mating]\nrescuees = -1\n"), 6, "mating.rescuees");
  ExpectConfigError(Minimal("[mating]\nrescuees = 5000000000\n"), 6, "mating.rescuees");
  ExpectConfigError(Minimal("[mating]\ntilt_tolerance_deg = 0.0\n"), 6, "tilt_tolerance_deg");
  ExpectConfigError(Minimal("[mating]\n[mating.skirt]\ndischarge_coefficient = 1.5\n"), 7,
                    "mating.skirt.discharge_coefficient");
  MatingSettings settings;
  settings.rescuees = 1001;
  EXPECT_THROW(MatingMonitor{settings}, std::invalid_argument);
  settings.rescuees = 1000;
  EXPECT_NO_THROW(MatingMonitor{settings});
  EXPECT_NO_THROW(ParseScenario(Minimal("[mating]\nrescuees = 1000\n"), "test.toml"));
}

TEST(ScenarioFile, ReadsTheSubmarineModeAndMatingActionsAsEnums) {
  const Scenario s = ParseScenario(
      Minimal("[submarine]\nmode = \"moving\"\n[[timeline]]\ntime = 1.0\ncommand = \"mating\"\n"
              "action = \"flood\"\n"),
      "test.toml");
  EXPECT_EQ(s.submarine.mode, SubmarineMode::kMoving);
  ASSERT_EQ(s.timeline.size(), 1u);
  EXPECT_EQ(s.timeline[0].action, MatingAction::kFlood);
  EXPECT_EQ(ParseScenario(Minimal(""), "test.toml").submarine.mode, SubmarineMode::kResting);
  ExpectConfigError(Minimal("[submarine]\nmode = \"sinking\"\n"), 6, "mode");
  ExpectConfigError(Minimal("[[timeline]]\ntime = 0.0\ncommand = \"mating\"\naction = \"dock\"\n"),
                    8, "action");
}

TEST(ScenarioFile, SortsTheTimelineByTimeKeepingFileOrderOfTies) {
  const Scenario s =
      ParseScenario(Minimal("[[timeline]]\ntime = 5.0\ngoal = \"off\"\n[[timeline]]\ntime = 1.0\n"
                            "goal = \"depart\"\n[[timeline]]\ntime = 5.0\ngoal = \"land\"\n"),
                    "test.toml");
  ASSERT_EQ(s.timeline.size(), 3u);
  EXPECT_EQ(s.timeline[0].kind, TimelineEntry::Kind::kGoalDepart);
  EXPECT_EQ(s.timeline[1].kind, TimelineEntry::Kind::kGoalOff);
  EXPECT_EQ(s.timeline[2].kind, TimelineEntry::Kind::kGoalLand);
}

TEST(ScenarioFile, RunnerNamesAThrusterTheVehicleLacks) {
  const Scenario s = ParseScenario(
      Minimal("[[timeline]]\ntime = 0.0\ncommand = \"thruster\"\nname = \"warp\"\nvalue = 1.0\n"),
      "test.toml");
  try {
    ScenarioRunner runner(s);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 6);
    EXPECT_NE(std::string(e.what()).find("warp"), std::string::npos);
  }
}

TEST(ScenarioFile, RunnerRejectsADsrvStartingInsideTheSubmarine) {
  const Scenario s = ParseScenario(Minimal("position_ned = [0.0, 0.0, 145.0]\n"), "test.toml");
  try {
    ScenarioRunner runner(s);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "dsrv.position_ned");
  }
}

TEST(ScenarioRun, FailsWithTheReasonWhenTheVehicleStateRunsAway) {
  // The DSRV with its axial drag's sign flipped (allowed on purpose) and a 3 m/s limit: from 1 m/s
  // u̇ = k u²/m blows up in about 42 s and passes 3 m/s after about 28 s. The run must fail and
  // say why, not report a docking.
  std::ifstream in(kVehicle);
  std::stringstream text;
  text << in.rdbuf();
  std::string vehicle = text.str();
  const std::string dissipative = "\"Xu|u|\" = -962.77";
  const size_t drag = vehicle.find(dissipative);
  ASSERT_NE(drag, std::string::npos);
  vehicle.replace(drag, dissipative.size(), "\"Xu|u|\" = +962.77");
  vehicle.replace(vehicle.find("[vehicle]\n"), 10,
                  "[vehicle]\nallow_negative_damping = true\nmax_speed = 3.0\n");
  // The copy's [geometry] mesh, relative to the original.
  const std::string mesh = "\"../meshes/dsrv_hull.off\"";
  vehicle.replace(vehicle.find(mesh), mesh.size(),
                  "\"" + std::string(AVALON_ASSETS_DIR) + "/meshes/dsrv_hull.off\"");
  const std::string path = testing::TempDir() + "/dsrv_runaway.toml";
  std::ofstream(path) << vehicle;
  Scenario scenario = ParseScenario("name = \"runaway\"\nduration = 40.0\n[dsrv]\nvehicle = \"" +
                                        path + "\"\nvelocity = [1.0, 0.0, 0.0]\n",
                                    "runaway.toml");
  ScenarioRunner runner(scenario);
  runner.Run();
  const ScenarioSummary summary = runner.Summary();
  EXPECT_FALSE(summary.passed);
  bool named = false;
  for (const std::string& why : summary.failed_criteria) {
    named = named || why.find("vehicle state fault") != std::string::npos;
  }
  EXPECT_TRUE(named);
  EXPECT_EQ(runner.dsrv_state().fault, StateFault::kSpeed);
  EXPECT_GT(runner.dsrv_state().fault_time, 20.0);
}

class AssetScenario : public testing::TestWithParam<const char*> {};

TEST_P(AssetScenario, MeetsItsOwnCriteria) {
  const ScenarioSummary r = RunScenario(GetParam());
  std::ostringstream text;
  WriteSummary(r, text);
  EXPECT_TRUE(r.passed) << text.str();
}

INSTANTIATE_TEST_SUITE_P(
    Scenarios, AssetScenario,
    testing::Values("aligned_approach.toml", "cross_current.toml", "hard_landing.toml",
                    "hull_collision.toml", "listed_30deg.toml", "listed_30deg_athwartships.toml",
                    "listed_45deg.toml", "listed_55deg.toml", "listed_45deg_trimmed_45deg.toml",
                    "listed_22.5deg_trimmed_33.75deg.toml", "trimmed_45deg.toml",
                    "misaligned_10deg.toml", "moving_target.toml", "release_and_depart.toml",
                    "rim_gap_5cm.toml", "tilted_seat.toml"));

TEST(DockingScenario, AlignedApproachSealsWithinItsExpectedTime) {
  const ScenarioSummary r = RunScenario("aligned_approach.toml");
  const double sealed = r.phase_times[int(MatingPhase::kSealed)];
  ASSERT_GT(sealed, 0);
  EXPECT_LT(sealed, 140.0);
  EXPECT_FALSE(r.hard_landing);
  EXPECT_FALSE(r.mating_failed);
  // Every phase up to SEALED, in order.
  for (int p = 1; p <= int(MatingPhase::kSealed); ++p) {
    EXPECT_GE(r.phase_times[p], r.phase_times[p - 1]);
  }
}

TEST(DockingScenario, AlignedApproachSealsAtHalfAndDoubleTheSubstepRate) {
  // Jolt's check: the same scenario at 1, 2 and 4 substeps per frame tells the same story: each
  // seals, within 5 s of the 240 Hz run (guidance timing, not a precision effect).
  double reference = -1;
  for (int rate : {240, 120, 480}) {
    Scenario s = LoadScenario(kScenarios + "aligned_approach.toml");
    s.substeps_per_second = rate;
    ScenarioRunner runner(s);
    runner.Run();
    const double sealed = runner.Summary().phase_times[int(MatingPhase::kSealed)];
    EXPECT_GT(sealed, 0) << rate;
    EXPECT_LT(sealed, s.criteria.within) << rate;
    if (reference < 0) reference = sealed;
    EXPECT_NEAR(sealed, reference, 5.0) << rate;
  }
}

TEST(DockingScenario, AlignedApproachIsTheSameTurnedAndMovedElsewhere) {
  // Drake's check: turn the whole scene 90 degrees about the vertical and move it.
  Scenario s = LoadScenario(kScenarios + "aligned_approach.toml");
  const Vector3 shift(300, -120, 0);
  auto turn = [](const Vector3& p) { return Vector3(-p.y(), p.x(), p.z()); };
  s.submarine.position_ned = turn(s.submarine.position_ned) + shift;
  s.submarine.attitude.yaw += M_PI / 2;
  s.dsrv.position_ned = turn(s.dsrv.position_ned) + shift;
  s.dsrv.attitude.yaw += M_PI / 2;
  ScenarioRunner runner(s);
  runner.Run();
  const double sealed = runner.Summary().phase_times[int(MatingPhase::kSealed)];
  EXPECT_NEAR(sealed, RunScenario("aligned_approach.toml").phase_times[int(MatingPhase::kSealed)],
              5.0);
}

TEST(DockingScenario, TenDegreeMisalignmentFailsToDewaterAndSaysWhy) {
  const ScenarioSummary r = RunScenario("misaligned_10deg.toml");
  EXPECT_LT(r.phase_times[int(MatingPhase::kSealed)], 0);
  EXPECT_TRUE(r.mating_failed);
  EXPECT_NE(r.mating_failure.find("cannot dewater"), std::string::npos);
  EXPECT_NE(r.mating_failure.find("tilt"), std::string::npos) << r.mating_failure;
}

TEST(DockingScenario, FiveCentimetreRimGapFailsToDewaterAndSaysWhy) {
  const ScenarioSummary r = RunScenario("rim_gap_5cm.toml");
  EXPECT_GE(r.phase_times[int(MatingPhase::kDewatering)], 0);
  EXPECT_LT(r.phase_times[int(MatingPhase::kSealed)], 0);
  EXPECT_NE(r.mating_failure.find("cannot dewater"), std::string::npos);
  EXPECT_NE(r.mating_failure.find("leaks"), std::string::npos) << r.mating_failure;
}

TEST(DockingScenario, LandingFasterThanThreeTenthsIsFlaggedHardWithItsImpulse) {
  const ScenarioSummary r = RunScenario("hard_landing.toml");
  EXPECT_TRUE(r.hard_landing);
  EXPECT_GT(r.landing_speed, 0.3);
  // The impulse stops the DSRV's normal velocity: of the order of its Bullet mass times the
  // landing speed (37 t dry plus the absorbed heave added mass, 0.3-0.5 m/s).
  EXPECT_GT(r.landing_impulse, 1e4);
  ASSERT_FALSE(r.events.empty());
  EXPECT_NE(r.events.front().Reason().find("HARD LANDING"), std::string_view::npos);
}

TEST(DockingScenario, HalfKnotCrossCurrentStillSealsUnderTheAutopilot) {
  const ScenarioSummary r = RunScenario("cross_current.toml");
  EXPECT_GT(r.phase_times[int(MatingPhase::kSealed)], 0);
  EXPECT_FALSE(r.hard_landing);
}

// Listed and trimmed up to the real DSRV's 45 deg (docs/references.md §3.1), the DSRV lands along
// the submarine's axis with its trim matching the seat, and seals.
struct TiltedSeat {
  const char* file;
  double list_deg, trim_deg;
};

class TiltedSeatScenario : public testing::TestWithParam<TiltedSeat> {};

TEST_P(TiltedSeatScenario, IsMatedAlongTheSubmarinesAxisUsingTrim) {
  const TiltedSeat c = GetParam();
  ScenarioRunner runner(LoadScenario(kScenarios + c.file));
  runner.Run();
  const ScenarioSummary r = runner.Summary();
  EXPECT_GT(r.phase_times[int(MatingPhase::kSealed)], 0) << r.mating_failure;
  EXPECT_FALSE(r.mating_failed) << r.mating_failure;
  EXPECT_FALSE(r.hard_landing);
  const EulerAngles a = runner.dsrv_state().attitude();
  // The trim holds the seat's list and trim; the heading stays the submarine's (0 deg).
  EXPECT_NEAR(a.roll, c.list_deg * M_PI / 180, 0.5 * M_PI / 180);
  EXPECT_NEAR(a.pitch, c.trim_deg * M_PI / 180, 0.5 * M_PI / 180);
  EXPECT_NEAR(a.yaw, 0, 1.0 * M_PI / 180);
  EXPECT_LT(runner.mating().tilt(), runner.scenario().mating.tilt_tolerance);
  // Nothing else of the DSRV touched the boat on the way down.
  EXPECT_GE(r.min_clearance, 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    ListAndTrim, TiltedSeatScenario,
    testing::Values(TiltedSeat{"listed_30deg.toml", 30, 0}, TiltedSeat{"listed_45deg.toml", 45, 0},
                    TiltedSeat{"trimmed_45deg.toml", 0, -45},
                    // List and trim together, within reach: a sweep cell that did not seat.
                    TiltedSeat{"listed_22.5deg_trimmed_33.75deg.toml", 22.5, -33.75}));

TEST(DockingScenario, ListBeyondTheTrimIsRefusedWithTheReason) {
  // 55 deg of list, past the athwartships trim's 47.2 deg: the guidance says so and never puts
  // the skirt down on one edge.
  const ScenarioSummary r = RunScenario("listed_55deg.toml");
  EXPECT_TRUE(r.mating_failed);
  EXPECT_NE(r.mating_failure.find("landing refused"), std::string::npos) << r.mating_failure;
  EXPECT_NE(r.mating_failure.find("list 55.0 deg"), std::string::npos) << r.mating_failure;
  EXPECT_NE(r.mating_failure.find("reach (list 47.2 deg"), std::string::npos) << r.mating_failure;
  EXPECT_LT(r.phase_times[int(MatingPhase::kContact)], 0);
  EXPECT_GT(r.min_clearance, 0.0);
}

TEST(DockingScenario, ListAndTrimTogetherBeyondTheTrimAreRefusedWithTheReason) {
  // 45 deg each is within reach alone, not together: listed 43.5 deg (45 less the capture
  // margin), the fore-and-aft trim reaches atan(1.216 cos 43.5 deg) = 41.4 deg.
  const ScenarioSummary r = RunScenario("listed_45deg_trimmed_45deg.toml");
  EXPECT_TRUE(r.mating_failed);
  EXPECT_NE(r.mating_failure.find("trim 45.0 deg"), std::string::npos) << r.mating_failure;
  EXPECT_NE(r.mating_failure.find("trim 41.4 deg at this list"), std::string::npos)
      << r.mating_failure;
  EXPECT_LT(r.phase_times[int(MatingPhase::kContact)], 0);
  EXPECT_GT(r.min_clearance, 0.0);
}

TEST(DockingScenario, ThirtyDegreeListIsMatedUsingTrimAcrossTheSubmarine) {
  // Across the boat its list is the DSRV's pitch, within the fore-and-aft trim's reach.
  ScenarioRunner runner(LoadScenario(kScenarios + "listed_30deg_athwartships.toml"));
  runner.Run();
  const ScenarioSummary r = runner.Summary();
  EXPECT_GT(r.phase_times[int(MatingPhase::kSealed)], 0);
  EXPECT_FALSE(r.mating_failed);
  EXPECT_NEAR(std::abs(runner.dsrv_state().attitude().pitch), 30 * M_PI / 180, 0.5 * M_PI / 180);
  EXPECT_LT(runner.mating().tilt(), runner.scenario().mating.tilt_tolerance);
}

TEST(DockingScenario, ThirtyDegreeListAcrossTheSubmarineAlsoSealsOnThePrimitives) {
  // The primitive rim (a ring of spheres) slid off the seat's centre when the approach's position
  // integral, wound up by the vehicle's lag behind its stopped reference, carried it 5 cm off the
  // seat's axis before touch-down (docs/docking.md, "Known defects").
  Scenario scenario = LoadScenario(kScenarios + "listed_30deg_athwartships.toml");
  scenario.collision = CollisionModel::kPrimitives;
  ScenarioRunner runner(scenario);
  runner.Run();
  const ScenarioSummary r = runner.Summary();
  EXPECT_GT(r.phase_times[int(MatingPhase::kSealed)], 0);
  EXPECT_TRUE(r.passed);
  EXPECT_LT(runner.mating().tilt(), runner.scenario().mating.tilt_tolerance);
}

TEST(DockingScenario, AfterFloodingTheDsrvLiftsClearOfTheSeat) {
  const ScenarioSummary r = RunScenario("release_and_depart.toml");
  const double flooding = r.phase_times[int(MatingPhase::kFlooding)];
  const double released = r.phase_times[int(MatingPhase::kReleased)];
  ASSERT_GT(flooding, 0);
  ASSERT_GE(released, flooding);
  EXPECT_TRUE(r.lifted_clear);
  EXPECT_EQ(r.rescuees_aboard, 4);
  double lifted = -1;
  for (const MatingEvent& e : r.events) {
    if (e.Reason().find("lifted clear") != std::string_view::npos) lifted = e.time;
  }
  EXPECT_GT(lifted, released);
}

TEST(DockingScenario, DsrvDrivenAtTheHullIsStoppedNeverPassingThrough) {
  // Driven at the hull 2 m above its axis, the DSRV is stopped and then, still under thrust,
  // slides up over the curved hull: it may go over, never through. Contact penetration stays
  // within Bullet's slop, and O (inside a 1.2 m ball of the DSRV's hull) never comes closer to
  // the submarine's axis than the two radii (amidships the hull is a 5.03 m cylinder).
  ScenarioRunner runner(LoadScenario(kScenarios + "hull_collision.toml"));
  double closest = 1e300;
  while (!runner.finished()) {
    runner.Step();
    const Vector3 p = runner.dsrv_state().position_ned - runner.submarine().motion().position_ned;
    closest = std::min(closest, std::hypot(p.y(), p.z()));
  }
  const ScenarioSummary r = runner.Summary();
  EXPECT_TRUE(r.hull_contact);
  EXPECT_GT(r.min_clearance, -0.05);
  EXPECT_GT(closest, 5.03 + 1.2 - 0.05);
}

TEST(DockingScenario, SameScenarioTwiceGivesBitIdenticalTelemetry) {
  std::string first, second;
  RunScenario("hard_landing.toml", &first);
  RunScenario("hard_landing.toml", &second);
  EXPECT_GT(first.size(), 1000u);
  EXPECT_TRUE(first == second);
}

TEST(DockingScenario, TelemetryColumnsNameTheirUnits) {
  // The header names each column's unit, and the values are in it: the last row's depth and
  // pitch are the runner's NED depth and its pitch converted to degrees.
  Scenario scenario = LoadScenario(kScenarios + "aligned_approach.toml");
  scenario.duration = 2.0;
  scenario.telemetry_interval = 0;  // every substep, so the last row is the final state
  ScenarioRunner runner(scenario);
  std::ostringstream csv;
  runner.SetTelemetry(&csv);
  runner.Run();
  std::istringstream in(csv.str());
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line)) last = line;
  auto split = [](const std::string& text) {
    std::vector<std::string> fields;
    std::stringstream ss(text);
    for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
    return fields;
  };
  const std::vector<std::string> names = split(header), values = split(last);
  ASSERT_EQ(names.size(), values.size());
  const std::vector<std::string> units = {"_s", "_m",   "_deg", "_m_s",  "_rad_s", "_kg", "_Pa",
                                          "_N", "_N_s", "_m3",  "_m3_s", "_N_m",   "_Wh", "_W"};
  for (const std::string& name : names) {
    if (name == "phase" || name == "guidance" || name == "stage" || name == "rim_contacts" ||
        name.rfind("f_", 0) == 0 || name.rfind("trim_", 0) == 0) {
      continue;  // names, counts and fractions
    }
    const bool has_unit = std::any_of(units.begin(), units.end(), [&](const std::string& u) {
      return name.size() > u.size() && name.compare(name.size() - u.size(), u.size(), u) == 0;
    });
    EXPECT_TRUE(has_unit) << "column '" << name << "' does not name its unit";
  }
  auto column = [&](const std::string& name) {
    const auto at = std::find(names.begin(), names.end(), name);
    EXPECT_NE(at, names.end()) << name;
    return at == names.end() ? NAN : std::stod(values[std::size_t(at - names.begin())]);
  };
  EXPECT_EQ(names.front(), "time_s");
  EXPECT_DOUBLE_EQ(column("time_s"), runner.time());
  EXPECT_DOUBLE_EQ(column("depth_m"), runner.dsrv_state().position_ned.z());
  EXPECT_NEAR(column("pitch_deg"), runner.dsrv_state().attitude().pitch * 180.0 / M_PI, 1e-9);
  EXPECT_NEAR(column("yaw_deg"), runner.dsrv_state().attitude().yaw * 180.0 / M_PI, 1e-9);
  EXPECT_GT(column("depth_m"), 10.0);  // metres below the surface, not kilometres or a fraction
}

TEST(DockingScenario, MovingSubmarineFollowsTheThesisModel) {
  // The kinematic body carries the model's pose; the model is Heun-integrated Eq 21-22.
  const Scenario s = ParseScenario(
      Minimal("[submarine]\nmode = \"moving\"\nposition_ned = [0.0, 0.0, 100.0]\nspeed = 0.0\n"
              "time_constant = 10.0\n[[timeline]]\ntime = 0.0\ncommand = \"submarine\"\n"
              "speed = 3.0\nyaw_rate_deg = 0.0\n"),
      "test.toml");
  Scenario longer = s;
  longer.duration = 20.0;
  longer.dsrv.position_ned = Vector3(0, -60, 50);
  ScenarioRunner runner(longer);
  runner.Run();
  const double expected = 3.0 * (20.0 - 10.0 * (1 - std::exp(-2.0)));
  EXPECT_NEAR(runner.submarine().motion().position_ned.x(), expected, 1e-3);
  // The Bullet body is where the model is (float precision in a single build).
  const Vector3 p_W = runner.submarine_pose().p_W;
  EXPECT_NEAR(runner.water().ned().PositionNed(p_W).x(), expected, 1e-3);
}

TEST(OperatorControls, ReplaceTheAutopilotsCommandsInEverySubstepUntilHandedBack) {
  ScenarioRunner runner(LoadScenario(kScenarios + "aligned_approach.toml"));
  runner.Advance(1.0);
  Thruster& vertical = runner.dsrv().Get<Thruster>("fwd_vertical_thruster");
  Thruster& propulsor = runner.dsrv().Get<VectoredPropulsor>("propulsor").thruster();
  TrimSystem& trim = runner.dsrv().Get<TrimSystem>("trim");
  const double toggle_rpm = vertical.settings().toggle_rpm > 0 ? vertical.settings().toggle_rpm
                                                               : vertical.settings().max_rpm;
  OperatorControls hand;
  hand.engaged = true;
  hand.shafts = {{"fwd_vertical_thruster", true, -1.0}, {"propulsor", false, 55.0}};
  hand.trims = {{"trim", 0.9}};
  runner.SetOperatorControls(hand);
  for (int i = 0; i < 3; ++i) {
    runner.Step();  // the autopilot writes its commands first; the operator's win
    EXPECT_EQ(vertical.rpm_command(), -toggle_rpm);
    EXPECT_EQ(propulsor.rpm_command(), 55.0);
    EXPECT_EQ(trim.target_forward_fraction(), 0.9);
  }
  // A bad command is refused whole: the operator keeps the controls as they were.
  OperatorControls bad = hand;
  bad.shafts.push_back({"warp_drive", true, 1.0});
  EXPECT_THROW(runner.SetOperatorControls(bad), std::invalid_argument);
  bad = hand;
  bad.shafts[0].value = 2.0;
  EXPECT_THROW(runner.SetOperatorControls(bad), std::invalid_argument);
  bad = hand;
  bad.shafts[1].value = std::nan("");
  EXPECT_THROW(runner.SetOperatorControls(bad), std::invalid_argument);
  bad = hand;
  bad.trims[0].name = "propulsor";
  EXPECT_THROW(runner.SetOperatorControls(bad), std::invalid_argument);
  runner.Step();
  EXPECT_EQ(vertical.rpm_command(), -toggle_rpm);
  // Handed back, the autopilot's own commands reach the actuators again.
  hand.engaged = false;
  runner.SetOperatorControls(hand);
  runner.Step();
  EXPECT_NE(propulsor.rpm_command(), 55.0);
  EXPECT_NE(trim.target_forward_fraction(), 0.9);
}

}  // namespace
}  // namespace avalon
