// TrimController: the DSRV's trim systems as the docking autopilot drives them. With the autopilot
// on, it moves the centre of gravity to where the autopilot's target roll and pitch are the
// equilibrium (TrimFeedForward, autopilot.h), with slow integral action on the attitude error for
// what the feed-forward does not know; with it off, it holds each trim system at its manual
// forward fraction (the scenario's timeline sets those). It also states the trim systems' reach:
// the largest list and trim angle they can hold.
//
// Angles [rad] are the SNAME Euler angles of VehicleState (roll φ, pitch θ); CG shifts are in the
// vehicle's frame S (x forward, y starboard, z down).
#pragma once

#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "avalon/vehicle_state.h"

namespace avalon {

class TrimSystem;

class TrimController {
 public:
  /// `trims`: the vehicle's trim systems in effector order (not owned; they outlive this).
  /// `initial`: the vehicle's state at the start, whose CG below CB gives the reach. The manual
  /// forward fractions start at each trim system's present one.
  TrimController(std::vector<TrimSystem*> trims, const VehicleState& initial);

  const std::vector<TrimSystem*>& trims() const { return trims_; }
  /// Whether a trim system of this name is here.
  bool Has(std::string_view name) const;
  /// The forward fraction [0, 1] held while the autopilot is off, for the system `name` (ignored
  /// for an unknown name).
  void SetManual(std::string_view name, double forward_fraction);

  /// Largest list (roll) and trim angle (pitch) the trim systems can hold [rad]: atan of the
  /// largest CG shift across (along) the hull over the CG's height below the CB; π/2 when the
  /// CG is not below the CB.
  double roll_authority() const { return roll_authority_; }
  double pitch_authority() const { return pitch_authority_; }
  /// Largest trim angle [rad] the trim systems can hold at a list `roll` [rad]: listed, the CG
  /// must move further along the hull for the same pitch (TrimFeedForward: x_G = −BG·tan θ/cos φ),
  /// so the reach shrinks to atan(tan(pitch_authority)·cos φ). π/2 when the CG is not below the CB.
  double PitchAuthorityAt(double roll) const;

  /// One substep of `dt` [s] with the autopilot on: commands every trim system towards the CG
  /// that holds `roll_target`, `pitch_target` [rad]. With `integrate` false the integral is held
  /// (on the seat, where the rim and not the trim sets the attitude). `held_moment` is the roll
  /// and pitch moment [N·m] (about O, S: x roll, y pitch) the thrusters are asked to hold and
  /// `gravity` [m/s^2] its magnitude: the integral answers the attitude the vehicle would take
  /// without that moment, so the trim takes a steady load off the thrusters instead of leaving
  /// them to hide it. Never throws or allocates.
  void Update(double dt, const VehicleState& s, double roll_target, double pitch_target,
              bool integrate = true, const Eigen::Vector2d& held_moment = Eigen::Vector2d::Zero(),
              double gravity = 9.80665);
  /// With the autopilot off: commands each trim system to its manual forward fraction.
  void HoldManual();

 private:
  std::vector<TrimSystem*> trims_;
  std::vector<double> manual_;
  double roll_authority_ = 0;   // largest list the trim can hold [rad]
  double pitch_authority_ = 0;  // largest trim angle [rad]
  double bg_ = 0;               // the CG's height below the CB at the start [m]
  double reach_x_ = 0;          // largest CG shift along the hull [m]
  Eigen::Vector2d integral_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d filtered_error_ = Eigen::Vector2d::Zero();  // low-passed (roll, pitch) error
};

}  // namespace avalon
