// A positioning servo for a control angle (rudder, stern plane, propulsor azimuth): deflection
// limit, optional first-order lag, and a slew-rate limit. Used by every steerable actuator.
#pragma once

#include <limits>

namespace avalon {

struct ServoSettings {
  /// Deflection limit: the angle stays in [-limit, limit] [rad], > 0.
  double limit = 0.5;
  /// Slew-rate limit |dδ/dt| [rad/s], > 0; infinity moves the angle in one substep.
  double rate_limit = std::numeric_limits<double>::infinity();
  /// Time constant of a first-order lag in front of the rate limit [s], >= 0; 0 = no lag.
  double time_constant = 0;
};

/// Tracks a commanded angle within the limits. Step() is exact for the lag (exponential over the
/// substep) and never exceeds the rate or the deflection limit.
class Servo {
 public:
  /// Throws std::invalid_argument for a non-positive limit or rate, or a negative time constant.
  explicit Servo(const ServoSettings& settings = {});

  /// Commanded angle [rad]; clamped to the limit when applied. Throws std::invalid_argument for
  /// a non-finite value.
  void SetCommand(double angle);
  double command() const { return command_; }
  /// Present angle [rad].
  double angle() const { return angle_; }
  /// Puts the servo at an angle at once (initial conditions); clamped to the limit.
  void Reset(double angle);
  /// Advances by dt [s] >= 0. Never throws.
  void Step(double dt);
  const ServoSettings& settings() const { return settings_; }

 private:
  ServoSettings settings_;
  double command_ = 0;
  double lagged_ = 0;
  double angle_ = 0;
};

}  // namespace avalon
