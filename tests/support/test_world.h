// A small Bullet world for tests (Jolt's PhysicsTestContext in spirit): create a world with a given
// "up", add a vehicle body with its hydrodynamics, step, read the NED state.
#pragma once

#include <memory>
#include <type_traits>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include "avalon/hydrodynamics_action.h"
#include "avalon/vehicle_model.h"
#include "avalon/water.h"

namespace avalon::testing {

/// True when Bullet was built with single-precision btScalar.
inline constexpr bool kSinglePrecision = std::is_same_v<btScalar, float>;

/// Which way is up in the test world, and a rotation of the whole scene about the vertical.
struct WorldFrame {
  enum class Up { kZ, kY } up = Up::kZ;
  double yaw_about_vertical = 0;  ///< rotates the scene's horizontal axes [rad]
};

class TestWorld {
 public:
  explicit TestWorld(const WorldFrame& frame = {}, const WaterSettings& water = {});
  ~TestWorld();

  btDiscreteDynamicsWorld& world() { return *world_; }
  Water& water() { return *water_; }

  /// Adds a body for `model` with a sphere collision shape of radius `collision_radius`, placed so
  /// that O is at `position_ned` with attitude `attitude`, and attaches a HydrodynamicsAction.
  HydrodynamicsAction& AddVehicle(const VehicleModel& model, const Vector3& position_ned,
                                  const EulerAngles& attitude = {}, double collision_radius = 0.5,
                                  const HydrodynamicsSettings& settings = {});
  /// Sets the body velocity from NED-free body velocities of O in S (ν = [u v w p q r]).
  void SetBodyVelocity(HydrodynamicsAction& action, const Vector6& nu);

  /// Steps `seconds` of simulation at a fixed substep (one substep per stepSimulation call).
  void Run(double seconds, double substep = 1.0 / 240.0);

 private:
  std::unique_ptr<btDefaultCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::unique_ptr<Water> water_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btDefaultMotionState>> motion_states_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::vector<std::unique_ptr<HydrodynamicsAction>> actions_;
};

/// R_WN for a world frame: the NED axes expressed in that world.
Matrix3 WorldFromNed(const WorldFrame& frame);

}  // namespace avalon::testing
