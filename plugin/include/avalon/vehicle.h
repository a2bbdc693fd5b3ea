// A complete vehicle: its hydrodynamic model (vehicle_file.h) plus its actuators, all read from
// one vehicle file, and a one-call way to put it on a Bullet rigid body.
//
//   avalon::Vehicle dsrv = avalon::LoadVehicle(AVALON_ASSETS_DIR "/vehicles/dsrv.toml");
//   avalon::AttachedVehicle attached = avalon::AttachVehicle(std::move(dsrv), body, water);
//   world->addAction(&attached.action());
//   attached.Get<avalon::VectoredPropulsor>("propulsor").SetRpm(200);
//   attached.Get<avalon::Thruster>("fwd_vertical_thruster").SetToggle(-1);
//
// The [actuators] section (docs/vehicles.md) lists [[actuators.thruster]], [actuators.propulsor]
// (or [[actuators.propulsor]]), [[actuators.fin]] (lift surfaces), [[actuators.plane]]
// (coefficient-form planes), [[actuators.ballast]] and [[actuators.trim]]. Any of them may carry
// `configuration = "..."`; it is then built only in that configuration (the DSRV's "vectored"
// propulsor or the thesis's "planes" approximation). The [actuators.roles] table names the
// actuators that the standard manoeuvres steer with.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "avalon/effector.h"
#include "avalon/hydrodynamics_action.h"
#include "avalon/vehicle_geometry.h"
#include "avalon/vehicle_model.h"

class btRigidBody;

namespace avalon {

class Water;

/// Actuators that the standard manoeuvres use, by name. The rudder and stern plane may be a
/// ControlSurface, a ControlPlane, or a VectoredPropulsor (its azimuth and elevation); the
/// propulsion a Thruster or a VectoredPropulsor.
struct VehicleRoles {
  std::string rudder;
  std::string stern_plane;
  std::string propulsion;
  double cruise_rpm = 0;  ///< the propulsion's nominal shaft speed [rev/min] (manoeuvres use it)
};

struct Vehicle {
  VehicleModel model;
  std::vector<std::unique_ptr<Effector>> effectors;
  VehicleRoles roles;
  std::string configuration;  ///< the one that was built ("" if the file has none)
  /// The [geometry] table's mesh (avalon/vehicle_geometry.h); nullopt for a file without one.
  std::optional<VehicleGeometry> geometry;
};

/// Reads a vehicle file: the model through LoadVehicleModel, then [actuators], then [geometry]
/// (its mesh loaded and checked against [hydrostatics], vehicle_geometry.h; the HACD collision
/// shape is made on demand by MakeVehicleCollisionShape). `configuration` "" takes the file's
/// `actuators.default_configuration`. Throws ConfigError naming file, line and field for anything
/// malformed, an unknown configuration, a role naming no actuator, a bad mesh, or a mesh whose
/// volume or centroid is more than 1 % from [hydrostatics].
Vehicle LoadVehicle(const std::filesystem::path& path, std::string_view configuration = {});
/// The same from text; `source_name` names it in errors.
Vehicle ParseVehicle(std::string_view toml_text, std::string_view source_name,
                     std::string_view configuration = {});

/// A vehicle on a body: owns the action (which owns the effectors).
class AttachedVehicle {
 public:
  explicit AttachedVehicle(std::unique_ptr<HydrodynamicsAction> action, VehicleRoles roles);

  HydrodynamicsAction& action() const { return *action_; }
  const VehicleRoles& roles() const { return roles_; }

  /// The effector of this name and type, or nullptr.
  template <class T>
  T* Find(std::string_view name) const {
    return dynamic_cast<T*>(action_->FindEffector(name));
  }
  /// The same; throws std::out_of_range when there is none of that name and type.
  template <class T>
  T& Get(std::string_view name) const {
    T* effector = Find<T>(name);
    if (!effector) throw std::out_of_range("no actuator '" + std::string(name) + "' of that type");
    return *effector;
  }

  // Role commands (std::logic_error if the vehicle has no such role; std::invalid_argument for
  // NaN/inf). Angles follow the SNAME fin signs (+rudder turns to port, +stern plane dives).
  void SetRudder(double angle);       ///< [rad]
  void SetSternPlane(double angle);   ///< [rad]
  void SetPropulsionRpm(double rpm);  ///< [rev/min]
  double rudder_limit() const;        ///< the rudder role's deflection limit [rad]
  double stern_plane_limit() const;   ///< [rad]

 private:
  std::unique_ptr<HydrodynamicsAction> action_;
  VehicleRoles roles_;
};

/// Creates the HydrodynamicsAction for the body, adds the effectors in the vehicle's order (by
/// kind: thrusters, propulsors, fins, planes, ballast, trim; each kind in file order) and binds the
/// coefficient-form planes to it. With a [geometry] mesh the action's hull is a MeshHull of it
/// (exact partial submersion at the surface); without one, the always-submerged hull of
/// [hydrostatics]. The body's collision shape is the caller's (MakeVehicleCollisionShape gives
/// the mesh's). The caller adds action() to the world (after the water). Throws what
/// HydrodynamicsAction throws.
AttachedVehicle AttachVehicle(Vehicle vehicle, btRigidBody* body, const Water& water,
                              const HydrodynamicsSettings& settings = {});

}  // namespace avalon
