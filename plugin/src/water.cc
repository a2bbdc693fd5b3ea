#include "avalon/water.h"

#include <cmath>
#include <stdexcept>

namespace avalon {
namespace {

void ValidateCurrent(const CurrentSettings& current) {
  if (!current.velocity_ned.allFinite())
    throw std::invalid_argument("current velocity must be finite");
  for (size_t i = 0; i < current.profile.size(); ++i) {
    const CurrentLayer& layer = current.profile[i];
    if (!std::isfinite(layer.depth) || !layer.velocity_ned.allFinite()) {
      throw std::invalid_argument("current profile point " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && !(layer.depth > current.profile[i - 1].depth)) {
      throw std::invalid_argument("current profile depths must increase strictly");
    }
  }
  const CurrentVariation& v = current.variation;
  if (v.enabled && !(v.time_constant > 0 && std::isfinite(v.time_constant))) {
    throw std::invalid_argument("current variation time constant must be positive");
  }
  if (v.enabled && !(v.sigma_ned.allFinite() && v.sigma_ned.minCoeff() >= 0)) {
    throw std::invalid_argument("current variation sigma must be finite and non-negative");
  }
}

}  // namespace

Water::Water(const WaterSettings& settings, const Vector3& gravity_W)
    : settings_(settings),
      gravity_W_(gravity_W),
      gravity_magnitude_(gravity_W.norm()),
      ned_(gravity_W, settings.east_hint_W, settings.origin_W),
      rng_(settings.current.variation.seed) {
  if (!(settings.density > 0) || !std::isfinite(settings.density)) {
    throw std::invalid_argument("water density must be positive");
  }
  ValidateCurrent(settings.current);
}

void Water::SetCurrent(const CurrentSettings& current) {
  ValidateCurrent(current);
  const bool reseed = current.variation.seed != settings_.current.variation.seed;
  settings_.current = current;
  if (reseed) rng_.seed(current.variation.seed);
  if (!current.variation.enabled) variation_ned_.setZero();
  ++current_revision_;
}

Vector3 Water::CurrentNed(double depth) const {
  const std::vector<CurrentLayer>& profile = settings_.current.profile;
  Vector3 mean = settings_.current.velocity_ned;
  if (!profile.empty()) {
    if (depth <= profile.front().depth) {
      mean = profile.front().velocity_ned;
    } else if (depth >= profile.back().depth) {
      mean = profile.back().velocity_ned;
    } else {
      size_t i = 1;
      while (profile[i].depth < depth) ++i;
      const double s = (depth - profile[i - 1].depth) / (profile[i].depth - profile[i - 1].depth);
      mean = (1 - s) * profile[i - 1].velocity_ned + s * profile[i].velocity_ned;
    }
  }
  return mean + variation_ned_;
}

void Water::Advance(double dt) {
  time_ += dt;
  const CurrentVariation& v = settings_.current.variation;
  if (!v.enabled || !(dt > 0)) return;
  ++current_revision_;
  // Exact discretisation of the Ornstein-Uhlenbeck process about zero (the variation is added to
  // the mean): δ' = e^{-dt/τ} δ + σ √(1 − e^{-2dt/τ}) n,  n ~ N(0, 1).
  const double decay = std::exp(-dt / v.time_constant);
  const double spread = std::sqrt(1.0 - decay * decay);
  for (int i = 0; i < 3; ++i) {
    const double n = normal_(rng_);
    variation_ned_[i] = decay * variation_ned_[i] + v.sigma_ned[i] * spread * n;
  }
}

void Water::updateAction(btCollisionWorld*, btScalar dt) { Advance(double(dt)); }

void Water::debugDraw(btIDebugDraw*) {}

}  // namespace avalon
