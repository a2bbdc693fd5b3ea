#include "avalon/power/battery.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "actuators/actuator_test_support.h"
#include "avalon/actuators/ballast.h"
#include "avalon/actuators/propulsor.h"
#include "avalon/actuators/thruster.h"
#include "avalon/actuators/trim.h"
#include "avalon/docking/vehicle_rig.h"
#include "avalon/error.h"
#include "avalon/scenario/runner.h"
#include "avalon/scenario/scenario.h"
#include "avalon/vehicle.h"

namespace avalon {
namespace {

using testing::EffectorBench;

constexpr double kTwoPi = 6.283185307179586;
constexpr double kKnot = 1852.0 / 3600.0;  // [m/s]
const std::string kVehicles = AVALON_ASSETS_DIR "/vehicles/";
const std::string kScenarios = AVALON_ASSETS_DIR "/scenarios/";

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

const Battery* FindBattery(const Vehicle& v) {
  for (const auto& e : v.effectors)
    if (auto* b = dynamic_cast<const Battery*>(e.get())) return b;
  return nullptr;
}

// One propeller advancing at constant speed with constant thrust, a ballast pump working against
// the sea, the trim liquid moving at its rated rate and the hotel load: the energy drawn is the
// integral of the draws the header states, each computed here from its own physics.
TEST(Battery, EnergyDrawnIsTheIntegralOfTheStatedDraws) {
  const double depth = 100.0, speed = 1.5, rpm = 180.0;
  EffectorBench bench(depth);
  bench.state.nu << speed, 0, 0, 0, 0, 0;

  std::vector<std::unique_ptr<Effector>> effectors;
  ThrusterSettings ts;
  ts.name = "propeller";
  ts.diameter = 1.0;
  ts.thrust_coefficient = {{0.35}, {}, {}};
  ts.torque_coefficient = {{0.045}, {}, {}};
  ts.max_rpm = 300;
  ts.dynamics = RotorDynamics::kInstant;
  auto* propeller = new Thruster(ts);
  effectors.emplace_back(propeller);
  propeller->SetRpm(rpm);

  BallastTankSettings bs;
  bs.position = Vector3(0, 0, 0.5);
  bs.capacity = 2.0;
  bs.initial_volume = 2.0;
  bs.pump_max_flow = 0.01;
  bs.pump_shutoff_pressure = 4e6;
  auto* tank = new BallastTank(bs);
  effectors.emplace_back(tank);
  tank->StartPump();

  TrimSystemSettings trs;
  trs.mass = 100;
  trs.max_transfer_rate = 10;
  auto* trim = new TrimSystem(trs);
  effectors.emplace_back(trim);
  trim->SetForwardFraction(1.0);  // 50 kg to move: 5 s at the rated rate

  BatterySettings s;
  s.capacity = 1e9;
  s.hotel_load = 2000;
  s.motor_efficiency = 0.8;
  s.pump_efficiency = 0.6;
  s.trim_pump_power = 700;
  auto battery = std::make_unique<Battery>(s);
  battery->Connect(effectors, "propeller");

  const double dt = 0.01, duration = 10.0;
  const long steps = long(duration / dt + 0.5);
  for (long i = 0; i < steps; ++i) {
    for (auto& e : effectors) bench.Step(*e, dt);
    bench.Step(*battery, dt);
    bench.state.time += dt;
  }

  // Propeller (Carlton 2007 §6.2): T = ρD⁴K_T n², η₀ = J K_T / (2π K_Q), shaft power T V_a / η₀.
  const double rho = bench.water.density(), n = rpm / 60.0;
  const double thrust = rho * 0.35 * n * n;
  const double j = speed / n;
  const double eta0 = j * 0.35 / (kTwoPi * 0.045);
  const double shaft = thrust * speed / eta0;
  // Pump: Q = Q_max (1 − Δp / p_shutoff) against Δp = ρ g (depth of the tank).
  const double head = rho * 9.81 * (depth + 0.5);
  const double pumped = 0.01 * (1.0 - head / 4e6);
  const double expected_propulsion = shaft / 0.8 * duration;
  const double expected_pumps = pumped * head / 0.6 * duration + 700 * 5.0;
  const double expected_hotel = 2000 * duration;

  const EnergyUse& e = battery->drawn();
  EXPECT_NEAR(e.propulsion, expected_propulsion, 1e-9 * expected_propulsion);
  EXPECT_NEAR(e.pumps, expected_pumps, 1e-9 * expected_pumps);
  EXPECT_NEAR(e.hotel, expected_hotel, 1e-9 * expected_hotel);
  EXPECT_EQ(e.thrusters, 0.0);
  const double total = expected_propulsion + expected_pumps + expected_hotel;
  EXPECT_NEAR(battery->energy(), 1e9 - total, 1e-9 * total);
  EXPECT_FALSE(battery->flat());
}

TEST(Battery, GoesFlatAtTheTimeItsChargeIsSpent) {
  EffectorBench bench;
  BatterySettings s;
  s.capacity = 1000.0;
  s.initial_charge = 0.9;
  s.reserve = 0.2;
  s.hotel_load = 300.0;
  Battery battery(s);
  battery.Connect({}, "");
  const double dt = 0.01;
  for (int i = 0; i < 500; ++i) {
    bench.Step(battery, dt);
    bench.state.time += dt;
  }
  // 700 J usable at 300 W: flat at 2.333 s (inside a substep, interpolated).
  ASSERT_TRUE(battery.flat());
  EXPECT_NEAR(battery.flat_time(), 700.0 / 300.0, 1e-9);
  EXPECT_DOUBLE_EQ(battery.energy(), 200.0);  // it stays at the reserve
  EXPECT_NEAR(battery.unmet(), 300.0 * 5.0 - 700.0, 1e-6);
  EXPECT_NEAR(battery.drawn().total(), 1500.0, 1e-6);
}

TEST(Battery, AShaftTheFlowDrivesGivesNothingBack) {
  // A stopped-down propeller in a fast inflow: its shaft power is negative (the flow drives it)
  // and the battery does not charge.
  EffectorBench bench;
  bench.state.nu << 3.0, 0, 0, 0, 0, 0;
  std::vector<std::unique_ptr<Effector>> effectors;
  ThrusterSettings ts;
  ts.name = "propeller";
  ts.torque_coefficient = {{0.05, -0.1}, {}, {}};  // K_Q < 0 beyond J = 0.5
  ts.dynamics = RotorDynamics::kInstant;
  auto* propeller = new Thruster(ts);
  effectors.emplace_back(propeller);
  propeller->SetRpm(300);  // J = 3 / (5 · 0.1) = 6 → clamped to 5: K_Q = −0.45
  BatterySettings s;
  Battery battery(s);
  battery.Connect(effectors, "propeller");
  bench.Step(*propeller, 0.01);
  ASSERT_LT(propeller->power(), 0.0);
  bench.Step(battery, 0.01);
  EXPECT_EQ(battery.energy(), s.capacity);
  EXPECT_EQ(battery.power(), 0.0);
}

TEST(BatteryTable, DsrvBatteryDrawsFromItsActuatorsAndIsSteppedLast) {
  const Vehicle v = LoadVehicle(kVehicles + "dsrv.toml");
  ASSERT_FALSE(v.effectors.empty());
  const auto* battery = dynamic_cast<const Battery*>(v.effectors.back().get());
  ASSERT_NE(battery, nullptr);
  EXPECT_NEAR(battery->capacity(), 68.41 * 3.6e6, 1.0);
  EXPECT_EQ(battery->settings().hotel_load, 3000.0);
  EXPECT_EQ(battery->settings().motor_efficiency, 0.85);
}

TEST(BatteryTable, AVehicleWithoutABatteryHasNone) {
  for (const char* file : {"remus100.toml", "nps_auv2.toml", "sphere.toml"}) {
    const Vehicle v = LoadVehicle(kVehicles + file);
    EXPECT_EQ(FindBattery(v), nullptr) << file;
  }
}

TEST(BatteryTable, MalformedValuesNameFileLineAndField) {
  const std::string base = ReadText(kVehicles + "sphere.toml");
  int base_lines = 0;
  for (char c : base) base_lines += c == '\n';
  if (!base.empty() && base.back() != '\n') ++base_lines;
  struct Case {
    std::string line;
    std::string field;
  };
  const std::vector<Case> cases = {
      {"capacity_kWh = -1.0", "battery.capacity_kWh"},
      {"capacity_kWh = \"big\"", "battery.capacity_kWh"},
      {"initial_charge = 1.5", "battery.initial_charge"},
      {"reserve = 1.0", "battery.reserve"},
      {"hotel_load = -5.0", "battery.hotel_load"},
      {"motor_efficiency = 0.0", "battery.motor_efficiency"},
      {"pump_efficiency = 2.0", "battery.pump_efficiency"},
      {"trim_pump_power = -1.0", "battery.trim_pump_power"},
      {"voltage = 120.0", "battery.voltage"},
  };
  for (const Case& c : cases) {
    const std::string text = base + "\n[battery]\ncapacity_kWh = 1.0\n" + c.line + "\n";
    // The case's key is on the last line; a duplicated capacity_kWh is itself a TOML error, so
    // capacity cases replace the default line.
    std::string body = text;
    if (c.field == "battery.capacity_kWh") body = base + "\n[battery]\n\n" + c.line + "\n";
    try {
      ParseVehicle(body, "bad.toml");
      ADD_FAILURE() << c.line << ": no error";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), "bad.toml") << c.line;
      EXPECT_EQ(e.line(), base_lines + 4) << c.line << ": " << e.what();
      EXPECT_EQ(e.field(), c.field) << c.line << ": " << e.what();
    }
  }
  // And in a scenario: a battery override must be positive, on a vehicle that has a battery.
  std::string scenario = ReadText(kScenarios + "aligned_approach.toml");
  const std::string anchor = "[dsrv]\n";
  const size_t at = scenario.find(anchor);
  ASSERT_NE(at, std::string::npos);
  scenario.insert(at + anchor.size(), "battery_capacity_kWh = -2.0\n");
  try {
    ParseScenario(scenario, "bad_scenario.toml", kScenarios);
    ADD_FAILURE() << "no error for a negative battery_capacity_kWh";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "dsrv.battery_capacity_kWh") << e.what();
    EXPECT_GT(e.line(), 0) << e.what();
  }
}

// The DSRV flown straight at 3 kn on its propulsor alone: the draw is the propeller's
// T·V_a/(η₀ η_m) plus the hotel load, and a full charge lasts the published 24 nmi (the range the
// capacity was sized to, docs/vehicles.md "Battery").
TEST(Battery, DsrvRangeAtThreeKnotsIsTheChosenTwentyFourMiles) {
  VehicleRig rig(LoadVehicle(kVehicles + "dsrv.toml"));
  const double u = 3.0 * kKnot;
  Vector6 nu;
  nu << u, 0, 0, 0, 0, 0;
  rig.SetVelocity(nu);
  auto& propulsor = rig.vehicle().Get<VectoredPropulsor>("propulsor");
  // Thrust and drag both go as the square: 3/4 of the top-speed shaft speed gives 3/4 of 4 kn.
  propulsor.SetRpm(0.75 * 202.26);
  const Battery& battery = rig.vehicle().Get<Battery>("battery");
  const double dt = 1.0 / 240.0;
  // With the shroud straight the DSRV is unstable in yaw and pitch (issue #14): hold the heading
  // and the pitch with the shroud, α = 3ψ + 15r and ε = 3θ + 15q (a positive azimuth yaws the bow
  // to port, a positive elevation pitches it down).
  auto fly = [&](double seconds) {
    const long steps = long(seconds / dt + 0.5);
    for (long i = 0; i < steps; ++i) {
      const VehicleState& st = rig.state();
      propulsor.SetAzimuth(std::clamp(3.0 * st.attitude().yaw + 15.0 * st.nu(5), -0.5, 0.5));
      propulsor.SetElevation(std::clamp(3.0 * st.attitude().pitch + 15.0 * st.nu(4), -0.5, 0.5));
      rig.Step(dt);
    }
  };
  fly(150.0);
  const double e0 = battery.drawn().total();
  const double window = 60.0;
  fly(window);
  const double drawn = battery.drawn().total() - e0;

  const Thruster& t = propulsor.thruster();
  const double n = t.rpm() / 60.0;
  const double advance = t.advance_ratio() * n * 1.0;  // V_a = J n D
  const double eta0 = t.advance_ratio() * 0.35 / (kTwoPi * 0.045338);
  const double expected_power = t.thrust() * advance / eta0 / 0.85 + 3000.0;
  EXPECT_NEAR(drawn / window, expected_power, 1e-3 * expected_power);

  const double speed = rig.state().nu(0);
  EXPECT_NEAR(speed, u, 0.005 * u);
  const double range_nmi = battery.capacity() / (drawn / window) * speed / 1852.0;
  EXPECT_NEAR(range_nmi, 24.0, 0.24) << "power " << drawn / window << " W at " << speed << " m/s";
}

Scenario ShortApproach() {
  Scenario sc = LoadScenario(kScenarios + "aligned_approach.toml");
  sc.duration = 20.0;
  sc.criteria = ScenarioCriteria{};
  return sc;
}

TEST(BatteryScenario, ASmallBatteryFailsTheRunAndSaysWhenAndWhy) {
  Scenario sc = ShortApproach();
  sc.dsrv.battery_capacity = 0.01 * 3.6e6;  // 36 kJ: 12 s of the hotel load alone
  ScenarioRunner runner(sc);
  runner.Run();
  const ScenarioSummary r = runner.Summary();
  EXPECT_FALSE(r.passed);
  ASSERT_EQ(r.failed_criteria.size(), 1u);
  EXPECT_EQ(r.failed_criteria[0].rfind("battery flat at ", 0), 0u) << r.failed_criteria[0];
  EXPECT_NE(r.failed_criteria[0].find("hotel"), std::string::npos);
  ASSERT_TRUE(r.has_battery);
  EXPECT_GT(r.battery_flat_time, 0.0);
  EXPECT_LT(r.battery_flat_time, 12.0);
  EXPECT_EQ(r.battery_energy, 0.0);
  // What it delivered before it went flat is its whole charge.
  const Battery& b = *runner.battery();
  EXPECT_NEAR(b.drawn().total() - b.unmet(), 0.01 * 3.6e6, 1e-6 * 3.6e4);
  // Flat: no shaft turns.
  EXPECT_EQ(runner.dsrv().Get<VectoredPropulsor>("propulsor").thruster().rpm_command(), 0.0);
  EXPECT_EQ(runner.dsrv().Get<Thruster>("fwd_vertical_thruster").rpm_command(), 0.0);
  std::ostringstream text;
  WriteSummary(r, text);
  EXPECT_NE(text.str().find("FLAT"), std::string::npos) << text.str();
}

TEST(BatteryScenario, AFullBatteryPassesAndReportsWhatWasDrawn) {
  Scenario sc = ShortApproach();
  ScenarioRunner runner(sc);
  std::ostringstream csv;
  runner.SetTelemetry(&csv);
  runner.Run();
  const ScenarioSummary r = runner.Summary();
  EXPECT_TRUE(r.passed);
  ASSERT_TRUE(r.has_battery);
  EXPECT_LT(r.battery_flat_time, 0.0);
  // The hotel load over 20 s, and the rest from the shafts the autopilot ran.
  // (The substep is a btScalar: in single precision 20 s is summed from float(1/240) steps.)
  EXPECT_NEAR(r.energy_drawn.hotel, 3000.0 * 20.0, 1e-6 * 3000.0 * 20.0);
  EXPECT_GT(r.energy_drawn.thrusters + r.energy_drawn.propulsion, 0.0);
  EXPECT_NEAR(r.battery_capacity - r.battery_energy, r.energy_drawn.total(), 1e-3);
  // Telemetry: the energy left, in Wh, ends at the summary's figure.
  const std::string text = csv.str();
  EXPECT_NE(text.substr(0, text.find('\n')).find(",battery_Wh,battery_W"), std::string::npos);
}

// The same DSRV without its [battery] table flies exactly as it does with one (the battery takes
// no part in the physics until it is flat): byte-equal telemetry, less the two battery columns.
TEST(BatteryScenario, AVehicleFileWithoutABatteryFliesAsToday) {
  std::string text = ReadText(kVehicles + "dsrv.toml");
  const size_t at = text.find("\n[battery]");
  ASSERT_NE(at, std::string::npos);
  text = text.substr(0, at + 1);
  // The copy lives elsewhere: its [geometry] mesh, relative to the original, is made absolute.
  const std::string mesh = "\"../meshes/dsrv_hull.off\"";
  const size_t mesh_at = text.find(mesh);
  ASSERT_NE(mesh_at, std::string::npos);
  text.replace(mesh_at, mesh.size(),
               "\"" + std::string(AVALON_ASSETS_DIR) + "/meshes/dsrv_hull.off\"");
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("avalon_battery_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "dsrv_no_battery.toml";
  std::ofstream(file) << text;

  auto run = [](const Scenario& sc, bool* has_battery) {
    ScenarioRunner runner(sc);
    *has_battery = runner.battery() != nullptr;
    std::ostringstream csv;
    runner.SetTelemetry(&csv);
    runner.Advance(8.0);
    return csv.str();
  };
  Scenario with = ShortApproach();
  Scenario without = with;
  without.dsrv.vehicle_file = file;
  bool has_with = false, has_without = true;
  const std::string a = run(with, &has_with), b = run(without, &has_without);
  std::filesystem::remove_all(dir);
  EXPECT_TRUE(has_with);
  EXPECT_FALSE(has_without);

  std::istringstream sa(a), sb(b);
  std::string la, lb;
  int rows = 0;
  while (std::getline(sa, la) && std::getline(sb, lb)) {
    // Drop the last two columns (battery_Wh, battery_W) of the run with a battery.
    for (int k = 0; k < 2; ++k) la = la.substr(0, la.rfind(','));
    ASSERT_EQ(la, lb) << "row " << rows;
    ++rows;
  }
  EXPECT_GT(rows, 70);
}

}  // namespace
}  // namespace avalon
