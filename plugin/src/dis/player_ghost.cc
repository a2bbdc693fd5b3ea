#include "avalon/dis/player_ghost.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "avalon/error.h"

namespace avalon {
namespace {

void RequirePositive(double value, const char* file, const char* field) {
  if (!std::isfinite(value) || value <= 0) {
    throw ConfigError(file, 0, field, "must be finite and > 0, got " + std::to_string(value));
  }
}

// Smoothstep: 0 at s = 0, 1 at s = 1, zero slope at both ends, so a correction neither jumps
// nor kinks the displayed track.
double Smoothstep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3 - 2 * s);
}

}  // namespace

PlayerSettings PlayerSettings::Thesis(double body_length) {
  PlayerSettings s;
  s.position_threshold = 0.1 * body_length;
  return s;
}

double RotationAngleBetween(const Matrix3& R_a, const Matrix3& R_b) {
  // Angle of R_aᵀ R_b from its trace, clamped against rounding.
  const double c = std::clamp(((R_a.transpose() * R_b).trace() - 1) / 2, -1.0, 1.0);
  return std::acos(c);
}

Player::Player(const PlayerSettings& settings) : settings_(settings) {
  RequirePositive(settings.position_threshold, "player settings", "position_threshold");
  RequirePositive(settings.orientation_threshold, "player settings", "orientation_threshold");
  RequirePositive(settings.heartbeat, "player settings", "heartbeat");
  if (std::uint8_t(settings.algorithm) > std::uint8_t(DeadReckoningAlgorithm::kFvb)) {
    throw ConfigError("player settings", 0, "algorithm", "not a DIS dead-reckoning algorithm");
  }
}

UpdateReason Player::Check(double time, const EntityMotion& truth) {
  if (!has_sent_) return UpdateReason::kFirst;
  // The copy of what every Ghost computes: the same dead reckoning from the same decoded values.
  const DeadReckonedPose ghost = DeadReckon(sent_, time - last_sent_time_);
  position_error_ = (ghost.location_E - truth.location_E).norm();
  orientation_error_ = RotationAngleBetween(ghost.R_ES, truth.R_ES);
  if (force_) return UpdateReason::kForced;
  if (position_error_ > settings_.position_threshold) return UpdateReason::kPosition;
  if (orientation_error_ > settings_.orientation_threshold) return UpdateReason::kOrientation;
  if (time - last_sent_time_ >= settings_.heartbeat) return UpdateReason::kHeartbeat;
  return UpdateReason::kNone;
}

void Player::Sent(double time, const DeadReckoningState& state) {
  sent_ = state;
  last_sent_time_ = time;
  has_sent_ = true;
  force_ = false;
  position_error_ = 0;
  orientation_error_ = 0;
}

Ghost::Ghost(const GhostSettings& settings) : settings_(settings) {
  RequirePositive(settings.timeout, "ghost settings", "timeout");
  if (!std::isfinite(settings.blend_time) || settings.blend_time < 0) {
    throw ConfigError("ghost settings", 0, "blend_time", "must be finite and >= 0");
  }
}

DeadReckonedPose Ghost::RawPose(double time) const {
  return DeadReckon(state_, time - state_time_);
}

// The fraction of the last correction's offset still shown at time [s].
double Ghost::RemainingCorrection(double time) const {
  if (settings_.blend_time <= 0) return 0;
  return 1 - Smoothstep((time - last_update_time_) / settings_.blend_time);
}

double Ghost::PositionCorrection(double time) const {
  const double remaining = RemainingCorrection(time);
  return remaining <= 0 ? 0.0 : remaining * offset_E_.norm();
}

DeadReckonedPose Ghost::Pose(double time) const {
  DeadReckonedPose pose = RawPose(time);
  const double remaining = RemainingCorrection(time);
  if (remaining <= 0) return pose;
  pose.location_E += remaining * offset_E_;
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity().slerp(remaining, offset_rotation_);
  pose.R_ES = q.toRotationMatrix() * pose.R_ES;
  return pose;
}

void Ghost::Correct(double time, const DeadReckoningState& state, double age) {
  if (!std::isfinite(age) || age < 0) age = 0;
  if (!has_state_ || settings_.blend_time <= 0) {
    offset_E_.setZero();
    offset_rotation_.setIdentity();
  } else {
    // Start the new track from where the display is now, so the entity never jumps.
    const DeadReckonedPose shown = Pose(time);
    const DeadReckonedPose next = DeadReckon(state, age);
    offset_E_ = shown.location_E - next.location_E;
    offset_rotation_ = Eigen::Quaterniond(shown.R_ES * next.R_ES.transpose()).normalized();
  }
  state_ = state;
  last_update_time_ = time;
  state_time_ = time - age;
  has_state_ = true;
}

}  // namespace avalon
