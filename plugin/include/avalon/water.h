// The water a vehicle moves in: density, the free surface, "down", and the ocean current.
//
// Frames: world W (Bullet's) and North-East-Down N (frames.h). Current velocities are stated in N
// and returned in either frame. Every hydrodynamic force in Avalon uses the velocity of the body
// relative to this water (Zehner 1993, Eq 20; Fossen 2011 §8.3).
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <BulletDynamics/Dynamics/btActionInterface.h>

#include "avalon/frames.h"
#include "avalon/types.h"

namespace avalon {

/// One point of a current depth profile; the profile is linear between points and constant
/// beyond the first and last.
struct CurrentLayer {
  double depth = 0;                        ///< below the mean free surface [m]
  Vector3 velocity_ned = Vector3::Zero();  ///< current there [m/s], NED
};

/// A first-order Gauss-Markov (Ornstein-Uhlenbeck) variation of the current about its mean:
/// dδ = -δ/τ dt + σ √(2/τ) dW, discretised exactly, so δ has mean zero and standard deviation σ
/// whatever the step, and the current varies about its mean instead of decaying to zero.
struct CurrentVariation {
  bool enabled = false;
  double time_constant = 300;                    ///< τ [s], > 0
  Vector3 sigma_ned = Vector3(0.05, 0.05, 0.0);  ///< stationary std. deviation per axis [m/s]
  std::uint64_t seed = 1;                        ///< same seed, same sequence
};

struct CurrentSettings {
  /// Uniform current [m/s], NED; used when `profile` is empty.
  Vector3 velocity_ned = Vector3::Zero();
  /// Depth profile; when not empty it replaces `velocity_ned`. Depths strictly increasing.
  std::vector<CurrentLayer> profile;
  CurrentVariation variation;
};

struct WaterSettings {
  double density = 1025.0;                 ///< ρ [kg/m^3], sea water at 10 °C
  Vector3 origin_W = Vector3::Zero();      ///< NED origin, on the mean free surface [m]
  Vector3 east_hint_W = Vector3(1, 0, 0);  ///< its horizontal part is east (frames.h)
  CurrentSettings current;
};

/// Water is a btActionInterface only to advance its clock and the current's variation: add it to
/// the world before the vehicles' actions (Bullet runs actions in the order they were added) when
/// a time-varying current is used. Without it the current is its (steady) mean.
class Water : public btActionInterface {
 public:
  /// @param gravity_W the world's gravity [m/s^2] (btDynamicsWorld::getGravity()); "down".
  /// Throws std::invalid_argument for non-positive density, zero gravity, a vertical east hint,
  /// a non-increasing profile, or a non-positive variation time constant.
  Water(const WaterSettings& settings, const Vector3& gravity_W);

  double density() const { return settings_.density; }
  const Vector3& gravity_W() const { return gravity_W_; }
  double gravity_magnitude() const { return gravity_magnitude_; }
  const NedFrame& ned() const { return ned_; }
  const WaterSettings& settings() const { return settings_; }
  double time() const { return time_; }  ///< [s] since construction, advanced by updateAction

  /// Depth of a world point below the mean free surface [m] (negative above it).
  double Depth(const Vector3& p_W) const { return ned_.Depth(p_W); }
  /// Current at a depth [m/s], NED, including the present Gauss-Markov variation.
  Vector3 CurrentNed(double depth) const;
  /// Current at a world point [m/s], expressed in W.
  Vector3 Current_W(const Vector3& p_W) const { return ned_.R_WN() * CurrentNed(Depth(p_W)); }

  /// Replaces the steady part of the current (e.g. from a scenario timeline). A change of the
  /// current is an acceleration of the water: vehicles meet it with its Froude–Krylov and
  /// added-mass force (ρ∇ + M_A)·Δu (docs/integration.md), a step change as an impulse.
  void SetCurrent(const CurrentSettings& current);
  /// Counts the changes of the current field (SetCurrent, each step of the variation): while it
  /// stays the same the water has not accelerated.
  std::uint64_t current_revision() const { return current_revision_; }
  /// Advances the clock and the variation by dt [s].
  void Advance(double dt);

  // btActionInterface
  void updateAction(btCollisionWorld* world, btScalar dt) override;
  void debugDraw(btIDebugDraw* drawer) override;

 private:
  WaterSettings settings_;
  Vector3 gravity_W_;
  double gravity_magnitude_;
  NedFrame ned_;
  double time_ = 0;
  std::uint64_t current_revision_ = 0;
  Vector3 variation_ned_ = Vector3::Zero();
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace avalon
