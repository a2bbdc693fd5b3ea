#include "sweep_file.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "avalon/error.h"

namespace avalon::sweep {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr const char* kSpeed = "current.speed";
constexpr const char* kDirection = "current.direction_deg";

int LineOf(const toml::node& node) { return int(node.source().begin.line); }

std::uint64_t Fnv1a(std::uint64_t h, const std::string& text) {
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

// SplitMix64 (Steele, Lea & Flood 2014): a fixed, portable generator, so that a seed gives the
// same samples with any compiler and standard library (std::*_distribution does not promise it).
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  /// Uniform on [0, 1) with 53 random bits.
  double Uniform() { return double(Next() >> 11) * 0x1.0p-53; }
  /// Uniform integer in [0, n), without modulo bias.
  std::uint64_t Below(std::uint64_t n) {
    const std::uint64_t limit = ~std::uint64_t(0) - (~std::uint64_t(0) % n);
    std::uint64_t x;
    do {
      x = Next();
    } while (x >= limit);
    return x % n;
  }

 private:
  std::uint64_t state_;
};

std::string ReadFile(const std::filesystem::path& path, const std::string& who, int line) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(who, line, "base", "cannot read " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// One step of a path: a key, optionally followed by [index].
struct Step {
  std::string key;
  int index = -1;
};

std::optional<std::vector<Step>> SplitPath(const std::string& path) {
  std::vector<Step> steps;
  std::size_t i = 0;
  while (i <= path.size()) {
    const std::size_t end = path.find_first_of(".[", i);
    Step step;
    step.key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (step.key.empty()) return std::nullopt;
    i = end;
    if (i != std::string::npos && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos || close == i + 1) return std::nullopt;
      const std::string digits = path.substr(i + 1, close - i - 1);
      if (digits.size() > 6 || digits.find_first_not_of("0123456789") != std::string::npos) {
        return std::nullopt;
      }
      step.index = std::stoi(digits);
      i = close + 1;
    }
    steps.push_back(step);
    if (i == std::string::npos || i == path.size()) return steps;
    if (path[i] != '.') return std::nullopt;
    ++i;
  }
  return std::nullopt;
}

// The horizontal current of a scenario table (north, east, down) [m/s], zero when it has none.
std::array<double, 3> CurrentOf(const toml::table& scenario) {
  std::array<double, 3> v{0, 0, 0};
  if (const toml::array* a = scenario.at_path("current.velocity_ned").as_array()) {
    for (std::size_t i = 0; i < 3 && i < a->size(); ++i) {
      v[i] = (*a)[i].value<double>().value_or(0.0);
    }
  }
  return v;
}

std::string SetCurrent(toml::table* scenario, std::optional<double> speed,
                       std::optional<double> direction_deg) {
  std::array<double, 3> v = CurrentOf(*scenario);
  const double s = speed ? *speed : std::hypot(v[0], v[1]);
  const double psi = direction_deg              ? *direction_deg * kDegToRad
                     : (v[0] == 0 && v[1] == 0) ? 0.0
                                                : std::atan2(v[1], v[0]);
  if (!(s >= 0)) return "the current's speed must be >= 0";
  toml::node* current = scenario->get("current");
  if (current == nullptr) {
    scenario->insert("current", toml::table{});
    current = scenario->get("current");
  }
  if (!current->is_table()) return "'current' is not a table";
  current->as_table()->insert_or_assign("velocity_ned",
                                        toml::array{s * std::cos(psi), s * std::sin(psi), v[2]});
  return "";
}

double NumberOf(const toml::node& node, const std::string& source, const std::string& field) {
  if (std::optional<double> d = node.value<double>()) {
    if (std::isfinite(*d)) return *d;
  }
  throw ConfigError(source, LineOf(node), field, "must be a finite number");
}

// Validates the keys of a table of the sweep file.
void CheckKeys(const toml::table& t, const std::vector<std::string>& known,
               const std::string& source, const std::string& prefix) {
  for (const auto& [key, node] : t) {
    if (std::find(known.begin(), known.end(), std::string(key.str())) == known.end()) {
      throw ConfigError(source, LineOf(node), prefix + std::string(key.str()), "unknown field");
    }
  }
}

void DrawSamples(Sweep* s) {
  const std::size_t n = s->parameters.size();
  s->samples.assign(std::size_t(s->runs), std::vector<double>(n, 0.0));
  if (s->method == Method::kGrid) {
    // Row-major: the first parameter varies slowest, the last fastest.
    for (int r = 0; r < s->runs; ++r) {
      int rest = r;
      for (std::size_t p = n; p-- > 0;) {
        const std::vector<double>& values = s->parameters[p].values;
        s->samples[std::size_t(r)][p] = values[std::size_t(rest) % values.size()];
        rest /= int(values.size());
      }
    }
    return;
  }
  Random random(s->seed);
  for (std::size_t p = 0; p < n; ++p) {
    const Parameter& par = s->parameters[p];
    if (s->method == Method::kMonteCarlo) {
      for (int r = 0; r < s->runs; ++r) {
        s->samples[std::size_t(r)][p] = par.min + (par.max - par.min) * random.Uniform();
      }
      continue;
    }
    // Latin hypercube (McKay, Beckman & Conover 1979): one sample in each of `runs` equal strata
    // of every parameter, the strata of different parameters paired by random permutations.
    std::vector<int> strata(std::size_t(s->runs));
    for (int r = 0; r < s->runs; ++r) strata[std::size_t(r)] = r;
    for (int r = s->runs - 1; r > 0; --r) {
      std::swap(strata[std::size_t(r)], strata[random.Below(std::uint64_t(r) + 1)]);
    }
    for (int r = 0; r < s->runs; ++r) {
      const double u = (strata[std::size_t(r)] + random.Uniform()) / s->runs;
      s->samples[std::size_t(r)][p] = par.min + (par.max - par.min) * u;
    }
  }
}

Scenario ScenarioFor(const Sweep& sweep, const std::vector<double>& values, int index) {
  toml::table table;
  try {
    table = toml::parse(sweep.base_text, sweep.base_path.string());
  } catch (const toml::parse_error& e) {
    throw ConfigError(sweep.base_path.string(), int(e.source().begin.line), "",
                      std::string(e.description()));
  }
  std::optional<double> speed, direction;
  for (std::size_t p = 0; p < sweep.parameters.size(); ++p) {
    const Parameter& par = sweep.parameters[p];
    if (par.path == kSpeed) {
      speed = values[p];
    } else if (par.path == kDirection) {
      direction = values[p];
    } else {
      const std::string why = ApplyParameter(&table, par.path, values[p], par.integer);
      if (!why.empty()) {
        throw ConfigError(sweep.source.string(), par.line, par.path,
                          "not a field of the scenario " + sweep.base_path.string() + ": " + why);
      }
    }
  }
  if (speed || direction) {
    const std::string why = SetCurrent(&table, speed, direction);
    if (!why.empty()) {
      const Parameter& par = *std::find_if(
          sweep.parameters.begin(), sweep.parameters.end(),
          [](const Parameter& p) { return p.path == kSpeed || p.path == kDirection; });
      throw ConfigError(sweep.source.string(), par.line, par.path, why);
    }
  }
  std::ostringstream text;
  text << table;
  const std::string run_name = sweep.base_path.string() + " (run " + std::to_string(index) +
                               " of " + sweep.source.string() + ")";
  try {
    Scenario scenario = ParseScenario(text.str(), run_name, sweep.base_path.parent_path());
    scenario.source = sweep.base_path.string();
    return scenario;
  } catch (const ConfigError& e) {
    // Name the parameter that wrote the field the scenario reader refused, when one did.
    for (const Parameter& par : sweep.parameters) {
      const std::string field = par.path == kSpeed || par.path == kDirection
                                    ? std::string("current.velocity_ned")
                                    : par.path.substr(0, par.path.find('['));
      if (field == e.field() || field.rfind(e.field() + ".", 0) == 0 ||
          e.field().rfind(field, 0) == 0) {
        throw ConfigError(
            sweep.source.string(), par.line, par.path,
            "run " + std::to_string(index) + ": scenario field '" + e.field() + "': " + e.what());
      }
    }
    throw ConfigError(sweep.source.string(), 0, e.field(),
                      "run " + std::to_string(index) + ": " + e.what());
  }
}

}  // namespace

std::string ApplyParameter(toml::table* scenario, const std::string& path, double value,
                           bool integer) {
  if (path == kSpeed) return SetCurrent(scenario, value, std::nullopt);
  if (path == kDirection) return SetCurrent(scenario, std::nullopt, value);
  const std::optional<std::vector<Step>> steps = SplitPath(path);
  if (!steps)
    return "malformed path (expected keys separated by '.', each with an optional [index])";
  toml::table* table = scenario;
  std::string walked;
  for (std::size_t i = 0; i < steps->size(); ++i) {
    const Step& step = (*steps)[i];
    const bool last = i + 1 == steps->size();
    walked += (walked.empty() ? "" : ".") + step.key;
    toml::node* node = table->get(step.key);
    if (node == nullptr) {
      // A missing leaf of an existing table may be a field the base leaves at its default: write
      // it, and let the scenario reader reject it if it is no field at all.
      // Missing tables on the way ([autopilot] when the base keeps every default) are made.
      if (step.index >= 0) return "the base scenario has no '" + walked + "'";
      if (last) {
        if (integer) {
          table->insert(step.key, std::int64_t(std::llround(value)));
        } else {
          table->insert(step.key, value);
        }
        return "";
      }
      table->insert(step.key, toml::table{});
      node = table->get(step.key);
    }
    toml::array* array = nullptr;
    if (step.index >= 0) {
      array = node->as_array();
      if (array == nullptr) return "'" + walked + "' is not an array";
      if (std::size_t(step.index) >= array->size()) {
        return "'" + walked + "' has " + std::to_string(array->size()) + " elements";
      }
      node = array->get(std::size_t(step.index));
      walked += "[" + std::to_string(step.index) + "]";
    }
    if (last) {
      if (!node->is_number()) return "'" + walked + "' is not a number in the base scenario";
      const bool as_integer = integer || node->is_integer();
      if (array != nullptr) {
        const auto at = array->begin() + step.index;
        if (as_integer) {
          array->replace(at, std::int64_t(std::llround(value)));
        } else {
          array->replace(at, value);
        }
      } else if (as_integer) {
        table->insert_or_assign(step.key, std::int64_t(std::llround(value)));
      } else {
        table->insert_or_assign(step.key, value);
      }
      return "";
    }
    table = node->as_table();
    if (table == nullptr) return "'" + walked + "' is not a table";
  }
  return "empty path";
}

Sweep ParseSweep(const std::string& text, const std::string& source_name,
                 const std::filesystem::path& directory) {
  Sweep s;
  s.source = source_name;
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    throw ConfigError(source_name, int(e.source().begin.line), "", std::string(e.description()));
  }
  CheckKeys(root, {"name", "description", "base", "method", "runs", "seed", "parameter", "plot"},
            source_name, "");
  s.name = root["name"].value<std::string>().value_or(
      std::filesystem::path(source_name).stem().string());
  const std::optional<std::string> base = root["base"].value<std::string>();
  if (!base) throw ConfigError(source_name, 0, "base", "missing: the base scenario file");
  s.base_path = directory / *base;
  s.base_text = ReadFile(s.base_path, source_name, LineOf(*root.get("base")));
  try {
    ParseScenario(s.base_text, s.base_path.string(), s.base_path.parent_path());
  } catch (const ConfigError& e) {
    throw ConfigError(source_name, LineOf(*root.get("base")), "base",
                      std::string("the base scenario does not load: ") + e.what());
  }

  const std::string method = root["method"].value<std::string>().value_or("grid");
  if (method == "grid") {
    s.method = Method::kGrid;
  } else if (method == "latin_hypercube") {
    s.method = Method::kLatinHypercube;
  } else if (method == "monte_carlo") {
    s.method = Method::kMonteCarlo;
  } else {
    throw ConfigError(source_name, LineOf(*root.get("method")), "method",
                      "must be \"grid\", \"latin_hypercube\" or \"monte_carlo\"");
  }
  if (const toml::node* seed = root.get("seed")) {
    const std::optional<std::int64_t> v = seed->value_exact<std::int64_t>();
    if (!v || *v < 0)
      throw ConfigError(source_name, LineOf(*seed), "seed", "must be an integer >= 0");
    s.seed = std::uint64_t(*v);
  }

  const toml::array* params = root["parameter"].as_array();
  if (params == nullptr || params->empty()) {
    throw ConfigError(source_name, 0, "parameter", "missing: at least one [[parameter]] table");
  }
  long long grid_runs = 1;
  for (const toml::node& node : *params) {
    const toml::table* t = node.as_table();
    if (t == nullptr) throw ConfigError(source_name, LineOf(node), "parameter", "must be a table");
    const std::string field = "parameter";
    CheckKeys(*t, {"path", "values", "min", "max", "steps", "integer"}, source_name, "parameter.");
    Parameter par;
    par.line = LineOf(node);
    const std::optional<std::string> path = (*t)["path"].value<std::string>();
    if (!path || path->empty()) {
      throw ConfigError(source_name, par.line, "parameter.path", "missing: the scenario field");
    }
    par.path = *path;
    for (const Parameter& other : s.parameters) {
      if (other.path == par.path) {
        throw ConfigError(source_name, par.line, "parameter.path",
                          "'" + par.path + "' given twice");
      }
    }
    par.integer = (*t)["integer"].value<bool>().value_or(false);
    const toml::node* min = t->get("min");
    const toml::node* max = t->get("max");
    if (min) par.min = NumberOf(*min, source_name, "parameter.min");
    if (max) par.max = NumberOf(*max, source_name, "parameter.max");
    if ((min || max) && !(min && max && par.min <= par.max)) {
      throw ConfigError(source_name, par.line, "parameter.max", "needs min and max, min <= max");
    }
    if (s.method == Method::kGrid) {
      if (const toml::array* values = (*t)["values"].as_array()) {
        for (const toml::node& v : *values) {
          par.values.push_back(NumberOf(v, source_name, "parameter.values"));
        }
      } else if (min) {
        const toml::node* steps = t->get("steps");
        const std::optional<std::int64_t> n =
            steps ? steps->value_exact<std::int64_t>() : std::nullopt;
        if (!n || *n < 1 || *n > 100000) {
          throw ConfigError(source_name, steps ? LineOf(*steps) : par.line, "parameter.steps",
                            "a grid with min and max needs steps, an integer in [1, 100000]");
        }
        for (std::int64_t i = 0; i < *n; ++i) {
          par.values.push_back(
              *n == 1 ? par.min : par.min + (par.max - par.min) * double(i) / double(*n - 1));
        }
      }
      if (par.values.empty()) {
        throw ConfigError(source_name, par.line, "parameter.values",
                          "a grid parameter needs values, or min, max and steps");
      }
      grid_runs *= (long long)par.values.size();
      if (grid_runs > 10000000) {
        throw ConfigError(source_name, par.line, "parameter", "the grid has over 10^7 runs");
      }
    } else {
      if (!min) {
        throw ConfigError(source_name, par.line, "parameter.min",
                          "missing: " + method + " draws each parameter from [min, max]");
      }
      if (t->get("values") || t->get("steps")) {
        throw ConfigError(source_name, par.line, "parameter.values",
                          "only a grid takes values or steps");
      }
    }
    s.parameters.push_back(par);
  }
  if (s.method == Method::kGrid) {
    if (root.get("runs")) {
      throw ConfigError(source_name, LineOf(*root.get("runs")), "runs",
                        "a grid's runs are the product of its parameters' values");
    }
    s.runs = int(grid_runs);
  } else {
    const toml::node* runs = root.get("runs");
    const std::optional<std::int64_t> n = runs ? runs->value_exact<std::int64_t>() : std::nullopt;
    if (!n || *n < 1 || *n > 10000000) {
      throw ConfigError(source_name, runs ? LineOf(*runs) : 0, "runs",
                        "must be an integer in [1, 10^7]");
    }
    s.runs = int(*n);
  }

  if (const toml::node* plot = root.get("plot")) {
    const toml::table* t = plot->as_table();
    if (t == nullptr) throw ConfigError(source_name, LineOf(*plot), "plot", "must be a table");
    CheckKeys(*t, {"x", "y"}, source_name, "plot.");
    s.plot_x = (*t)["x"].value<std::string>().value_or("");
    s.plot_y = (*t)["y"].value<std::string>().value_or("");
    for (const std::string* axis : {&s.plot_x, &s.plot_y}) {
      if (axis->empty()) continue;
      if (std::none_of(s.parameters.begin(), s.parameters.end(),
                       [&](const Parameter& p) { return p.path == *axis; })) {
        throw ConfigError(source_name, LineOf(*plot), axis == &s.plot_x ? "plot.x" : "plot.y",
                          "'" + *axis + "' is not a parameter of the sweep");
      }
    }
  }

  DrawSamples(&s);
  for (std::size_t p = 0; p < s.parameters.size(); ++p) {
    if (!s.parameters[p].integer) continue;
    for (std::vector<double>& run : s.samples) run[p] = double(std::llround(run[p]));
  }
  // Every run's scenario must load: a bad path or value is found now, not an hour into the sweep.
  for (int r = 0; r < s.runs; ++r) ScenarioFor(s, s.samples[std::size_t(r)], r);
  s.fingerprint = Fnv1a(Fnv1a(0xcbf29ce484222325ull, text), s.base_text);
  return s;
}

Sweep LoadSweep(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path.string(), 0, "", "cannot read the sweep file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseSweep(text.str(), path.string(), path.parent_path());
}

Scenario RunScenario(const Sweep& sweep, int index) {
  return ScenarioFor(sweep, sweep.samples.at(std::size_t(index)), index);
}

}  // namespace avalon::sweep
