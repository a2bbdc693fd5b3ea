// Numbers a file can write but the Bullet build in use cannot hold: each is rejected at its field,
// with the range of that build, instead of turning into infinity or zero inside Bullet and showing
// up later as something else ("the body must be dynamic (mass > 0)" for mass = 1e300).
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include "avalon/error.h"
#include "avalon/hydrodynamics_action.h"
#include "avalon/scenario/scenario.h"
#include "avalon/vehicle_file.h"
#include "avalon/water.h"
#include "support/test_world.h"

namespace avalon {
namespace {

using testing::kSinglePrecision;

const char* BuildName() {
  return kSinglePrecision ? "single-precision Bullet (btScalar = float)"
                          : "double-precision Bullet (btScalar = double)";
}

std::string ReadAsset(const std::string& relative) {
  std::ifstream in(std::string(AVALON_ASSETS_DIR) + "/" + relative);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The sphere's file with one line replaced.
std::string SphereWith(const std::string& line_start, const std::string& replacement) {
  std::string text = ReadAsset("vehicles/sphere.toml");
  const size_t at = text.find("\n" + line_start);
  EXPECT_NE(at, std::string::npos) << line_start;
  const size_t end = text.find('\n', at + 1);
  return text.replace(at + 1, end - at - 1, replacement);
}

std::string Number(double x) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.17g", x);
  return text;
}

// The message of the ConfigError that parsing `text` throws ("" if it parses).
std::string VehicleError(const std::string& text) {
  try {
    ParseVehicleModel(text, "sphere.toml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// Bullet holds a mass m and 1/m: both normal numbers of btScalar.
double InvertibleMax() { return 1.0 / double(std::numeric_limits<btScalar>::min()); }
double InvertibleMin() { return 1.0 / double(std::numeric_limits<btScalar>::max()); }

TEST(BulletRange, AnAbsurdMassNamesTheFieldAndTheRangeOfTheBuild) {
  // 1e300 kg: beyond a float altogether; a double holds it, and 1/m, so that build takes it.
  const std::string e = VehicleError(SphereWith("mass =", "mass = 1e300"));
  if (kSinglePrecision) {
    EXPECT_NE(e.find("sphere.toml:11: mass.mass: 1e+300 is outside the range of"),
              std::string::npos)
        << e;
    EXPECT_NE(e.find(BuildName()), std::string::npos) << e;
    EXPECT_NE(e.find("3.40282e+38"), std::string::npos) << e;
  } else {
    EXPECT_EQ(e, "");
  }
  // Just beyond what the build holds with its inverse, either way, in both builds.
  for (double mass : {2 * InvertibleMax(), 0.5 * InvertibleMin()}) {
    const std::string m = VehicleError(SphereWith("mass =", "mass = " + Number(mass)));
    EXPECT_NE(m.find("sphere.toml:11: mass.mass: "), std::string::npos) << m;
    EXPECT_NE(m.find(std::string("is outside the range of ") + BuildName() + " for a mass: "),
              std::string::npos)
        << m;
    EXPECT_NE(m.find(" kg"), std::string::npos) << m;
  }
}

TEST(BulletRange, AbsurdInertiaAndVolumeNameTheirFields) {
  const double big = 2 * InvertibleMax();
  const std::string inertia = VehicleError(
      SphereWith("inertia =", "inertia = [" + Number(big) + ", " + Number(big) + ", 1.0]"));
  EXPECT_NE(inertia.find("sphere.toml:13: mass.inertia"), std::string::npos) << inertia;
  EXPECT_NE(inertia.find(BuildName()), std::string::npos) << inertia;
  const std::string volume =
      VehicleError(SphereWith("displaced_volume =", "displaced_volume = " + Number(big / 1000)));
  EXPECT_NE(volume.find("sphere.toml:16: hydrostatics.displaced_volume: the displaced water's "
                        "mass"),
            std::string::npos)
      << volume;
  EXPECT_NE(volume.find(BuildName()), std::string::npos) << volume;
}

TEST(BulletRange, EveryNumberOfAFileStaysWithinTheBuildsScalars) {
  if (!kSinglePrecision) GTEST_SKIP() << "a double holds every finite number TOML can write";
  // A coefficient and a scenario position: Bullet would hold either as infinity.
  const std::string drag = VehicleError(SphereWith("\"Xu|u|\" =", "\"Xu|u|\" = -1e39"));
  EXPECT_NE(drag.find("sphere.toml:26: coefficients.Xu|u|: -1e+39 is outside the range of "
                      "single-precision Bullet (btScalar = float) for any number"),
            std::string::npos)
      << drag;
  std::string scenario = ReadAsset("scenarios/aligned_approach.toml");
  const std::string from = "position_ned = [-25.0, 0.0, 131.0]";
  ASSERT_NE(scenario.find(from), std::string::npos);
  scenario.replace(scenario.find(from), from.size(), "position_ned = [-1e300, 0.0, 131.0]");
  try {
    ParseScenario(scenario, "aligned_approach.toml", std::string(AVALON_ASSETS_DIR) + "/scenarios");
    ADD_FAILURE() << "a DSRV 1e300 m astern was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("dsrv.position_ned[0]: -1e+300 is outside the range"),
              std::string::npos)
        << e.what();
  }
}

TEST(BulletRange, TheActionNamesABulletMassItCannotHold) {
  if (!kSinglePrecision) {
    GTEST_SKIP() << "in a double, an added mass beyond the range overflows the model's own "
                    "checks (M_RB + M_A positive definite) first";
  }
  testing::TestWorld world;
  btSphereShape shape(0.5);
  btRigidBody body(btRigidBody::btRigidBodyConstructionInfo(1, nullptr, &shape));
  VehicleModel model = ParseVehicleModel(ReadAsset("vehicles/sphere.toml"), "sphere.toml");
  // A model built in code, past the file checks: its added mass alone is beyond the range.
  model.added_mass.matrix *= 2 * InvertibleMax() / model.added_mass.matrix(0, 0);
  try {
    HydrodynamicsAction action(&body, model, world.water());
    ADD_FAILURE() << "the action took a body of mass " << 1 / body.getInvMass();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Bullet's mass for the body"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(BuildName()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace avalon
