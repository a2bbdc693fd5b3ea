// Sweep files (TOML): many runs of one scenario with some of its fields varied. docs/docking.md
// ("Sweeps") is the reference; assets/sweeps/*.toml are the examples.
//
//   base = "../scenarios/aligned_approach.toml"   # relative to the sweep file
//   method = "grid"                               # "grid", "latin_hypercube" or "monte_carlo"
//   runs = 40                                     # latin_hypercube and monte_carlo
//   seed = 1                                      # latin_hypercube and monte_carlo
//   [[parameter]]
//   path = "current.speed"                        # a scenario field (see ApplyParameter)
//   values = [0.0, 0.1, 0.2]                      # grid: the values, or min, max and steps
//   [plot]
//   x = "current.direction_deg"
//   y = "current.speed"
//
// Units are the scenario file's (SI; `_deg` fields in degrees). Every run of a sweep is a pure
// function of the sweep file, the base scenario and its run index, so the same sweep gives the
// same runs in any process, in any order.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "avalon/scenario/scenario.h"

namespace avalon::sweep {

enum class Method { kGrid, kLatinHypercube, kMonteCarlo };

struct Parameter {
  /// The scenario field: a TOML key path into the base scenario ("autopilot.descent_speed",
  /// "dsrv.position_ned[1]", "timeline[0].time"), or one of the derived fields
  /// "current.speed" [m/s] and "current.direction_deg" (towards which the horizontal current
  /// flows, clockwise from north), which together set current.velocity_ned's north and east.
  std::string path;
  int line = 0;                ///< of its [[parameter]] table in the sweep file
  std::vector<double> values;  ///< grid: the values, in order
  double min = 0, max = 0;     ///< latin_hypercube and monte_carlo: uniform on [min, max]
  bool integer = false;        ///< written to the scenario as a TOML integer (rounded)
};

struct Sweep {
  std::string name;
  std::filesystem::path source;     ///< the sweep file
  std::filesystem::path base_path;  ///< the base scenario file
  std::string base_text;            ///< its contents
  Method method = Method::kGrid;
  int runs = 0;            ///< number of runs (the grid's product of value counts)
  std::uint64_t seed = 1;  ///< latin_hypercube and monte_carlo
  std::vector<Parameter> parameters;
  std::string plot_x, plot_y;  ///< parameter paths of the envelope plot; empty: the first two
  /// The parameter values of every run, runs × parameters, fixed at load time.
  std::vector<std::vector<double>> samples;
  /// FNV-1a of the sweep file and the base scenario: a results database belongs to one sweep.
  std::uint64_t fingerprint = 0;
};

/// Reads a sweep file, draws its samples and checks every run's scenario. Throws ConfigError naming
/// the sweep file, the line and the field: a syntax error, an unknown key, a bad method or range,
/// a base scenario that does not load, or a parameter path that is not a field of the scenario
/// (the message then names the scenario field and what the scenario reader said of it).
Sweep LoadSweep(const std::filesystem::path& path);
/// The same from text; `base` and relative paths resolve against `directory`.
Sweep ParseSweep(const std::string& text, const std::string& source_name,
                 const std::filesystem::path& directory);

/// The scenario of run `index` (0 <= index < sweep.runs): the base with the run's values written
/// into its fields. Throws ConfigError naming the sweep file when a value does not suit the field.
Scenario RunScenario(const Sweep& sweep, int index);

/// Writes `value` at `path` in a scenario table (see Parameter::path for the forms). Returns an
/// empty string on success, otherwise why the path names no field of the table.
std::string ApplyParameter(toml::table* scenario, const std::string& path, double value,
                           bool integer);

}  // namespace avalon::sweep
