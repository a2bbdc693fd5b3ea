// The thesis's networked-vehicle pair (Zehner 1993, ch. VI), in DIS terms.
//
// A Player owns an entity's true motion and keeps a private copy of the Ghost every other node
// is extrapolating; it asks for an update when that copy drifts past a threshold or when the
// heartbeat is due. A Ghost lives on each receiving node: it dead-reckons the last update with the
// sender's algorithm, blends each correction in smoothly, and times out a silent entity.
#pragma once

#include <Eigen/Geometry>

#include "avalon/dis/dead_reckoning.h"
#include "avalon/types.h"

namespace avalon {

/// When a Player sends. Defaults are IEEE 1278.1's: DRA_POS_THRSH 1 m, DRA_ORIENT_THRSH 3°,
/// and a 5 s heartbeat (HRT_BEAT_TIMER of DIS 5/6, always compliant with DIS 7).
struct PlayerSettings {
  double position_threshold = 1.0;                                      ///< [m], > 0
  double orientation_threshold = 3.0 * 3.14159265358979323846 / 180.0;  ///< [rad], > 0
  double heartbeat = 5.0;                                               ///< [s], > 0
  DeadReckoningAlgorithm algorithm = DeadReckoningAlgorithm::kRvw;

  /// The thesis's rule: the position threshold is 10 % of the body length [m].
  static PlayerSettings Thesis(double body_length);
};

/// Why a Player asked for an update.
enum class UpdateReason { kNone, kFirst, kPosition, kOrientation, kHeartbeat, kForced };

class Player {
 public:
  /// Throws ConfigError (file "player settings", the field's name) for a threshold or heartbeat
  /// that is not finite and positive.
  explicit Player(const PlayerSettings& settings);

  /// Called each frame with the true motion at time [s]. Returns the reason to send now, or
  /// kNone. The caller that sends must then call Sent() with the state it put on the wire.
  UpdateReason Check(double time, const EntityMotion& truth);
  /// Records that state (as decoded by receivers, i.e. after the float rounding of the wire) was
  /// sent at time [s]; the Player's copy of the Ghost restarts from it.
  void Sent(double time, const DeadReckoningState& state);
  /// Makes the next Check return kForced (e.g. the appearance changed).
  void ForceUpdate() { force_ = true; }

  /// Position and orientation error of the Ghost copy at the last Check [m], [rad].
  double position_error() const { return position_error_; }
  double orientation_error() const { return orientation_error_; }
  double last_sent_time() const { return last_sent_time_; }
  bool has_sent() const { return has_sent_; }
  const PlayerSettings& settings() const { return settings_; }

 private:
  PlayerSettings settings_;
  DeadReckoningState sent_;
  double last_sent_time_ = 0;
  bool has_sent_ = false;
  bool force_ = false;
  double position_error_ = 0;
  double orientation_error_ = 0;
};

/// How a Ghost presents a remote entity.
struct GhostSettings {
  /// A Ghost not updated for this long is dropped [s]. The default is DIS 6's
  /// HRT_BEAT_MPLIER × HRT_BEAT_TIMER = 2.4 × 5 s; DIS 7 peers that heartbeat subsurface
  /// platforms at 55 s need 132 s; the thesis used 7 s.
  double timeout = 12.0;
  /// A correction is blended in over this long [s]; 0 snaps to the new update.
  double blend_time = 0.5;
};

class Ghost {
 public:
  /// Throws ConfigError (file "ghost settings") for a non-positive timeout or negative blend.
  explicit Ghost(const GhostSettings& settings = {});

  /// A new update arrived at time [s], describing the entity `age` seconds earlier (>= 0: how
  /// much later than the sender's earlier updates it travelled, see DisListener). The displayed
  /// pose continues from where it was and converges on the new dead-reckoned track over
  /// blend_time.
  void Correct(double time, const DeadReckoningState& state, double age = 0);
  /// The pose to display at time [s] (dead reckoning plus the fading correction offset).
  DeadReckonedPose Pose(double time) const;
  /// The pure dead-reckoned pose from the last update, with no blending.
  DeadReckonedPose RawPose(double time) const;
  /// How far the displayed position is from the pure dead-reckoned one at time [s]: the part of
  /// the last correction still being blended in [m], |Pose(time) − RawPose(time)| without
  /// dead-reckoning either (an instructor station shows it for every Ghost, every frame).
  double PositionCorrection(double time) const;
  /// True when no update arrived within the timeout before time [s] (or never).
  bool TimedOut(double time) const {
    return !has_state_ || time - last_update_time_ > settings_.timeout;
  }
  double last_update_time() const { return last_update_time_; }
  /// The time the present state describes, on the same clock: last_update_time() − its age [s].
  double state_time() const { return state_time_; }
  bool has_state() const { return has_state_; }
  const DeadReckoningState& state() const { return state_; }

 private:
  double RemainingCorrection(double time) const;

  GhostSettings settings_;
  DeadReckoningState state_;
  double last_update_time_ = 0;
  double state_time_ = 0;
  bool has_state_ = false;
  // Correction offset at last_update_time_: displayed − new dead reckoning.
  Vector3 offset_E_ = Vector3::Zero();
  Eigen::Quaterniond offset_rotation_ = Eigen::Quaterniond::Identity();  ///< applied on the left
};

/// Angle [rad] of the rotation between two orientations, in [0, π].
double RotationAngleBetween(const Matrix3& R_a, const Matrix3& R_b);

}  // namespace avalon
