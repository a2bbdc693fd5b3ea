// avalon-manoeuvre: runs the standard manoeuvres of docs/references.md §4 on a vehicle file and
// prints their figures.
//
//   avalon-manoeuvre assets/vehicles/nps_auv2.toml --turn 20 --zigzag 20/20
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "avalon/docking/manoeuvres.h"

namespace {

constexpr double kDeg = 3.141592653589793 / 180.0;

bool ParsePair(const std::string& text, double* first, double* second) {
  const size_t slash = text.find('/');
  if (slash == std::string::npos) return false;
  try {
    size_t used = 0;
    *first = std::stod(text.substr(0, slash), &used);
    if (used != slash) return false;
    const std::string rest = text.substr(slash + 1);
    *second = std::stod(rest, &used);
    return used == rest.size() && std::isfinite(*first) && std::isfinite(*second) && *first > 0 &&
           *second > 0;
  } catch (const std::exception&) {
    return false;
  }
}

void PrintZigZag(const char* kind, const avalon::ZigZagResult& z) {
  std::printf("%s zig-zag %.0f/%.0f deg: %s\n", kind, z.rudder / kDeg, z.switch_angle / kDeg,
              z.stable ? "stable" : "NOT stable");
  for (size_t i = 0; i < z.overshoots.size(); ++i)
    std::printf("  overshoot %zu: %.2f deg, %.1f s after reversal\n", i + 1, z.overshoots[i] / kDeg,
                z.overshoot_times[i]);
  if (z.period > 0) std::printf("  period: %.1f s\n", z.period);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Standard manoeuvres (straight line, turning circle, zig-zags) for a vehicle file"};
  avalon::ManoeuvreSettings s;
  std::string file;
  std::vector<double> turns;
  std::vector<std::string> zigzags, vertical;
  app.add_option("vehicle", file, "vehicle file (.toml)")->required()->check(CLI::ExistingFile);
  app.add_option("--configuration", s.configuration,
                 "actuator configuration (default: the file's)");
  app.add_option("--rpm", s.rpm, "propulsion rpm (default: the file's cruise_rpm)");
  app.add_option("--depth", s.depth, "start depth [m]")->check(CLI::Range(0.0, 1e4));
  app.add_option("--density", s.water_density, "water density [kg/m^3]")
      ->check(CLI::Range(900.0, 1100.0));
  app.add_option("--initial-speed", s.initial_speed, "surge at the start [m/s]");
  app.add_option("--approach", s.approach_time, "straight run before execution [s]")
      ->check(CLI::Range(0.0, 1e5));
  app.add_option("--max-time", s.max_time, "limit after execution [s]")
      ->check(CLI::Range(1.0, 1e5));
  app.add_option("--dt", s.time_step, "substep [s]")->check(CLI::Range(1e-4, 0.5));
  app.add_option("--pitch-hold", s.pitch_hold_gain, "stern plane per pitch, k_theta [rad/rad]");
  app.add_option("--pitch-rate-hold", s.pitch_rate_hold_gain,
                 "stern plane per pitch rate [rad s/rad]");
  app.add_option("--heading-hold", s.heading_hold_gain,
                 "rudder per heading error during the approach [rad/rad]");
  app.add_option("--heading-rate-hold", s.heading_rate_hold_gain,
                 "rudder per yaw rate during the approach [rad s/rad]");
  app.add_flag("--neutral", s.trim_neutral, "trim the vehicle neutrally buoyant first");
  app.add_option("--turn", turns, "turning circle at this rudder angle [deg] (repeatable)");
  app.add_option("--zigzag", zigzags, "horizontal zig-zag rudder/switch heading [deg], e.g. 20/20");
  app.add_option("--vertical-zigzag", vertical, "vertical zig-zag stern plane/switch pitch [deg]");
  CLI11_PARSE(app, argc, argv);
  s.vehicle_file = file;

  try {
    const avalon::StraightLineResult line = avalon::RunStraightLine(s);
    std::printf(
        "straight line: speed %.3f m/s (u %.3f), roll %.2f deg, pitch %.2f deg, "
        "depth rate %+.3f m/s, du over last 10 s %.4f m/s\n",
        line.speed, line.surge, line.roll / kDeg, line.pitch / kDeg, line.depth_rate,
        line.speed_change);
    for (double rudder : turns) {
      const avalon::TurningCircleResult t = avalon::RunTurningCircle(s, rudder * kDeg);
      std::printf(
          "turning circle %.1f deg rudder: advance %.1f m, transfer %.1f m, tactical "
          "diameter %s m, steady r %.2f deg/s, radius %.1f m, speed %.3f m/s, roll %.2f "
          "deg, depth change %+.2f m\n",
          rudder, t.advance, t.transfer,
          t.reached_180 ? std::to_string(t.tactical_diameter).c_str() : "(not reached)",
          t.steady_turn_rate / kDeg, t.steady_radius, t.steady_speed, t.steady_roll / kDeg,
          t.depth_change);
    }
    for (const std::string& z : zigzags) {
      double rudder = 0, heading = 0;
      if (!ParsePair(z, &rudder, &heading)) {
        std::fprintf(stderr, "--zigzag %s: expected two positive angles like 20/20\n", z.c_str());
        return 2;
      }
      PrintZigZag("horizontal", avalon::RunHorizontalZigZag(s, rudder * kDeg, heading * kDeg));
    }
    for (const std::string& z : vertical) {
      double plane = 0, pitch = 0;
      if (!ParsePair(z, &plane, &pitch)) {
        std::fprintf(stderr, "--vertical-zigzag %s: expected two positive angles like 10/10\n",
                     z.c_str());
        return 2;
      }
      PrintZigZag("vertical", avalon::RunVerticalZigZag(s, plane * kDeg, pitch * kDeg));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "avalon-manoeuvre: %s\n", e.what());
    return 1;
  }
  return 0;
}
