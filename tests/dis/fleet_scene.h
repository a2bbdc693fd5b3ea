// A thousand-vehicle DIS exercise for tests and benchmarks: N REMUS 100s (assets/vehicles/
// remus100.toml) in one HydrodynamicsFleet, in a plain z-up Bullet world, each published by one
// DisPublisher with its own Player. Vehicle i holds its own surge thrust and yaw moment, so the
// fleet turns circles of different sizes and speeds, and the Players' thresholds fire at
// different times (as they would in an exercise, not all in one frame).
#pragma once

#include <memory>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include "avalon/dis/publisher.h"
#include "avalon/hydrodynamics_fleet.h"
#include "avalon/water.h"

namespace avalon::testing {

class DisFleetScene {
 public:
  /// `every_frame`: Players that send every frame (thresholds and heartbeat ~0) instead of the
  /// IEEE 1278.1 defaults (1 m, 3°, 5 s).
  DisFleetScene(int vehicles, const UdpSettings& udp, bool every_frame);
  ~DisFleetScene();

  /// One frame of `dt` [s] (one Bullet substep), then Publish for every vehicle. Vehicle i is
  /// first published at frame i % 30, so that the first updates and heartbeats are spread over
  /// half a second instead of one burst.
  void Frame(double dt);

  int vehicles() const { return int(bodies_.size()); }
  double time() const { return time_; }
  const DisPublisher& publisher() const { return *publisher_; }
  const HydrodynamicsFleet& fleet() const { return *fleet_; }

 private:
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_{&config_};
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btDiscreteDynamicsWorld world_{&dispatcher_, &broadphase_, &solver_, &config_};
  std::unique_ptr<Water> water_;
  btSphereShape shape_{0.2};
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::unique_ptr<HydrodynamicsFleet> fleet_;
  std::unique_ptr<DisPublisher> publisher_;
  std::vector<int> handles_;
  double time_ = 0;
  long frame_ = 0;
};

}  // namespace avalon::testing
