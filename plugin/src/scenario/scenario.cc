#include "avalon/scenario/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "avalon/error.h"
#include "internal/config_reader.h"
#include "scenario/mission_file.h"

namespace avalon {
namespace {

using internal::ConfigDocument;
using internal::ConfigTable;

constexpr double kDegToRad = M_PI / 180.0;

double Angle(const ConfigTable& t, std::string_view key_deg, double fallback_rad) {
  return t.GetDouble(key_deg, fallback_rad / kDegToRad) * kDegToRad;
}

EulerAngles Attitude(const ConfigTable& t, std::string_view key, const EulerAngles& fallback) {
  const Vector3 deg =
      t.GetVector3(key, Vector3(fallback.roll, fallback.pitch, fallback.yaw) / kDegToRad);
  EulerAngles e{deg.x() * kDegToRad, deg.y() * kDegToRad, deg.z() * kDegToRad};
  if (std::abs(e.pitch) >= 0.5 * M_PI) t.Fail(key, "pitch must be within (-90, 90) degrees");
  return e;
}

Vector3 Unit(const ConfigTable& t, std::string_view key, const Vector3& fallback) {
  const Vector3 v = t.GetVector3(key, fallback);
  if (!(v.norm() > 1e-9)) t.Fail(key, "must not be the zero vector");
  return v.normalized();
}

MatingPhase Phase(const ConfigTable& t, std::string_view key) {
  const std::string name = t.GetString(key);
  const std::optional<MatingPhase> phase = ParseMatingPhase(name);
  if (!phase) {
    t.Fail(key, "unknown phase '" + name +
                    "' (FREE, CONTACT, SEATED, DEWATERING, SEALED, TRANSFER, FLOODING, RELEASED)");
  }
  return *phase;
}

std::filesystem::path Relative(const ConfigTable& t, std::string_view key,
                               const std::filesystem::path& directory) {
  const std::filesystem::path file = t.GetString(key);
  return file.is_absolute() || directory.empty() ? file : directory / file;
}

// The hatch seats of a features file (assets/meshes/features.toml, FLU) in S (FRD).
std::vector<SeatSpec> SeatsFromFeatures(const std::filesystem::path& path) {
  const ConfigDocument doc = ConfigDocument::FromFile(path);
  const ConfigTable root(doc.root(), doc, "");
  const ConfigTable sub = root.GetTable("submarine");
  std::vector<SeatSpec> seats;
  if (sub.Has("hatch_seats")) {
    for (const ConfigTable& s : sub.GetTableArray("hatch_seats")) {
      SeatSpec seat;
      seat.name = s.GetString("name");
      const Vector3 c = s.GetVector3("centre");
      seat.position = Vector3(c.x(), -c.y(), -c.z());
      seat.radius = s.GetPositive("outer_radius", seat.radius);
      seats.push_back(seat);
    }
  }
  if (seats.empty()) sub.Fail("hatch_seats", "the submarine mesh has no hatch seats");
  return seats;
}

void ReadSubmarine(const ConfigTable& t, const std::filesystem::path& directory,
                   SubmarineSpec* sub) {
  if (t.Has("mesh")) {
    sub->mesh = Relative(t, "mesh", directory);
    sub->mesh_line = t.LineOf("mesh");
    sub->features = t.Has("features") ? Relative(t, "features", directory)
                                      : sub->mesh.parent_path() / "features.toml";
  }
  sub->mesh_axes = t.GetString("mesh_axes", sub->mesh_axes);
  const std::string mode = t.GetString("mode", "resting");
  if (mode == "resting") {
    sub->mode = SubmarineMode::kResting;
  } else if (mode == "moving") {
    sub->mode = SubmarineMode::kMoving;
  } else {
    t.Fail("mode", "must be \"resting\" or \"moving\"");
  }
  sub->length = t.GetPositive("length", sub->length);
  sub->diameter = t.GetPositive("diameter", sub->diameter);
  if (sub->length <= sub->diameter) t.Fail("length", "must exceed the diameter");
  sub->sail_size = t.GetVector3("sail_size", sub->sail_size);
  if (!(sub->sail_size.minCoeff() >= 0)) t.Fail("sail_size", "must be >= 0");
  sub->sail_position = t.GetVector3("sail_position", sub->sail_position);
  sub->position_ned = t.GetVector3("position_ned", sub->position_ned);
  sub->attitude.roll = Angle(t, "list_deg", 0);
  sub->attitude.pitch = Angle(t, "trim_deg", 0);
  sub->attitude.yaw = Angle(t, "heading_deg", 0);
  if (std::abs(sub->attitude.roll) > 0.5 * M_PI) t.Fail("list_deg", "must be within [-90, 90]");
  // Up to 60 deg: past the DSRV's 45 deg, so that a scenario can show the refusal.
  if (std::abs(sub->attitude.pitch) > M_PI / 3) t.Fail("trim_deg", "must be within [-60, 60]");
  sub->model.time_constant = t.GetPositive("time_constant", sub->model.time_constant);
  sub->model.max_speed = t.GetNonNegative("max_speed", sub->model.max_speed);
  sub->model.max_yaw_rate = Angle(t, "max_yaw_rate_deg", sub->model.max_yaw_rate);
  if (!(sub->model.max_yaw_rate >= 0)) t.Fail("max_yaw_rate_deg", "must be >= 0");
  sub->speed = t.GetDouble("speed", sub->speed);
  sub->yaw_rate = Angle(t, "yaw_rate_deg", sub->yaw_rate);
  if (t.Has("seat")) {
    sub->seats.clear();
    for (const ConfigTable& s : t.GetTableArray("seat")) {
      SeatSpec seat;
      seat.name = s.GetString("name");
      seat.position = s.GetVector3("position");
      seat.radius = s.GetPositive("radius", seat.radius);
      for (const SeatSpec& other : sub->seats) {
        if (other.name == seat.name) s.Fail("name", "seat '" + seat.name + "' given twice");
      }
      s.CheckNoUnknownKeys();
      sub->seats.push_back(seat);
    }
    if (sub->seats.empty()) t.Fail("seat", "needs at least one seat");
  } else {
    t.MarkUsed("seat");
    if (!sub->mesh.empty()) sub->seats = SeatsFromFeatures(sub->features);
  }
  t.CheckNoUnknownKeys();
}

// Whether a vehicle file has a [geometry] table (its mesh is then the DSRV's shape on the meshes).
// A file that cannot be read is reported when the runner loads it, not here.
bool HasGeometryTable(const std::filesystem::path& vehicle_file) {
  try {
    return ConfigDocument::FromFile(vehicle_file).root().contains("geometry");
  } catch (const ConfigError&) {
    return false;
  }
}

void ReadDsrv(const ConfigTable& t, const std::filesystem::path& directory, DsrvSpec* d) {
  std::filesystem::path file = t.GetString("vehicle");
  d->vehicle_file = file.is_absolute() || directory.empty() ? file : directory / file;
  d->vehicle_has_geometry = HasGeometryTable(d->vehicle_file);
  if (t.Has("mesh")) {
    d->mesh = Relative(t, "mesh", directory);
    d->mesh_line = t.LineOf("mesh");
  }
  d->mesh_axes = t.GetString("mesh_axes", d->mesh_axes);
  d->configuration = t.GetString("configuration", d->configuration);
  d->position_ned = t.GetVector3("position_ned", d->position_ned);
  d->attitude = Attitude(t, "attitude_deg", d->attitude);
  d->velocity = t.GetVector3("velocity", d->velocity);
  d->hull_length = t.GetPositive("hull_length", d->hull_length);
  d->hull_diameter = t.GetPositive("hull_diameter", d->hull_diameter);
  if (d->hull_length <= d->hull_diameter) t.Fail("hull_length", "must exceed hull_diameter");
  d->hull_center = t.GetVector3("hull_center", d->hull_center);
  d->rim_center = t.GetVector3("rim_center", d->rim_center);
  d->rim_axis = Unit(t, "rim_axis", d->rim_axis);
  const std::int64_t spheres = t.GetInt("rim_spheres", d->rim_spheres);
  if (spheres < 3 || spheres > 64) t.Fail("rim_spheres", "must be in [3, 64]");
  d->rim_spheres = int(spheres);
  d->rim_sphere_radius = t.GetPositive("rim_sphere_radius", d->rim_sphere_radius);
  d->cabin = t.GetVector3("cabin", d->cabin);
  d->ballast = t.GetVector3("ballast", d->ballast);
  if (t.Has("ballast_volume")) {
    d->ballast_volume = t.GetNonNegative("ballast_volume", 0);
    d->ballast_volume_line = t.LineOf("ballast_volume");
  }
  d->friction = t.GetNonNegative("friction", d->friction);
  if (t.Has("battery_capacity_kWh"))
    d->battery_capacity = t.GetPositive("battery_capacity_kWh", 0.0) * 3.6e6;
  t.CheckNoUnknownKeys();
}

void ReadMating(const ConfigTable& t, MatingSettings* m) {
  // Types here; ranges in one place, CheckMatingSettings (mating.h), reported at the file's key.
  const std::optional<ConfigTable> s = t.FindTable("skirt");
  if (s) {
    SkirtSettings& k = m->skirt;
    k.rim_radius = s->GetDouble("rim_radius", k.rim_radius);
    k.volume = s->GetDouble("volume", k.volume);
    k.pump_rate = s->GetDouble("pump_rate", k.pump_rate);
    k.pump_time_constant = s->GetDouble("pump_time_constant", k.pump_time_constant);
    k.discharge_coefficient = s->GetDouble("discharge_coefficient", k.discharge_coefficient);
    k.gasket_compliance = s->GetDouble("gasket_compliance", k.gasket_compliance);
    k.residual_gap = s->GetDouble("residual_gap", k.residual_gap);
    k.flood_valve_area = s->GetDouble("flood_valve_area", k.flood_valve_area);
    s->CheckNoUnknownKeys();
  }
  m->tilt_tolerance = Angle(t, "tilt_tolerance_deg", m->tilt_tolerance);
  m->offset_tolerance = t.GetDouble("offset_tolerance", m->offset_tolerance);
  m->seat_hold_time = t.GetDouble("seat_hold_time", m->seat_hold_time);
  m->contact_loss_time = t.GetDouble("contact_loss_time", m->contact_loss_time);
  m->hard_landing_speed = t.GetDouble("hard_landing_speed", m->hard_landing_speed);
  m->seat_timeout = t.GetDouble("seat_timeout", m->seat_timeout);
  m->dewater_stall_time = t.GetDouble("dewater_stall_time", m->dewater_stall_time);
  m->imposed_gap = t.GetDouble("imposed_gap", m->imposed_gap);
  m->seal_loss_fraction = t.GetDouble("seal_loss_fraction", m->seal_loss_fraction);
  m->automatic = t.GetBool("automatic", m->automatic);
  m->hatch_time = t.GetDouble("hatch_time", m->hatch_time);
  // Saturated into an int; the range is CheckMatingSettings's.
  const std::int64_t rescuees = t.GetInt("rescuees", m->rescuees);
  m->rescuees = int(std::clamp<std::int64_t>(rescuees, std::numeric_limits<int>::min(),
                                             std::numeric_limits<int>::max()));
  m->rescuee_mass = t.GetDouble("rescuee_mass", m->rescuee_mass);
  m->transfer_interval = t.GetDouble("transfer_interval", m->transfer_interval);
  m->clear_height = t.GetDouble("clear_height", m->clear_height);
  m->ballast_limit = t.GetDouble("ballast_limit", m->ballast_limit);
  t.CheckNoUnknownKeys();
  if (const std::optional<SettingProblem> problem = CheckMatingSettings(*m)) {
    const std::string& field = problem->field;
    constexpr std::string_view kSkirt = "skirt.";
    if (field.compare(0, kSkirt.size(), kSkirt) == 0) {
      const std::string key = field.substr(kSkirt.size());
      if (s) s->Fail(key, problem->message);
      t.Fail(field, problem->message);
    }
    // The file gives the tilt tolerance in degrees.
    t.Fail(field == "tilt_tolerance" ? "tilt_tolerance_deg" : field, problem->message);
  }
}

void ReadAutopilot(const ConfigTable& t, AutopilotSettings* a) {
  a->position_bandwidth = t.GetPositive("position_bandwidth", a->position_bandwidth);
  a->attitude_bandwidth = t.GetPositive("attitude_bandwidth", a->attitude_bandwidth);
  a->damping_ratio = t.GetPositive("damping_ratio", a->damping_ratio);
  a->integral_time = t.GetPositive("integral_time", a->integral_time);
  a->integral_limit = t.GetNonNegative("integral_limit", a->integral_limit);
  a->reference_deceleration = t.GetPositive("reference_deceleration", a->reference_deceleration);
  a->speed_gain = t.GetPositive("speed_gain", a->speed_gain);
  a->transit_speed = t.GetPositive("transit_speed", a->transit_speed);
  a->standoff = t.GetPositive("standoff", a->standoff);
  a->capture_radius = t.GetPositive("capture_radius", a->capture_radius);
  a->capture_heading = Angle(t, "capture_heading_deg", a->capture_heading);
  a->capture_attitude = Angle(t, "capture_attitude_deg", a->capture_attitude);
  if (!(a->capture_heading > 0)) t.Fail("capture_heading_deg", "must be > 0");
  if (!(a->capture_attitude > 0)) t.Fail("capture_attitude_deg", "must be > 0");
  a->capture_time = t.GetNonNegative("capture_time", a->capture_time);
  a->descent_speed = t.GetPositive("descent_speed", a->descent_speed);
  a->press_force = t.GetNonNegative("press_force", a->press_force);
  a->ascent_speed = t.GetPositive("ascent_speed", a->ascent_speed);
  t.CheckNoUnknownKeys();
}

TimelineEntry ReadEntry(const ConfigTable& t, const SubmarineSpec& sub) {
  TimelineEntry e;
  e.time = t.GetNonNegative("time", 0);
  e.line = t.LineOf("time");
  const std::string goal = t.Has("goal") ? t.GetString("goal") : std::string();
  const std::string command = t.Has("command") ? t.GetString("command") : std::string();
  if (goal.empty() == command.empty()) {
    t.FailTable("each timeline entry needs exactly one of `goal` or `command`");
  }
  if (!goal.empty()) {
    if (goal == "off") {
      e.kind = TimelineEntry::Kind::kGoalOff;
    } else if (goal == "hold") {
      e.kind = TimelineEntry::Kind::kGoalHold;
      HoldGoal& h = e.hold;
      const bool depth = t.Has("depth"), altitude = t.Has("altitude");
      if (depth && altitude) t.Fail("altitude", "give depth or altitude, not both");
      h.vertical = depth      ? VerticalReference::kDepth
                   : altitude ? VerticalReference::kAltitude
                              : VerticalReference::kNone;
      h.depth = t.GetDouble("depth", 0);
      h.altitude = t.GetDouble("altitude", 0);
      h.hold_heading = t.Has("heading_deg");
      h.heading = Angle(t, "heading_deg", 0);
      h.hold_speed = t.Has("speed");
      h.speed = t.GetDouble("speed", 0);
    } else if (goal == "station") {
      e.kind = TimelineEntry::Kind::kGoalStation;
      e.position_ned = t.GetVector3("position_ned");
      e.heading = Angle(t, "heading_deg", 0);
    } else if (goal == "land") {
      e.kind = TimelineEntry::Kind::kGoalLand;
      e.seat = t.GetString("seat", sub.seats.front().name);
      const bool known = std::any_of(sub.seats.begin(), sub.seats.end(),
                                     [&](const SeatSpec& s) { return s.name == e.seat; });
      if (!known) t.Fail("seat", "the submarine has no seat '" + e.seat + "'");
      e.match_attitude = t.GetBool("match_attitude", true);
      e.athwartships = t.GetBool("athwartships", false);
    } else if (goal == "depart") {
      e.kind = TimelineEntry::Kind::kGoalDepart;
    } else {
      t.Fail("goal", "unknown goal '" + goal + "' (off, hold, station, land, depart)");
    }
  } else if (command == "thruster") {
    e.kind = TimelineEntry::Kind::kThruster;
    e.name = t.GetString("name");
    e.value = t.GetDouble("value");
    if (std::abs(e.value) > 1) t.Fail("value", "must be in [-1, 1]");
  } else if (command == "trim") {
    e.kind = TimelineEntry::Kind::kTrim;
    e.name = t.GetString("name");
    e.value = t.GetDouble("value");
    if (e.value < 0 || e.value > 1) t.Fail("value", "must be in [0, 1]");
  } else if (command == "mating") {
    e.kind = TimelineEntry::Kind::kMating;
    const std::string action = t.GetString("action");
    if (action == "dewater") {
      e.action = MatingAction::kDewater;
    } else if (action == "transfer") {
      e.action = MatingAction::kTransfer;
    } else if (action == "flood") {
      e.action = MatingAction::kFlood;
    } else {
      t.Fail("action", "unknown mating action '" + action + "' (dewater, transfer, flood)");
    }
  } else if (command == "current") {
    e.kind = TimelineEntry::Kind::kCurrent;
    e.velocity_ned = t.GetVector3("velocity_ned");
  } else if (command == "submarine") {
    e.kind = TimelineEntry::Kind::kSubmarine;
    if (sub.mode != SubmarineMode::kMoving) t.Fail("command", "the submarine is not \"moving\"");
    e.speed = t.GetDouble("speed");
    e.yaw_rate = Angle(t, "yaw_rate_deg", 0);
  } else if (command == "operator") {
    // The operator's hand (avalon/scenario/operator_console.h), so a scenario can fly by hand.
    e.kind = TimelineEntry::Kind::kOperator;
    const std::string input = t.GetString("input");
    const std::optional<OperatorCommand> op = ParseOperatorCommand(input);
    if (!op) t.Fail("input", "unknown operator command '" + input + "'");
    if (!IsVehicleCommand(*op)) {
      t.Fail("input", "'" + input + "' is a display command; the timeline takes vehicle commands");
    }
    const bool submarine_order = *op == OperatorCommand::kSubmarineCourseLeft ||
                                 *op == OperatorCommand::kSubmarineCourseRight ||
                                 *op == OperatorCommand::kSubmarineAhead ||
                                 *op == OperatorCommand::kSubmarineStop;
    if (submarine_order && sub.mode != SubmarineMode::kMoving) {
      t.Fail("input", "'" + input + "' orders the submarine, which is not \"moving\"");
    }
    e.operator_command = *op;
  } else {
    t.Fail("command", "unknown command '" + command +
                          "' (thruster, trim, mating, current, submarine, operator)");
  }
  t.CheckNoUnknownKeys();
  return e;
}

void ReadCriteria(const ConfigTable& t, ScenarioCriteria* c) {
  if (t.Has("reach")) c->reach = Phase(t, "reach");
  c->within = t.GetPositive("within", c->within);
  if (t.Has("avoid")) c->avoid = Phase(t, "avoid");
  if (t.Has("hard_landing")) c->hard_landing = t.GetBool("hard_landing");
  if (t.Has("mating_failure")) c->mating_failure = t.GetBool("mating_failure");
  c->failure_contains = t.GetString("failure_contains", "");
  if (t.Has("lift_clear")) c->lift_clear = t.GetBool("lift_clear");
  if (t.Has("min_clearance")) c->min_clearance = t.GetDouble("min_clearance");
  if (t.Has("hull_contact")) c->contact = t.GetBool("hull_contact");
  if (t.Has("max_rescuees_left")) c->max_rescuees_short = t.GetNonNegative("max_rescuees_left", 0);
  t.CheckNoUnknownKeys();
}

Scenario Read(const ConfigDocument& doc, const std::filesystem::path& directory) {
  Scenario s;
  s.source = doc.source();
  const ConfigTable root(doc.root(), doc, "");
  s.name = root.GetString("name");
  s.description = root.GetString("description", "");
  s.duration = root.GetPositive("duration", s.duration);
  if (s.duration > 1e6) root.Fail("duration", "must be <= 1e6 s");
  const std::int64_t rate = root.GetInt("substeps_per_second", s.substeps_per_second);
  if (rate < 10 || rate > 10000) root.Fail("substeps_per_second", "must be in [10, 10000]");
  s.substeps_per_second = int(rate);
  s.telemetry_interval = root.GetNonNegative("telemetry_interval", s.telemetry_interval);

  if (std::optional<ConfigTable> t = root.FindTable("seabed")) {
    s.seabed_depth = t->GetPositive("depth", s.seabed_depth);
    s.seabed_friction = t->GetNonNegative("friction", s.seabed_friction);
    SeabedMeshSpec& bed = s.seabed_mesh;
    if (t->Has("mesh")) {
      bed.path = Relative(*t, "mesh", directory);
      bed.line = t->LineOf("mesh");
    }
    const std::string shape = t->GetString("shape", "heightfield");
    if (shape == "heightfield") {
      bed.shape = SeabedMeshSpec::Shape::kHeightfield;
    } else if (shape == "bvh") {
      bed.shape = SeabedMeshSpec::Shape::kBvh;
    } else {
      t->Fail("shape", "must be \"heightfield\" or \"bvh\"");
    }
    bed.spacing = t->GetPositive("spacing", bed.spacing);
    if ((t->Has("shape") || t->Has("spacing")) && bed.path.empty()) {
      t->Fail(t->Has("shape") ? "shape" : "spacing", "applies only to a seabed mesh (`mesh`)");
    }
    t->CheckNoUnknownKeys();
  }
  if (std::optional<ConfigTable> t = root.FindTable("water")) {
    s.water.density = t->GetPositive("density", s.water.density);
    t->CheckNoUnknownKeys();
  }
  if (std::optional<ConfigTable> t = root.FindTable("current")) {
    s.water.current.velocity_ned = t->GetVector3("velocity_ned", Vector3::Zero());
    if (std::optional<ConfigTable> v = t->FindTable("variation")) {
      CurrentVariation& cv = s.water.current.variation;
      cv.enabled = true;
      cv.time_constant = v->GetPositive("time_constant", cv.time_constant);
      cv.sigma_ned = v->GetVector3("sigma_ned", cv.sigma_ned);
      if (!(cv.sigma_ned.minCoeff() >= 0)) v->Fail("sigma_ned", "must be >= 0");
      const std::int64_t seed = v->GetInt("seed", 1);
      if (seed < 0) v->Fail("seed", "must be >= 0");
      cv.seed = std::uint64_t(seed);
      v->CheckNoUnknownKeys();
    }
    t->CheckNoUnknownKeys();
  }
  if (std::optional<ConfigTable> t = root.FindTable("submarine")) {
    ReadSubmarine(*t, directory, &s.submarine);
  }
  if (std::optional<ConfigTable> t = root.FindTable("mother")) {
    s.mother.emplace();
    ReadSubmarine(*t, directory, &*s.mother);
    if (s.mother->mode != SubmarineMode::kMoving) t->Fail("mode", "the mother must be \"moving\"");
    if (s.mother->mesh != s.submarine.mesh) {
      t->Fail("mesh", "the mother submarine must use the [submarine] mesh");
    }
  }
  if (std::optional<ConfigTable> t = root.FindTable("mission")) {
    s.mission = internal::ReadMissionSettings(*t);
    if (!s.mother) t->FailTable("a mission needs a [mother] submarine");
    for (const std::string* seat : {&s.mission->mother_seat, &s.mission->rescue_seat}) {
      const bool known = std::any_of(s.submarine.seats.begin(), s.submarine.seats.end(),
                                     [&](const SeatSpec& k) { return k.name == *seat; });
      if (!known) {
        t->Fail(seat == &s.mission->mother_seat ? "mother_seat" : "rescue_seat",
                "the submarine has no seat '" + *seat + "'");
      }
    }
  } else if (s.mother) {
    root.Fail("mother", "a [mother] submarine needs a [mission]");
  }
  ReadDsrv(root.GetTable("dsrv"), directory, &s.dsrv);
  const bool meshes =
      !s.submarine.mesh.empty() && (!s.dsrv.mesh.empty() || s.dsrv.vehicle_has_geometry);
  s.collision = meshes ? CollisionModel::kMeshes : CollisionModel::kPrimitives;
  if (root.Has("collision")) {
    const std::string c = root.GetString("collision");
    if (c == "meshes") {
      if (!meshes) {
        root.Fail("collision",
                  "\"meshes\" needs [submarine] mesh, and a DSRV mesh: [dsrv] mesh or a "
                  "[geometry] table in the vehicle file");
      }
      s.collision = CollisionModel::kMeshes;
    } else if (c == "primitives") {
      s.collision = CollisionModel::kPrimitives;
    } else {
      root.Fail("collision", "must be \"meshes\" or \"primitives\"");
    }
  }
  if (std::optional<ConfigTable> t = root.FindTable("mating")) ReadMating(*t, &s.mating);
  if (std::optional<ConfigTable> t = root.FindTable("autopilot")) ReadAutopilot(*t, &s.autopilot);
  for (const SeatSpec& seat : s.submarine.seats) {
    if (seat.radius <= s.mating.skirt.rim_radius) {
      throw ConfigError(s.source, 0, "submarine.seat",
                        "seat '" + seat.name + "' is smaller than the skirt rim");
    }
  }
  if (root.Has("timeline")) {
    for (const ConfigTable& t : root.GetTableArray("timeline")) {
      s.timeline.push_back(ReadEntry(t, s.submarine));
    }
  } else {
    root.MarkUsed("timeline");
  }
  std::stable_sort(s.timeline.begin(), s.timeline.end(),
                   [](const TimelineEntry& a, const TimelineEntry& b) { return a.time < b.time; });
  if (std::optional<ConfigTable> t = root.FindTable("criteria")) ReadCriteria(*t, &s.criteria);
  root.CheckNoUnknownKeys();
  return s;
}

}  // namespace

std::optional<MatingPhase> ParseMatingPhase(std::string_view name) {
  for (int i = 0; i < kMatingPhaseCount; ++i) {
    if (MatingPhaseName(MatingPhase(i)) == name) return MatingPhase(i);
  }
  return std::nullopt;
}

Scenario LoadScenario(const std::filesystem::path& path) {
  const ConfigDocument doc = ConfigDocument::FromFile(path);
  return Read(doc, doc.directory());
}

Scenario ParseScenario(std::string_view toml_text, std::string_view source_name,
                       const std::filesystem::path& directory) {
  const ConfigDocument doc = ConfigDocument::FromString(toml_text, source_name);
  return Read(doc, directory);
}

}  // namespace avalon
