// The [battery] table of a vehicle file (docs/vehicles.md, "Battery"). LoadVehicle
// (plugin/src/vehicle.cc) reads it after [actuators], so the battery draws from them.
#pragma once

#include "avalon/vehicle.h"
#include "internal/config_reader.h"

namespace avalon::internal {

/// Reads `[battery]` of the vehicle document whose root table is `root`, connects it to the
/// vehicle's effectors and appends it to `vehicle->effectors` (last, so it is stepped after its
/// loads). A file without [battery] gives no battery. Throws ConfigError naming file, line and
/// field.
void ReadBattery(const ConfigTable& root, Vehicle* vehicle);

}  // namespace avalon::internal
