// avalon-sim: runs one scenario file headless (no rendering) and reports the outcome.
//
//   avalon-sim assets/scenarios/aligned_approach.toml --telemetry out.csv --summary out.txt
//   avalon-sim assets/scenarios/aligned_approach.toml --plots plots/   # PNG plots of the run
//   avalon-sim --replay avalon-output/flight_recording.txt -t replay.csv  # a recorded flight
//
// Exit status: 0 when every pass/fail criterion of the scenario holds, 1 when the scenario
// fails, 2 for bad input (a malformed scenario or vehicle file) or an output it could not write
// (an unwritable folder, a full disk). An output appears under its name only when complete.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "avalon/error.h"
#include "avalon/scenario/flight_recording.h"
#include "avalon/scenario/mission.h"
#include "avalon/scenario/runner.h"
#include "avalon/scenario/scenario.h"
#include "output/safe_output.h"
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
  std::string collision;
  std::string replay_path;
  auto* scenario_option = app.add_option("scenario", scenario_path, "scenario file (.toml)");
  auto* replay_option = app.add_option(
      "--replay", replay_path,
      "fly a flight recording (avalon-demo's OUTPUT_DIR/flight_recording.txt; "
      "docs/flight-recorder.md) again: its scenario, its operator inputs at their substeps, to "
      "the substep where it ended; the telemetry is the recorded flight's, bit for bit");
  replay_option->check(CLI::ExistingFile);
  scenario_option->excludes(replay_option);
  app.add_option("-t,--telemetry", telemetry_path,
                 "write telemetry CSV here (one row per telemetry_interval of the scenario)");
  app.add_option("-s,--summary", summary_path, "also write the summary to this file");
  app.add_option("-d,--duration", duration,
                 "simulate this long [s] instead of the scenario's duration")
      ->check(CLI::PositiveNumber)
      ->excludes(replay_option);
  app.add_option("--plots", plots_dir,
                 "write PNG plots of the run here (motion, actuators, mating; the mating phases "
                 "shaded; python3-matplotlib); the telemetry goes to DIR/telemetry.csv unless "
                 "--telemetry names another file");
  app.add_flag("-q,--quiet", quiet, "do not print the summary");
  app.add_option("-c,--collision", collision,
                 "collide as the meshes or as primitives, overriding the scenario's `collision`")
      ->check(CLI::IsMember({"meshes", "primitives"}))
      ->excludes(replay_option);
  CLI11_PARSE(app, argc, argv);
  if (scenario_path.empty() && replay_path.empty()) {
    std::cerr << "avalon-sim: give a scenario file or --replay FILE\n";
    return 2;
  }

  try {
    std::optional<avalon::FlightRecording> replay;
    if (!replay_path.empty()) {
      replay = avalon::ReadFlightRecording(replay_path);
      scenario_path = replay->scenario.string();
    }
    avalon::Scenario scenario = avalon::LoadScenario(scenario_path);
    if (replay) avalon::PrepareReplay(*replay, replay_path, &scenario);
    if (duration > 0) scenario.duration = duration;
    if (collision == "primitives") scenario.collision = avalon::CollisionModel::kPrimitives;
    if (collision == "meshes") {
      if (scenario.submarine.mesh.empty() ||
          (scenario.dsrv.mesh.empty() && !scenario.dsrv.vehicle_has_geometry)) {
        std::cerr << "avalon-sim: " << scenario_path
                  << ": --collision meshes needs [submarine] mesh, and [dsrv] mesh or a "
                     "[geometry] table in the vehicle file\n";
        return 2;
      }
      scenario.collision = avalon::CollisionModel::kMeshes;
    }
    if (scenario.mission) {
      // A rescue mission (docs/mission.md): its own summary; passes when the crew is out.
      avalon::MissionRunner mission(std::move(scenario));
      std::optional<avalon::OutputFile> telemetry;
      if (!telemetry_path.empty()) {
        telemetry.emplace(telemetry_path);
        mission.runner().SetTelemetry(&telemetry->stream());
      }
      std::optional<avalon::OutputFile> summary_file;
      if (!summary_path.empty()) summary_file.emplace(summary_path);
      const auto wall_start = std::chrono::steady_clock::now();
      mission.Run();
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      const avalon::MissionSummary summary = mission.Summary();
      if (telemetry) telemetry->Commit();
      if (summary_file) {
        avalon::WriteMissionSummary(summary, summary_file->stream());
        summary_file->Commit();
      }
      if (!quiet) avalon::WriteMissionSummary(summary, std::cout);
      std::fprintf(stderr, "avalon-sim: simulated %.0f s in %.1f s wall (%.0fx real time)\n",
                   summary.time, wall, summary.time / std::max(wall, 1e-9));
      return summary.passed ? 0 : 1;
    }
    avalon::ScenarioRunner runner(std::move(scenario));
    if (replay) runner.SetReplay(replay->inputs);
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
      if (summary_path.empty()) {
        summary_path = (std::filesystem::path(plots_dir) / "summary.txt").string();
      }
    }
    // Each output under a temporary name until complete (output/safe_output.h).
    std::optional<avalon::OutputFile> telemetry;
    if (!telemetry_path.empty()) {
      telemetry.emplace(telemetry_path);
      runner.SetTelemetry(&telemetry->stream());
    }
    std::optional<avalon::OutputFile> summary_file;
    if (!summary_path.empty()) summary_file.emplace(summary_path);
    runner.Run();
    const avalon::ScenarioSummary summary = runner.Summary();
    if (telemetry) telemetry->Commit();
    if (summary_file) {
      avalon::WriteSummary(summary, summary_file->stream());
      summary_file->Commit();
    }
    if (!quiet) avalon::WriteSummary(summary, std::cout);
    if (!plots_dir.empty()) {
      // The plots take their phase times from the summary's events.
      for (const std::string& png :
           avalon::WritePlots(telemetry_path, summary_path, plots_dir, summary.name)) {
        std::cerr << "avalon-sim: plot " << png << "\n";
      }
    }
    return summary.passed ? 0 : 1;
  } catch (const avalon::OutputError& e) {
    std::cerr << "avalon-sim: " << e.what() << "\n";
    return 2;
  } catch (const avalon::ConfigError& e) {
    std::cerr << "avalon-sim: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "avalon-sim: " << scenario_path << ": " << e.what() << "\n";
    return 2;
  }
}
