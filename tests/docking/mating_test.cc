// The mating state machine and the skirt's seal physics, driven with synthetic geometry so every
// expectation comes from the orifice law and the phase rules, not from a simulation.
#include "avalon/docking/mating.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "avalon/water.h"

namespace avalon {
namespace {

constexpr double kDt = 1.0 / 240;
constexpr double kRho = 1025.0;
constexpr double kSea = kRho * 9.80665 * 150.0;  // 150 m of sea water [Pa]

// A rim resting on a seat at the origin with the given tilt, offset and contact.
MatingGeometry Resting(double tilt, double offset = 0, bool contact = true) {
  MatingGeometry g;
  g.seat_center = Vector3::Zero();
  g.seat_normal = Vector3::UnitZ();
  g.rim_axis = -Vector3(std::sin(tilt), 0, std::cos(tilt));
  g.rim_center = Vector3(offset, 0, contact ? 0.0 : 2.0);
  g.contact_points = contact ? 4 : 0;
  g.contact_impulse = contact ? 10.0 : 0.0;
  g.sea_pressure = kSea;
  g.water_density = kRho;
  return g;
}

// Runs the monitor for `seconds` with fixed geometry; returns the time reached.
double Simulate(MatingMonitor* m, double t, double seconds, const MatingGeometry& g) {
  const int n = int(std::lround(seconds / kDt));
  for (int i = 0; i < n; ++i) {
    t += kDt;
    m->Update(t, kDt, g);
  }
  return t;
}

TEST(RimGap, IsTheTiltLiftAveragedAroundTheRim) {
  // Without a gasket the mean of R sinθ (1 + cos φ) over φ is R sinθ.
  EXPECT_NEAR(MeanRimGap(0.7, 0.1, 0, 0, 0), 0.7 * std::sin(0.1), 1e-12);
  // A gasket that takes up more than the largest local gap seals completely.
  EXPECT_DOUBLE_EQ(MeanRimGap(0.7, 0.001, 0.01, 0, 0), 0.0);
  // Imposed and residual gaps add everywhere.
  EXPECT_NEAR(MeanRimGap(0.7, 0, 0.004, 0.05, 1e-5), 0.05001, 1e-12);
  // A level rim lifted h off its seat stands h off it all round, less the gasket's take-up.
  EXPECT_NEAR(MeanRimGap(0.7, 0, 0.01, 0, 0, 0.03), 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(MeanRimGap(0.7, 0, 0.01, 0, 0, 0.008), 0.0);
}

// A monitor taken to SEALED on a level seat with the rim resting at height 0.
double Seal(MatingMonitor* m) {
  double t = Simulate(m, 0, 5.0, Resting(0, 0));
  EXPECT_TRUE(m->RequestDewater(t));
  t = Simulate(m, t, 100.0, Resting(0, 0));
  EXPECT_EQ(m->phase(), MatingPhase::kSealed);
  return t;
}

TEST(MatingMonitor, SeatMovingAwayReleasesTheHoldDownWithinTheContactLossTime) {
  // The submarine drops away at 0.2 m/s: the rim is off the seat, rising above it. The gap opens
  // with the lift, the skirt refills through it, and once the rim has had no contact for the
  // contact-loss time the seal is lost whatever is left: no hold-down after that, ever.
  MatingSettings s;
  s.automatic = false;
  MatingMonitor m(s);
  double t = Seal(&m);
  ASSERT_GT(m.HoldDownForce(), 2e6);
  const double t_off = t;
  double t_zero = -1;
  for (int i = 1; t - t_off < 3.0; ++i) {
    MatingGeometry g = Resting(0, 0);
    g.rim_center.z() = 0.2 * i * kDt;
    g.contact_points = 0;
    g.contact_impulse = 0;
    t += kDt;
    m.Update(t, kDt, g);
    if (t_zero < 0 && m.HoldDownForce() == 0) t_zero = t;
    if (t_zero >= 0) {
      ASSERT_EQ(m.HoldDownForce(), 0.0) << "t " << t - t_off;
    }
  }
  ASSERT_GE(t_zero, 0);
  EXPECT_LE(t_zero - t_off, s.contact_loss_time + kDt);
  EXPECT_TRUE(m.failed());
  EXPECT_NE(m.failure().find("seal lost"), std::string_view::npos) << m.failure();
  // Refilled through the gap first (then RELEASED) or lost for want of contact (then FREE).
  EXPECT_TRUE(m.phase() == MatingPhase::kFree || m.phase() == MatingPhase::kReleased)
      << MatingPhaseName(m.phase());
}

TEST(MatingMonitor, RimLiftedWithContactElsewhereLeaksTheSealAway) {
  // Touching somewhere (a skid) does not seal a rim lifted 3 cm: the 2 cm gap past the gasket
  // leaks C_d·2πR·gap·√(2ΔP/ρ), 5.6 m³/s here; the skirt refills, ΔP collapses through the
  // orifice law, and the hold-down is gone within a few times V/Q.
  MatingSettings s;
  s.automatic = false;
  MatingMonitor m(s);
  double t = Seal(&m);
  const double t_lift = t;
  MatingGeometry lifted = Resting(0, 0);
  lifted.rim_center.z() = 0.03;
  const double q =
      OrificeFlow(s.skirt.discharge_coefficient,
                  2 * M_PI * s.skirt.rim_radius * (0.02 + s.skirt.residual_gap), kSea, kRho);
  while (m.HoldDownForce() > 0 && t - t_lift < 10.0) t = Simulate(&m, t, kDt, lifted);
  EXPECT_NEAR(m.lift(), 0.03, 1e-12);
  EXPECT_NEAR(m.seal().mean_gap, 0.02 + s.skirt.residual_gap, 1e-9);
  EXPECT_EQ(m.HoldDownForce(), 0.0);
  EXPECT_LT(t - t_lift, 2 * s.skirt.volume / q + 2 * kDt);
  EXPECT_TRUE(m.failed());
  EXPECT_NE(m.failure().find("seal lost"), std::string_view::npos) << m.failure();
}

TEST(SkirtHoldDown, PushesOnlyThroughAContactAndCarriesTheDrySkirtsBuoyancy) {
  // Without a contact to return it, ΔP·A would be work from nothing: none is applied. The dry
  // skirt's buoyancy ρ V_dry g acts whatever the contact, upward, at the skirt's centroid; on the
  // seat it is part of the seal's pressure force and goes through the contact with ΔP·A.
  MatingSettings s;
  s.automatic = false;
  MatingMonitor m(s);
  double t = Seal(&m);
  const Water water(WaterSettings{}, Vector3(0, 0, -9.80665));
  VehicleState state;
  state.R_WS = water.ned().R_WN();  // level: S is NED
  const Vector3 rim(0, 0, 1.5), axis(0, 0, 1);
  SkirtHoldDown hold(m, rim, axis, Vector3(1, 0, 0), Vector3(-1, 0, 0));
  auto step = [&]() {
    EffectorOutput out;
    out.point_masses.reserve(4);
    hold.Step(EffectorContext{kDt, state, water}, &out);
    return out;
  };
  EffectorOutput touching = step();
  const double buoyancy = water.density() * 9.80665 * s.skirt.volume;
  // Net ΔP·A − ρgV_dry onto the seat (+z in S), nothing as an ordinary force.
  EXPECT_NEAR(touching.contact_wrench.force.z(), m.PressureForce() - buoyancy,
              1e-6 * m.PressureForce());
  EXPECT_EQ(touching.wrench.force.norm(), 0.0);
  // The rim leaves the seat: the pressure is still there for now, the push is not.
  MatingGeometry off = Resting(0, 0);
  off.contact_points = 0;
  m.Update(t + kDt, kDt, off);
  ASSERT_GT(m.PressureForce(), 2e6);
  EffectorOutput lifted = step();
  EXPECT_EQ(lifted.contact_wrench.force.norm(), 0.0);
  EXPECT_NEAR(lifted.wrench.force.z(), -buoyancy, 1e-9 * buoyancy);
}

TEST(RimOverhang, IsTheArcOfTheRimBeyondTheSeatEdge) {
  // Centred and smaller than the face: all on it; unbounded face: never over an edge.
  EXPECT_EQ(RimOverhang(0.675, 0.0, 0.85), 0.0);
  EXPECT_EQ(RimOverhang(0.675, 0.5, 0.0), 0.0);
  // Just inside: the rim's far point at S − ε.
  EXPECT_EQ(RimOverhang(0.675, 0.85 - 0.675 - 1e-9, 0.85), 0.0);
  // Where S² = d² + R², the rim crosses the edge at φ = ±90°: exactly half is beyond it.
  const double d = 0.5, R = 0.675;
  EXPECT_NEAR(RimOverhang(R, d, std::sqrt(d * d + R * R)), 0.5, 1e-12);
  // Wholly off the face, and a rim larger than a face it is centred on.
  EXPECT_EQ(RimOverhang(R, 0.85 + R + 0.01, 0.85), 1.0);
  EXPECT_EQ(RimOverhang(1.0, 0.0, 0.85), 1.0);
  // Against sampled points of the circle, at the half-on-the-edge case's offset.
  int beyond = 0;
  constexpr int kSamples = 100000;
  for (int i = 0; i < kSamples; ++i) {
    const double phi = 2 * M_PI * (i + 0.5) / kSamples;
    beyond += std::hypot(0.506 + R * std::cos(phi), R * std::sin(phi)) > 0.85;
  }
  EXPECT_NEAR(RimOverhang(R, 0.506, 0.85), double(beyond) / kSamples, 1e-4);
}

TEST(OrificeFlow, FollowsTorricelli) {
  // Q = C_d A √(2ΔP/ρ); quadrupling ΔP doubles the flow.
  EXPECT_NEAR(OrificeFlow(0.61, 0.01, 1e5, 1000), 0.61 * 0.01 * std::sqrt(200.0), 1e-12);
  EXPECT_NEAR(OrificeFlow(0.61, 0.01, 4e5, 1000), 2 * OrificeFlow(0.61, 0.01, 1e5, 1000), 1e-12);
  EXPECT_EQ(OrificeFlow(0.61, 0.01, -5, 1000), 0.0);
}

TEST(MatingMonitor, AlignedSkirtGoesThroughEveryPhaseInOrder) {
  MatingSettings s;
  s.rescuees = 3;
  MatingMonitor m(s);
  double t = Simulate(&m, 0, 1.0, Resting(0, 0, false));
  EXPECT_EQ(m.phase(), MatingPhase::kFree);
  t = Simulate(&m, t, 600.0, Resting(0.001, 0.01));
  EXPECT_EQ(m.phase(), MatingPhase::kReleased);
  EXPECT_FALSE(m.failed());
  EXPECT_EQ(m.rescuees_aboard(), 3);
  // Phases entered in order, each after the previous one.
  for (int p = 1; p < kMatingPhaseCount; ++p) {
    EXPECT_GT(m.phase_time(MatingPhase(p)), m.phase_time(MatingPhase(p - 1)))
        << MatingPhaseName(MatingPhase(p));
  }
  // SEATED after the hold time.
  EXPECT_NEAR(m.phase_time(MatingPhase::kSeated) - m.phase_time(MatingPhase::kContact),
              s.seat_hold_time, 2 * kDt);
  // Every transition is logged with a reason.
  ASSERT_GE(m.events().size(), 7u);
  for (const MatingEvent& e : m.events()) EXPECT_FALSE(e.Reason().empty());
}

TEST(MatingMonitor, DewateringTakesTheSkirtVolumeOverThePumpRate) {
  MatingSettings s;
  MatingMonitor m(s);
  Simulate(&m, 0, 200.0, Resting(0, 0));
  const double dewater =
      m.phase_time(MatingPhase::kSealed) - m.phase_time(MatingPhase::kDewatering);
  // The pressure lag takes about ln(1000) τ; then the level falls at Q_pump − Q_leak, with the
  // residual-gap leak from the orifice law.
  const double area = 2 * M_PI * s.skirt.rim_radius * s.skirt.residual_gap;
  const double leak = OrificeFlow(s.skirt.discharge_coefficient, area, kSea, kRho);
  const double expected =
      std::log(1000.0) * s.skirt.pump_time_constant + s.skirt.volume / (s.skirt.pump_rate - leak);
  EXPECT_NEAR(dewater, expected, 0.5);
}

TEST(MatingMonitor, SealedSkirtHoldsDownWithSeaPressureTimesArea) {
  MatingSettings s;
  s.automatic = false;
  MatingMonitor m(s);
  double t = Simulate(&m, 0, 5.0, Resting(0, 0));
  ASSERT_EQ(m.phase(), MatingPhase::kSeated);
  EXPECT_EQ(m.HoldDownForce(), 0.0);
  ASSERT_TRUE(m.RequestDewater(t));
  Simulate(&m, t, 100.0, Resting(0, 0));
  ASSERT_EQ(m.phase(), MatingPhase::kSealed);
  // ΔP·A less the dry skirt's buoyancy ρgV (12 kN of 2.1 MN here).
  const double area = M_PI * s.skirt.rim_radius * s.skirt.rim_radius;
  const double net = kSea * area - kRho * 9.80665 * s.skirt.volume;
  EXPECT_NEAR(m.HoldDownForce(), net, 1e-3 * net);
  EXPECT_NEAR(m.PressureForce() - m.HoldDownForce(), kRho * 9.80665 * s.skirt.volume, 1.0);
  // At 150 m that is about 2.1 MN: more than five times the DSRV's weight.
  EXPECT_GT(m.HoldDownForce(), 2e6);
}

TEST(MatingMonitor, FiveCentimetreGapCannotBeDewateredAndSaysWhy) {
  MatingSettings s;
  s.imposed_gap = 0.05;
  MatingMonitor m(s);
  Simulate(&m, 0, 120.0, Resting(0, 0));
  EXPECT_LT(m.phase_time(MatingPhase::kSealed), 0);
  EXPECT_TRUE(m.failed());
  EXPECT_NE(m.failure().find("cannot dewater"), std::string_view::npos);
  EXPECT_NE(m.failure().find("50.0 mm"), std::string_view::npos) << m.failure();
  // The pressure the pump reached is what the orifice law allows through the gap.
  const double area = 2 * M_PI * s.skirt.rim_radius * (0.05 + s.skirt.residual_gap);
  const double ca = s.skirt.discharge_coefficient * area;
  const double dp_eq = 0.5 * kRho * std::pow(s.skirt.pump_rate / ca, 2);
  EXPECT_LT(dp_eq, 1e-3 * kSea);
}

TEST(MatingMonitor, TenDegreeTiltIsNeverSeatedAndSaysWhyItCannotDewater) {
  MatingSettings s;
  MatingMonitor m(s);
  const double tilt = 10 * M_PI / 180;
  Simulate(&m, 0, s.seat_timeout + 5, Resting(tilt, 0));
  EXPECT_EQ(m.phase(), MatingPhase::kContact);
  EXPECT_TRUE(m.failed());
  EXPECT_NE(m.failure().find("cannot dewater"), std::string_view::npos);
  EXPECT_NE(m.failure().find("tilt 10.0 deg"), std::string_view::npos) << m.failure();
}

TEST(MatingMonitor, TiltWithinToleranceButLeakyStillFailsToDewater) {
  // Let a tilted rim count as seated: the leak through the wedge-shaped gap defeats the pump.
  MatingSettings s;
  s.tilt_tolerance = 12 * M_PI / 180;
  MatingMonitor m(s);
  Simulate(&m, 0, 60.0, Resting(10 * M_PI / 180, 0));
  EXPECT_GE(m.phase_time(MatingPhase::kDewatering), 0);
  EXPECT_LT(m.phase_time(MatingPhase::kSealed), 0);
  EXPECT_TRUE(m.failed());
  EXPECT_NE(m.failure().find("leaks"), std::string_view::npos) << m.failure();
}

TEST(MatingMonitor, LandingFasterThanThreeTenthsMetrePerSecondIsHard) {
  for (double speed : {0.2, 0.5}) {
    MatingSettings s;
    MatingMonitor m(s);
    MatingGeometry approach = Resting(0, 0, false);
    approach.rim_velocity = Vector3(0, 0, -speed);
    double t = Simulate(&m, 0, 0.5, approach);
    MatingGeometry touch = Resting(0, 0);
    touch.contact_impulse = 1234.0;
    t = Simulate(&m, t, kDt, touch);
    EXPECT_TRUE(m.landed());
    EXPECT_NEAR(m.landing_speed(), speed, 1e-12);
    EXPECT_EQ(m.hard_landing(), speed > 0.3) << speed;
    EXPECT_DOUBLE_EQ(m.landing_impulse(), 1234.0);
    if (speed > 0.3) {
      EXPECT_NE(m.events().back().Reason().find("HARD LANDING"), std::string_view::npos);
    }
  }
}

TEST(MatingMonitor, ContactLostGoesBackToFree) {
  MatingMonitor m(MatingSettings{});
  double t = Simulate(&m, 0, 0.5, Resting(0, 0));
  ASSERT_EQ(m.phase(), MatingPhase::kContact);
  Simulate(&m, t, 1.0, Resting(0, 0, false));
  EXPECT_EQ(m.phase(), MatingPhase::kFree);
}

TEST(MatingMonitor, OffsetBeyondToleranceIsNotSeated) {
  MatingSettings s;
  MatingMonitor m(s);
  Simulate(&m, 0, 10.0, Resting(0, 0.2));
  EXPECT_EQ(m.phase(), MatingPhase::kContact);
  EXPECT_NEAR(m.offset(), 0.2, 1e-12);
}

TEST(MatingMonitor, FloodingEqualisesAndReleasesTheHoldDown) {
  MatingSettings s;
  s.automatic = false;
  MatingMonitor m(s);
  double t = Simulate(&m, 0, 5.0, Resting(0, 0));
  m.RequestDewater(t);
  t = Simulate(&m, t, 100.0, Resting(0, 0));
  ASSERT_EQ(m.phase(), MatingPhase::kSealed);
  EXPECT_FALSE(m.RequestDewater(t));  // refused, and logged
  ASSERT_TRUE(m.RequestFlood(t));
  const double t_flood = t;
  t = Simulate(&m, t, 150.0, Resting(0, 0));
  EXPECT_EQ(m.phase(), MatingPhase::kReleased);
  EXPECT_EQ(m.HoldDownForce(), 0.0);
  // The flood valve and the residual rim gap fill the air pocket, each at C_d A √(2ΔP/ρ).
  const double gap_area = 2 * M_PI * s.skirt.rim_radius * s.skirt.residual_gap;
  const double q =
      OrificeFlow(s.skirt.discharge_coefficient, s.skirt.flood_valve_area + gap_area, kSea, kRho);
  EXPECT_NEAR(m.phase_time(MatingPhase::kReleased) - t_flood, s.skirt.volume / q, 0.1);
}

TEST(MatingMonitor, RejectsNonsenseSettings) {
  MatingSettings s;
  s.skirt.rim_radius = 0;
  EXPECT_THROW(MatingMonitor{s}, std::invalid_argument);
  s = MatingSettings{};
  s.imposed_gap = -1;
  EXPECT_THROW(MatingMonitor{s}, std::invalid_argument);
}

}  // namespace
}  // namespace avalon
