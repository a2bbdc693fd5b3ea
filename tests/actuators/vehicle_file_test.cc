#include "avalon/vehicle.h"

#include <string>

#include <gtest/gtest.h>

#include "avalon/actuators/ballast.h"
#include "avalon/actuators/control_plane.h"
#include "avalon/actuators/control_surface.h"
#include "avalon/actuators/propulsor.h"
#include "avalon/actuators/thruster.h"
#include "avalon/actuators/trim.h"
#include "avalon/error.h"

namespace avalon {
namespace {

const std::string kVehicles = AVALON_ASSETS_DIR "/vehicles/";

std::vector<std::string> Names(const Vehicle& v) {
  std::vector<std::string> names;
  for (const auto& e : v.effectors) names.emplace_back(e->name());
  return names;
}

TEST(VehicleFile, RemusAndNpsLoadWithCoefficientPlanes) {
  for (const char* file : {"remus100.toml", "nps_auv2.toml"}) {
    const Vehicle v = LoadVehicle(kVehicles + file);
    EXPECT_EQ(Names(v), (std::vector<std::string>{"propeller", "rudder", "stern_plane"})) << file;
    EXPECT_NE(dynamic_cast<const Thruster*>(v.effectors[0].get()), nullptr);
    EXPECT_NE(dynamic_cast<const ControlPlane*>(v.effectors[1].get()), nullptr);
    EXPECT_EQ(v.roles.propulsion, "propeller");
    EXPECT_EQ(v.roles.cruise_rpm, 1500.0);
    EXPECT_FALSE(v.model.added_mass.coriolis) << file << ": its cross terms already hold C_A";
  }
}

TEST(VehicleFile, DsrvBuildsEitherConfigurationOfTheSameVehicle) {
  const Vehicle vectored = LoadVehicle(kVehicles + "dsrv.toml");
  EXPECT_EQ(vectored.configuration, "vectored");
  EXPECT_EQ(Names(vectored),
            (std::vector<std::string>{"fwd_vertical_thruster", "aft_vertical_thruster",
                                      "fwd_transverse_thruster", "aft_transverse_thruster",
                                      "propulsor", "ballast", "trim", "list", "battery"}));
  EXPECT_NE(dynamic_cast<const VectoredPropulsor*>(vectored.effectors[4].get()), nullptr);
  EXPECT_EQ(vectored.roles.rudder, "propulsor");

  const Vehicle planes = LoadVehicle(kVehicles + "dsrv.toml", "planes");
  EXPECT_EQ(Names(planes), (std::vector<std::string>{
                               "propeller", "fwd_vertical_thruster", "aft_vertical_thruster",
                               "fwd_transverse_thruster", "aft_transverse_thruster", "rudder",
                               "stern_plane", "ballast", "trim", "list", "battery"}));
  EXPECT_NE(dynamic_cast<const ControlSurface*>(planes.effectors[5].get()), nullptr);
  EXPECT_EQ(planes.roles.rudder, "rudder");
  // Same hull either way.
  EXPECT_EQ(planes.model.mass.mass, vectored.model.mass.mass);
  // Appendix C's feet and pounds-force, converted.
  const auto* fwd = dynamic_cast<const Thruster*>(vectored.effectors[0].get());
  ASSERT_NE(fwd, nullptr);
  EXPECT_NEAR(fwd->settings().position.x(), 21.7 * 0.3048, 1e-3);
  EXPECT_NEAR(fwd->settings().max_thrust, 400 * 4.448222, 0.1);
}

// Parses a minimal vehicle with one actuator table and returns the error text ("" if none).
std::string ErrorFor(const std::string& actuators, const std::string& configuration = "") {
  const std::string text = R"(
[vehicle]
name = "box"
[mass]
mass = 100.0
inertia = [10.0, 10.0, 10.0]
[hydrostatics]
displaced_volume = 0.1
)" + actuators;
  try {
    ParseVehicle(text, "test.toml", configuration);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(VehicleFile, ActuatorErrorsNameFileLineAndField) {
  const std::string thruster = R"(
[[actuators.thruster]]
name = "t"
position = [0.0, 0.0, 0.0]
thrust_coefficient = 0.4
torque_coefficient = 0.05
)";
  EXPECT_EQ(ErrorFor(thruster), "");
  EXPECT_EQ(ErrorFor(thruster + "diameter = -1.0\n"),
            "test.toml:15: actuators.thruster[0].diameter: must be > 0");
  EXPECT_NE(
      ErrorFor(thruster + "diamter = 0.2\n").find("test.toml:15: actuators.thruster[0].diamter"),
      std::string::npos);
  EXPECT_NE(ErrorFor(thruster + "max_rpm = nan\n").find("actuators.thruster[0].max_rpm"),
            std::string::npos);
  EXPECT_NE(ErrorFor(thruster + "dynamics = \"magic\"\n").find("not one of instant"),
            std::string::npos);
  EXPECT_NE(ErrorFor(thruster + "thrust_coefficient_table = { j = [0.0], value = [0.4] }\n")
                .find("give either"),
            std::string::npos);
  EXPECT_NE(ErrorFor(thruster, "missing").find("no actuator has configuration"), std::string::npos);
  EXPECT_NE(ErrorFor(thruster + "[actuators.roles]\nrudder = \"nothing\"\n")
                .find("test.toml:16: actuators.roles.rudder: no actuator named 'nothing'"),
            std::string::npos);
  EXPECT_NE(ErrorFor(thruster + "[[actuators.thruster]]\nname = \"t\"\nposition = [1.0, 0.0, "
                                "0.0]\nthrust_coefficient = 0.4\ntorque_coefficient = 0.05\n")
                .find("another actuator has this name"),
            std::string::npos);
  EXPECT_NE(ErrorFor("[[actuators.ballast]]\nname = \"b\"\nposition = [0.0, 0.0, 0.0]\n"
                     "capacity = 1.0\ninitial_volume = 2.0\n")
                .find("actuators.ballast[0].initial_volume: exceeds the capacity"),
            std::string::npos);
  EXPECT_NE(ErrorFor("[[actuators.plane]]\nname = \"p\"\ncontrol = \"aileron\"\n")
                .find("actuators.plane[0].control"),
            std::string::npos);
  EXPECT_NE(ErrorFor("[actuators.propulsor]\nname = \"p\"\nposition = [0.0, 0.0, 0.0]\n"
                     "direction = [0.0, 1.0, 0.0]\nthrust_coefficient = 0.4\n"
                     "torque_coefficient = 0.05\nazimuth = {}\nelevation = {}\n")
                .find("direction at zero angles must be +x"),
            std::string::npos);
}

}  // namespace
}  // namespace avalon
