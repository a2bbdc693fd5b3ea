// The trim controller's integral against the mercury's transfer lag, on a state set here (no
// Bullet, no trim physics): the oracle is the hydrostatic equilibrium, x_G − x_B = −BG·tan θ.
#include "avalon/docking/trim_controller.h"

#include <cmath>

#include <gtest/gtest.h>

#include "avalon/actuators/trim.h"
#include "avalon/docking/autopilot.h"
#include "avalon/frames.h"

namespace avalon {
namespace {

TEST(TrimController, AfterATransferTheIntegralDoesNotActOnTheTransfersLag) {
  // The DSRV's fore-and-aft mercury (dsrv.toml: 1500 kg, tanks at ±6 m), BG 0.20 m, 37 t.
  TrimSystemSettings settings;
  settings.forward_position = Vector3(6, 0, 0.9);
  settings.aft_position = Vector3(-6, 0, 0.9);
  settings.mass = 1500;
  settings.max_transfer_rate = 5;
  TrimSystem trim(settings);
  VehicleState s;
  s.mass = 37000;
  s.center_of_gravity = Vector3(0, 0, 0.2);
  const double gravity = 9.80665, bg = 0.2;
  const double pitch = -33.75 * M_PI / 180;
  TrimController controller({&trim}, s);
  s.R_NS = RotationFromEuler({0, pitch, 0});
  // While the mercury travels the thrusters hold the DSRV at the target pitch against the whole
  // righting moment: they hold W·BG·sin θ, bow down. 60 s of a transfer that has not arrived.
  const double dt = 1.0 / 240;
  const Eigen::Vector2d held(0, s.mass * gravity * bg * std::sin(pitch));
  for (int i = 0; i < 60 * 240; ++i) controller.Update(dt, s, 0, pitch, true, held, gravity);
  ASSERT_NE(trim.target_forward_fraction(), trim.forward_fraction());  // still on its way
  // The mercury arrives where the target pitch is the equilibrium, and from then on it follows
  // every command at once (the CG with it), with the DSRV on its target pitch and the thrusters
  // holding nothing: the trim has nothing to correct, and its split must stay where it is. A
  // filter that had seen the transfer's lag wound the integral 5.7 deg bow down (its limit) and
  // moved the split from 0.7 to 0.76 instead.
  const double x_arrived = TrimFeedForward(bg, 0, pitch).y();
  trim.ResetForwardFraction(0.7);
  for (int i = 0; i < 60 * 240; ++i) {
    s.center_of_gravity.x() =
        x_arrived + (trim.forward_fraction() - 0.7) * settings.mass * 12.0 / s.mass;
    controller.Update(dt, s, 0, pitch, true, Eigen::Vector2d::Zero(), gravity);
    trim.ResetForwardFraction(trim.target_forward_fraction());
  }
  // 1e-6 of the split is 1.5 g of mercury; the very first substep, before the transfer was
  // commanded, integrated one substep of the lag (1e-8 rad, 5e-9 of the split).
  EXPECT_NEAR(trim.forward_fraction(), 0.7, 1e-6);
}

}  // namespace
}  // namespace avalon
