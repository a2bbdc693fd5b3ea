// The DSRV's coefficients are derived from its geometry (docs/vehicles.md). This test is the
// derivation program: it recomputes every [DER] number of assets/vehicles/dsrv.toml from the
// documented facts and the stated assumptions, and checks the file against it.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "avalon/actuators/ballast.h"
#include "avalon/actuators/propulsor.h"
#include "avalon/actuators/thruster.h"
#include "avalon/actuators/trim.h"
#include "avalon/vehicle.h"

namespace avalon {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kRho = 1025.0;

// Facts (docs/references.md §3.1, Zehner 1993 Appendix C) and assumptions, as in the file.
constexpr double kLength = 15.0, kRadius = 1.2;         // 15 m × 2.4 m [SRC]
constexpr double kDisplacement = 37000.0;               // 37 t submerged [SRC]
constexpr double kTopSpeed = 4 * 1852.0 / 3600.0;       // 4 kn [SRC]
constexpr double kShaftPower = 15 * 745.7;              // 15 shp [SRC]
constexpr double kThrusterPower = 7.5 * 745.7;          // 7.5 hp [SRC]
constexpr double kScrewEfficiency = 0.75;               // Z93 Appendix C propulsor
constexpr double kThrusterMaxThrust = 400 * 4.4482216;  // 400 lbf [SRC Z93, converted]
constexpr double kFoot = 0.3048;
constexpr double kBallastMass = 1905.0;          // variable ballast [SRC]
constexpr double kMercury = 1500.0, kBG = 0.20;  // [ASM]
constexpr double kListMercury = 5000.0;          // athwartships trim [ASM]

// Hull profile [ASM]: elliptical nose over [5.5, 7.5], parallel body, cone to 0.6 m at −7.5.
double Radius(double x) {
  if (x > 5.5) return kRadius * std::sqrt(std::max(0.0, 1 - std::pow((x - 5.5) / 2.0, 2)));
  if (x < -4.5) return kRadius - (kRadius - 0.6) * (-4.5 - x) / 3.0;
  return kRadius;
}

const std::string kFile = AVALON_ASSETS_DIR "/vehicles/dsrv.toml";

double Term(const VehicleModel& m, const std::string& name) {
  for (const HydroTerm& t : m.terms)
    if (t.name == name) return t.coefficient;
  ADD_FAILURE() << name;
  return 0;
}

// Relative agreement to the file's printed figures.
void ExpectClose(double file, double derived, const char* what) {
  EXPECT_NEAR(file, derived, 1e-4 * std::abs(derived) + 1e-9) << what;
}

TEST(DsrvDerivation, AddedMassIsStripTheoryOverTheProfile) {
  // Prestero 2001 eq. 4.18: m_a(x) = ρπR(x)², integrated along the hull (midpoint rule).
  const int n = 30000;
  const double h = kLength / n;
  double i0 = 0, i1 = 0, i2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = -kLength / 2 + (i + 0.5) * h;
    const double ma = kRho * kPi * Radius(x) * Radius(x);
    i0 += ma * h, i1 += x * ma * h, i2 += x * x * ma * h;
  }
  // Axial: Lamb's k₁ for the spheroid of the same L/D (docs/references.md §5).
  const double e = std::sqrt(1 - std::pow(2 * kRadius / kLength, 2));
  const double a0 = 2 * (1 - e * e) / std::pow(e, 3) * (0.5 * std::log((1 + e) / (1 - e)) - e);
  const double k1 = a0 / (2 - a0);
  const double axial = k1 * kRho * 4.0 / 3.0 * kPi * (kLength / 2) * kRadius * kRadius;

  const Matrix6& A = LoadVehicle(kFile).model.added_mass.matrix;
  ExpectClose(A(0, 0), axial, "X_u̇");
  ExpectClose(A(1, 1), i0, "Y_v̇");
  ExpectClose(A(2, 2), i0, "Z_ẇ");
  ExpectClose(A(1, 5), i1, "−Y_ṙ");
  ExpectClose(A(2, 4), -i1, "−Z_q̇");
  ExpectClose(A(4, 4), i2, "M_q̇");
  ExpectClose(A(5, 5), i2, "N_ṙ");
}

TEST(DsrvDerivation, DragLiftAndCrossFlowFollowFromTheGeometryAndTheTopSpeed) {
  const VehicleModel m = LoadVehicle(kFile).model;
  // Axial drag: the propulsor's thrust at full power and top speed, T = η P / U, balances it.
  const double thrust = kScrewEfficiency * kShaftPower / kTopSpeed;
  ExpectClose(Term(m, "Xu|u|"), -thrust / (kTopSpeed * kTopSpeed), "Xu|u|");
  // Body lift (Prestero §4.3.3): −½ρd²c_ydβ with c_ydβ = 1.2, at 0.65 L aft of the nose.
  const double lift = 0.5 * kRho * std::pow(2 * kRadius, 2) * 1.2;
  const double x_cp = kLength / 2 - 0.65 * kLength;
  ExpectClose(Term(m, "Yuv"), -lift, "Yuv");
  ExpectClose(Term(m, "Zuw"), -lift, "Zuw");
  ExpectClose(Term(m, "Muw"), -x_cp * -lift, "Muw");
  ExpectClose(Term(m, "Nuv"), x_cp * -lift, "Nuv");
  // Cross-flow stations every metre with the profile's diameter.
  ASSERT_EQ(m.cross_flow.stations.size(), 16u);
  for (const CrossFlowStation& s : m.cross_flow.stations) {
    EXPECT_NEAR(s.breadth, 2 * Radius(s.x), 1e-4) << s.x;
    EXPECT_NEAR(s.height, 2 * Radius(s.x), 1e-4) << s.x;
  }
}

TEST(DsrvDerivation, MassesMakeItNeutralWithItsCgAtTheStatedBg) {
  const Vehicle v = LoadVehicle(kFile);
  ExpectClose(v.model.hydrostatics.displaced_volume, kDisplacement / kRho, "volume");
  const BallastTank* ballast = nullptr;
  const TrimSystem* trim = nullptr;
  const TrimSystem* list = nullptr;
  for (const auto& e : v.effectors) {
    if (auto* b = dynamic_cast<const BallastTank*>(e.get())) ballast = b;
    if (auto* t = dynamic_cast<const TrimSystem*>(e.get())) (t->name() == "list" ? list : trim) = t;
  }
  ASSERT_TRUE(ballast && trim && list);
  ExpectClose(ballast->settings().capacity, kBallastMass / kRho, "capacity");
  ExpectClose(trim->settings().mass, kMercury, "trim mercury");
  ExpectClose(list->settings().mass, kListMercury, "list mercury");
  const double water = kRho * ballast->volume();
  EXPECT_NEAR(water, kBallastMass / 2, 0.1);
  EXPECT_NEAR(v.model.mass.mass + water + kMercury + kListMercury, kDisplacement, 0.1);
  const double z_total =
      (v.model.mass.mass * v.model.mass.center_of_gravity.z() +
       water * ballast->settings().position.z() + kMercury * trim->settings().forward_position.z() +
       kListMercury * list->settings().forward_position.z()) /
      kDisplacement;
  EXPECT_NEAR(z_total, kBG, 1e-4);
  // Sea valve: Z93's maximum flood rate (50 lb/s) at the 610 m rescue depth.
  const double flow = 50 * 0.45359237 / kRho;
  ExpectClose(ballast->settings().pump_max_flow, flow, "pump");
  ExpectClose(ballast->settings().valve_area,
              flow / (0.61 * std::sqrt(2 * kRho * 9.81 * 610 / kRho)), "valve");
}

TEST(DsrvDerivation, PropellerCoefficientsGiveTheDocumentedPowerAndThrust) {
  const Vehicle v = LoadVehicle(kFile);
  for (const auto& e : v.effectors) {
    const Thruster* t = dynamic_cast<const Thruster*>(e.get());
    if (auto* p = dynamic_cast<const VectoredPropulsor*>(e.get())) t = &p->thruster();
    if (!t) continue;
    const ThrusterSettings& s = t->settings();
    const double n = s.max_rpm / 60;
    const double kt = s.thrust_coefficient.Evaluate(0), kq = s.torque_coefficient.Evaluate(0);
    const double thrust = kRho * std::pow(s.diameter, 4) * kt * n * n;
    const double power = 2 * kPi * n * kRho * std::pow(s.diameter, 5) * kq * n * n;
    const std::string name(t->name());
    if (name == "propulsor" || name == "propeller") {
      EXPECT_NEAR(thrust, kScrewEfficiency * kShaftPower / kTopSpeed, 0.5) << name;
      EXPECT_NEAR(power, kShaftPower, 1.0) << name;
      EXPECT_NEAR(s.position.x(), -25.0 * kFoot, 1e-3);
    } else {
      EXPECT_NEAR(thrust, kThrusterMaxThrust, 0.5) << name;
      EXPECT_NEAR(s.max_thrust, kThrusterMaxThrust, 0.1) << name;
      EXPECT_NEAR(power, kThrusterPower, 2e-4 * kThrusterPower) << name;  // rpm rounded to 500
      const double x = std::abs(s.position.x());
      EXPECT_NEAR(x, (name.find("vertical") != std::string::npos ? 21.7 : 19.0) * kFoot, 1e-3);
    }
  }
}

}  // namespace
}  // namespace avalon
