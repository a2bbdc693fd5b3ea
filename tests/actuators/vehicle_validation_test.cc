// The three vehicle files against published data (docs/references.md): REMUS 100 (Prestero 2001),
// NPS AUV II (Healey & Lienard 1993) and the DSRV (its documented performance). The same action
// and actuator code drive all three.
#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>

#include <gtest/gtest.h>

#include "avalon/actuators/ballast.h"
#include "avalon/actuators/propulsor.h"
#include "avalon/actuators/thruster.h"
#include "avalon/actuators/trim.h"
#include "avalon/added_mass.h"
#include "avalon/docking/manoeuvres.h"
#include "avalon/docking/vehicle_rig.h"
#include "avalon/hull.h"
#include "avalon/vehicle.h"
#include "avalon/vehicle_file.h"

namespace avalon {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kDeg = kPi / 180.0;
const std::string kVehicles = AVALON_ASSETS_DIR "/vehicles/";

double Coefficient(const VehicleModel& model, const std::string& name) {
  for (const HydroTerm& t : model.terms)
    if (t.name == name) return t.coefficient;
  ADD_FAILURE() << "no term " << name;
  return 0;
}

// ---------------------------------------------------------------------------------------------
// REMUS 100 (Prestero 2001).

// Prestero's field runs were trimmed and under depth and heading control; with the published
// B − W = 9 N at the CB the model cannot be trimmed by its ±13.6° planes, and with fixed fins it is
// unstable in pitch and yaw (its linear Nr = Nur·u is small). So the run is trimmed neutral and
// held straight by a pitch and heading autopilot on the planes.
ManoeuvreSettings RemusRun() {
  ManoeuvreSettings s;
  s.vehicle_file = kVehicles + "remus100.toml";
  s.water_density = 1030;  // Prestero Table 2.7
  s.initial_speed = 1.5;
  s.approach_time = 40;
  s.max_time = 60;
  s.trim_neutral = true;
  s.pitch_hold_gain = 1.0;
  s.pitch_rate_hold_gain = 0.5;
  s.heading_hold_gain = 1.0;
  s.heading_rate_hold_gain = 0.5;
  return s;
}

TEST(Remus100, ReachesPrestero154MetresPerSecondAndMinus53DegreesRollAtNominalThrust) {
  const StraightLineResult r = RunStraightLine(RemusRun());
  RecordProperty("speed_m_per_s", std::to_string(r.speed));
  RecordProperty("roll_deg", std::to_string(r.roll / kDeg));
  // Xprop = −Xu|u| u² ⇒ u = √(3.86/1.62) = 1.5436 m/s (Table 8.1: 1.54).
  EXPECT_NEAR(r.surge, std::sqrt(3.86 / 1.62), 0.01 * 1.5436);
  // Kprop = z_g W sin φ ⇒ φ = −asin(0.543/(0.0196·299)) = −5.32° (measured −5.3°, §4.6).
  EXPECT_NEAR(r.roll / kDeg, -5.3, 0.6);
  EXPECT_LT(r.speed_change, 0.01);
}

TEST(Remus100, FourDegreeRudderTurnsAtAboutTenDegreesPerSecond) {
  const TurningCircleResult t = RunTurningCircle(RemusRun(), 4 * kDeg);
  RecordProperty("yaw_rate_deg_per_s", std::to_string(t.steady_turn_rate / kDeg));
  // Prestero §7.5.1/§8.3: δr ≈ 4° gives r ≈ 10°/s; a positive rudder turns to port (r < 0).
  EXPECT_LT(t.steady_turn_rate, 0);
  EXPECT_NEAR(std::abs(t.steady_turn_rate) / kDeg, 10.0, 2.0);
}

TEST(Remus100, CoefficientsKeepPresteroMunkAndSymmetryIdentities) {
  const VehicleModel m = LoadVehicleModel(kVehicles + "remus100.toml");
  const Matrix6& A = m.added_mass.matrix;  // M_A = −[X_u̇ ...]
  const double Xud = -A(0, 0), Yvd = -A(1, 1), Zwd = -A(2, 2), Yrd = -A(1, 5), Zqd = -A(2, 4);
  const double Mqd = -A(4, 4), Kpd_unadjusted = -0.0141;
  // Added-mass cross terms, Prestero eq. 4.22–4.26 (to the table's 3 figures).
  EXPECT_NEAR(Coefficient(m, "Xwq"), Zwd, 0.05);
  EXPECT_NEAR(Coefficient(m, "Xqq"), Zqd, 0.005);
  EXPECT_NEAR(Coefficient(m, "Xvr"), -Yvd, 0.05);
  EXPECT_NEAR(Coefficient(m, "Xrr"), -Yrd, 0.005);
  EXPECT_NEAR(Coefficient(m, "Ywp"), -Zwd, 0.05);
  EXPECT_NEAR(Coefficient(m, "Ypq"), -Zqd, 0.005);
  EXPECT_NEAR(Coefficient(m, "Zvp"), Yvd, 0.05);
  EXPECT_NEAR(Coefficient(m, "Zrp"), Yrd, 0.005);
  EXPECT_NEAR(Coefficient(m, "Mvp"), -Yrd, 0.005);
  EXPECT_NEAR(Coefficient(m, "Nwp"), Zqd, 0.005);
  // Mrp = Kṗ − Nṙ and Npq = −(Kṗ − Mq̇) hold with the UNADJUSTED Kṗ (Table 4.3), not the ×5 one
  // in the file: one of the thesis's inconsistencies.
  EXPECT_NEAR(Coefficient(m, "Mrp"), Kpd_unadjusted - (-A(5, 5)), 0.01);
  EXPECT_NEAR(Coefficient(m, "Npq"), -(Kpd_unadjusted - Mqd), 0.01);
  // Munk moments: Muwa = −(Zẇ − Xu̇) = +34.6, Nuva = −(Xu̇ − Yv̇) = −34.6 (destabilising), plus body
  // lift (∓4.47) and fin lift (∓6.15).
  EXPECT_NEAR(Coefficient(m, "Muw"), -(Zwd - Xud) - 4.47 - 6.15, 0.05);
  EXPECT_NEAR(Coefficient(m, "Nuv"), -(Xud - Yvd) + 4.47 + 6.15, 0.05);
  // Port-starboard / up-down symmetry of a body of revolution with cruciform fins.
  EXPECT_EQ(Coefficient(m, "Yuv"), Coefficient(m, "Zuw"));
  EXPECT_EQ(Coefficient(m, "Yuudr"), -Coefficient(m, "Zuuds"));
  EXPECT_EQ(Coefficient(m, "Nuudr"), Coefficient(m, "Muuds"));
  EXPECT_EQ(Coefficient(m, "Nuv"), -Coefficient(m, "Muw"));
  EXPECT_EQ(Coefficient(m, "Nur"), Coefficient(m, "Muq"));
  EXPECT_EQ(Coefficient(m, "Yur"), -Coefficient(m, "Zuq"));
  EXPECT_EQ(Coefficient(m, "Nv|v|"), -Coefficient(m, "Mw|w|"));
  EXPECT_EQ(A, A.transpose());
  // Fin-lift lever arms are exact: Nuuδr/Yuuδr = x_fin = −0.638 (Table A.5).
  EXPECT_NEAR(Coefficient(m, "Nuudr") / Coefficient(m, "Yuudr"), -0.638, 0.001);
  // Known inconsistency, kept as published: Yv|v| got Table 8.2's ×10, Zw|w| did not.
  EXPECT_EQ(Coefficient(m, "Yv|v|"), 10 * Coefficient(m, "Zw|w|"));
}

TEST(Remus100, AxialAddedMassMatchesLambForItsLengthToDiameter) {
  // docs/references.md §5: Xu̇ = −k₁(L/D)·ρ(4/3)π(l/2)(d/2)², l = 1.33 m, d = 0.191 m, ρ = 1030.
  const Matrix6 spheroid = ProlateSpheroidAddedMass(1.33, 0.191, 1030.0);
  const VehicleModel m = LoadVehicleModel(kVehicles + "remus100.toml");
  EXPECT_NEAR(m.added_mass.matrix(0, 0), spheroid(0, 0), 0.02 * spheroid(0, 0));  // 0.930 vs 0.939
}

// The linearised depth plane of Prestero Ch. 9 (Table 9.3's linear coefficients at U = 1.54 m/s)
// as a vehicle file, and its equations (eq. 9.34–9.36) as the oracle:
//   [m − Zẇ, −Zq̇; −Mẇ, Iyy − Mq̇] [ẇ; q̇] = [Zw w + (Zq + mU) q + Zδ δs; Mw w + Mq q + Mθ θ + Mδ δs].
// The test takes the numerical Jacobian of the action's dynamics (central differences over one
// short substep) and compares it entry by entry with the matrices built from the table.
constexpr char kRemusDepthPlane[] = R"(
[vehicle]
name = "REMUS 100 depth plane, Prestero 2001 Table 9.3"
[mass]
mass = 30.48
center_of_gravity = [0.0, 0.0, 0.0196]
inertia = [0.177, 3.45, 3.45]
inertia_about = "origin"
[hydrostatics]
displaced_volume = 0.0304822
[added_mass]
coriolis = false
[coefficients]
Xudot = -0.930
Yvdot = -35.5
Zwdot = -35.5
Zqdot = -1.93
Mwdot = -1.93
Mqdot = -4.88
Nrdot = -4.88
Kpdot = -0.0704
Xu = -13.5
Zw = -66.6
Zq = -9.67
Zds = -50.6
Mw = 30.7
Mq = -6.87
Mds = -34.6
)";

TEST(RemusDepthPlane, NumericalJacobianMatchesPresteroLinearModel) {
  const double U = 1.54, m = 30.48;
  VehicleRigSettings rs;
  rs.water.density = 1030;
  VehicleRig rig(Vehicle{ParseVehicleModel(kRemusDepthPlane, "depth_plane"), {}, {}, {}}, rs);
  // Substep and perturbation sizes: small enough for the linearly implicit step's O(dt) error,
  // large enough that single-precision velocities resolve the change.
  constexpr bool kFloat = std::is_same_v<btScalar, float>;
  const double dt = kFloat ? 2e-3 : 1e-4;
  const double h = kFloat ? 0.02 : 0.005;
  // ν̇ for a state (w, q, θ, δs) about straight and level at U.
  auto rates = [&](double w, double q, double theta, double ds) {
    rig.SetPose(Vector3(0, 0, 50), EulerAngles{0, theta, 0});
    Vector6 nu = Vector6::Zero();
    nu << U, 0, w, 0, q, 0;
    rig.SetVelocity(nu);
    rig.action().SetControl(kSternPlane, ds);
    // The first substep starts from a velocity set by hand, which Bullet rotates with the body
    // before the action reads it; from then on the action hands Bullet velocities that read back
    // exactly. So difference the second substep.
    rig.Step(dt);
    const Vector6 before = rig.state().nu;
    rig.Step(dt);
    return Vector6((rig.state().nu - before) / dt);
  };
  Eigen::Matrix<double, 2, 4> jacobian;
  for (int j = 0; j < 4; ++j) {
    double plus[4] = {0, 0, 0, 0}, minus[4] = {0, 0, 0, 0};
    plus[j] = h;
    minus[j] = -h;
    const Vector6 d = (rates(plus[0], plus[1], plus[2], plus[3]) -
                       rates(minus[0], minus[1], minus[2], minus[3])) /
                      (2 * h);
    jacobian(0, j) = d(kHeave);
    jacobian(1, j) = d(kPitch);
  }
  Eigen::Matrix2d M;
  M << m + 35.5, 1.93, 1.93, 3.45 + 4.88;
  Eigen::Matrix<double, 2, 4> F;
  // Columns w, q, θ, δs (Table 9.3; Z_θ = 0 level, M_θ = −5.77).
  F << -66.6, -9.67 + m * U, 0.0, -50.6, 30.7, -6.87, -5.77, -34.6;
  const Eigen::Matrix<double, 2, 4> expected = M.inverse() * F;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 4; ++j) {
      if (std::abs(expected(i, j)) < 0.05) {
        EXPECT_NEAR(jacobian(i, j), expected(i, j), 0.01) << "entry " << i << "," << j;
      } else {
        EXPECT_NEAR(jacobian(i, j), expected(i, j), 0.05 * std::abs(expected(i, j)))
            << "entry " << i << "," << j;
      }
    }
  }
  // The published 3-state model (eq. 9.40) ignores the w coupling. Its δs entry, −4.16, holds
  // within 5 % here too; its θ entry, −0.69, within 6 %: Table 9.3's M_θ = −5.77 is itself 1.6 %
  // below −z_g W = −5.86 from Tables 2.3 and 2.5, which the simulation uses.
  EXPECT_NEAR(jacobian(1, 2), -0.69, 0.06 * 0.69);
  EXPECT_NEAR(jacobian(1, 3), -4.16, 0.05 * 4.16);
}

// ---------------------------------------------------------------------------------------------
// NPS AUV II (Healey & Lienard 1993).

ManoeuvreSettings NpsRun() {
  ManoeuvreSettings s;
  s.vehicle_file = kVehicles + "nps_auv2.toml";
  s.initial_speed = 1.8;
  s.approach_time = 100;
  s.max_time = 300;
  return s;
}

TEST(NpsAuv2, StraightLineAt1500RpmIsTheSelfPropulsionPoint) {
  const StraightLineResult r = RunStraightLine(NpsRun());
  RecordProperty("speed_m_per_s", std::to_string(r.speed));
  // Thrust and resistance balance where η_p = 0.012 n_p / u = 1: u = 0.012·1500·2π/60 = 1.885 m/s.
  EXPECT_NEAR(r.surge, 0.012 * 1500 * 2 * kPi / 60, 0.01 * 1.885);
  EXPECT_NEAR(r.pitch, 0, 0.5 * kDeg);
  EXPECT_NEAR(r.roll, 0, 0.5 * kDeg);
}

TEST(NpsAuv2, TurningCirclesAt10And20DegreesAreReportedAndStable) {
  const TurningCircleResult t10 = RunTurningCircle(NpsRun(), 10 * kDeg);
  const TurningCircleResult t20 = RunTurningCircle(NpsRun(), 20 * kDeg);
  for (const TurningCircleResult* t : {&t10, &t20}) {
    const std::string p = t == &t10 ? "rudder10_" : "rudder20_";
    RecordProperty(p + "advance_m", std::to_string(t->advance));
    RecordProperty(p + "transfer_m", std::to_string(t->transfer));
    RecordProperty(p + "tactical_diameter_m", std::to_string(t->tactical_diameter));
    RecordProperty(p + "turn_rate_deg_per_s", std::to_string(t->steady_turn_rate / kDeg));
    EXPECT_TRUE(t->reached_180);
    EXPECT_LT(t->steady_turn_rate, 0);  // positive rudder: to port
    EXPECT_LT(std::abs(t->steady_roll), 10 * kDeg);
    EXPECT_GT(t->steady_speed, 0.5);  // speed lost in the turn, not all of it
    EXPECT_GT(t->advance, t->transfer);
  }
  // More rudder, a tighter circle.
  EXPECT_LT(t20.tactical_diameter, t10.tactical_diameter);
  EXPECT_GT(std::abs(t20.steady_turn_rate), std::abs(t10.steady_turn_rate));
}

TEST(NpsAuv2, TwentyTwentyZigZagIsReportedAndStable) {
  const ZigZagResult z = RunHorizontalZigZag(NpsRun(), 20 * kDeg, 20 * kDeg, 4);
  for (size_t i = 0; i < z.overshoots.size(); ++i)
    RecordProperty("overshoot_" + std::to_string(i + 1) + "_deg",
                   std::to_string(z.overshoots[i] / kDeg));
  EXPECT_TRUE(z.stable);
  ASSERT_EQ(z.overshoots.size(), 4u);
  for (double o : z.overshoots) {
    EXPECT_GT(o, 0);
    EXPECT_LT(o, 20 * kDeg);
  }
}

TEST(NpsAuv2, TurningCircleIsTheSameAtAnyHeadingAndSubstep) {
  // Drake's check (the scene turned about the vertical) and Jolt's (the substep changed): the
  // figures are properties of the vehicle, not of the world frame or the step.
  ManoeuvreSettings base = NpsRun();
  base.max_time = 150;
  const TurningCircleResult reference = RunTurningCircle(base, 20 * kDeg);
  ManoeuvreSettings turned = base;
  turned.heading = 2.0;
  ManoeuvreSettings fine = base;
  fine.time_step = base.time_step / 2;
  ManoeuvreSettings coarse = base;
  coarse.time_step = base.time_step * 2;
  // Float Bullet stores the pose in single precision: the turned run differs by rounding only.
  const double tolerance = std::is_same_v<btScalar, float> ? 0.05 : 0.01;  // [m]
  const TurningCircleResult at_heading = RunTurningCircle(turned, 20 * kDeg);
  EXPECT_NEAR(at_heading.tactical_diameter, reference.tactical_diameter, tolerance);
  EXPECT_NEAR(at_heading.advance, reference.advance, tolerance);
  EXPECT_NEAR(at_heading.steady_turn_rate, reference.steady_turn_rate, 1e-4);
  for (const ManoeuvreSettings* s : {&fine, &coarse}) {
    const TurningCircleResult r = RunTurningCircle(*s, 20 * kDeg);
    // The turn is resolved at the substep, so 90° and 180° are found to within U·dt; the
    // integration itself is first order in dt.
    EXPECT_NEAR(r.tactical_diameter, reference.tactical_diameter,
                0.02 * reference.tactical_diameter);
    EXPECT_NEAR(r.steady_turn_rate, reference.steady_turn_rate,
                0.02 * std::abs(reference.steady_turn_rate));
  }
}

// ---------------------------------------------------------------------------------------------
// DSRV (derived model; the checks are its documented performance and physical invariants).

// The vectored DSRV is unstable in yaw and pitch with its shroud held straight (the Munk moment of
// a finless 15 m hull); it runs with a heading and pitch hold on the shroud.
ManoeuvreSettings DsrvRun(const std::string& configuration = "") {
  ManoeuvreSettings s;
  s.vehicle_file = kVehicles + "dsrv.toml";
  s.configuration = configuration;
  s.initial_speed = 1.8;
  s.approach_time = 200;
  s.max_time = 300;
  s.pitch_hold_gain = 1;
  s.pitch_rate_hold_gain = 10;
  s.heading_hold_gain = 1;
  s.heading_rate_hold_gain = 10;
  return s;
}

constexpr double kDsrvTopSpeed = 4 * 1852.0 / 3600.0;  // 4 kn, docs/references.md §3.1

TEST(Dsrv, ReachesItsDocumentedTopSpeedAtFullPropulsorPower) {
  for (const std::string configuration : {"vectored", "planes"}) {
    const StraightLineResult r = RunStraightLine(DsrvRun(configuration));
    RecordProperty(configuration + "_speed_m_per_s", std::to_string(r.speed));
    EXPECT_NEAR(r.speed, kDsrvTopSpeed, 0.02 * kDsrvTopSpeed) << configuration;
    EXPECT_LT(r.speed_change, 0.01) << configuration;
  }
  // The shaft power at that point is the documented 15 shp.
  Vehicle v = LoadVehicle(kVehicles + "dsrv.toml");
  VehicleRig rig(std::move(v));
  Vector6 nu = Vector6::Zero();
  nu(0) = kDsrvTopSpeed;
  rig.SetVelocity(nu);
  auto& propulsor = rig.vehicle().Get<VectoredPropulsor>("propulsor");
  propulsor.SetRpm(202.26);
  rig.Run(20, 0.01);
  EXPECT_NEAR(propulsor.thruster().power(), 15 * 745.7, 0.02 * 15 * 745.7);
}

TEST(Dsrv, HoversOnItsVerticalThrusters) {
  VehicleRig rig(LoadVehicle(kVehicles + "dsrv.toml"));
  AttachedVehicle& v = rig.vehicle();
  // 200 kg heavier than neutral; a depth hold on the two vertical thrusters (each lifts F/2, at
  // rpm = 60 √(F/2 / (ρD⁴K_T))) must settle on Archimedes' answer: F = 200 kg · g.
  auto& ballast = v.Get<BallastTank>("ballast");
  ballast.SetVolume(ballast.volume() + 200.0 / 1025.0);
  auto& fwd = v.Get<Thruster>("fwd_vertical_thruster");
  auto& aft = v.Get<Thruster>("aft_vertical_thruster");
  const double depth0 = rig.state().depth;
  for (int i = 0; i < 18000; ++i) {
    const VehicleState& s = rig.state();
    const double lift =
        std::max(0.0, 2000.0 * (s.depth - depth0) + 20000.0 * s.nu(kHeave) + 200 * 9.81);
    const double rpm = 60 * std::sqrt(0.5 * lift / (1025 * std::pow(0.5, 4) * 0.4));
    fwd.SetRpm(rpm);
    aft.SetRpm(rpm);
    rig.Step(0.01);
  }
  EXPECT_NEAR(rig.state().depth, depth0, 0.05);
  EXPECT_NEAR(rig.state().attitude().pitch, 0, 0.5 * kDeg);
  EXPECT_NEAR(fwd.thrust() + aft.thrust(), 200 * 9.81, 0.01 * 200 * 9.81);
  EXPECT_LT(rig.state().nu.head<3>().norm(), 0.005);
  // The transverse pair, pushing opposite ways, turns it on the spot.
  v.Get<Thruster>("fwd_transverse_thruster").SetToggle(+1);
  v.Get<Thruster>("aft_transverse_thruster").SetToggle(-1);
  rig.Run(30, 0.01);
  EXPECT_GT(rig.state().nu(kYaw), 0.01);  // bow to starboard
  EXPECT_LT((rig.state().position_ned.head<2>()).norm(), 1.0);
}

TEST(Dsrv, TurnsAndDivesWithItsShroud) {
  const TurningCircleResult t = RunTurningCircle(DsrvRun(), 20 * kDeg);
  RecordProperty("turn_rate_deg_per_s", std::to_string(t.steady_turn_rate / kDeg));
  RecordProperty("tactical_diameter_m", std::to_string(t.tactical_diameter));
  EXPECT_TRUE(t.reached_180);
  EXPECT_LT(t.steady_turn_rate, 0);  // positive azimuth: bow to port
  EXPECT_LT(std::abs(t.depth_change), 2.0);
  EXPECT_LT(std::abs(t.steady_roll), 5 * kDeg);

  VehicleRig rig(LoadVehicle(kVehicles + "dsrv.toml"));
  auto& propulsor = rig.vehicle().Get<VectoredPropulsor>("propulsor");
  Vector6 nu = Vector6::Zero();
  nu(0) = 1.5;
  rig.SetVelocity(nu);
  propulsor.SetRpm(202.26);
  propulsor.SetElevation(10 * kDeg);  // tilt the thrust up: bow down
  rig.Run(20, 0.01);
  EXPECT_LT(rig.state().attitude().pitch, -2 * kDeg);
  EXPECT_GT(rig.state().depth, 50.5);
}

TEST(Dsrv, SurfacesWhenItPumpsOutItsBallastAndFloatsAtItsArchimedesDraft) {
  Vehicle vehicle = LoadVehicle(kVehicles + "dsrv.toml");
  const double volume = vehicle.model.hydrostatics.displaced_volume;
  const double radius = std::cbrt(3 * volume / (4 * kPi));
  const Vector3 center_B = vehicle.model.p_BoO_B();  // the CB is at O
  VehicleRigSettings rs;
  rs.position_ned = Vector3(0, 0, 30);
  VehicleRig rig(std::move(vehicle), rs);
  // A sphere of the same volume at the CB breaks the surface continuously.
  rig.action().SetHull(std::make_unique<SphereHull>(radius, center_B));
  auto& ballast = rig.vehicle().Get<BallastTank>("ballast");
  const double pumped = ballast.volume();
  ballast.StartPump();
  rig.Run(400, 0.01);
  EXPECT_EQ(ballast.volume(), 0.0);
  // Floating: the emerged cap holds the pumped-out water, πh²(3R − h)/3 = V_pumped; O sits R − h
  // below the surface.
  double h = 0.5;
  for (int i = 0; i < 50; ++i)
    h -= (kPi * h * h * (3 * radius - h) / 3 - pumped) / (kPi * (2 * radius * h - h * h));
  EXPECT_NEAR(rig.state().depth, radius - h, 0.1);
  EXPECT_LT(rig.state().nu.head<3>().norm(), 0.05);
}

// The DSRV at rest with one trim system commanded to the share that puts its CG under the CB at
// 45° (x_G = −z_G for trim, y_G = z_G for list; the vehicle rests with the CG–CB line vertical):
// the attitude it settles at is the one the first moments predict, the other angle stays level.
void ExpectTrimSystemHolds45Degrees(const std::string& name, int axis) {
  Vehicle vehicle = LoadVehicle(kVehicles + "dsrv.toml");
  VehicleRig rig(std::move(vehicle));
  auto& trim = rig.vehicle().Get<TrimSystem>(name);
  const auto& ballast = rig.vehicle().Get<BallastTank>("ballast");
  const VehicleModel& model = rig.action().model();
  // Total first moment of mass about the CB (O) for a share f of this system, the others as
  // they start.
  const double water = 1025 * ballast.volume();
  Vector3 fixed_moment =
      model.mass.mass * model.mass.center_of_gravity + water * ballast.settings().position;
  for (int i = 0; i < rig.action().effector_count(); ++i) {
    const auto* other = dynamic_cast<const TrimSystem*>(&rig.action().effector(i));
    if (other && other != &trim) fixed_moment += other->MassMoment();
  }
  const TrimSystemSettings& ts = trim.settings();
  auto moment = [&](double f) {
    return fixed_moment + ts.mass * (f * ts.forward_position + (1 - f) * ts.aft_position);
  };
  // |first moment along `axis`| = z first moment ⇒ solve for f (linear in f).
  const Vector3 m0 = moment(0.5), m1 = moment(1);
  const double f45 = 0.5 + 0.5 * (m0.z() - std::abs(m0[axis])) /
                               (std::abs(m1[axis]) - std::abs(m0[axis]) - (m1.z() - m0.z()));
  ASSERT_GT(f45, 0.5);
  ASSERT_LT(f45, 1.0);
  trim.SetForwardFraction(f45);
  rig.Run(600, 0.02);
  EXPECT_NEAR(trim.forward_fraction(), f45, 1e-9);
  if (axis == 0) {
    EXPECT_NEAR(rig.state().attitude().pitch / kDeg, -45.0, 1.0);  // forward-heavy: bow down
    EXPECT_NEAR(rig.state().attitude().roll, 0, 0.5 * kDeg);
  } else {
    EXPECT_NEAR(rig.state().attitude().roll / kDeg, 45.0, 1.0);  // starboard-heavy: to starboard
    EXPECT_NEAR(rig.state().attitude().pitch, 0, 0.5 * kDeg);
  }
}

TEST(Dsrv, TrimsTo45DegreesAsMomentOverRightingMomentPredicts) {
  ExpectTrimSystemHolds45Degrees("trim", 0);
}

TEST(Dsrv, ListsTo45DegreesAsMomentOverRightingMomentPredicts) {
  ExpectTrimSystemHolds45Degrees("list", 1);
}

}  // namespace
}  // namespace avalon
