#include "avalon/actuators/servo.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace avalon {

Servo::Servo(const ServoSettings& settings) : settings_(settings) {
  if (!(settings.limit > 0) || std::isnan(settings.limit))
    throw std::invalid_argument("servo limit must be > 0");
  if (!(settings.rate_limit > 0)) throw std::invalid_argument("servo rate_limit must be > 0");
  if (!(settings.time_constant >= 0) || !std::isfinite(settings.time_constant))
    throw std::invalid_argument("servo time_constant must be finite and >= 0");
}

void Servo::SetCommand(double angle) {
  if (!std::isfinite(angle)) throw std::invalid_argument("servo command must be finite");
  command_ = angle;
}

void Servo::Reset(double angle) {
  if (!std::isfinite(angle)) throw std::invalid_argument("servo angle must be finite");
  angle_ = std::clamp(angle, -settings_.limit, settings_.limit);
  lagged_ = angle_;
  command_ = angle_;
}

void Servo::Step(double dt) {
  if (!(dt > 0)) return;
  const double target = std::clamp(command_, -settings_.limit, settings_.limit);
  // First-order lag, exact over the substep: x(t+dt) = x_c + (x - x_c) e^{-dt/τ}.
  if (settings_.time_constant > 0) {
    lagged_ = target + (lagged_ - target) * std::exp(-dt / settings_.time_constant);
  } else {
    lagged_ = target;
  }
  // Slew-rate limit, then the deflection limit.
  const double max_step = settings_.rate_limit * dt;
  angle_ += std::clamp(lagged_ - angle_, -max_step, max_step);
  angle_ = std::clamp(angle_, -settings_.limit, settings_.limit);
}

}  // namespace avalon
