// avalon-sim: runs one scenario file headless (no rendering) and reports the outcome.
//
//   avalon-sim assets/scenarios/aligned_approach.toml --telemetry out.csv --summary out.txt
//   avalon-sim assets/scenarios/aligned_approach.toml --plots plots/   # PNG plots of the run
//
// Exit status: 0 when every pass/fail criterion of the scenario holds, 1 when the scenario
// fails, 2 for bad input (a malformed scenario or vehicle file, an unwritable output).
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "avalon/error.h"
#include "avalon/scenario/runner.h"
#include "avalon/scenario/scenario.h"
#include "plots.h"

int main(int argc, char** argv) {
  CLI::App app{
      "avalon-sim: run a DSRV docking or collision scenario headless.\n"
      "Reads a scenario file (TOML; see docs/docking.md), simulates it at a fixed substep, prints "
      "a summary (outcome, mating phase times, peak contact impulse, minimum clearance) and exits "
      "0 if the scenario's pass/fail criteria hold, 1 if they do not, 2 on bad input."};
  std::string scenario_path;
  std::string telemetry_path;
  std::string summary_path;
  std::string plots_dir;
  double duration = 0;
  bool quiet = false;
  app.add_option("scenario", scenario_path, "scenario file (.toml)")->required();
  app.add_option("-t,--telemetry", telemetry_path,
                 "write telemetry CSV here (one row per telemetry_interval of the scenario)");
  app.add_option("-s,--summary", summary_path, "also write the summary to this file");
  app.add_option("-d,--duration", duration,
                 "simulate this long [s] instead of the scenario's duration")
      ->check(CLI::PositiveNumber);
  app.add_option("--plots", plots_dir,
                 "write PNG plots of the run here (motion, actuators, mating; the mating phases "
                 "shaded; python3-matplotlib); the telemetry goes to DIR/telemetry.csv unless "
                 "--telemetry names another file");
  app.add_flag("-q,--quiet", quiet, "do not print the summary");
  CLI11_PARSE(app, argc, argv);

  try {
    avalon::Scenario scenario = avalon::LoadScenario(scenario_path);
    if (duration > 0) scenario.duration = duration;
    avalon::ScenarioRunner runner(std::move(scenario));
    std::ofstream telemetry;
    if (!plots_dir.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(plots_dir, ec);
      if (ec) {
        std::cerr << "avalon-sim: cannot create " << plots_dir << ": " << ec.message() << "\n";
        return 2;
      }
      if (telemetry_path.empty()) {
        telemetry_path = (std::filesystem::path(plots_dir) / "telemetry.csv").string();
      }
    }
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
      telemetry.close();
    }
    if (!plots_dir.empty()) {
      // The plots take their phase times from the summary's events.
      std::string plot_summary = summary_path;
      if (plot_summary.empty()) {
        plot_summary = (std::filesystem::path(plots_dir) / "summary.txt").string();
        std::ofstream out(plot_summary);
        avalon::WriteSummary(summary, out);
        if (!out) {
          std::cerr << "avalon-sim: cannot write the summary to " << plot_summary << "\n";
          return 2;
        }
      }
      for (const std::string& png :
           avalon::WritePlots(telemetry_path, plot_summary, plots_dir, summary.name)) {
        std::cerr << "avalon-sim: plot " << png << "\n";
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
