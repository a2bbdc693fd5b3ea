// The [actuators] section of a vehicle file (docs/vehicles.md): the readers of each actuator table
// (thruster, propulsor, fin, plane, ballast, trim), configurations and roles. LoadVehicle
// (plugin/src/vehicle.cc) calls it after the model sections.
#pragma once

#include <string_view>

#include "avalon/vehicle.h"
#include "internal/config_reader.h"

namespace avalon::internal {

/// Reads `[actuators]` of the vehicle document whose root table is `root` into
/// `vehicle->effectors`, `vehicle->roles` and `vehicle->configuration`. `requested` "" takes the
/// file's `actuators.default_configuration`. A file without [actuators] gives no actuators (an
/// error if a configuration was requested). Throws ConfigError naming file, line and field.
void ReadActuators(const ConfigTable& root, std::string_view requested, Vehicle* vehicle);

}  // namespace avalon::internal
