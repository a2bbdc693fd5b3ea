#include "avalon/vehicle.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "actuators/actuator_tables.h"
#include "avalon/actuators/control_plane.h"
#include "avalon/actuators/control_surface.h"
#include "avalon/actuators/propulsor.h"
#include "avalon/actuators/thruster.h"
#include "avalon/error.h"
#include "avalon/geometry/mesh_hull.h"
#include "internal/config_reader.h"
#include "internal/vehicle_file_internal.h"
#include "power/battery_table.h"

namespace avalon {
namespace {

using internal::ConfigDocument;
using internal::ConfigTable;

Vehicle ParseDocument(const ConfigDocument& doc, std::string_view configuration) {
  Vehicle vehicle;
  vehicle.model = internal::ParseVehicleModelDocument(doc);
  const ConfigTable root(doc.root(), doc, "");
  internal::ReadActuators(root, configuration, &vehicle);
  vehicle.geometry = internal::ReadVehicleGeometry(root, vehicle.model);
  internal::ReadBattery(root, &vehicle);
  return vehicle;
}

}  // namespace

Vehicle LoadVehicle(const std::filesystem::path& path, std::string_view configuration) {
  return ParseDocument(ConfigDocument::FromFile(path), configuration);
}

Vehicle ParseVehicle(std::string_view toml_text, std::string_view source_name,
                     std::string_view configuration) {
  return ParseDocument(ConfigDocument::FromString(toml_text, source_name), configuration);
}

AttachedVehicle::AttachedVehicle(std::unique_ptr<HydrodynamicsAction> action, VehicleRoles roles)
    : action_(std::move(action)), roles_(std::move(roles)) {}

namespace {

void RequireFinite(double value, const char* what) {
  if (!std::isfinite(value)) throw std::invalid_argument(std::string(what) + " must be finite");
}

Effector* RoleEffector(const HydrodynamicsAction& action, const std::string& name,
                       const char* role) {
  Effector* e = name.empty() ? nullptr : action.FindEffector(name);
  if (!e) throw std::logic_error(std::string("this vehicle has no ") + role + " role");
  return e;
}

}  // namespace

void AttachedVehicle::SetRudder(double angle) {
  RequireFinite(angle, "rudder angle");
  Effector* e = RoleEffector(*action_, roles_.rudder, "rudder");
  if (auto* s = dynamic_cast<ControlSurface*>(e)) return s->SetAngle(angle);
  if (auto* p = dynamic_cast<ControlPlane*>(e)) return p->SetAngle(angle);
  if (auto* v = dynamic_cast<VectoredPropulsor*>(e)) return v->SetAzimuth(angle);
  throw std::logic_error("the rudder role names an actuator that cannot steer");
}

void AttachedVehicle::SetSternPlane(double angle) {
  RequireFinite(angle, "stern plane angle");
  Effector* e = RoleEffector(*action_, roles_.stern_plane, "stern_plane");
  if (auto* s = dynamic_cast<ControlSurface*>(e)) return s->SetAngle(angle);
  if (auto* p = dynamic_cast<ControlPlane*>(e)) return p->SetAngle(angle);
  if (auto* v = dynamic_cast<VectoredPropulsor*>(e)) return v->SetElevation(angle);
  throw std::logic_error("the stern_plane role names an actuator that cannot steer");
}

void AttachedVehicle::SetPropulsionRpm(double rpm) {
  RequireFinite(rpm, "propulsion rpm");
  Effector* e = RoleEffector(*action_, roles_.propulsion, "propulsion");
  if (auto* t = dynamic_cast<Thruster*>(e)) return t->SetRpm(rpm);
  if (auto* v = dynamic_cast<VectoredPropulsor*>(e)) return v->SetRpm(rpm);
  throw std::logic_error("the propulsion role names an actuator that cannot propel");
}

namespace {

double LimitOf(const Effector* e, bool azimuth) {
  if (auto* s = dynamic_cast<const ControlSurface*>(e)) return s->settings().servo.limit;
  if (auto* p = dynamic_cast<const ControlPlane*>(e)) return p->settings().servo.limit;
  if (auto* v = dynamic_cast<const VectoredPropulsor*>(e))
    return azimuth ? v->azimuth_limit() : v->elevation_limit();
  throw std::logic_error("the role names an actuator that cannot steer");
}

}  // namespace

double AttachedVehicle::rudder_limit() const {
  return LimitOf(RoleEffector(*action_, roles_.rudder, "rudder"), true);
}

double AttachedVehicle::stern_plane_limit() const {
  return LimitOf(RoleEffector(*action_, roles_.stern_plane, "stern_plane"), false);
}

AttachedVehicle AttachVehicle(Vehicle vehicle, btRigidBody* body, const Water& water,
                              const HydrodynamicsSettings& settings) {
  auto action = std::make_unique<HydrodynamicsAction>(body, vehicle.model, water, settings);
  if (vehicle.geometry) action->SetHull(std::make_unique<MeshHull>(vehicle.geometry->mesh_B));
  for (auto& effector : vehicle.effectors) {
    if (auto* plane = dynamic_cast<ControlPlane*>(effector.get())) plane->Bind(action.get());
    action->AddEffector(std::move(effector));
  }
  return AttachedVehicle(std::move(action), std::move(vehicle.roles));
}

}  // namespace avalon
