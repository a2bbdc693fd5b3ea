// Sweep files: the samples each method draws, and the errors a bad sweep file gets.
#include "sweep_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "avalon/error.h"

namespace avalon::sweep {
namespace {

const std::string kScenarios = std::string(AVALON_ASSETS_DIR) + "/scenarios";

Sweep Parse(const std::string& text) { return ParseSweep(text, "test_sweep.toml", kScenarios); }

// The ConfigError of a sweep that must not load.
ConfigError ErrorOf(const std::string& text) {
  try {
    Parse(text);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "the sweep loaded:\n" << text;
  return ConfigError("", 0, "", "");
}

TEST(SweepFile, GridRunsAreTheProductInRowMajorOrder) {
  const Sweep s = Parse(R"(
base = "hard_landing.toml"
[[parameter]]
path = "dsrv.velocity[2]"
values = [0.1, 0.2]
[[parameter]]
path = "mating.hard_landing_speed"
min = 0.2
max = 0.4
steps = 3
)");
  ASSERT_EQ(s.runs, 6);
  const std::vector<std::vector<double>> expected = {{0.1, 0.2}, {0.1, 0.3}, {0.1, 0.4},
                                                     {0.2, 0.2}, {0.2, 0.3}, {0.2, 0.4}};
  for (int r = 0; r < 6; ++r) {
    EXPECT_EQ(s.samples[r][0], expected[r][0]) << r;
    EXPECT_NEAR(s.samples[r][1], expected[r][1], 1e-15) << r;
  }
}

TEST(SweepFile, RunScenarioWritesTheValuesIntoTheScenario) {
  const Sweep s = Parse(R"(
base = "aligned_approach.toml"
[[parameter]]
path = "current.speed"
values = [0.2]
[[parameter]]
path = "current.direction_deg"
values = [90.0, 135.0]
[[parameter]]
path = "autopilot.descent_speed"
values = [0.25]
[[parameter]]
path = "dsrv.position_ned[1]"
values = [3.0]
[[parameter]]
path = "mating.rescuees"
values = [7]
)");
  ASSERT_EQ(s.runs, 2);
  const Scenario a = RunScenario(s, 1);
  // 0.2 m/s towards 135° (south-east): north −0.2/√2, east +0.2/√2.
  EXPECT_NEAR(a.water.current.velocity_ned.x(), -0.2 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(a.water.current.velocity_ned.y(), 0.2 / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(a.water.current.velocity_ned.z(), 0.0);
  EXPECT_EQ(a.autopilot.descent_speed, 0.25);  // [autopilot] is not in the base: made
  EXPECT_EQ(a.dsrv.position_ned.y(), 3.0);
  EXPECT_EQ(a.dsrv.position_ned.x(), -25.0);  // the other elements stay
  EXPECT_EQ(a.mating.rescuees, 7);            // an integer field stays an integer
  EXPECT_EQ(a.name, "aligned approach");
  const Scenario b = RunScenario(s, 0);
  EXPECT_NEAR(b.water.current.velocity_ned.x(), 0.0, 1e-12);
  EXPECT_NEAR(b.water.current.velocity_ned.y(), 0.2, 1e-12);
}

TEST(SweepFile, LatinHypercubePutsOneSampleInEveryStratumOfEveryParameter) {
  const Sweep s = Parse(R"(
base = "hard_landing.toml"
method = "latin_hypercube"
runs = 50
seed = 7
[[parameter]]
path = "dsrv.velocity[2]"
min = 0.1
max = 0.6
[[parameter]]
path = "dsrv.position_ned[1]"
min = -1.0
max = 1.0
)");
  ASSERT_EQ(s.runs, 50);
  for (int p = 0; p < 2; ++p) {
    const double lo = p == 0 ? 0.1 : -1.0, hi = p == 0 ? 0.6 : 1.0;
    std::set<int> strata;
    for (const auto& run : s.samples) {
      const double u = (run[p] - lo) / (hi - lo);
      ASSERT_GE(u, 0.0);
      ASSERT_LT(u, 1.0);
      strata.insert(int(u * 50));
    }
    EXPECT_EQ(strata.size(), 50u) << "parameter " << p;
  }
  // The pairing is random, not the diagonal.
  int diagonal = 0;
  for (const auto& run : s.samples) {
    diagonal += int((run[0] - 0.1) / 0.5 * 50) == int((run[1] + 1.0) / 2.0 * 50) ? 1 : 0;
  }
  EXPECT_LT(diagonal, 10);
}

TEST(SweepFile, MonteCarloIsUniformAndTheSameForTheSameSeed) {
  const std::string text = R"(
base = "hard_landing.toml"
method = "monte_carlo"
runs = 500
seed = SEED
[[parameter]]
path = "dsrv.velocity[2]"
min = 0.0
max = 1.0
)";
  auto with_seed = [&](const std::string& seed) {
    std::string t = text;
    t.replace(t.find("SEED"), 4, seed);
    return Parse(t);
  };
  const Sweep a = with_seed("3"), b = with_seed("3"), c = with_seed("4");
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_NE(a.samples, c.samples);
  // Mean 1/2 and variance 1/12 of the uniform distribution, within 4 standard errors.
  double sum = 0, sum2 = 0;
  for (const auto& run : a.samples) {
    sum += run[0];
    sum2 += run[0] * run[0];
  }
  const double n = double(a.runs), mean = sum / n, variance = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 4 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(variance, 1.0 / 12, 4 * std::sqrt(1.0 / 180 / n));
}

TEST(SweepFile, AnUnknownPathNamesTheSweepFileTheLineAndTheScenarioField) {
  // A misspelt leaf: the scenario reader's "unknown field", told as the sweep's parameter.
  ConfigError e = ErrorOf(R"(base = "aligned_approach.toml"

[[parameter]]
path = "autopilot.descnt_speed"
values = [0.1]
)");
  EXPECT_EQ(e.file(), "test_sweep.toml");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.field(), "autopilot.descnt_speed");
  EXPECT_NE(std::string(e.what()).find("scenario field 'autopilot.descnt_speed'"),
            std::string::npos)
      << e.what();
  // A table the scenario has no such array in.
  e = ErrorOf(R"(base = "aligned_approach.toml"
[[parameter]]
path = "dsrv.position_ned[3]"
values = [0.1]
)");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.field(), "dsrv.position_ned[3]");
  EXPECT_NE(std::string(e.what()).find("has 3 elements"), std::string::npos) << e.what();
  // A malformed path.
  for (const char* path : {"dsrv..position_ned", "dsrv.position_ned[x]", "dsrv.position_ned[1",
                           "dsrv.position_ned[99999999999]", ".duration", "duration."}) {
    e = ErrorOf(std::string("base = \"aligned_approach.toml\"\n[[parameter]]\npath = \"") + path +
                "\"\nvalues = [0.1]\n");
    EXPECT_EQ(e.field(), path);
    EXPECT_NE(std::string(e.what()).find("malformed path"), std::string::npos) << e.what();
  }
  // A string field is not a number.
  e = ErrorOf(R"(base = "aligned_approach.toml"
[[parameter]]
path = "submarine.mode"
values = [1.0]
)");
  EXPECT_EQ(e.field(), "submarine.mode");
  EXPECT_NE(std::string(e.what()).find("not a number"), std::string::npos) << e.what();
  // A value the field does not take is found at load time, with its run.
  e = ErrorOf(R"(base = "aligned_approach.toml"
[[parameter]]
path = "autopilot.descent_speed"
values = [0.1, -0.1]
)");
  EXPECT_EQ(e.field(), "autopilot.descent_speed");
  EXPECT_NE(std::string(e.what()).find("run 1"), std::string::npos) << e.what();
}

TEST(SweepFile, MalformedSweepsAreRejectedWithTheField) {
  EXPECT_EQ(ErrorOf("base = \"aligned_approach.toml\"\nmethd = \"grid\"\n").field(), "methd");
  EXPECT_EQ(ErrorOf("[[parameter]]\npath = \"a\"\nvalues = [1.0]\n").field(), "base");
  EXPECT_EQ(
      ErrorOf("base = \"no_such.toml\"\n[[parameter]]\npath = \"a\"\nvalues = [1.0]\n").field(),
      "base");
  EXPECT_EQ(ErrorOf("base = \"aligned_approach.toml\"\nmethod = \"sobol\"\n").line(), 2);
  EXPECT_EQ(ErrorOf("base = \"aligned_approach.toml\"\nmethod = \"monte_carlo\"\nruns = 5\n"
                    "[[parameter]]\npath = \"duration\"\nvalues = [1.0]\n")
                .field(),
            "parameter.min");
  EXPECT_EQ(ErrorOf("base = \"aligned_approach.toml\"\n[[parameter]]\npath = \"duration\"\n"
                    "values = [1.0, nan]\n")
                .field(),
            "parameter.values");
  EXPECT_EQ(ErrorOf("base = \"aligned_approach.toml\"\n[[parameter]]\npath = \"duration\"\n"
                    "values = [10.0]\n[plot]\nx = \"current.speed\"\n")
                .field(),
            "plot.x");
  EXPECT_EQ(ErrorOf("base = \"aligned_approach.toml\"\n[[parameter]]\npath = \"duration\"\n"
                    "values = [10.0]\n[[parameter]]\npath = \"duration\"\nvalues = [10.0]\n")
                .line(),
            5);
}

}  // namespace
}  // namespace avalon::sweep
