// Vehicle files: what a good file means, and a clear error naming file, line and field for each
// kind of bad one.
#include "avalon/vehicle_file.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "avalon/error.h"

namespace avalon {
namespace {

const char* kMinimal = R"(
[vehicle]
name = "test"

[mass]
mass = 100.0
center_of_gravity = [0.0, 0.0, 0.02]
inertia = [2.0, 10.0, 10.0]

[hydrostatics]
displaced_volume = 0.1
)";

std::string With(const std::string& extra) { return std::string(kMinimal) + extra; }

// Expects ParseVehicleModel to fail with a message naming the line and field.
void ExpectError(const std::string& text, int line, const std::string& field,
                 const std::string& words) {
  try {
    ParseVehicleModel(text, "bad.toml");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "bad.toml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(VehicleFile, ReadsTheSphereAsset) {
  const VehicleModel m = LoadVehicleModel(std::string(AVALON_ASSETS_DIR) + "/vehicles/sphere.toml");
  EXPECT_EQ(m.name, "sphere");
  EXPECT_NEAR(m.mass.mass, 563.523, 1e-9);
  EXPECT_NEAR(m.added_mass.matrix(1, 1), 268.344, 1e-3);
  ASSERT_EQ(m.terms.size(), 3u);
  EXPECT_EQ(m.terms[0].output, kSurge);
  EXPECT_DOUBLE_EQ(m.terms[0].coefficient, -189.18);
}

TEST(VehicleFile, ReadsCoefficientsAndDerivativesAsTheLiteratureWritesThem) {
  const VehicleModel m = ParseVehicleModel(With(R"(
[coefficients]
"Xu|u|" = -1.62
Yuv = -28.6
Xudot = -0.93
Yvdot = -35.5
Zwdot = -35.5
Yrdot = 1.93
Nvdot = 1.93
Mqdot = -4.88
Nrdot = -4.88
Kpdot = -0.0704
)"),
                                           "remus.toml");
  EXPECT_EQ(m.terms.size(), 2u);
  EXPECT_DOUBLE_EQ(m.added_mass.matrix(0, 0), 0.93);   // M_A = −X_u̇
  EXPECT_DOUBLE_EQ(m.added_mass.matrix(1, 5), -1.93);  // M_A(v, r) = −Y_ṙ
  EXPECT_DOUBLE_EQ(m.added_mass.matrix(5, 1), -1.93);
}

TEST(VehicleFile, ConvertsInertiaGivenAboutTheOrigin) {
  // Parallel-axis theorem: I_G = I_O − m·z_g² about x and y for a CG at (0, 0, z_g).
  std::string text = kMinimal;
  text.insert(text.find("[hydrostatics]"), "inertia_about = \"origin\"\n");
  const VehicleModel m = ParseVehicleModel(text, "x.toml");
  EXPECT_NEAR(m.mass.inertia(0, 0), 2.0 - 100.0 * 0.02 * 0.02, 1e-12);
  EXPECT_NEAR(m.mass.inertia(2, 2), 10.0, 1e-12);
}

TEST(VehicleFile, ScalesPrimeCoefficients) {
  const VehicleModel m = ParseVehicleModel(With(R"(
[prime_coefficients]
length = 2.0
density = 1000.0
Yuv = -0.1
)"),
                                           "prime.toml");
  ASSERT_EQ(m.terms.size(), 1u);
  EXPECT_DOUBLE_EQ(m.terms[0].coefficient, -0.1 * 0.5 * 1000.0 * 4.0);
}

TEST(VehicleFile, NamesTheLineOfAnUnknownCoefficient) {
  ExpectError(With("[coefficients]\nXu|u| = 1\n"), 13, "", "TOML syntax error");
  ExpectError(With("[coefficients]\nXq = -1.0\nQwerty = 2.0\n"), 14, "coefficients.Qwerty",
              "not a coefficient name");
}

TEST(VehicleFile, RejectsUnknownSectionsAndFields) {
  ExpectError(With("[thrusters]\nn = 1\n"), 12, "thrusters", "unknown field");
  ExpectError(std::string(kMinimal).replace(std::string(kMinimal).find("center_of_gravity"), 17,
                                            "center_of_gravty"),
              7, "mass.center_of_gravty", "unknown field");
}

TEST(VehicleFile, RejectsWrongTypesAndMissingFields) {
  ExpectError(std::string(kMinimal).replace(std::string(kMinimal).find("100.0"), 5, "\"heavy\""), 6,
              "mass.mass", "expected a number");
  ExpectError("[vehicle]\nname = \"x\"\n[mass]\nmass = 1.0\ninertia = [1.0, 1.0, 1.0]\n", 0,
              "hydrostatics", "missing required field");
  ExpectError(std::string(kMinimal).replace(std::string(kMinimal).find("100.0"), 5, "nan"), 6,
              "mass.mass", "finite");
}

TEST(VehicleFile, RejectsNonPositiveMassAndVolume) {
  ExpectError(std::string(kMinimal).replace(std::string(kMinimal).find("100.0"), 5, "-5.0"), 6,
              "mass.mass", "positive");
  ExpectError(std::string(kMinimal).replace(std::string(kMinimal).find("0.1\n"), 3, "0.0"), 11,
              "hydrostatics.displaced_volume", "positive");
}

TEST(VehicleFile, RejectsAnAsymmetricOrIndefiniteAddedMass) {
  ExpectError(With("[coefficients]\nYrdot = 1.93\n"), 12, "added_mass", "symmetric");
  ExpectError(With("[coefficients]\nXudot = 50.0\n"), 12, "added_mass", "positive semi-definite");
  ExpectError(
      With("[added_mass]\nshape = \"sphere\"\nradius = 0.3\n[coefficients]\nXudot = -1.0\n"), 12,
      "added_mass", "given twice");
}

TEST(VehicleFile, RejectsAnImpossibleInertia) {
  ExpectError(std::string(kMinimal).replace(std::string(kMinimal).find("[2.0, 10.0, 10.0]"), 17,
                                            "[1.0, 1.0, 5.0]"),
              8, "mass.inertia", "I1 + I2 >= I3");
}

std::string NpsAuvText() {
  std::ifstream in(std::string(AVALON_ASSETS_DIR) + "/vehicles/nps_auv2.toml");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

int LineOfText(const std::string& text, const std::string& what) {
  const size_t at = text.find(what);
  return at == std::string::npos ? -1 : 1 + int(std::count(text.begin(), text.begin() + at, '\n'));
}

TEST(VehicleFile, RejectsDiagonalDampingThatAddsEnergy) {
  // NPS AUV II's xuu = −3.85e-3 with its sign lost: X = +½ρL²·3.85e-3·u|u| pushes the vehicle
  // along its own velocity and adds energy; the file, line and coefficient are named.
  std::string text = NpsAuvText();
  const size_t at = text.find("xuu = -3.85e-3");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 14, "xuu = +3.85e-3");
  ExpectError(text, LineOfText(text, "xuu = +3.85e-3"), "prime_coefficients.xuu", "adds energy");
  // Diagonal terms in every form: plain, |.|, long form, forward-speed damping.
  ExpectError(With("[coefficients]\nNr = 5.0\n"), 13, "coefficients.Nr", "adds energy");
  ExpectError(With("[coefficients]\n\"Mq|q|\" = 5.0\n"), 13, "coefficients.Mq|q|", "adds energy");
  ExpectError(With("[coefficients]\nYuv = 28.6\n"), 13, "coefficients.Yuv", "adds energy");
  ExpectError(With("[coefficients]\nxres = -1.0\n"), 13, "coefficients.xres", "adds energy");
  // Terms that do no work or couple planes are not judged: Xqq, Yr, a fin term.
  EXPECT_NO_THROW(
      ParseVehicleModel(With("[coefficients]\nXqq = 1.0\nYur = 3.0\nYuudr = 9.6\n"), "ok.toml"));
  // Deliberate negative damping is a stated choice.
  std::string allowed = text;
  allowed.replace(allowed.find("[vehicle]\n"), 10, "[vehicle]\nallow_negative_damping = true\n");
  EXPECT_NO_THROW(ParseVehicleModel(allowed, "allowed.toml"));
}

TEST(VehicleFile, ReadsTheModelsLimits) {
  const VehicleModel m = ParseVehicleModel(
      std::string(kMinimal).replace(std::string(kMinimal).find("name = \"test\""), 13,
                                    "name = \"test\"\nmax_speed = 12.0\nmax_angular_rate = 3.0"),
      "limits.toml");
  EXPECT_EQ(m.limits.max_speed, 12.0);
  EXPECT_EQ(m.limits.max_angular_rate, 3.0);
  EXPECT_EQ(ParseVehicleModel(kMinimal, "x.toml").limits.max_speed, ModelLimits{}.max_speed);
  ExpectError(std::string(kMinimal).replace(std::string(kMinimal).find("name = \"test\""), 13,
                                            "name = \"test\"\nmax_speed = -1.0"),
              4, "vehicle.max_speed", "");
}

TEST(VehicleFile, ReportsAMissingFile) {
  EXPECT_THROW(LoadVehicleModel("/nonexistent/vehicle.toml"), ConfigError);
}

}  // namespace
}  // namespace avalon
