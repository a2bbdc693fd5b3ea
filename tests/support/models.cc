#include "support/models.h"

#include "avalon/added_mass.h"
#include "avalon/coefficients.h"

namespace avalon::testing {
namespace {

HydroTerm Term(const char* name, double value) {
  ParsedCoefficient parsed;
  std::string error;
  ParseCoefficientName(name, &parsed, &error);
  HydroTerm term = parsed.term;
  term.coefficient *= value;
  return term;
}

}  // namespace

VehicleModel SphereModel(double radius, double relative_density, double drag_coefficient) {
  VehicleModel model;
  model.name = "sphere";
  const double volume = 4.0 / 3.0 * kPi * radius * radius * radius;
  model.mass.mass = relative_density * kRho * volume;
  model.mass.inertia = Matrix3::Identity() * 0.4 * model.mass.mass * radius * radius;
  model.hydrostatics.displaced_volume = volume;
  model.added_mass.matrix = SphereAddedMass(radius, kRho);
  if (drag_coefficient > 0) {
    const double k = -0.5 * kRho * drag_coefficient * kPi * radius * radius;
    model.terms = {Term("Xu|u|", k), Term("Yv|v|", k), Term("Zw|w|", k)};
  }
  return model;
}

VehicleModel SpheroidModel(double length, double diameter, double bg) {
  VehicleModel model;
  model.name = "spheroid";
  const double a = length / 2, b = diameter / 2;
  const double volume = 4.0 / 3.0 * kPi * a * b * b;
  model.mass.mass = kRho * volume;
  const double m = model.mass.mass;
  model.mass.inertia = Vector3(2 * b * b, a * a + b * b, a * a + b * b).asDiagonal();
  model.mass.inertia *= m / 5.0;
  model.hydrostatics.displaced_volume = volume;
  model.hydrostatics.center_of_buoyancy = Vector3(0, 0, -bg);
  model.added_mass.matrix = ProlateSpheroidAddedMass(length, diameter, kRho);
  return model;
}

}  // namespace avalon::testing
