// The shroud as a ring wing (avalon/actuators/propulsor.h): its lift against the slope formula,
// the formula against its two limits, and the straight-line stability it gives the DSRV in a
// pull-out test after a turn (docs/vehicles.md, "The shroud as a ring wing").
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "actuators/actuator_test_support.h"
#include "avalon/actuators/propulsor.h"
#include "avalon/docking/vehicle_rig.h"
#include "avalon/error.h"
#include "avalon/vehicle.h"

namespace avalon {
namespace {

using testing::EffectorBench;

constexpr double kPi = 3.141592653589793;
constexpr double kDeg = kPi / 180.0;
const std::string kVehicles = AVALON_ASSETS_DIR "/vehicles/";

VectoredPropulsorSettings Ducted() {
  VectoredPropulsorSettings s;
  s.thruster.name = "propulsor";
  s.thruster.position = Vector3(-7.62, 0, 0);
  s.thruster.diameter = 1.0;
  s.thruster.dynamics = RotorDynamics::kInstant;
  s.azimuth.limit = 32 * kDeg;
  s.elevation.limit = 28 * kDeg;
  s.duct.diameter = 1.6;
  s.duct.chord = 0.8;
  return s;
}

TEST(RingWing, LiftSlopeMeetsSlenderBodyAndLiftingLineLimits) {
  // Slender ring (Λ → 0): twice a planar slender wing of span D, πΛ on D·c.
  EXPECT_NEAR(RingWingLiftSlope(1e-4) / 1e-4, kPi, 1e-6);
  // Short ring (Λ → ∞): sections of 2π all round, Prandtl's halved induced angle: π²/(1 + π/2Λ).
  for (double aspect : {50.0, 200.0, 1000.0}) {
    const double lifting_line = kPi * kPi / (1 + kPi / (2 * aspect));
    EXPECT_NEAR(RingWingLiftSlope(aspect), lifting_line, 2e-3 * lifting_line) << aspect;
  }
  // In between it rises with Λ and stays below both limits.
  double last = 0;
  for (double aspect = 0.1; aspect < 20; aspect *= 1.5) {
    const double slope = RingWingLiftSlope(aspect);
    EXPECT_GT(slope, last);
    EXPECT_LT(slope, kPi * aspect);
    EXPECT_LT(slope, kPi * kPi / (1 + kPi / (2 * aspect)));
    last = slope;
  }
}

TEST(RingWing, DuctLiftAtASmallAngleIsTheSlopeFormula) {
  // Sideslip at speed u, v, shroud straight, shaft stopped: N = ½ρ D c C_Lα u v exactly, across
  // the axis, with the cross-flow (toward port for v > 0: the water meets the duct from starboard).
  EffectorBench bench(50.0);
  VectoredPropulsor p(Ducted());
  const double u = 2.0, v = 0.05;
  bench.state.nu << u, v, 0, 0, 0, 0;
  const EffectorOutput out = bench.Step(p, 0.01);
  const double rho = bench.water.density();
  const double slope = RingWingLiftSlope(2.0);
  EXPECT_DOUBLE_EQ(p.duct_lift_slope(), slope);
  const double expected = 0.5 * rho * 1.6 * 0.8 * slope * u * v;
  EXPECT_NEAR(p.duct_force().y(), -expected, 1e-9 * expected);
  EXPECT_NEAR(p.duct_force().x(), 0, 1e-12);
  EXPECT_NEAR(p.duct_force().z(), 0, 1e-12);
  // The small-angle lift q S C_Lα α, α = atan(v/u): the same to O(α²).
  const double q = 0.5 * rho * (u * u + v * v);
  EXPECT_NEAR(expected, q * 1.28 * slope * std::atan(v / u), 2e-3 * expected);
  // It acts at the duct: a yaw moment x_d · F_y that turns the bow into the sideslip (weathervane).
  EXPECT_NEAR(out.wrench.moment.z(), -7.62 * p.duct_force().y(), 1e-6 * expected);
  EXPECT_GT(out.wrench.moment.z(), 0);

  // Yaw rate r: the duct meets the flow r·x_d from the side, and the force opposes the rate.
  EffectorBench turning(50.0);
  VectoredPropulsor q_prop(Ducted());
  turning.state.nu << u, 0, 0, 0, 0, 0.01;
  const EffectorOutput turn_out = turning.Step(q_prop, 0.01);
  EXPECT_NEAR(q_prop.duct_force().y(), 0.5 * rho * 1.28 * slope * u * (7.62 * 0.01),
              1e-9 * 0.5 * rho * 1.28 * slope * u * 0.0762);
  EXPECT_LT(turn_out.wrench.moment.z(), 0);
}

TEST(RingWing, VectoringTurnsTheDuctIntoTheFlow) {
  // The shroud swivelled by δ in straight flow meets it at δ: N = ½ρDc C_Lα U² cos δ sin δ,
  // perpendicular to the duct axis.
  EffectorBench bench(50.0);
  VectoredPropulsorSettings s = Ducted();
  s.azimuth.rate_limit = 1e9;
  s.azimuth.time_constant = 0;
  VectoredPropulsor p(s);
  const double u = 2.0, delta = 5 * kDeg;
  p.SetAzimuth(delta);
  bench.state.nu << u, 0, 0, 0, 0, 0;
  bench.Step(p, 0.01);
  ASSERT_NEAR(p.azimuth(), delta, 1e-12);
  const double n = 0.5 * bench.water.density() * 1.28 * RingWingLiftSlope(2.0) * u * u *
                   std::cos(delta) * std::sin(delta);
  const Vector3 d(std::cos(delta), std::sin(delta), 0);
  EXPECT_NEAR(p.duct_force().norm(), n, 1e-9 * n);
  EXPECT_NEAR(p.duct_force().dot(d), 0, 1e-9 * n);
  // Turned to starboard, the duct meets the water on its starboard face's normal: the force is
  // toward starboard, the side the thrust swung to, so the duct adds to the steering (a rudder).
  EXPECT_GT(p.duct_force().y(), 0);
}

TEST(RingWing, MalformedDuctValuesNameFileLineAndField) {
  std::ifstream in(kVehicles + "dsrv.toml");
  std::stringstream text;
  text << in.rdbuf();
  const std::string good = "duct = { diameter = 1.6, chord = 0.8 }";
  for (const char* bad : {"duct = { diameter = -1.6, chord = 0.8 }", "duct = { diameter = 1.6 }",
                          "duct = { diameter = 1.6, chord = 0.8, span = 2.0 }",
                          "duct = { diameter = 1.6, chord = 0.8, lift_slope = 0.0 }"}) {
    std::string body = text.str();
    const size_t at = body.find(good);
    ASSERT_NE(at, std::string::npos);
    int line = 1 + int(std::count(body.begin(), body.begin() + long(at), '\n'));
    body.replace(at, good.size(), bad);
    try {
      ParseVehicle(body, "bad.toml");
      ADD_FAILURE() << bad;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_EQ(e.field().rfind("actuators.propulsor", 0), 0u) << e.what();
      EXPECT_NE(e.field().find("duct."), std::string::npos) << e.what();
    }
  }
}

// Pull-out (Fossen's MSS pullout; docs/references.md §4): a steady turn on the shroud's azimuth,
// then the shroud straight. A straight-line stable vehicle's turn rate decays to zero; an
// unstable one keeps a residual rate, the same either way. Pitch is held on the elevation (the
// hull is also unstable in pitch), the azimuth is free after the pull-out.
struct PullOut {
  double turn_rate = 0;      ///< r in the steady turn [rad/s]
  double residual_rate = 0;  ///< r at the end, shroud straight [rad/s]
  double speed = 0;          ///< [m/s] at the end
};

Vehicle DsrvWithDuct(bool ring_wing) {
  std::ifstream in(kVehicles + "dsrv.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string body = text.str();
  if (!ring_wing) {
    const std::string duct = "duct = { diameter = 1.6, chord = 0.8 }\n";
    const size_t at = body.find(duct);
    if (at == std::string::npos) throw std::logic_error("dsrv.toml has no duct line");
    body.erase(at, duct.size());
  }
  // Parsed from text, the [geometry] mesh path (relative to the vehicle file) has no directory
  // to resolve against: make it absolute.
  const std::string mesh = "\"../meshes/dsrv_hull.off\"";
  const size_t mesh_at = body.find(mesh);
  if (mesh_at == std::string::npos) throw std::logic_error("dsrv.toml has no mesh line");
  body.replace(mesh_at, mesh.size(),
               "\"" + std::string(AVALON_ASSETS_DIR) + "/meshes/dsrv_hull.off\"");
  return ParseVehicle(body, kVehicles + "dsrv.toml");
}

PullOut RunPullOut(bool ring_wing, double azimuth, double dt = 0.01) {
  VehicleRig rig(DsrvWithDuct(ring_wing));
  auto& propulsor = rig.vehicle().Get<VectoredPropulsor>("propulsor");
  Vector6 nu = Vector6::Zero();
  nu(0) = 2.0;
  rig.SetVelocity(nu);
  propulsor.SetRpm(202.26);
  auto run = [&](double seconds, bool hold_heading, double command) {
    const long steps = long(seconds / dt + 0.5);
    for (long i = 0; i < steps; ++i) {
      const VehicleState& s = rig.state();
      propulsor.SetElevation(std::clamp(1.0 * s.attitude().pitch + 10.0 * s.nu(4), -0.4, 0.4));
      propulsor.SetAzimuth(hold_heading ? std::clamp(s.attitude().yaw + 10.0 * s.nu(5), -0.4, 0.4)
                                        : command);
      rig.Step(dt);
    }
  };
  run(100, true, 0);
  run(150, false, azimuth);
  PullOut r;
  r.turn_rate = rig.state().nu(5);
  run(300, false, 0);
  r.residual_rate = rig.state().nu(5);
  r.speed = rig.state().nu.head<3>().norm();
  return r;
}

TEST(RingWing, PullOutAfterATurnWithAndWithoutTheRingWing) {
  // Without the ring wing the DSRV keeps turning after the shroud is straightened (residual rate,
  // the same magnitude either way: unstable in yaw); with it the rate decays to zero (stable).
  for (bool ring_wing : {false, true}) {
    const PullOut port = RunPullOut(ring_wing, 15 * kDeg);
    const PullOut starboard = RunPullOut(ring_wing, -15 * kDeg);
    const std::string tag = ring_wing ? "ring_wing_" : "no_ring_wing_";
    RecordProperty(tag + "turn_deg_per_s", std::to_string(port.turn_rate / kDeg));
    RecordProperty(tag + "residual_port_deg_per_s", std::to_string(port.residual_rate / kDeg));
    RecordProperty(tag + "residual_starboard_deg_per_s",
                   std::to_string(starboard.residual_rate / kDeg));
    RecordProperty(tag + "speed_m_per_s", std::to_string(port.speed));
    EXPECT_LT(port.turn_rate, -1 * kDeg) << tag;  // positive azimuth: bow to port
    EXPECT_NEAR(starboard.turn_rate, -port.turn_rate, 0.01 * std::abs(port.turn_rate)) << tag;
    if (ring_wing) {
      EXPECT_LT(std::abs(port.residual_rate), 0.01 * kDeg) << tag;
      EXPECT_LT(std::abs(starboard.residual_rate), 0.01 * kDeg) << tag;
    } else {
      EXPECT_LT(port.residual_rate, -1 * kDeg) << tag;
      EXPECT_NEAR(starboard.residual_rate, -port.residual_rate, 0.01 * std::abs(port.residual_rate))
          << tag;
    }
  }
  // The same answer at half the substep.
  EXPECT_LT(std::abs(RunPullOut(true, 15 * kDeg, 0.005).residual_rate), 0.01 * kDeg);
  EXPECT_LT(RunPullOut(false, 15 * kDeg, 0.005).residual_rate, -1 * kDeg);
}

}  // namespace
}  // namespace avalon
