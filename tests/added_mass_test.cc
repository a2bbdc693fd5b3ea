// Added mass of simple shapes against Lamb's published coefficients (Lamb 1932 §373; the table of
// docs/references.md §5, which reproduces Lamb's and Blevins' tables).
#include "avalon/added_mass.h"

#include <gtest/gtest.h>

namespace avalon {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRho = 1025.0;

TEST(LambIntegrals, SphereHasTwoThirdsOnEachAxis) {
  const LambIntegrals k = ComputeLambIntegrals(1.3, 1.3, 1.3);
  EXPECT_NEAR(k.alpha0, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(k.beta0, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(k.gamma0, 2.0 / 3.0, 1e-12);
}

TEST(LambIntegrals, SumToTwoForAnyEllipsoid) {
  // α0 + β0 + γ0 = 2 (Lamb 1932 §114).
  const LambIntegrals k = ComputeLambIntegrals(3.0, 1.2, 0.4);
  EXPECT_NEAR(k.alpha0 + k.beta0 + k.gamma0, 2.0, 1e-12);
}

TEST(SphereAddedMass, IsHalfTheDisplacedMass) {
  // r = 0.5 m, ρ = 1025: A = 268.344 kg (docs/references.md §5).
  const Matrix6 m = SphereAddedMass(0.5, kRho);
  EXPECT_NEAR(m(0, 0), 268.344, 1e-3);
  EXPECT_NEAR(m(1, 1), 268.344, 1e-3);
  EXPECT_NEAR(m(2, 2), 268.344, 1e-3);
  EXPECT_EQ(m(3, 3), 0.0);
}

struct SpheroidCase {
  double l_over_d, k1, k2, k_rot;
};

class ProlateSpheroid : public ::testing::TestWithParam<SpheroidCase> {};

TEST_P(ProlateSpheroid, MatchesLambsTable) {
  const SpheroidCase c = GetParam();
  const double d = 1.0, l = c.l_over_d * d;
  const double a = l / 2, b = d / 2;
  const double mass = 4.0 / 3.0 * kPi * kRho * a * b * b;
  const double I_y = mass * (a * a + b * b) / 5.0;
  const Matrix6 m = ProlateSpheroidAddedMass(l, d, kRho);
  EXPECT_NEAR(m(0, 0) / mass, c.k1, 2e-6);
  EXPECT_NEAR(m(1, 1) / mass, c.k2, 2e-6);
  EXPECT_NEAR(m(2, 2) / mass, c.k2, 2e-6);
  EXPECT_NEAR(m(4, 4) / I_y, c.k_rot, 2e-6);
  EXPECT_NEAR(m(5, 5) / I_y, c.k_rot, 2e-6);
  EXPECT_NEAR(m(3, 3), 0.0, 1e-9 * mass);  // a body of revolution entrains no fluid in roll
}

// Values of docs/references.md §5 (Lamb's k1, k2, k').
INSTANTIATE_TEST_SUITE_P(LambTable, ProlateSpheroid,
                         ::testing::Values(SpheroidCase{1.5, 0.303749, 0.622084, 0.095124},
                                           SpheroidCase{2.0, 0.210015, 0.704210, 0.239424},
                                           SpheroidCase{5.0, 0.059121, 0.894261, 0.699851},
                                           SpheroidCase{10.0, 0.020706, 0.960235, 0.883538}));

TEST(ProlateSpheroid, DependsOnShapeNotSize) {
  // Stonefish's Lamb factor changes with absolute size (docs/references.md §6.1); ours must
  // scale exactly with the displaced mass.
  const Matrix6 small = ProlateSpheroidAddedMass(1.0, 0.2, kRho);
  const Matrix6 large = ProlateSpheroidAddedMass(10.0, 2.0, kRho);
  EXPECT_NEAR(large(0, 0) / small(0, 0), 1000.0, 1e-9 * 1000);
  EXPECT_NEAR(large(5, 5) / small(5, 5), 1e5, 1e-9 * 1e5);
}

TEST(CylinderAddedMass, UsesStripTheoryAcrossTheAxis) {
  const double l = 4.0, d = 0.5, r = d / 2;
  const Matrix6 m = CylinderAddedMass(l, d, kRho);
  EXPECT_NEAR(m(1, 1), kRho * kPi * r * r * l, 1e-9);  // kg, not kg/m
  EXPECT_NEAR(m(5, 5), kRho * kPi * r * r * l * l * l / 12.0, 1e-9);
  EXPECT_GT(m(0, 0), 0.0);
  EXPECT_LT(m(0, 0), m(1, 1));
}

TEST(TransportAddedMass, KeepsKineticEnergyOfTheSameMotion) {
  Matrix6 M_P = EllipsoidAddedMass(2.0, 0.7, 0.5, kRho);
  const Vector3 p_OP(0.8, -0.1, 0.3);
  const Matrix6 M_O = TransportAddedMass(M_P, p_OP);
  Vector6 nu_O;
  nu_O << 1.0, -0.4, 0.2, 0.3, -0.7, 0.5;
  Vector6 nu_P = nu_O;
  nu_P.head<3>() += nu_O.tail<3>().cross(p_OP);  // v_P = v_O + ω × r
  EXPECT_NEAR(nu_O.dot(M_O * nu_O), nu_P.dot(M_P * nu_P), 1e-9 * nu_P.dot(M_P * nu_P));
}

TEST(AddedMassShapes, RejectNonPositiveDimensions) {
  EXPECT_THROW(SphereAddedMass(0.0, kRho), std::invalid_argument);
  EXPECT_THROW(EllipsoidAddedMass(1.0, -1.0, 1.0, kRho), std::invalid_argument);
  EXPECT_THROW(ProlateSpheroidAddedMass(1.0, 2.0, kRho), std::invalid_argument);
}

}  // namespace
}  // namespace avalon
