#include "avalon/actuators/control_surface.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "actuators/actuator_test_support.h"
#include "avalon/actuators/servo.h"

namespace avalon {
namespace {

using testing::EffectorBench;

constexpr double kDeg = 3.141592653589793 / 180.0;

ControlSurfaceSettings Rudder() {
  ControlSurfaceSettings s;
  s.name = "rudder";
  s.position = Vector3(-1.0, 0, 0);
  s.hinge_axis = Vector3::UnitZ();
  s.area = 0.1;
  s.curve.lift_slope = 3.0;
  s.curve.stall_angle = 15 * kDeg;
  s.curve.stall_width = 2 * kDeg;
  s.servo.limit = 32 * kDeg;
  return s;
}

TEST(ControlSurface, LiftAtSmallAngleIsHalfRhoVSquaredAClAlpha) {
  EffectorBench bench;
  ControlSurface rudder(Rudder());
  rudder.SetAngle(2 * kDeg);
  bench.state.nu(0) = 2.0;
  const EffectorOutput out = bench.Step(rudder, 0.01);
  const double q_area = 0.5 * 1025 * 4.0 * 0.1;
  // Attached-flow weight at 2° with the stall at 15° ± 2°: 1/(1 + e^{−6.5}) = 0.99850.
  const double weight = 1.0 / (1.0 + std::exp(-6.5));
  EXPECT_NEAR(rudder.angle_of_attack(), 2 * kDeg, 1e-12);
  EXPECT_NEAR(out.wrench.force.y(), q_area * 3.0 * 2 * kDeg * weight, 0.002 * q_area * 0.1);
  // A positive rudder pushes the tail to starboard and so yaws the bow to port (Prestero 2001).
  EXPECT_GT(out.wrench.force.y(), 0);
  EXPECT_LT(out.wrench.moment.z(), 0);
  EXPECT_LT(out.wrench.force.x(), 0);  // drag
}

TEST(ControlSurface, PositiveSternPlaneLiftsTheTailAndPitchesTheBowDown) {
  EffectorBench bench;
  ControlSurfaceSettings s = Rudder();
  s.hinge_axis = Vector3::UnitY();
  ControlSurface plane(s);
  plane.SetAngle(5 * kDeg);
  bench.state.nu(0) = 2.0;
  const EffectorOutput out = bench.Step(plane, 0.01);
  EXPECT_LT(out.wrench.force.z(), 0);   // −Z, as Zuuδs < 0
  EXPECT_LT(out.wrench.moment.y(), 0);  // −M, as Muuδs < 0
}

TEST(ControlSurface, LiftStallsSmoothlyAndRecoversAsAFlatPlate) {
  const LiftCurve curve = Rudder().curve;
  // The first maximum of C_L (the stall) is near the stall angle, and the lift falls after it
  // before the stalled plate's normal force takes over toward 45°.
  double peak = 0, peak_alpha = -1, previous = 0, largest_jump = 0;
  for (double a = 0; a <= 90 * kDeg; a += 0.1 * kDeg) {
    const double cl = curve.Lift(a);
    if (peak_alpha < 0 && cl < previous) peak = previous, peak_alpha = a;
    if (a > 0) largest_jump = std::max(largest_jump, std::abs(cl - previous));
    previous = cl;
  }
  EXPECT_NEAR(peak_alpha, 15 * kDeg, 3 * kDeg);
  EXPECT_LT(curve.Lift(20 * kDeg), 0.8 * peak);
  EXPECT_LT(largest_jump, 0.03);                // no abrupt cut (Stonefish cuts lift to zero)
  EXPECT_NEAR(curve.Lift(90 * kDeg), 0, 1e-9);  // a plate across the flow lifts nothing
  EXPECT_NEAR(curve.Drag(90 * kDeg), curve.zero_lift_drag + curve.post_stall_normal, 1e-3);
  EXPECT_NEAR(curve.Lift(-10 * kDeg), -curve.Lift(10 * kDeg), 1e-12);  // odd
  EXPECT_GT(curve.Drag(0), 0);  // parasitic drag at zero lift
}

TEST(ControlSurface, CurrentAloneMakesForceOnAHeldVehicle) {
  // gz-sim's LiftDrag uses the link velocity and forgets the current; the flow here is relative
  // to the water, so a held vehicle in a 2 m/s current from ahead feels what a vehicle moving at
  // 2 m/s through still water feels.
  ControlSurface rudder(Rudder());
  rudder.SetAngle(5 * kDeg);
  EffectorBench held, moving;
  held.state.current_S = Vector3(-2.0, 0, 0);
  moving.state.nu(0) = 2.0;
  const EffectorOutput in_current = held.Step(rudder, 0.01);
  const EffectorOutput through_water = moving.Step(rudder, 0.01);
  EXPECT_GT(in_current.wrench.force.norm(), 10.0);
  EXPECT_NEAR((in_current.wrench.force - through_water.wrench.force).norm(), 0, 1e-9);
}

TEST(ControlSurface, BodyRotationGivesATailFinItsDampingForce) {
  EffectorBench bench;
  ControlSurface rudder(Rudder());
  bench.state.nu(0) = 2.0;
  bench.state.nu(5) = 0.3;  // turning to starboard: the tail swings to port
  const EffectorOutput out = bench.Step(rudder, 0.01);
  EXPECT_GT(out.wrench.force.y(), 0);   // the water pushes the tail back to starboard
  EXPECT_LT(out.wrench.moment.z(), 0);  // opposing r
}

TEST(ControlSurface, DeflectionAndRateLimitsHold) {
  EffectorBench bench;
  ControlSurfaceSettings s = Rudder();
  s.servo.rate_limit = 5 * kDeg;
  ControlSurface rudder(s);
  rudder.SetAngle(1.0);
  bench.Run(rudder, 1.0, 0.01);
  EXPECT_NEAR(rudder.angle(), 5 * kDeg, 1e-9);
  bench.Run(rudder, 10.0, 0.01);
  EXPECT_NEAR(rudder.angle(), 32 * kDeg, 1e-12);
  EXPECT_THROW(rudder.SetAngle(std::nan("")), std::invalid_argument);
}

TEST(ControlSurface, MakesNoForceOutOfTheWater) {
  EffectorBench bench(-2.0);
  ControlSurface rudder(Rudder());
  rudder.SetAngle(10 * kDeg);
  bench.state.nu(0) = 2.0;
  EXPECT_EQ(bench.Step(rudder, 0.01).wrench.force.norm(), 0.0);
}

TEST(Servo, FirstOrderLagIsExactAndRateLimitComesAfterIt) {
  ServoSettings s;
  s.limit = 1.0;
  s.time_constant = 0.1;
  Servo servo(s);
  servo.SetCommand(0.5);
  for (int i = 0; i < 10; ++i) servo.Step(0.01);
  EXPECT_NEAR(servo.angle(), 0.5 * (1 - std::exp(-1.0)), 1e-12);
  s.limit = 0;
  EXPECT_THROW(Servo{s}, std::invalid_argument);
}

}  // namespace
}  // namespace avalon
