#include "actuators/actuator_tables.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "avalon/actuators/ballast.h"
#include "avalon/actuators/control_plane.h"
#include "avalon/actuators/control_surface.h"
#include "avalon/actuators/propulsor.h"
#include "avalon/actuators/thruster.h"
#include "avalon/actuators/trim.h"
#include "avalon/error.h"

namespace avalon::internal {
namespace {

constexpr double kDeg = 3.141592653589793 / 180.0;

// The tables of one actuator kind: `[actuators.<key>]` (one) or `[[actuators.<key>]]` (many).
std::vector<ConfigTable> TablesOf(const ConfigTable& actuators, std::string_view key) {
  if (!actuators.Has(key)) return {};
  if (actuators.CountRows(key) > 0) return actuators.GetTableArray(key);
  return {actuators.GetTable(key)};
}

// A K(J) curve: a number (constant), an array (polynomial in J), or `<key>_table = { j, value }`.
PropellerCurve ReadCurve(const ConfigTable& t, const std::string& key, bool required) {
  PropellerCurve curve;
  const std::string table_key = key + "_table";
  if (t.Has(key) && t.Has(table_key)) t.Fail(key, "give either " + key + " or " + table_key);
  if (t.Has(table_key)) {
    const ConfigTable table = t.GetTable(table_key);
    curve.table_j = table.GetDoubleArray("j");
    curve.table_value = table.GetDoubleArray("value");
    table.CheckNoUnknownKeys();
  } else if (t.Has(key)) {
    curve.polynomial =
        t.CountRows(key) > 0 ? t.GetDoubleArray(key) : std::vector<double>{t.GetDouble(key)};
  } else if (required) {
    t.Fail(key, "missing (a number, a polynomial [c0, c1, ...] in J, or " + table_key + ")");
  }
  try {
    if (!curve.polynomial.empty() || !curve.table_j.empty()) curve.Validate(key);
  } catch (const std::invalid_argument& e) {
    t.Fail(t.Has(key) ? key : table_key, e.what());
  }
  return curve;
}

ServoSettings ReadServo(const ConfigTable& t, const ServoSettings& defaults) {
  ServoSettings s = defaults;
  s.limit = t.GetDouble("limit_deg", defaults.limit / kDeg) * kDeg;
  if (!(s.limit > 0)) t.Fail("limit_deg", "must be > 0");
  if (t.Has("rate_deg_per_s")) {
    s.rate_limit = t.GetDouble("rate_deg_per_s") * kDeg;
    if (!(s.rate_limit > 0)) t.Fail("rate_deg_per_s", "must be > 0");
  }
  s.time_constant = t.GetDouble("time_constant", defaults.time_constant);
  if (!(s.time_constant >= 0)) t.Fail("time_constant", "must be >= 0");
  return s;
}

Vector3 ReadDirection(const ConfigTable& t, std::string_view key, const Vector3& fallback) {
  const Vector3 d = t.GetVector3(key, fallback);
  if (!(d.norm() > 1e-9)) t.Fail(key, "must be a non-zero direction");
  return d.normalized();
}

ThrusterSettings ReadThruster(const ConfigTable& t) {
  ThrusterSettings s;
  s.name = t.GetString("name");
  s.position = t.GetVector3("position");
  s.direction = ReadDirection(t, "direction", Vector3::UnitX());
  s.diameter = t.GetPositive("diameter", s.diameter);
  s.thrust_coefficient = ReadCurve(t, "thrust_coefficient", true);
  s.torque_coefficient = ReadCurve(t, "torque_coefficient", true);
  s.reverse_thrust_coefficient = ReadCurve(t, "reverse_thrust_coefficient", false);
  s.reverse_torque_coefficient = ReadCurve(t, "reverse_torque_coefficient", false);
  s.wake_fraction = t.GetDouble("wake_fraction", 0.0);
  if (!(s.wake_fraction >= 0 && s.wake_fraction < 1)) t.Fail("wake_fraction", "must be in [0, 1)");
  const std::int64_t handedness = t.GetInt("handedness", 1);
  if (handedness != 1 && handedness != -1) t.Fail("handedness", "must be +1 or -1");
  s.handedness = int(handedness);
  s.max_rpm = t.GetPositive("max_rpm", s.max_rpm);
  s.max_thrust = t.GetPositive("max_thrust", s.max_thrust);
  s.dead_band_rpm = t.GetNonNegative("dead_band_rpm", 0.0);
  s.toggle_rpm = t.GetNonNegative("toggle_rpm", 0.0);
  const std::string dynamics = t.GetString("dynamics", "first_order");
  if (dynamics == "instant") {
    s.dynamics = RotorDynamics::kInstant;
  } else if (dynamics == "first_order") {
    s.dynamics = RotorDynamics::kFirstOrder;
    s.time_constant = t.GetPositive("time_constant", s.time_constant);
  } else if (dynamics == "motor") {
    s.dynamics = RotorDynamics::kMotor;
    const ConfigTable m = t.GetTable("motor");
    s.motor.inertia = m.GetPositive("inertia", s.motor.inertia);
    s.motor.torque_constant = m.GetPositive("torque_constant", s.motor.torque_constant);
    s.motor.back_emf_constant = m.GetPositive("back_emf_constant", s.motor.back_emf_constant);
    s.motor.resistance = m.GetPositive("resistance", s.motor.resistance);
    s.motor.max_voltage = m.GetPositive("max_voltage", s.motor.max_voltage);
    m.CheckNoUnknownKeys();
  } else {
    t.Fail("dynamics", "'" + dynamics + "' is not one of instant, first_order, motor");
  }
  return s;
}

ControlSurfaceSettings ReadFin(const ConfigTable& t) {
  ControlSurfaceSettings s;
  s.name = t.GetString("name");
  s.position = t.GetVector3("position");
  s.hinge_axis = ReadDirection(t, "hinge_axis", Vector3::UnitZ());
  s.chord_axis = ReadDirection(t, "chord_axis", Vector3::UnitX());
  s.area = t.GetPositive("area", s.area);
  LiftCurve& c = s.curve;
  c.lift_slope = t.GetDouble("lift_slope", c.lift_slope);
  c.stall_angle = t.GetPositive("stall_angle_deg", c.stall_angle / kDeg) * kDeg;
  c.stall_width = t.GetPositive("stall_width_deg", c.stall_width / kDeg) * kDeg;
  c.zero_lift_drag = t.GetNonNegative("zero_lift_drag", c.zero_lift_drag);
  c.induced_drag_factor = t.GetNonNegative("induced_drag_factor", c.induced_drag_factor);
  c.post_stall_normal = t.GetPositive("post_stall_normal", c.post_stall_normal);
  s.servo = ReadServo(t, s.servo);
  return s;
}

ControlPlaneSettings ReadPlane(const ConfigTable& t) {
  ControlPlaneSettings s;
  s.name = t.GetString("name");
  const std::string control = t.GetString("control");
  if (control == "rudder") {
    s.slot = kRudder;
  } else if (control == "stern_plane") {
    s.slot = kSternPlane;
  } else if (control == "bow_plane") {
    s.slot = kBowPlane;
  } else {
    t.Fail("control", "'" + control + "' is not one of rudder, stern_plane, bow_plane");
  }
  s.servo = ReadServo(t, s.servo);
  return s;
}

BallastTankSettings ReadBallast(const ConfigTable& t) {
  BallastTankSettings s;
  s.name = t.GetString("name");
  s.position = t.GetVector3("position");
  s.capacity = t.GetPositive("capacity", s.capacity);
  s.initial_volume = t.GetNonNegative("initial_volume", 0.0);
  if (s.initial_volume > s.capacity) t.Fail("initial_volume", "exceeds the capacity");
  s.valve_area = t.GetPositive("valve_area", s.valve_area);
  s.discharge_coefficient = t.GetPositive("discharge_coefficient", s.discharge_coefficient);
  if (s.discharge_coefficient > 1) t.Fail("discharge_coefficient", "must be <= 1");
  s.pump_max_flow = t.GetPositive("pump_max_flow", s.pump_max_flow);
  s.pump_shutoff_pressure = t.GetPositive("pump_shutoff_pressure", s.pump_shutoff_pressure);
  s.tank_pressure = t.GetDouble("tank_pressure", 0.0);
  return s;
}

TrimSystemSettings ReadTrim(const ConfigTable& t) {
  TrimSystemSettings s;
  s.name = t.GetString("name");
  s.forward_position = t.GetVector3("forward_position");
  s.aft_position = t.GetVector3("aft_position");
  s.mass = t.GetPositive("mass", s.mass);
  s.max_transfer_rate = t.GetPositive("max_transfer_rate", s.max_transfer_rate);
  s.initial_forward_fraction = t.GetDouble("initial_forward_fraction", 0.5);
  if (!(s.initial_forward_fraction >= 0 && s.initial_forward_fraction <= 1))
    t.Fail("initial_forward_fraction", "must be in [0, 1]");
  return s;
}

// Builds one actuator from its table, turning a settings check into an error at the table.
template <class Make>
void Build(const ConfigTable& t, std::string_view configuration, Vehicle* vehicle,
           const Make& make) {
  if (t.Has("configuration") && t.GetString("configuration") != configuration) {
    t.MarkUsed("configuration");
    for (const std::string& key : t.Keys()) t.MarkUsed(key);
    return;
  }
  std::unique_ptr<Effector> effector;
  try {
    effector = make(t);
  } catch (const std::invalid_argument& e) {
    t.FailTable(e.what());
  }
  t.CheckNoUnknownKeys();
  for (const auto& other : vehicle->effectors) {
    if (other->name() == effector->name()) t.Fail("name", "another actuator has this name");
  }
  vehicle->effectors.push_back(std::move(effector));
}

const Effector* FindIn(const Vehicle& vehicle, std::string_view name) {
  for (const auto& e : vehicle.effectors)
    if (e->name() == name) return e.get();
  return nullptr;
}

}  // namespace

void ReadActuators(const ConfigTable& root, std::string_view requested, Vehicle* vehicle) {
  const std::optional<ConfigTable> found = root.FindTable("actuators");
  if (!found) {
    if (!requested.empty())
      throw ConfigError(root.document().source(), 0, "actuators",
                        "no configuration '" + std::string(requested) + "' (no [actuators])");
    return;
  }
  const ConfigTable& a = *found;
  const std::string fallback = a.GetString("default_configuration", "");
  const std::string configuration = requested.empty() ? fallback : std::string(requested);
  vehicle->configuration = configuration;

  for (const ConfigTable& t : TablesOf(a, "thruster"))
    Build(t, configuration, vehicle,
          [](const ConfigTable& t) { return std::make_unique<Thruster>(ReadThruster(t)); });
  for (const ConfigTable& t : TablesOf(a, "propulsor"))
    Build(t, configuration, vehicle, [](const ConfigTable& t) {
      VectoredPropulsorSettings s;
      s.thruster = ReadThruster(t);
      const ConfigTable azimuth = t.GetTable("azimuth");
      const ConfigTable elevation = t.GetTable("elevation");
      s.azimuth = ReadServo(azimuth, s.azimuth);
      s.elevation = ReadServo(elevation, s.elevation);
      azimuth.CheckNoUnknownKeys();
      elevation.CheckNoUnknownKeys();
      // The shroud as a ring wing (propulsor.h): `duct = { diameter, chord, ... }`.
      if (const std::optional<ConfigTable> duct = t.FindTable("duct")) {
        DuctSettings& d = s.duct;
        for (const char* key : {"diameter", "chord"})
          if (!(duct->GetDouble(key) > 0)) duct->Fail(key, "must be > 0");
        d.diameter = duct->GetDouble("diameter");
        d.chord = duct->GetDouble("chord");
        d.lift_slope = duct->GetPositive("lift_slope", RingWingLiftSlope(d.diameter / d.chord));
        d.center_of_pressure = duct->GetDouble("center_of_pressure", d.center_of_pressure);
        duct->CheckNoUnknownKeys();
      }
      return std::make_unique<VectoredPropulsor>(s);
    });
  for (const ConfigTable& t : TablesOf(a, "fin"))
    Build(t, configuration, vehicle,
          [](const ConfigTable& t) { return std::make_unique<ControlSurface>(ReadFin(t)); });
  for (const ConfigTable& t : TablesOf(a, "plane"))
    Build(t, configuration, vehicle,
          [](const ConfigTable& t) { return std::make_unique<ControlPlane>(ReadPlane(t)); });
  for (const ConfigTable& t : TablesOf(a, "ballast"))
    Build(t, configuration, vehicle,
          [](const ConfigTable& t) { return std::make_unique<BallastTank>(ReadBallast(t)); });
  for (const ConfigTable& t : TablesOf(a, "trim"))
    Build(t, configuration, vehicle,
          [](const ConfigTable& t) { return std::make_unique<TrimSystem>(ReadTrim(t)); });

  if (!configuration.empty()) {
    // A configuration must select something, or it is a typo.
    bool used = false;
    for (const char* kind : {"thruster", "propulsor", "fin", "plane", "ballast", "trim"})
      for (const ConfigTable& t : TablesOf(a, kind))
        used = used || (t.Has("configuration") && t.GetString("configuration") == configuration);
    if (!used)
      a.Fail(requested.empty() ? "default_configuration" : "configuration",
             "no actuator has configuration = \"" + configuration + "\"");
  }

  // Roles, per configuration: [actuators.roles] or [actuators.roles.<configuration>].
  if (const std::optional<ConfigTable> roles_table = a.FindTable("roles")) {
    // Keys other than the role fields are per-configuration tables: read the chosen one.
    const std::vector<std::string> fields = {"rudder", "stern_plane", "propulsion", "cruise_rpm"};
    std::optional<ConfigTable> r = roles_table;
    for (const std::string& key : roles_table->Keys()) {
      if (std::find(fields.begin(), fields.end(), key) != fields.end()) continue;
      if (key == configuration) {
        r = roles_table->GetTable(key);
      } else {
        roles_table->GetTable(key);  // must be a table (another configuration's roles)
      }
    }
    VehicleRoles& roles = vehicle->roles;
    roles.rudder = r->GetString("rudder", "");
    roles.stern_plane = r->GetString("stern_plane", "");
    roles.propulsion = r->GetString("propulsion", "");
    roles.cruise_rpm = r->GetDouble("cruise_rpm", 0.0);
    for (const char* key : {"rudder", "stern_plane", "propulsion"}) {
      const std::string name = r->GetString(key, "");
      if (!name.empty() && !FindIn(*vehicle, name))
        r->Fail(key, "no actuator named '" + name + "' in this configuration");
    }
    r->CheckNoUnknownKeys();
    roles_table->CheckNoUnknownKeys();
  }
  a.CheckNoUnknownKeys();
}

}  // namespace avalon::internal
