// Vehicle files (TOML): a vehicle's coefficients as data, so a vehicle from a paper is typed in,
// not programmed. assets/vehicles/*.toml are examples; docs/vehicles.md is the reference.
#pragma once

#include <filesystem>
#include <string_view>

#include "avalon/vehicle_model.h"

namespace avalon {

/// Reads a vehicle file's hydrodynamic model. Throws ConfigError naming file, line and field for
/// a syntax error, an unknown section or coefficient, a wrong type, a missing field, a
/// non-positive mass or volume, or a mass matrix that is not symmetric positive definite.
VehicleModel LoadVehicleModel(const std::filesystem::path& path);

/// The same from text; `source_name` names it in errors.
VehicleModel ParseVehicleModel(std::string_view toml_text, std::string_view source_name);

}  // namespace avalon
