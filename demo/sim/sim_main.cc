// avalon-sim: runs one scenario file headless (no rendering) and reports the outcome.
//
//   avalon-sim assets/scenarios/aligned_approach.toml --telemetry out.csv --summary out.txt
//
// Exit status: 0 when every pass/fail criterion of the scenario holds, 1 when the scenario
// fails, 2 for bad input (a malformed scenario or vehicle file, an unwritable output).
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "avalon/error.h"
#include "avalon/scenario/runner.h"
#include "avalon/scenario/scenario.h"

int main(int argc, char** argv) {
  CLI::App app{
      "avalon-sim: run a DSRV docking or collision scenario headless.\n"
      "Reads a scenario file (TOML; see docs/docking.md), simulates it at a fixed substep, prints "
      "a summary (outcome, mating phase times, peak contact impulse, minimum clearance) and exits "
      "0 if the scenario's pass/fail criteria hold, 1 if they do not, 2 on bad input."};
  std::string scenario_path;
  std::string telemetry_path;
  std::string summary_path;
  double duration = 0;
  bool quiet = false;
  std::string collision;
  app.add_option("scenario", scenario_path, "scenario file (.toml)")->required();
  app.add_option("-t,--telemetry", telemetry_path,
                 "write telemetry CSV here (one row per telemetry_interval of the scenario)");
  app.add_option("-s,--summary", summary_path, "also write the summary to this file");
  app.add_option("-d,--duration", duration,
                 "simulate this long [s] instead of the scenario's duration")
      ->check(CLI::PositiveNumber);
  app.add_flag("-q,--quiet", quiet, "do not print the summary");
  app.add_option("-c,--collision", collision,
                 "collide as the meshes or as primitives, overriding the scenario's `collision`")
      ->check(CLI::IsMember({"meshes", "primitives"}));
  CLI11_PARSE(app, argc, argv);

  try {
    avalon::Scenario scenario = avalon::LoadScenario(scenario_path);
    if (duration > 0) scenario.duration = duration;
    if (collision == "primitives") scenario.collision = avalon::CollisionModel::kPrimitives;
    if (collision == "meshes") {
      if (scenario.submarine.mesh.empty() || scenario.dsrv.mesh.empty()) {
        std::cerr << "avalon-sim: " << scenario_path
                  << ": --collision meshes needs [submarine] mesh and [dsrv] mesh\n";
        return 2;
      }
      scenario.collision = avalon::CollisionModel::kMeshes;
    }
    avalon::ScenarioRunner runner(std::move(scenario));
    std::ofstream telemetry;
    if (!telemetry_path.empty()) {
      telemetry.open(telemetry_path, std::ios::binary);
      if (!telemetry) {
        std::cerr << "avalon-sim: cannot write telemetry to " << telemetry_path << "\n";
        return 2;
      }
      runner.SetTelemetry(&telemetry);
    }
    runner.Run();
    const avalon::ScenarioSummary summary = runner.Summary();
    if (!quiet) avalon::WriteSummary(summary, std::cout);
    if (!summary_path.empty()) {
      std::ofstream out(summary_path);
      if (!out) {
        std::cerr << "avalon-sim: cannot write the summary to " << summary_path << "\n";
        return 2;
      }
      avalon::WriteSummary(summary, out);
    }
    if (telemetry.is_open()) {
      telemetry.flush();
      if (!telemetry) {
        std::cerr << "avalon-sim: writing " << telemetry_path << " failed\n";
        return 2;
      }
    }
    return summary.passed ? 0 : 1;
  } catch (const avalon::ConfigError& e) {
    std::cerr << "avalon-sim: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "avalon-sim: " << scenario_path << ": " << e.what() << "\n";
    return 2;
  }
}
