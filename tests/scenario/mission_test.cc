// The rescue mission (assets/scenarios/rescue_mission.toml, docs/mission.md): it brings the
// whole crew out in the stated number of trips; after each transfer the DSRV is within ±1 % of
// neutral, and without the ballast transfer it would not be (so the check can fail); and the
// `[mother]` and `[mission]` tables report bad input at the file's line and field.
#include "avalon/scenario/mission.h"

#include <cmath>
#include <memory>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "avalon/error.h"
#include "avalon/scenario/scenario.h"

namespace avalon {
namespace {

const std::string kMission = AVALON_ASSETS_DIR "/scenarios/rescue_mission.toml";

// One run of the full mission, shared by the tests that read its summary (~1.5 h simulated).
class RescueMission : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    MissionRunner mission(LoadScenario(kMission));
    mission.Run();
    summary_ = std::make_unique<MissionSummary>(mission.Summary());
    std::ostringstream text;
    WriteMissionSummary(*summary_, text);
    text_ = text.str();
  }
  static void TearDownTestSuite() { summary_.reset(); }
  static std::unique_ptr<MissionSummary> summary_;
  static std::string text_;
};
std::unique_ptr<MissionSummary> RescueMission::summary_;
std::string RescueMission::text_;

TEST_F(RescueMission, RescuesTheWholeCrewInThreeTrips) {
  const MissionSummary& s = *summary_;
  ASSERT_TRUE(s.passed) << text_;
  EXPECT_EQ(s.crew, 72);
  EXPECT_EQ(s.rescued, 72);
  ASSERT_EQ(s.trips.size(), 3u) << text_;
  for (const MissionTrip& t : s.trips) {
    EXPECT_EQ(t.rescued, 24) << "trip " << t.number;
    EXPECT_GT(t.end, t.start);
    EXPECT_GT(t.shaft_energy, 0);
  }
}

TEST_F(RescueMission, EveryTripsWeightStaysCompensated) {
  const MissionSummary& s = *summary_;
  ASSERT_EQ(s.trips.size(), 3u) << text_;
  EXPECT_LE(std::abs(s.imbalance_at_start), 0.01);
  for (const MissionTrip& t : s.trips) {
    // 24 × 80 kg = 1,920 kg aboard against at most 1,905 kg of ballast passed over.
    EXPECT_LE(t.ballast_passed, 1905.0 + 1e-9) << "trip " << t.number;
    EXPECT_GT(t.ballast_passed, 1900.0) << "trip " << t.number;
    EXPECT_LE(std::abs(t.imbalance_after_pickup), 0.01) << "trip " << t.number;
    EXPECT_LE(std::abs(t.imbalance_after_offload), 0.01) << "trip " << t.number;
  }
}

TEST_F(RescueMission, RescuesEveryoneOnOneBatteryCharge) {
  const MissionSummary& s = *summary_;
  ASSERT_TRUE(s.has_battery) << "assets/vehicles/dsrv.toml has a [battery]";
  ASSERT_TRUE(s.passed) << text_;
  EXPECT_GT(s.state_of_charge, 0.0);
  double sum = 0;
  for (const MissionTrip& t : s.trips) {
    // The battery gives more than the shafts take (motor losses, pumps, hotel load).
    EXPECT_GT(t.battery_energy, t.shaft_energy) << "trip " << t.number;
    sum += t.battery_energy;
  }
  EXPECT_LE(sum, s.battery_energy);
}

TEST(Mission, WithASmallBatteryItFailsAndSaysWhen) {
  Scenario sc = LoadScenario(kMission);
  sc.dsrv.battery_capacity = 3.0 * 3.6e6;  // 3 kWh of the DSRV's 68.4
  MissionRunner mission(std::move(sc));
  mission.Run();
  const MissionSummary s = mission.Summary();
  EXPECT_FALSE(s.passed);
  EXPECT_LT(s.rescued, 72);
  EXPECT_NE(s.failure.find("battery flat at"), std::string::npos) << s.failure;
}

TEST_F(RescueMission, TransitsAtTwoToFourKnotsFromAtLeastFiveHundredMetres) {
  const MissionSummary& s = *summary_;
  ASSERT_FALSE(s.trips.empty());
  // Each trip has both transit legs; the disabled submarine's seat is >= 500 m from the mother's.
  for (const MissionTrip& t : s.trips) {
    int transits = 0;
    for (const MissionLeg& l : t.legs) transits += l.phase == MissionPhase::kTransit;
    EXPECT_EQ(transits, 2) << "trip " << t.number;
  }
  const Scenario sc = LoadScenario(kMission);
  ASSERT_TRUE(sc.mission && sc.mother);
  const double knots = 1852.0 / 3600.0;
  EXPECT_GE(sc.mission->transit_speed, 2 * knots);
  EXPECT_LE(sc.mission->transit_speed, 4 * knots);
  EXPECT_GE((sc.mother->position_ned - sc.submarine.position_ned).head<2>().norm(), 500.0);
}

TEST(Mission, WithoutTheBallastTransferTheDsrvIsOffNeutralAndTheMissionSaysSo) {
  Scenario sc = LoadScenario(kMission);
  sc.mating.ballast_limit = 0;
  MissionRunner mission(std::move(sc));
  mission.Run();
  const MissionSummary s = mission.Summary();
  EXPECT_FALSE(s.passed);
  EXPECT_EQ(s.rescued, 0);
  EXPECT_NE(s.failure.find("off neutral after the transfer"), std::string::npos) << s.failure;
}

std::string Mission(const std::string& extra) {
  return "name = \"m\"\n"
         "[submarine]\nmesh = \"" AVALON_ASSETS_DIR
         "/meshes/submarine.off\"\n"
         "[dsrv]\nvehicle = \"" AVALON_ASSETS_DIR "/vehicles/dsrv.toml\"\n" +
         extra;
}

void ExpectConfigError(const std::string& text, int line, const std::string& field) {
  try {
    ParseScenario(text, "m.toml");
    FAIL() << "no error for field " << field;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "m.toml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.field().find(field), std::string::npos) << e.what();
  }
}

TEST(MissionFile, ReportsBadMissionAndMotherTablesAtTheirLineAndField) {
  const std::string mother =
      "[mother]\nmesh = \"" AVALON_ASSETS_DIR "/meshes/submarine.off\"\nmode = \"moving\"\n";
  // Lines 1-5 are Mission()'s; the mother's table starts at line 6.
  ExpectConfigError(Mission(mother + "[mission]\ncrew = 0\n"), 10, "crew");
  ExpectConfigError(Mission(mother + "[mission]\nrescue_seat = \"bow\"\n"), 10, "rescue_seat");
  ExpectConfigError(Mission(mother + "[mission]\ntransit_sped = 1.5\n"), 10, "transit_sped");
  ExpectConfigError(Mission("[mother]\nmesh = \"" AVALON_ASSETS_DIR
                            "/meshes/submarine.off\"\nmode = \"resting\"\n[mission]\n"),
                    8, "mode");
  // A mother without a mission, and a mission without a mother.
  EXPECT_THROW(ParseScenario(Mission(mother), "m.toml"), ConfigError);
  EXPECT_THROW(ParseScenario(Mission("[mission]\ncrew = 24\n"), "m.toml"), ConfigError);
  // A mission needs both.
  EXPECT_THROW(MissionRunner(ParseScenario(Mission(""), "m.toml")), ConfigError);
}

}  // namespace
}  // namespace avalon
