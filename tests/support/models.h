// Vehicle models for tests, built from textbook shapes so every number has an analytic meaning.
#pragma once

#include "avalon/vehicle_model.h"

namespace avalon::testing {

inline constexpr double kRho = 1025.0;
inline constexpr double kPi = 3.14159265358979323846;

/// A solid sphere of radius R whose mass is `relative_density` × the displaced mass, with exact
/// potential-flow added mass (⅔πρR³) and quadratic drag ½ρC_dπR² on each axis.
VehicleModel SphereModel(double radius, double relative_density, double drag_coefficient);

/// A neutrally buoyant prolate spheroid (length L, diameter D) with Lamb's added mass (from the
/// model library) and no damping; CB at the CG unless `bg` > 0 puts the CB that far above it.
VehicleModel SpheroidModel(double length, double diameter, double bg = 0.0);

}  // namespace avalon::testing
