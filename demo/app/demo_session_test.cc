// DemoSession: each of the thesis's Table 4 vehicle commands reaches its actuator on the DSRV
// of the aligned docking scenario, and the operator's commands move the vehicle the way the
// thesis describes (thrust up makes it rise, rudder left turns it to port).
#include "demo_session.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "avalon/actuators/ballast.h"
#include "avalon/actuators/propulsor.h"
#include "avalon/actuators/thruster.h"
#include "avalon/error.h"
#include "avalon/scenario/flight_recording.h"
#include "avalon/scenario/scenario.h"
#include "avalon/vehicle.h"
#include "demo_scene.h"
#include "scripted_flight.h"

namespace avalon {
namespace {

using C = OperatorCommand;

Scenario AlignedApproach() {
  return LoadScenario(std::string(AVALON_ASSETS_DIR) + "/scenarios/aligned_approach.toml");
}

const std::string kMovingTarget = std::string(AVALON_ASSETS_DIR) + "/scenarios/moving_target.toml";

const Thruster& ThrusterNamed(DemoSession& session, const char* name) {
  return session.runner().dsrv().Get<Thruster>(name);
}

// The thruster a command drives and the toggle state (along the thruster's axis) it asks for.
struct ThrusterCase {
  C command;
  const char* thruster;
  int state;
};

class DemoSessionThrusters : public ::testing::TestWithParam<ThrusterCase> {};

TEST_P(DemoSessionThrusters, CommandRunsItsThrusterInItsDirectionAndASecondPressStopsIt) {
  const ThrusterCase& c = GetParam();
  DemoSession session(AlignedApproach());
  EXPECT_EQ(session.ApplyVehicleCommand(c.command), "");
  EXPECT_FALSE(session.operator_settings().autopilot) << "taking the controls disengages it";
  session.AdvanceTo(session.runner().substep() * 2);
  const Thruster& t = ThrusterNamed(session, c.thruster);
  EXPECT_DOUBLE_EQ(t.rpm_command(), c.state * t.settings().toggle_rpm) << c.thruster;
  session.ApplyVehicleCommand(c.command);
  session.AdvanceTo(session.runner().substep() * 4);
  EXPECT_DOUBLE_EQ(t.rpm_command(), 0.0) << c.thruster;
}

// Table 4: buttons 1/4 forward transverse left/right, 5/8 aft transverse left/right, 3/7 forward
// vertical up/down, 2/6 aft vertical up/down. The transverse thrusters' axis is +y (starboard),
// the vertical ones' −z (up), in the DSRV vehicle file.
INSTANTIATE_TEST_SUITE_P(
    Table4, DemoSessionThrusters,
    ::testing::Values(ThrusterCase{C::kForwardTransverseLeft, "fwd_transverse_thruster", -1},
                      ThrusterCase{C::kForwardTransverseRight, "fwd_transverse_thruster", +1},
                      ThrusterCase{C::kAftTransverseLeft, "aft_transverse_thruster", -1},
                      ThrusterCase{C::kAftTransverseRight, "aft_transverse_thruster", +1},
                      ThrusterCase{C::kForwardVerticalUp, "fwd_vertical_thruster", +1},
                      ThrusterCase{C::kForwardVerticalDown, "fwd_vertical_thruster", -1},
                      ThrusterCase{C::kAftVerticalUp, "aft_vertical_thruster", +1},
                      ThrusterCase{C::kAftVerticalDown, "aft_vertical_thruster", -1}));

TEST(DemoSession, OppositeThrusterCommandReversesIt) {
  DemoSession session(AlignedApproach());
  session.ApplyVehicleCommand(C::kForwardVerticalUp);
  session.ApplyVehicleCommand(C::kForwardVerticalDown);
  session.AdvanceTo(session.runner().substep());
  const Thruster& t = ThrusterNamed(session, "fwd_vertical_thruster");
  EXPECT_DOUBLE_EQ(t.rpm_command(), -t.settings().toggle_rpm);
}

TEST(DemoSession, PropulsorRpmStepsUpAndDownAndStops) {
  DemoSession session(AlignedApproach());
  const Thruster& propulsor =
      session.runner().dsrv().Get<VectoredPropulsor>("propulsor").thruster();
  const double max_rpm = propulsor.settings().max_rpm;
  session.ApplyVehicleCommand(C::kPropulsorRpmUp);
  session.ApplyVehicleCommand(C::kPropulsorRpmUp);
  session.AdvanceTo(session.runner().substep());
  EXPECT_NEAR(propulsor.rpm_command(), 0.2 * max_rpm, 1e-9);
  session.ApplyVehicleCommand(C::kPropulsorRpmDown);
  session.AdvanceTo(2 * session.runner().substep());
  EXPECT_NEAR(propulsor.rpm_command(), 0.1 * max_rpm, 1e-9);
  for (int i = 0; i < 30; ++i) session.ApplyVehicleCommand(C::kPropulsorRpmUp);
  session.AdvanceTo(3 * session.runner().substep());
  EXPECT_NEAR(propulsor.rpm_command(), max_rpm, 1e-9) << "clamped at full ahead";
  session.ApplyVehicleCommand(C::kPropulsorStop);
  session.AdvanceTo(4 * session.runner().substep());
  EXPECT_DOUBLE_EQ(propulsor.rpm_command(), 0.0);
}

TEST(DemoSession, RudderAndSternPlaneSwingThePropulsorWithSnameSigns) {
  DemoSession session(AlignedApproach());
  session.ApplyVehicleCommand(C::kRudderLeft);
  session.ApplyVehicleCommand(C::kSternPlaneDive);
  session.AdvanceTo(2.0);  // the servos slew at 5 deg/s; 2 deg takes 0.4 s
  const VectoredPropulsor& p = session.runner().dsrv().Get<VectoredPropulsor>("propulsor");
  // Positive azimuth turns to port (the thesis's "turn to the left"); positive elevation dives.
  EXPECT_NEAR(p.azimuth(), 2.0 * M_PI / 180, 1e-6);
  EXPECT_NEAR(p.elevation(), 2.0 * M_PI / 180, 1e-6);
  session.ApplyVehicleCommand(C::kRudderRight);
  session.ApplyVehicleCommand(C::kRudderRight);
  session.ApplyVehicleCommand(C::kSternPlaneRise);
  session.AdvanceTo(4.0);
  EXPECT_NEAR(p.azimuth(), -2.0 * M_PI / 180, 1e-6);
  EXPECT_NEAR(p.elevation(), 0.0, 1e-6);
}

TEST(DemoSession, BallastPumpAndSeaValveToggleAndShowOnThePanel) {
  DemoSession session(AlignedApproach());
  const BallastTank& tank = session.runner().dsrv().Get<BallastTank>("ballast");
  InstrumentPanel panel;
  session.ApplyVehicleCommand(C::kBallastPumpToggle);
  session.AdvanceTo(0.5);
  session.FillPanel(&panel);
  EXPECT_DOUBLE_EQ(tank.pump_speed(), 0.5);
  EXPECT_TRUE(panel.ballast_pump_running);  // "Ballast Pump Running"
  EXPECT_FALSE(panel.sea_valve_open);
  session.ApplyVehicleCommand(C::kBallastRateUp);
  EXPECT_NEAR(tank.pump_speed(), 0.6, 1e-12);
  // Opening the sea valve stops the pump: the thesis runs one or the other.
  session.ApplyVehicleCommand(C::kSeaValveToggle);
  session.ApplyVehicleCommand(C::kBallastRateDown);
  session.AdvanceTo(1.0);
  session.FillPanel(&panel);
  EXPECT_NEAR(tank.valve_opening(), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(tank.pump_speed(), 0.0);
  EXPECT_TRUE(panel.sea_valve_open);  // "Sea Valve Open"
  EXPECT_FALSE(panel.ballast_pump_running);
  session.ApplyVehicleCommand(C::kSeaValveToggle);
  EXPECT_DOUBLE_EQ(tank.valve_opening(), 0.0);
}

TEST(DemoSession, UpwardThrustMakesTheDsrvRiseAgainstTheSameVehicleWithout) {
  DemoSession pushed(AlignedApproach());
  DemoSession idle(AlignedApproach());
  pushed.ApplyVehicleCommand(C::kForwardVerticalUp);
  pushed.ApplyVehicleCommand(C::kAftVerticalUp);
  idle.ApplyVehicleCommand(C::kPropulsorStop);  // manual, nothing running
  pushed.AdvanceTo(8.0);
  idle.AdvanceTo(8.0);
  const double rise = idle.runner().dsrv_state().depth - pushed.runner().dsrv_state().depth;
  EXPECT_GT(rise, 0.05);
  // Both thrusters at one lever arm each side of O: pitch stays small.
  EXPECT_LT(std::abs(pushed.runner().dsrv_state().attitude().pitch), 0.05);
}

TEST(DemoSession, AutopilotToggleHandsBackAndCentresTheRudder) {
  DemoSession session(AlignedApproach());
  session.ApplyVehicleCommand(C::kRudderLeft);
  EXPECT_FALSE(session.operator_settings().autopilot);
  session.ApplyVehicleCommand(C::kAutopilotToggle);
  EXPECT_TRUE(session.operator_settings().autopilot);
  EXPECT_DOUBLE_EQ(session.operator_settings().rudder, 0.0);
  session.AdvanceTo(2.0);
  InstrumentPanel panel;
  session.FillPanel(&panel);
  EXPECT_TRUE(panel.autopilot);
  EXPECT_NEAR(panel.rudder_deg, 0.0, 1e-6);
}

TEST(DemoSession, ToggleCurrentStartsAndStopsAPresetCurrent) {
  // Zehner's menu "Toggle Current" (Table 4): the aligned approach has still water, so the preset
  // is a 0.5 kn current; a second toggle stops it. It is not a vehicle command: the autopilot
  // stays.
  DemoSession session(AlignedApproach());
  const Water& water = session.runner().water();
  ASSERT_LT(water.CurrentNed(100).norm(), 1e-9);
  EXPECT_EQ(session.ApplyVehicleCommand(C::kCurrentToggle), "");
  EXPECT_NEAR(water.CurrentNed(100).norm(), 0.257, 1e-9);
  EXPECT_TRUE(session.operator_settings().autopilot);
  EXPECT_EQ(session.ApplyVehicleCommand(C::kCurrentToggle), "");
  EXPECT_LT(water.CurrentNed(100).norm(), 1e-9);
}

TEST(DemoSession, SubmarineOrdersOnABoatRestingOnTheBedSayWhyNot) {
  DemoSession session(AlignedApproach());
  for (C order :
       {C::kSubmarineAhead, C::kSubmarineStop, C::kSubmarineCourseLeft, C::kSubmarineCourseRight}) {
    const std::string note = session.ApplyVehicleCommand(order);
    EXPECT_NE(note.find("rests on the seabed"), std::string::npos) << note;
  }
  EXPECT_TRUE(session.operator_settings().autopilot) << "a refused command leaves the autopilot";
}

TEST(DemoSession, SubmarineOrdersSteerTheMovingSubmarineAlongTheThesisResponse) {
  // §VII.A.2 through the window's input path: right arrow (ordered course 10° to starboard) and
  // "Q" (4 knots), then 60 s. The thesis model with T_a = 30 s (moving_target.toml), from
  // u₀ = 0.3 m/s on a steady course: u(t) = u_c + (u₀ − u_c) e^(−t/T_a) (Eq 21) and, through the
  // course law of submarine_model.h, ψ(t) = ψ_c − e₀ (1 + t/2T_a) e^(−t/2T_a).
  DemoSession session(LoadScenario(kMovingTarget));
  const double T = session.runner().scenario().submarine.model.time_constant;
  ASSERT_DOUBLE_EQ(T, 30.0);
  const double t0 = 2.0;
  session.AdvanceTo(t0);
  const double u0 = session.runner().submarine().motion().speed;
  const double psi0 = session.runner().submarine().motion().attitude.yaw;
  EXPECT_EQ(session.ApplyVehicleCommand(C::kSubmarineCourseRight), "");
  EXPECT_EQ(session.ApplyVehicleCommand(C::kSubmarineAhead), "");
  EXPECT_TRUE(session.operator_settings().autopilot) << "a submarine order is not a DSRV command";
  const double e0 = 10 * M_PI / 180, u_c = 4 * 1852.0 / 3600;
  for (double t : {10.0, 30.0, 60.0}) {
    session.AdvanceTo(t0 + t);
    const SubmarineMotion& m = session.runner().submarine().motion();
    const double decay = std::exp(-t / (2 * T));
    // Heun at 240 Hz: errors below 1e-8 (submarine_model_test.cc); the runner adds nothing.
    EXPECT_NEAR(m.speed, u_c + (u0 - u_c) * std::exp(-t / T), 1e-7) << t;
    EXPECT_NEAR(m.attitude.yaw, psi0 + e0 - e0 * (1 + t / (2 * T)) * decay, 1e-7) << t;
  }
  // A second right arrow steps the ordered course on by 10°; "A" orders all stop.
  EXPECT_EQ(session.ApplyVehicleCommand(C::kSubmarineCourseRight), "");
  EXPECT_NEAR(session.runner().submarine().ordered_course(), psi0 + 2 * e0, 1e-12);
  EXPECT_EQ(session.ApplyVehicleCommand(C::kSubmarineStop), "");
  EXPECT_DOUBLE_EQ(session.runner().submarine().commanded_speed(), 0.0);
}

// The flight recorder: a scripted manual flight through the window's input path, recorded,
// written, read back and replayed through a fresh runner, gives the same telemetry byte for byte.
std::string ReplayTelemetry(const FlightRecording& recording) {
  Scenario scenario = LoadScenario(recording.scenario);
  PrepareReplay(recording, "test recording", &scenario);
  ScenarioRunner runner(std::move(scenario));
  std::ostringstream csv;
  runner.SetTelemetry(&csv);
  runner.SetReplay(recording.inputs);
  runner.Run();
  return csv.str();
}

TEST(FlightRecorder, RecordedManualFlightReplaysToIdenticalTelemetry) {
  const double end = 16.0;
  Scenario scenario = LoadScenario(kMovingTarget);
  DemoSession session(std::move(scenario));
  std::ostringstream flown;
  session.runner().SetTelemetry(&flown);
  FlyScript(&session, MovingTargetHandFlight(), end);
  const FlightRecording recorded = session.Recording(kMovingTarget);
  ASSERT_EQ(recorded.inputs.size(), MovingTargetHandFlight().size());
  EXPECT_EQ(recorded.end_substep, 16 * 240);
  // The flight did fly by hand: the DSRV is manual and the submarine turned under its orders.
  EXPECT_FALSE(session.operator_settings().autopilot);
  EXPECT_GT(std::abs(session.runner().submarine().motion().attitude.yaw), 1e-4);

  std::ostringstream text;
  WriteFlightRecording(recorded, text);
  const FlightRecording read = ParseFlightRecording(text.str(), "recording.txt");
  ASSERT_EQ(read.inputs.size(), recorded.inputs.size());
  const std::string replayed = ReplayTelemetry(read);
  EXPECT_GT(flown.str().size(), 10000u);
  EXPECT_TRUE(replayed == flown.str()) << "the replay's telemetry differs from the flight's";

  // The check can fail: the same inputs one substep late give other telemetry.
  FlightRecording late = read;
  for (RecordedInput& input : late.inputs) ++input.substep;
  EXPECT_FALSE(ReplayTelemetry(late) == flown.str());
}

TEST(FlightRecorder, ReplayRefusesAChangedScenarioAndTheControlsDuringIt) {
  DemoSession session(LoadScenario(kMovingTarget));
  session.ApplyVehicleCommand(C::kPropulsorRpmUp);
  session.AdvanceTo(0.5);
  FlightRecording recording = session.Recording(kMovingTarget);
  recording.scenario_fingerprint ^= 1;
  Scenario scenario = LoadScenario(kMovingTarget);
  try {
    PrepareReplay(recording, "flight.txt", &scenario);
    ADD_FAILURE() << "a changed scenario was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "scenario_fnv1a64");
    EXPECT_NE(std::string(e.what()).find("has changed"), std::string::npos) << e.what();
  }
  DemoSession replay(LoadScenario(kMovingTarget));
  replay.StartReplay(session.Recording(kMovingTarget));
  EXPECT_NE(replay.ApplyVehicleCommand(C::kRudderLeft).find("replaying"), std::string::npos);
}

TEST(DemoSession, MeshPoseTurnsSnameIntoForwardLeftUp) {
  // A level DSRV heading north in the runner's world (north +y, up +z): S x = W y, S y (east) =
  // W x, S z (down) = −W z. The mesh's y (port) is then W −x and its z (up) W +z.
  Matrix3 R_WS;
  R_WS << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  const Eigen::Isometry3d X = MeshPoseFromSname(R_WS, Vector3(1, 2, -3));
  EXPECT_TRUE(X.linear().col(0).isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_TRUE(X.linear().col(1).isApprox(Eigen::Vector3d(-1, 0, 0)));
  EXPECT_TRUE(X.linear().col(2).isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_TRUE(X.translation().isApprox(Eigen::Vector3d(1, 2, -3)));
}

TEST(DemoSession, PanelReadsTheLiveState) {
  DemoSession session(AlignedApproach());
  session.AdvanceTo(1.0);
  InstrumentPanel panel;
  session.FillPanel(&panel);
  const VehicleState& s = session.runner().dsrv_state();
  EXPECT_DOUBLE_EQ(panel.depth, s.depth);
  EXPECT_DOUBLE_EQ(panel.altitude, session.runner().scenario().seabed_depth - s.depth);
  EXPECT_GE(panel.heading_deg, 0.0);
  EXPECT_LT(panel.heading_deg, 360.0);
  EXPECT_DOUBLE_EQ(panel.sim_time, session.runner().time());
  EXPECT_EQ(panel.depth_history.size(), 1u);
  // Skirt open to the sea: its pressure is the sea's at the seat, ρ g d plus one atmosphere.
  const double seat_depth = session.runner().water().ned().Depth(session.runner().seat_center_W());
  EXPECT_NEAR(panel.skirt_pressure, 101325.0 + 1025.0 * 9.80665 * seat_depth, 0.01 * 1.5e6);
}

TEST(InstructorStation, RowShowsTheRemoteEntitysPduFieldsAgeAndGhostError) {
  RemoteEntity e;
  e.type = kDsrvEntityType;
  const char marking[] = "DSRV-1";
  std::copy(marking, marking + sizeof marking, e.marking.begin());
  e.algorithm = DeadReckoningAlgorithm::kRvw;
  e.last_update_time = 10.0;
  e.position_ned = Vector3(12.0, -3.0, 137.5);
  e.attitude.yaw = -M_PI / 2;  // heading 270
  e.attitude.pitch = 0.1;
  e.velocity_ned = Vector3(0.3, 0.4, 0.0);
  const RemoteEntityRow row = MakeRemoteEntityRow(e, nullptr, 12.5);
  EXPECT_EQ(row.marking, "DSRV-1");
  EXPECT_EQ(row.dead_reckoning, "DRM_RVW");
  EXPECT_DOUBLE_EQ(row.since_heard, 2.5);
  EXPECT_DOUBLE_EQ(row.depth, 137.5);
  EXPECT_NEAR(row.heading_deg, 270.0, 1e-9);
  EXPECT_NEAR(row.pitch_deg, 0.1 * 180.0 / M_PI, 1e-9);
  EXPECT_NEAR(row.speed, 0.5, 1e-12);
  EXPECT_EQ(row.ghost_error, 0.0);  // no ghost: nothing being blended
  char type[48];
  std::snprintf(type, sizeof type, "%u:%u:%u:", unsigned(kDsrvEntityType.kind),
                unsigned(kDsrvEntityType.domain), unsigned(kDsrvEntityType.country));
  EXPECT_EQ(row.entity_type.rfind(type, 0), 0u) << row.entity_type;
}

}  // namespace
}  // namespace avalon
