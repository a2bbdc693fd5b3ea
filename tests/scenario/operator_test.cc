// The operator's hand as data: operator commands in a scenario's timeline (read as enums, bad ones
// refused at their line and field) fly the DSRV and order the moving submarine as the window's
// keys do; and flight recordings (avalon/scenario/flight_recording.h) are read strictly, a
// truncated or hostile file refused with its file, line and field.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "avalon/actuators/propulsor.h"
#include "avalon/actuators/thruster.h"
#include "avalon/error.h"
#include "avalon/scenario/flight_recording.h"
#include "avalon/scenario/runner.h"
#include "avalon/scenario/scenario.h"
#include "avalon/vehicle.h"

namespace avalon {
namespace {

const std::string kScenarios = AVALON_ASSETS_DIR "/scenarios/";

std::string FileText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// moving_target.toml with `extra` appended (more timeline entries), its paths resolved as there.
Scenario MovingTargetWith(const std::string& extra) {
  return ParseScenario(FileText(kScenarios + "moving_target.toml") + extra, "moving.toml",
                       kScenarios);
}

std::string Operator(double time, const char* input) {
  return "\n[[timeline]]\ntime = " + std::to_string(time) + "\ncommand = \"operator\"\ninput = \"" +
         input + "\"\n";
}

TEST(OperatorTimeline, ReadsOperatorCommandsAsEnumsInFileOrder) {
  const Scenario s =
      MovingTargetWith(Operator(1.0, "propulsor_rpm_up") + Operator(1.0, "submarine_ahead"));
  ASSERT_EQ(s.timeline.size(), 4u);
  EXPECT_EQ(s.timeline[2].kind, TimelineEntry::Kind::kOperator);
  EXPECT_EQ(s.timeline[2].operator_command, OperatorCommand::kPropulsorRpmUp);
  EXPECT_EQ(s.timeline[3].operator_command, OperatorCommand::kSubmarineAhead);
}

void ExpectTimelineError(const std::string& scenario_file, const std::string& extra,
                         const std::string& field, const std::string& says) {
  const std::string text = FileText(kScenarios + scenario_file);
  // The entry's [[timeline]] header (a missing key) or a line after it.
  const int line = int(std::count(text.begin(), text.end(), '\n')) + 2;
  try {
    ParseScenario(text + extra, "test.toml", kScenarios);
    ADD_FAILURE() << "accepted: " << extra;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "test.toml");
    EXPECT_GE(e.line(), line) << e.what();
    EXPECT_NE(e.field().find(field), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

TEST(OperatorTimeline, RefusesUnknownAndDisplayCommandsAndOrdersToARestingBoat) {
  ExpectTimelineError("moving_target.toml", Operator(1, "full_speed"), "input", "unknown");
  ExpectTimelineError("moving_target.toml", Operator(1, "view_top"), "input", "display command");
  ExpectTimelineError("aligned_approach.toml", Operator(1, "submarine_course_left"), "input",
                      "not \"moving\"");
  ExpectTimelineError("moving_target.toml", "\n[[timeline]]\ntime = 1.0\ncommand = \"operator\"\n",
                      "input", "");
}

TEST(OperatorTimeline, HandCommandsFlyTheDsrvAsTheKeysDo) {
  // "S", three presses of "W" and the forward vertical thruster up, from the timeline: the
  // autopilot lets go, the propulsor runs at 30 % of its maximum rpm and the thruster at its
  // toggle rpm.
  ScenarioRunner runner(
      MovingTargetWith(Operator(1.0, "propulsor_stop") + Operator(1.0, "propulsor_rpm_up") +
                       Operator(1.0, "propulsor_rpm_up") + Operator(1.0, "propulsor_rpm_up") +
                       Operator(2.0, "forward_vertical_up")));
  runner.Advance(0.5);
  EXPECT_TRUE(runner.operator_settings().autopilot);
  runner.Advance(3.0);
  EXPECT_FALSE(runner.operator_settings().autopilot);
  const Thruster& propulsor = runner.dsrv().Get<VectoredPropulsor>("propulsor").thruster();
  EXPECT_NEAR(propulsor.rpm_command(), 0.3 * propulsor.settings().max_rpm, 1e-9);
  const Thruster& vertical = runner.dsrv().Get<Thruster>("fwd_vertical_thruster");
  EXPECT_DOUBLE_EQ(vertical.rpm_command(), vertical.settings().toggle_rpm);
}

TEST(OperatorTimeline, SubmarineOrdersFollowTheThesisFirstOrderResponse) {
  // "Q" and two right arrows at t = 4 s: 4 knots on a course 20° to starboard. Against
  // Eq 21 and the course law's critically damped solution (submarine_model.h), T_a = 30 s.
  ScenarioRunner runner(MovingTargetWith(Operator(4.0, "submarine_ahead") +
                                         Operator(4.0, "submarine_course_right") +
                                         Operator(4.0, "submarine_course_right")));
  const double T = 30.0, u0 = 0.3, u_c = 4 * 1852.0 / 3600, e0 = 20 * M_PI / 180;
  runner.Advance(4.0);
  ASSERT_NEAR(runner.submarine().motion().speed, u0, 1e-12);
  for (double t : {15.0, 45.0, 90.0}) {
    runner.Advance(4.0 + t);
    const SubmarineMotion& m = runner.submarine().motion();
    EXPECT_NEAR(m.speed, u_c + (u0 - u_c) * std::exp(-t / T), 1e-7) << t;
    EXPECT_NEAR(m.attitude.yaw, e0 - e0 * (1 + t / (2 * T)) * std::exp(-t / (2 * T)), 1e-7) << t;
  }
}

// Flight recordings.
const std::string kHeader =
    "avalon-flight-recording 1\nscenario /tmp/s.toml\nscenario_fnv1a64 00ff\n"
    "substeps_per_second 240\n";

void ExpectRecordingError(const std::string& text, int line, const std::string& field,
                          const std::string& says) {
  try {
    ParseFlightRecording(text, "flight.txt");
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "flight.txt");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

TEST(FlightRecording, WritesAndReadsBackEveryInput) {
  FlightRecording r;
  r.scenario = "/tmp/a b/s.toml";
  r.scenario_fingerprint = 0xfedcba9876543210ULL;
  r.substeps_per_second = 120;
  r.inputs = {{0, OperatorCommand::kRudderLeft},
              {0, OperatorCommand::kSubmarineAhead},
              {77, OperatorCommand::kCurrentToggle}};
  r.end_substep = 1000;
  std::ostringstream out;
  WriteFlightRecording(r, out);
  const FlightRecording back = ParseFlightRecording(out.str(), "x");
  EXPECT_EQ(back.scenario, r.scenario);
  EXPECT_EQ(back.scenario_fingerprint, r.scenario_fingerprint);
  EXPECT_EQ(back.substeps_per_second, 120);
  ASSERT_EQ(back.inputs.size(), 3u);
  EXPECT_EQ(back.inputs[1].command, OperatorCommand::kSubmarineAhead);
  EXPECT_EQ(back.inputs[2].substep, 77);
  EXPECT_EQ(back.end_substep, 1000);
}

TEST(FlightRecording, RefusesATruncatedRecording) {
  const std::string whole = kHeader + "input 10 rudder_left\ninput 20 rudder_right\nend 100\n";
  ASSERT_NO_THROW(ParseFlightRecording(whole, "flight.txt"));
  // Cut anywhere before the last newline: every prefix is refused.
  for (std::size_t n = 0; n + 1 < whole.size(); ++n) {
    EXPECT_THROW(ParseFlightRecording(whole.substr(0, n), "flight.txt"), ConfigError) << n;
  }
  ExpectRecordingError(kHeader + "input 10 rudder_left\n", 6, "end", "truncated");
  ExpectRecordingError(kHeader + "end 10", 5, "end", "truncated");
  ExpectRecordingError("", 1, "header", "empty");
}

TEST(FlightRecording, RefusesHostileRecordsAtTheirLineAndField) {
  ExpectRecordingError("avalon-flight-recording 2\n", 1, "version", "not supported");
  ExpectRecordingError("GIF89a\n", 1, "header", "not a flight recording");
  ExpectRecordingError(kHeader + "input 5 fly_away\nend 9\n", 5, "input.command", "unknown");
  ExpectRecordingError(kHeader + "input 5 view_top\nend 9\n", 5, "input.command", "display");
  ExpectRecordingError(kHeader + "input -5 rudder_left\nend 9\n", 5, "input.substep", "-5");
  ExpectRecordingError(kHeader + "input 1e3 rudder_left\nend 9\n", 5, "input.substep", "1e3");
  ExpectRecordingError(kHeader + "input 99999999999999999999 rudder_left\nend 9\n", 5,
                       "input.substep", "integer");
  ExpectRecordingError(kHeader + "input 8 rudder_left\ninput 7 rudder_left\nend 9\n", 6,
                       "input.substep", "must not decrease");
  ExpectRecordingError(kHeader + "input 8 rudder_left\nend 7\n", 6, "end", "before its last");
  ExpectRecordingError(kHeader + "end 0\n", 5, "end", "integer");
  ExpectRecordingError(kHeader + "end 9\ninput 9 rudder_left\n", 6, "input", "nothing may follow");
  ExpectRecordingError(kHeader + "input 9 rudder_left extra\nend 9\n", 5, "input", "SUBSTEP");
  ExpectRecordingError(kHeader + "teleport 9\nend 9\n", 5, "teleport", "unknown record");
  ExpectRecordingError(kHeader + std::string("input 9 rud\0der_left\nend 9\n", 27), 5, "",
                       "control character");
  ExpectRecordingError(kHeader + "# " + std::string(5000, 'x') + "\nend 9\n", 5, "", "4096");
  ExpectRecordingError("avalon-flight-recording 1\nscenario_fnv1a64 zz\n", 2, "scenario_fnv1a64",
                       "hexadecimal");
  ExpectRecordingError("avalon-flight-recording 1\nend 9\n", 3, "scenario", "missing");
}

}  // namespace
}  // namespace avalon
