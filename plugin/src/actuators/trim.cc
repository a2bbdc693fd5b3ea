#include "avalon/actuators/trim.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace avalon {

void ValidateTrimSystemSettings(const TrimSystemSettings& s) {
  auto require = [&](bool ok, const char* message) {
    if (!ok) throw std::invalid_argument("trim system '" + s.name + "': " + message);
  };
  require(s.forward_position.allFinite() && s.aft_position.allFinite(), "positions must be finite");
  require(std::isfinite(s.mass) && s.mass > 0, "mass must be > 0");
  require(std::isfinite(s.max_transfer_rate) && s.max_transfer_rate > 0,
          "max_transfer_rate must be > 0");
  require(std::isfinite(s.initial_forward_fraction) && s.initial_forward_fraction >= 0 &&
              s.initial_forward_fraction <= 1,
          "initial_forward_fraction must be in [0, 1]");
}

TrimSystem::TrimSystem(const TrimSystemSettings& settings)
    : settings_(settings),
      fraction_(settings.initial_forward_fraction),
      target_(settings.initial_forward_fraction) {
  ValidateTrimSystemSettings(settings_);
}

void TrimSystem::SetForwardFraction(double fraction) {
  if (!std::isfinite(fraction))
    throw std::invalid_argument("trim system '" + settings_.name + "': fraction must be finite");
  target_ = std::clamp(fraction, 0.0, 1.0);
}

void TrimSystem::ResetForwardFraction(double fraction) {
  SetForwardFraction(fraction);
  fraction_ = target_;
}

Vector3 TrimSystem::MassMoment() const {
  return settings_.mass *
         (fraction_ * settings_.forward_position + (1.0 - fraction_) * settings_.aft_position);
}

void TrimSystem::Step(const EffectorContext& ctx, EffectorOutput* out) {
  // Transfer at the pump's rate toward the commanded split.
  const double max_change = settings_.max_transfer_rate * ctx.dt / settings_.mass;
  fraction_ += std::clamp(target_ - fraction_, -max_change, max_change);
  const double forward = settings_.mass * fraction_;
  const double aft = settings_.mass - forward;
  if (forward > 0) out->point_masses.push_back({forward, settings_.forward_position});
  if (aft > 0) out->point_masses.push_back({aft, settings_.aft_position});
}

}  // namespace avalon
