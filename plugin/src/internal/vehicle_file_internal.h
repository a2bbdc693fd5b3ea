// For loaders that read more of a vehicle file than its hydrodynamic model (avalon/vehicle.h).
#pragma once

#include <optional>

#include "avalon/vehicle_geometry.h"
#include "avalon/vehicle_model.h"
#include "internal/config_reader.h"

namespace avalon::internal {

/// Reads the model sections of a vehicle document ([vehicle], [mass], [hydrostatics],
/// [added_mass], [coefficients], [prime_coefficients], [cross_flow]), rejects unknown top-level
/// sections other than [actuators] and [geometry] (left to their readers), and validates.
VehicleModel ParseVehicleModelDocument(const ConfigDocument& doc);

/// Reads the [geometry] table (nullopt when there is none), loads its mesh and checks it against
/// the model's [hydrostatics] (avalon/vehicle_geometry.h). Throws ConfigError naming the file, line
/// and field.
std::optional<VehicleGeometry> ReadVehicleGeometry(const ConfigTable& root,
                                                   const VehicleModel& model);

}  // namespace avalon::internal
