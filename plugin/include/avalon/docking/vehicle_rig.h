// A vehicle alone in open water: its own Bullet world (z up, g = 9.81 m/s²), a Water, and one
// body carrying the vehicle. The standard manoeuvres, the avalon-manoeuvre tool, the vehicle
// validation tests and the benchmarks all run on it.
#pragma once

#include <memory>

#include "avalon/frames.h"
#include "avalon/types.h"
#include "avalon/vehicle.h"
#include "avalon/water.h"

class btDiscreteDynamicsWorld;
class btRigidBody;

namespace avalon {

struct VehicleRigSettings {
  Vector3 position_ned = Vector3(0, 0, 50);  ///< where O starts [m], NED
  EulerAngles attitude;                      ///< initial φ θ ψ [rad]
  WaterSettings water;                       ///< density, current (east hint is set by the rig)
  double gravity = 9.81;                     ///< [m/s²]
  double collision_radius = 0.5;             ///< the body's sphere shape [m] (nothing to hit)
  HydrodynamicsSettings hydrodynamics;
};

class VehicleRig {
 public:
  /// Throws what AttachVehicle throws.
  explicit VehicleRig(Vehicle vehicle, const VehicleRigSettings& settings = {});
  ~VehicleRig();
  VehicleRig(const VehicleRig&) = delete;
  VehicleRig& operator=(const VehicleRig&) = delete;

  AttachedVehicle& vehicle() { return *vehicle_; }
  HydrodynamicsAction& action() { return vehicle_->action(); }
  Water& water() { return *water_; }
  btDiscreteDynamicsWorld& world() { return *world_; }
  btRigidBody& body() { return *body_; }
  const VehicleState& state() const { return vehicle_->action().state(); }

  /// Sets the velocity of O, ν = [u v w p q r] in S [m/s, rad/s].
  void SetVelocity(const Vector6& nu);
  /// Moves O to a NED position with an attitude, keeping the body velocity in S.
  void SetPose(const Vector3& position_ned, const EulerAngles& attitude);
  /// One Bullet step of dt [s] (one substep).
  void Step(double dt);
  /// Steps for `seconds` at substep dt.
  void Run(double seconds, double dt);

 private:
  struct Bullet;
  std::unique_ptr<Bullet> bullet_;
  btDiscreteDynamicsWorld* world_ = nullptr;
  btRigidBody* body_ = nullptr;
  std::unique_ptr<Water> water_;
  std::unique_ptr<AttachedVehicle> vehicle_;
};

}  // namespace avalon
