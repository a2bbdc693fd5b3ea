#include "avalon/vehicle_file.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "avalon/added_mass.h"
#include "avalon/error.h"
#include "avalon/frames.h"
#include "internal/config_reader.h"
#include "internal/vehicle_file_internal.h"

namespace avalon {
namespace {

using internal::ConfigDocument;
using internal::ConfigTable;

AddedMassAbsorption ParseAbsorption(const ConfigTable& t, std::string_view key) {
  const std::string s = t.GetString(key, "mean");
  if (s == "none") return AddedMassAbsorption::kNone;
  if (s == "minimum") return AddedMassAbsorption::kMinimum;
  if (s == "mean") return AddedMassAbsorption::kMean;
  if (s == "maximum") return AddedMassAbsorption::kMaximum;
  if (s == "surge") return AddedMassAbsorption::kSurge;
  if (s == "sway") return AddedMassAbsorption::kSway;
  if (s == "heave") return AddedMassAbsorption::kHeave;
  t.Fail(key, "'" + s + "' is not one of none, minimum, mean, maximum, surge, sway, heave");
}

void ReadMass(const ConfigTable& t, VehicleModel* model) {
  MassProperties& mp = model->mass;
  mp.mass = t.GetDouble("mass");
  if (!(mp.mass > 0)) t.Fail("mass", "must be positive");
  mp.center_of_gravity = t.GetVector3("center_of_gravity", Vector3::Zero());
  const bool has_diagonal = t.Has("inertia");
  const bool has_matrix = t.Has("inertia_matrix");
  if (has_diagonal == has_matrix) {
    t.FailTable("give exactly one of inertia = [Ixx, Iyy, Izz] or inertia_matrix = [[...], ...]");
  }
  Matrix3 I = has_diagonal ? Matrix3(t.GetVector3("inertia").asDiagonal())
                           : Matrix3(t.GetMatrix("inertia_matrix", 3, 3));
  const std::string about = t.GetString("inertia_about", "cg");
  if (about == "origin") {
    // I_O = I_G − m S(r_g)²  ⇒  I_G = I_O + m S(r_g)².
    I += mp.mass * Skew(mp.center_of_gravity) * Skew(mp.center_of_gravity);
  } else if (about != "cg") {
    t.Fail("inertia_about", "must be \"cg\" or \"origin\"");
  }
  mp.inertia = I;
}

Matrix6 ReadAddedMassShape(const ConfigTable& t, double density) {
  const std::string shape = t.GetString("shape");
  auto positive = [&](std::string_view key) {
    const double v = t.GetDouble(key);
    if (!(v > 0)) t.Fail(key, "must be positive");
    return v;
  };
  try {
    if (shape == "sphere") return SphereAddedMass(positive("radius"), density);
    if (shape == "prolate_spheroid") {
      const double length = positive("length"), diameter = positive("diameter");
      if (length < diameter) t.Fail("length", "a prolate spheroid needs length >= diameter");
      return ProlateSpheroidAddedMass(length, diameter, density);
    }
    if (shape == "ellipsoid") {
      const Vector3 axes = t.GetVector3("semi_axes");
      if (!(axes.minCoeff() > 0)) t.Fail("semi_axes", "must be positive");
      return EllipsoidAddedMass(axes.x(), axes.y(), axes.z(), density);
    }
    if (shape == "cylinder")
      return CylinderAddedMass(positive("length"), positive("diameter"), density);
  } catch (const std::invalid_argument& e) {
    t.Fail("shape", e.what());
  }
  t.Fail("shape", "'" + shape + "' is not one of sphere, prolate_spheroid, ellipsoid, cylinder");
}

// Whether a term is diagonal damping, and if so whether it removes energy. A term whose factors
// are all the output's own velocity ν_i (Xu, Xu|u|, Yv|v|, Mq, the long form's xuu, xres) gives the
// power ν_i·τ_i = c·ν_i^(a+1)·|ν_i|^b, a the plain factors: dissipative for every ν_i only if a is
// odd and c <= 0. The forward-speed form u·ν_i (Yuv, Zuw, Muq, Nur and the long form's yv, zw,
// kp, mq, nr), i not surge, removes energy ahead (u > 0) only if c <= 0. Returns false for a
// diagonal term that adds energy, with the reason in *why.
bool DiagonalDampingIsDissipative(const HydroTerm& term, std::string* why) {
  const int own = int(term.output);
  int plain = 0, own_factors = 0, surge_plain = 0;
  for (int i = 0; i < term.factor_count; ++i) {
    const TermFactor& f = term.factors[i];
    if (f.kind == TermFactor::Kind::kControl) return true;
    if (f.index == own) {
      ++own_factors;
      if (f.kind == TermFactor::Kind::kVelocity) ++plain;
    } else if (f.index == kSurge && f.kind == TermFactor::Kind::kVelocity) {
      ++surge_plain;
    } else {
      return true;
    }
  }
  if (term.factor_count == 0) return true;
  if (own_factors == term.factor_count) {
    if (plain % 2 == 0) {
      *why =
          "an even function of its own velocity, it pushes the same way whichever way the "
          "vehicle moves and adds energy one way (write it with |.|, as in Xu|u|)";
      return false;
    }
    if (term.coefficient > 0) {
      *why =
          "a diagonal damping term must be <= 0 (it opposes its own velocity); this value adds "
          "energy";
      return false;
    }
    return true;
  }
  if (own_factors == 1 && plain == 1 && surge_plain == 1 && term.factor_count == 2 &&
      term.coefficient > 0) {
    *why =
        "forward-speed damping u*v_i must be <= 0 (it opposes v_i when going ahead); this value "
        "adds energy";
    return false;
  }
  return true;
}

// Reads the coefficients of one table into terms and added-mass derivatives. `scale` turns a
// value as written into its dimensional form (identity, or the prime system's ½ρL^k). Diagonal
// damping that adds energy is an error unless the file allows negative damping.
template <class Scale>
void ReadCoefficients(const ConfigTable& t, const std::vector<std::string>& reserved,
                      const Scale& scale, bool allow_negative_damping, VehicleModel* model,
                      Matrix6* from_derivatives, bool* any_derivative) {
  for (const std::string& key : t.Keys()) {
    if (std::find(reserved.begin(), reserved.end(), key) != reserved.end()) continue;
    ParsedCoefficient parsed;
    std::string why;
    if (!ParseCoefficientName(key, &parsed, &why)) t.Fail(key, "not a coefficient name: " + why);
    const double value = scale(parsed, key, t.GetDouble(key));
    if (parsed.kind == ParsedCoefficient::Kind::kAddedMass) {
      double& entry = (*from_derivatives)(parsed.added_row, parsed.added_col);
      if (entry != 0) t.Fail(key, "this added-mass derivative is given twice");
      entry = -value;  // M_A(i, j) = −(derivative), SNAME sign convention
      *any_derivative = true;
    } else {
      HydroTerm term = parsed.term;
      term.coefficient *= value;
      std::string energy;
      if (!allow_negative_damping && !DiagonalDampingIsDissipative(term, &energy)) {
        t.Fail(key, energy +
                        " (a sign typo?); set allow_negative_damping = true in [vehicle] if it is "
                        "meant");
      }
      model->terms.push_back(term);
    }
  }
}

void ReadCrossFlow(const ConfigTable& t, VehicleModel* model) {
  CrossFlow& cf = model->cross_flow;
  if (t.Has("drag_coefficient")) {
    cf.drag_coefficient_y = cf.drag_coefficient_z = t.GetDouble("drag_coefficient");
  }
  cf.drag_coefficient_y = t.GetDouble("drag_coefficient_y", cf.drag_coefficient_y);
  cf.drag_coefficient_z = t.GetDouble("drag_coefficient_z", cf.drag_coefficient_z);
  if (!(cf.drag_coefficient_y >= 0 && cf.drag_coefficient_z >= 0)) {
    t.FailTable("drag coefficients must be non-negative");
  }
  // stations = [[x, breadth, height], ...], x increasing.
  const int rows = t.CountRows("stations");
  const Eigen::MatrixXd st = t.GetMatrix("stations", rows, 3);
  for (int i = 0; i < rows; ++i) {
    if (!(st(i, 1) >= 0 && st(i, 2) >= 0)) t.Fail("stations", "breadth and height must be >= 0");
    if (i > 0 && !(st(i, 0) > st(i - 1, 0))) t.Fail("stations", "x must increase strictly");
    cf.stations.push_back({st(i, 0), st(i, 1), st(i, 2)});
  }
  if (cf.stations.size() < 2) t.Fail("stations", "needs at least two stations");
}

// Turns an invalid_argument from ValidateVehicleModel ("vehicle model: a.b: message") into a
// ConfigError at the line of field a.b.
[[noreturn]] void RethrowAtField(const ConfigTable& root, const std::invalid_argument& e) {
  std::string text = e.what();
  const std::string prefix = "vehicle model: ";
  if (text.rfind(prefix, 0) == 0) text = text.substr(prefix.size());
  const size_t colon = text.find(": ");
  const std::string field = colon == std::string::npos ? "" : text.substr(0, colon);
  const std::string message = colon == std::string::npos ? text : text.substr(colon + 2);
  int line = 0;
  const size_t dot = field.find('.');
  const std::string section = field.substr(0, dot);
  if (section == "added_mass" && !root.Has(section) && root.Has("coefficients")) {
    line = root.LineOf("coefficients");  // the matrix came from the derivatives there
  } else if (!section.empty() && root.Has(section)) {
    line = root.LineOf(section);
    if (dot != std::string::npos) {
      if (const toml::table* table = root.document().root()[section].as_table()) {
        if (const toml::node* node = table->get(field.substr(dot + 1)))
          line = int(node->source().begin.line);
      }
    }
  }
  throw ConfigError(root.document().source(), line, field, message);
}

}  // namespace

namespace internal {

VehicleModel ParseVehicleModelDocument(const ConfigDocument& doc) {
  const ConfigTable root(doc.root(), doc, "");
  VehicleModel model;
  model.source = doc.source();
  // Sections read by other subsystems (avalon/vehicle.h, avalon/geometry).
  root.MarkUsed("actuators");
  root.MarkUsed("battery");
  root.MarkUsed("geometry");

  const ConfigTable vehicle = root.GetTable("vehicle");
  model.name = vehicle.GetString("name");
  vehicle.GetString("description", "");
  try {
    model.R_BS = RotationFromBodyAxes(vehicle.GetString("body_axes", "FRD"));
  } catch (const std::invalid_argument& e) {
    vehicle.Fail("body_axes", e.what());
  }
  model.reference_density = vehicle.GetDouble("reference_density", 1025.0);
  if (!(model.reference_density > 0)) vehicle.Fail("reference_density", "must be positive");
  const bool allow_negative_damping = vehicle.GetBool("allow_negative_damping", false);
  model.limits.max_speed = vehicle.GetPositive("max_speed", model.limits.max_speed);
  model.limits.max_angular_rate =
      vehicle.GetPositive("max_angular_rate", model.limits.max_angular_rate);
  vehicle.CheckNoUnknownKeys();

  const ConfigTable mass = root.GetTable("mass");
  ReadMass(mass, &model);
  mass.CheckNoUnknownKeys();

  const ConfigTable hydrostatics = root.GetTable("hydrostatics");
  model.hydrostatics.displaced_volume = hydrostatics.GetDouble("displaced_volume");
  if (!(model.hydrostatics.displaced_volume > 0)) {
    hydrostatics.Fail("displaced_volume", "must be positive");
  }
  model.hydrostatics.center_of_buoyancy =
      hydrostatics.GetVector3("center_of_buoyancy", Vector3::Zero());
  hydrostatics.CheckNoUnknownKeys();

  Matrix6 from_derivatives = Matrix6::Zero();
  bool any_derivative = false;
  if (auto c = root.FindTable("coefficients")) {
    ReadCoefficients(
        *c, {}, [](const ParsedCoefficient&, const std::string&, double v) { return v; },
        allow_negative_damping, &model, &from_derivatives, &any_derivative);
  }
  if (auto c = root.FindTable("prime_coefficients")) {
    const double length = c->GetDouble("length");
    if (!(length > 0)) c->Fail("length", "must be positive");
    const double density = c->GetDouble("density", model.reference_density);
    if (!(density > 0)) c->Fail("density", "must be positive");
    ReadCoefficients(
        *c, {"length", "density"},
        [&](const ParsedCoefficient& parsed, const std::string& key, double v) {
          if (parsed.kind == ParsedCoefficient::Kind::kTerm && parsed.velocity_factors != 2) {
            c->Fail(key,
                    "a prime-system force term must be quadratic in velocity (two velocity "
                    "factors, e.g. Yuv, Yuudr); write " +
                        std::to_string(parsed.velocity_factors) +
                        "-velocity terms in [coefficients]");
          }
          return DimensionalizePrime(parsed, v, density, length);
        },
        allow_negative_damping, &model, &from_derivatives, &any_derivative);
  }

  AddedMass& am = model.added_mass;
  if (auto t = root.FindTable("added_mass")) {
    am.reference_point = t->GetVector3("reference_point", Vector3::Zero());
    am.coriolis = t->GetBool("coriolis", true);
    am.absorption = ParseAbsorption(*t, "absorption");
    const double density = t->GetDouble("density", model.reference_density);
    const bool has_matrix = t->Has("matrix");
    const bool has_shape = t->Has("shape");
    if (has_matrix && has_shape) t->FailTable("give either matrix or shape, not both");
    if ((has_matrix || has_shape) && any_derivative) {
      t->FailTable(
          "added mass is given twice: here and as derivatives (Xudot, ...) in the "
          "coefficients");
    }
    if (has_matrix) {
      am.matrix = t->GetMatrix("matrix", 6, 6);
    } else if (has_shape) {
      am.matrix = ReadAddedMassShape(*t, density);
    } else {
      am.matrix = from_derivatives;
    }
    t->CheckNoUnknownKeys();
  } else {
    am.matrix = from_derivatives;
  }

  if (auto t = root.FindTable("cross_flow")) {
    ReadCrossFlow(*t, &model);
    t->CheckNoUnknownKeys();
  }
  root.CheckNoUnknownKeys();

  try {
    ValidateVehicleModel(model);
  } catch (const std::invalid_argument& e) {
    RethrowAtField(root, e);
  }
  return model;
}

}  // namespace internal

VehicleModel LoadVehicleModel(const std::filesystem::path& path) {
  return internal::ParseVehicleModelDocument(ConfigDocument::FromFile(path));
}

VehicleModel ParseVehicleModel(std::string_view toml_text, std::string_view source_name) {
  return internal::ParseVehicleModelDocument(ConfigDocument::FromString(toml_text, source_name));
}

}  // namespace avalon
