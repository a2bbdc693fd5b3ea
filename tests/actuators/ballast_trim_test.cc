#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "actuators/actuator_test_support.h"
#include "avalon/actuators/ballast.h"
#include "avalon/actuators/trim.h"

namespace avalon {
namespace {

using testing::EffectorBench;

BallastTankSettings Tank() {
  BallastTankSettings s;
  s.position = Vector3(0.5, 0, 0.3);
  s.capacity = 2.0;
  s.initial_volume = 1.0;
  s.valve_area = 1e-3;
  s.discharge_coefficient = 0.6;
  s.pump_max_flow = 0.01;
  s.pump_shutoff_pressure = 4e6;
  return s;
}

double SeaPressure(double depth) { return 1025.0 * 9.81 * depth; }

TEST(BallastTank, FloodsThroughTheOrificeAtCdASqrt2DeltaPOverRho) {
  EffectorBench bench(100.0 - 0.3);  // tank centroid at 100 m
  BallastTank tank(Tank());
  tank.OpenValve();
  bench.Step(tank, 1.0);
  const double expected = 0.6 * 1e-3 * std::sqrt(2.0 * SeaPressure(100.0) / 1025.0);  // 0.0266
  EXPECT_NEAR(tank.flood_rate(), expected, 1e-9);
  EXPECT_NEAR(tank.volume(), 1.0 + expected, 1e-9);
  // Four times the pressure, twice the rate; half open, half the rate.
  EffectorBench deep(400.0 - 0.3);
  deep.Step(tank, 0.01);
  EXPECT_NEAR(tank.flood_rate(), 2 * expected, 1e-9);
  tank.SetValveOpening(0.5);
  deep.Step(tank, 0.01);
  EXPECT_NEAR(tank.flood_rate(), expected, 1e-9);
}

TEST(BallastTank, PumpRateFallsAsTheHeadRises) {
  BallastTank tank(Tank());
  tank.StartPump();
  EffectorBench surface(-0.3), mid(4e6 / 2 / (1025.0 * 9.81) - 0.3), below_shutoff(500.0);
  surface.Step(tank, 0.01);
  EXPECT_NEAR(tank.pump_rate(), 0.01, 1e-12);
  mid.Step(tank, 0.01);
  EXPECT_NEAR(tank.pump_rate(), 0.005, 1e-9);
  below_shutoff.Step(tank, 0.01);  // 5 MPa > 4 MPa shut-off head
  EXPECT_EQ(tank.pump_rate(), 0.0);
}

TEST(BallastTank, StaysWithinItsCapacity) {
  EffectorBench bench(200.0);
  BallastTank tank(Tank());
  tank.OpenValve();
  bench.Run(tank, 200.0, 0.1);
  EXPECT_DOUBLE_EQ(tank.volume(), 2.0);
  EXPECT_EQ(tank.flood_rate(), 0.0);
  tank.CloseValve();
  tank.StartPump();
  bench.Run(tank, 1000.0, 0.1);
  EXPECT_DOUBLE_EQ(tank.volume(), 0.0);
  EXPECT_EQ(tank.pump_rate(), 0.0);
}

TEST(BallastTank, WaterIsAPointMassAtTheTank) {
  EffectorBench bench(50.0);
  BallastTank tank(Tank());
  const EffectorOutput out = bench.Step(tank, 0.01);
  ASSERT_EQ(out.point_masses.size(), 1u);
  EXPECT_NEAR(out.point_masses[0].mass, 1025.0, 1e-9);
  EXPECT_EQ(out.point_masses[0].position, Vector3(0.5, 0, 0.3));
}

TEST(BallastTank, DoesNotFloodAboveTheSurfaceAndRejectsNaN) {
  EffectorBench bench(-1.0);
  BallastTank tank(Tank());
  tank.OpenValve();
  bench.Step(tank, 1.0);
  EXPECT_EQ(tank.flood_rate(), 0.0);
  EXPECT_THROW(tank.SetPumpSpeed(std::nan("")), std::invalid_argument);
  BallastTankSettings bad = Tank();
  bad.initial_volume = 3.0;
  EXPECT_THROW(BallastTank{bad}, std::invalid_argument);
}

TEST(TrimSystem, MovesItsLiquidAtTheTransferRate) {
  EffectorBench bench;
  TrimSystemSettings s;
  s.forward_position = Vector3(6, 0, 0.8);
  s.aft_position = Vector3(-6, 0, 0.8);
  s.mass = 1000;
  s.max_transfer_rate = 10;
  TrimSystem trim(s);
  trim.SetForwardFraction(1.0);
  bench.Run(trim, 10.0, 0.01);
  EXPECT_NEAR(trim.forward_fraction(), 0.6, 1e-9);  // 100 kg of 1000 moved
  const EffectorOutput out = bench.Run(trim, 100.0, 0.01);
  EXPECT_DOUBLE_EQ(trim.forward_fraction(), 1.0);
  ASSERT_EQ(out.point_masses.size(), 1u);
  EXPECT_EQ(out.point_masses[0].mass, 1000);
  EXPECT_NEAR((trim.MassMoment() - Vector3(6000, 0, 800)).norm(), 0, 1e-9);
  EXPECT_THROW(trim.SetForwardFraction(INFINITY), std::invalid_argument);
}

}  // namespace
}  // namespace avalon
