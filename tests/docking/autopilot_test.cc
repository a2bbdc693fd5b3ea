// Thrust allocation and the autopilot's loops on a rigid body integrated here in closed form
// (no Bullet): the oracles are the allocation identity, and the settling of critically damped
// loops with integral action against a constant disturbance.
#include "avalon/docking/autopilot.h"

#include <cmath>

#include <gtest/gtest.h>

namespace avalon {
namespace {

// The thesis's DSRV layout (Zehner 1993 Fig 1): vertical and lateral thrusters fore and aft,
// and the stern propulsor.
std::vector<ThrusterChannel> DsrvChannels() {
  return {
      {Vector3(5.5, 0, 0), Vector3(0, 0, 1), 2000},   // forward vertical
      {Vector3(-5.5, 0, 0), Vector3(0, 0, 1), 2000},  // aft vertical
      {Vector3(5.0, 0, 0), Vector3(0, 1, 0), 2000},   // forward lateral
      {Vector3(-5.0, 0, 0), Vector3(0, 1, 0), 2000},  // aft lateral
      {Vector3(-7.0, 0, 0), Vector3(1, 0, 0), 4000},  // propulsor
  };
}

TEST(ThrustAllocator, ReproducesAnyWrenchTheThrustersCanMake) {
  ThrustAllocator allocator(DsrvChannels());
  Wrench desired;
  desired.force = Vector3(1000, -500, 800);
  desired.moment = Vector3(0, 1500, -2000);
  double f[ThrustAllocator::kMaxChannels];
  allocator.Allocate(desired, f);
  const Wrench got = allocator.Achieved(f);
  EXPECT_LT((got.force - desired.force).norm(), 1e-9);
  EXPECT_LT((got.moment - desired.moment).norm(), 1e-9);
}

TEST(ThrustAllocator, IgnoresRollItCannotMakeAndClampsEachChannelToItsLimit) {
  ThrustAllocator allocator(DsrvChannels());
  Wrench roll;
  roll.moment = Vector3(1e4, 0, 0);
  double f[ThrustAllocator::kMaxChannels];
  allocator.Allocate(roll, f);
  for (int i = 0; i < allocator.channel_count(); ++i) EXPECT_NEAR(f[i], 0.0, 1e-12);
  Wrench huge;
  huge.force = Vector3(0, 0, 1e6);
  allocator.Allocate(huge, f);
  EXPECT_NEAR(std::max(std::abs(f[0]), std::abs(f[1])), 1.0, 1e-12);
  const Wrench got = allocator.Achieved(f);
  EXPECT_NEAR(got.force.z(), 4000, 1e-6);  // both vertical thrusters flat out
  // A saturated heave demand leaves surge untouched.
  huge.force.x() = 1000;
  allocator.Allocate(huge, f);
  EXPECT_NEAR(allocator.Achieved(f).force.x(), 1000, 1e-6);
}

// A neutrally buoyant body with diagonal mass, moving in the horizontal plane and heave, under
// the allocator's wrench plus a constant disturbing force (a current's drag) [N], NED.
struct PlantResult {
  Vector3 position_error;
  double heading_error;
};
PlantResult StationKeep(const Vector3& disturbance_ned, double seconds) {
  ThrustAllocator allocator(DsrvChannels());
  AutopilotSettings settings;
  Autopilot pilot(settings, allocator);
  const Vector3 goal(10, -5, 100);
  pilot.SetStation(goal, 0.3);
  VehicleState s;
  s.position_ned = Vector3(0, 0, 100);
  s.mass = 40000;
  s.submerged_volume = s.mass / 1025.0;
  Matrix6 M = Matrix6::Zero();
  M.diagonal() << 45000, 70000, 70000, 5e4, 6e5, 6e5;
  AutopilotInputs in;
  in.state = &s;
  in.mass_matrix = M;
  in.density = 1025;
  AutopilotOutputs out;
  const double dt = 0.02;
  EulerAngles attitude;  // yaw only; R_NS follows it
  for (int i = 0; i < int(seconds / dt); ++i) {
    s.R_NS = RotationFromEuler(attitude);
    pilot.Update(dt, in, &out);
    const Wrench tau = allocator.Achieved(out.fractions);
    // Semi-implicit Euler of M ν̇ = τ + disturbance, kinematics in NED with yaw only.
    Vector3 force = tau.force + s.R_NS.transpose() * disturbance_ned;
    s.nu.head<3>() += dt * force.cwiseQuotient(M.diagonal().head<3>());
    s.nu(5) += dt * tau.moment.z() / M(5, 5);
    s.position_ned += dt * s.R_NS * s.nu.head<3>();
    attitude.yaw += dt * s.nu(5);
  }
  return {goal - s.position_ned, 0.3 - attitude.yaw};
}

TEST(Autopilot, StationKeepingSettlesOnTheGoal) {
  const PlantResult r = StationKeep(Vector3::Zero(), 200);
  EXPECT_LT(r.position_error.norm(), 0.02);
  EXPECT_LT(std::abs(r.heading_error), 1e-3);
}

TEST(Autopilot, IntegralActionTakesUpASteadyCurrentDrag) {
  // 800 N across the goal: proportional control alone would leave 800 / (m ωn²) ≈ 0.13 m.
  const PlantResult r = StationKeep(Vector3(0, 800, 0), 400);
  EXPECT_LT(r.position_error.norm(), 0.02);
}

TEST(TrimFeedForward, PutsTheCentreOfGravityUnderTheBuoyancy) {
  // At the returned offset, r_G − r_B is parallel to gravity in S for that attitude.
  const double bg = 0.1, roll = 0.5, pitch = -0.2;
  const Eigen::Vector2d yx = TrimFeedForward(bg, roll, pitch);
  const Vector3 gb(yx.y(), yx.x(), bg);
  const Vector3 down_S = RotationFromEuler({roll, pitch, 0.3}).transpose() * Vector3::UnitZ();
  EXPECT_LT(gb.normalized().cross(down_S).norm(), 1e-12);
}

}  // namespace
}  // namespace avalon
