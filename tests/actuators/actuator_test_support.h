// A water and a vehicle state to call effectors directly, without a Bullet world.
#pragma once

#include <type_traits>

#include <LinearMath/btScalar.h>

#include "avalon/effector.h"
#include "avalon/vehicle_state.h"
#include "avalon/water.h"

namespace avalon::testing {

/// Water in a z-up world (gravity 9.81 m/s² along −z), NED origin at the world origin, and a
/// vehicle state level and heading north with O at `depth`.
struct EffectorBench {
  explicit EffectorBench(double depth = 10.0, const WaterSettings& settings = {})
      : water(settings, Vector3(0, 0, -9.81)) {
    state.R_WS = water.ned().R_WN();
    state.R_NS = Matrix3::Identity();
    SetDepth(depth);
  }
  void SetDepth(double depth) {
    state.p_WoO_W = water.ned().PositionWorld(Vector3(0, 0, depth));
    state.position_ned = Vector3(0, 0, depth);
    state.depth = depth;
  }
  /// Steps an effector once by dt and returns what it output.
  EffectorOutput Step(Effector& effector, double dt) {
    EffectorOutput out;
    out.point_masses.reserve(8);
    EffectorContext ctx{dt, state, water};
    effector.Step(ctx, &out);
    return out;
  }
  /// Steps for `seconds` at `dt`, returning the last output.
  EffectorOutput Run(Effector& effector, double seconds, double dt) {
    EffectorOutput out;
    const long steps = long(seconds / dt + 0.5);
    for (long i = 0; i < steps; ++i) out = Step(effector, dt);
    return out;
  }

  Water water;
  VehicleState state;
};

}  // namespace avalon::testing
