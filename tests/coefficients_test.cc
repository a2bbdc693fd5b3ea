// The coefficient grammar against the names the literature uses (Prestero 2001, Healey & Lienard
// 1993, Zehner 1993 Appendix C, gz-sim).
#include "avalon/coefficients.h"

#include <cmath>

#include <gtest/gtest.h>

namespace avalon {
namespace {

using Kind = TermFactor::Kind;

ParsedCoefficient Parse(const char* name) {
  ParsedCoefficient p;
  std::string error;
  EXPECT_TRUE(ParseCoefficientName(name, &p, &error)) << name << ": " << error;
  return p;
}

// Evaluates a parsed term at a velocity and controls.
double Evaluate(const HydroTerm& term, const Vector6& nu, const double controls[3]) {
  double value = term.coefficient;
  for (int i = 0; i < term.factor_count; ++i) {
    const TermFactor& f = term.factors[i];
    value *= f.kind == Kind::kVelocity      ? nu[f.index]
             : f.kind == Kind::kAbsVelocity ? std::abs(nu[f.index])
                                            : controls[f.index];
  }
  return value;
}

const Vector6 kNu = (Vector6() << 1.5, -0.3, 0.2, -0.1, 0.25, -0.4).finished();
const double kControls[3] = {0.1, -0.2, 0.05};

TEST(CoefficientNames, AbsoluteValueFormsAreDrag) {
  for (const char* name : {"Xu|u|", "Xuu", "Xuabsu", "XUabsU"}) {
    const ParsedCoefficient p = Parse(name);
    EXPECT_EQ(p.term.output, kSurge) << name;
    EXPECT_DOUBLE_EQ(Evaluate(p.term, -kNu, kControls), -1.5 * 1.5) << name;  // u|u| is odd
  }
}

TEST(CoefficientNames, RepeatedVelocityOutsideItsPlaneIsASignedProduct) {
  // Prestero's Xqq multiplies q² (an added-mass cross term); Healey's Zvv multiplies v².
  EXPECT_DOUBLE_EQ(Evaluate(Parse("Xqq").term, kNu, kControls), 0.25 * 0.25);
  EXPECT_DOUBLE_EQ(Evaluate(Parse("Xqq").term, -kNu, kControls), 0.25 * 0.25);
  EXPECT_DOUBLE_EQ(Evaluate(Parse("Zvv").term, kNu, kControls), 0.3 * 0.3);
  // ... and inside its plane it is drag: Prestero's Yrr is r|r|, Mww is w|w|.
  EXPECT_DOUBLE_EQ(Evaluate(Parse("Yrr").term, kNu, kControls), -0.4 * 0.4);
  EXPECT_DOUBLE_EQ(Evaluate(Parse("Mww").term, -kNu, kControls), -0.2 * 0.2);
}

TEST(CoefficientNames, LinearAndCrossTermsMultiplyTheirVelocities) {
  EXPECT_DOUBLE_EQ(Evaluate(Parse("Yv").term, kNu, kControls), -0.3);
  EXPECT_DOUBLE_EQ(Evaluate(Parse("Yuv").term, kNu, kControls), 1.5 * -0.3);
  EXPECT_DOUBLE_EQ(Evaluate(Parse("Nur").term, kNu, kControls), 1.5 * -0.4);
  EXPECT_DOUBLE_EQ(Evaluate(Parse("Mw|w|").term, -kNu, kControls), -0.2 * 0.2);
  EXPECT_DOUBLE_EQ(Evaluate(Parse("Kp|p|").term, kNu, kControls), -0.1 * 0.1);
  EXPECT_DOUBLE_EQ(Evaluate(Parse("Yuudr").term, kNu, kControls), 1.5 * 1.5 * 0.1);
  EXPECT_DOUBLE_EQ(Evaluate(Parse("Zuuds").term, kNu, kControls), 1.5 * 1.5 * -0.2);
}

TEST(CoefficientNames, ShortFormFinLiftReversesAstern) {
  // A fin's lift goes with the dynamic pressure ½ρ·u|u|: astern, the same deflection pushes the
  // other way, as the long form (zds) and ControlSurface have it. Exact in any precision.
  Vector6 ahead = Vector6::Zero(), astern = Vector6::Zero();
  ahead[kSurge] = 1.5;
  astern[kSurge] = -1.5;
  for (const char* name : {"Yuudr", "Zuuds", "Muuds", "Nuudr", "Kuudr", "Zuudb"}) {
    const HydroTerm term = Parse(name).term;
    const double f_ahead = Evaluate(term, ahead, kControls);
    EXPECT_NE(f_ahead, 0.0) << name;
    EXPECT_DOUBLE_EQ(Evaluate(term, astern, kControls), -f_ahead) << name;
  }
  // The long form with an explicit uu says the same.
  EXPECT_DOUBLE_EQ(Evaluate(Parse("Zuuds").term, astern, kControls),
                   Evaluate(Parse("zds").term, astern, kControls));
}

TEST(CoefficientNames, ThesisLongFormCarriesTheForwardSpeed) {
  // Zehner (1993) Appendix C: zw*u*w, mq*u*q, nr*u*r, yvq*v*q, xqq*q², zds*u*|u|*ds, xres.
  EXPECT_DOUBLE_EQ(Evaluate(Parse("zw").term, kNu, kControls), 1.5 * 0.2);
  EXPECT_DOUBLE_EQ(Evaluate(Parse("mq").term, kNu, kControls), 1.5 * 0.25);
  EXPECT_DOUBLE_EQ(Evaluate(Parse("nr").term, kNu, kControls), 1.5 * -0.4);
  EXPECT_DOUBLE_EQ(Evaluate(Parse("yvq").term, kNu, kControls), -0.3 * 0.25);
  EXPECT_DOUBLE_EQ(Evaluate(Parse("xqq").term, kNu, kControls), 0.25 * 0.25);
  EXPECT_DOUBLE_EQ(Evaluate(Parse("zds").term, -kNu, kControls), -1.5 * 1.5 * -0.2);
  EXPECT_DOUBLE_EQ(Evaluate(Parse("xres").term, kNu, kControls), -1.5 * 1.5);
  EXPECT_EQ(Parse("zw").velocity_factors, 2);
}

TEST(CoefficientNames, DotDerivativesGoToTheAddedMassMatrix) {
  ParsedCoefficient p = Parse("Yrdot");
  EXPECT_EQ(p.kind, ParsedCoefficient::Kind::kAddedMass);
  EXPECT_EQ(p.added_row, kSway);
  EXPECT_EQ(p.added_col, kYaw);
  p = Parse("Xu\xCC\x87");  // Xu̇ with the combining dot above
  EXPECT_EQ(p.kind, ParsedCoefficient::Kind::kAddedMass);
  EXPECT_EQ(p.added_row, kSurge);
  EXPECT_EQ(p.added_col, kSurge);
  p = Parse("mqdot");
  EXPECT_EQ(p.added_row, kPitch);
  EXPECT_EQ(p.added_col, kPitch);
}

TEST(CoefficientNames, PrimeSystemScalesWithTheRightPowerOfLength) {
  // Gertler & Hagen (1967): X'u̇ ½ρL³, Y'ṙ ½ρL⁴, N'ṙ ½ρL⁵, Y'uv ½ρL², N'ur ½ρL⁴, N'uudr ½ρL³.
  const double rho = 1000, L = 2;
  auto k = [&](const char* name) {
    return DimensionalizePrime(Parse(name), 1.0, rho, L) / (0.5 * rho);
  };
  EXPECT_DOUBLE_EQ(k("Xudot"), 8);
  EXPECT_DOUBLE_EQ(k("Yrdot"), 16);
  EXPECT_DOUBLE_EQ(k("Nrdot"), 32);
  EXPECT_DOUBLE_EQ(k("Yuv"), 4);
  EXPECT_DOUBLE_EQ(k("Nur"), 16);
  EXPECT_DOUBLE_EQ(k("Nuudr"), 8);
}

TEST(CoefficientNames, RejectWhatIsNotACoefficient) {
  ParsedCoefficient p;
  std::string error;
  for (const char* name : {"", "Q", "X", "Xz", "X|u", "Xdx", "Xudotv", "length", "Xuuuuu"}) {
    EXPECT_FALSE(ParseCoefficientName(name, &p, &error)) << name;
    EXPECT_FALSE(error.empty()) << name;
  }
}

}  // namespace
}  // namespace avalon
