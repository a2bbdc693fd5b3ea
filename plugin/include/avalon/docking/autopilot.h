// The DSRV's autopilot and docking guidance.
//
// - Hold: depth or altitude, heading and speed hold (cruise).
// - Station: 6-DOF station keeping of a point of the vehicle at a NED position and heading, on the
//   four hover thrusters and the propulsor (ThrustAllocator), with integral action that takes up
//   the current's steady drag.
// - Landing: approach-and-landing guidance for the skirt. A reference point moves at a limited
//   speed to a hover point `standoff` above the hatch seat, aligned with the submarine's heading;
//   when the rim is captured there, and the trim system has matched the submarine's list and trim,
//   the reference descends along the seat normal at `descent_speed` until the rim touches. Then
//   the thrusters press the skirt on lightly, and stop once the skirt is sealed.
// - Depart: after the seal is released, climb back to the hover point.
// The trim targets (roll, pitch) are the submarine's list and trim in Landing, level otherwise;
// TrimFeedForward gives the centre-of-gravity shift that holds such an attitude.
//
// Controls are computed in the SNAME frame S about O; positions and velocities in NED.
#pragma once

#include <string_view>
#include <vector>

#include "avalon/frames.h"
#include "avalon/types.h"
#include "avalon/vehicle_state.h"

namespace avalon {

/// One force-producing actuator as the allocator sees it.
struct ThrusterChannel {
  Vector3 position = Vector3::Zero();    ///< from O [m], S
  Vector3 direction = Vector3::UnitX();  ///< thrust axis for positive command, S (unit)
  double max_thrust = 1.0;               ///< [N], > 0
};

/// Least-squares thrust allocation τ = B f (Fossen 2011 §12.3, unweighted pseudo-inverse), with
/// f the thrust of each channel as a fraction of its maximum, each clamped to [-1, 1] on its own
/// (a saturated heave demand does not starve surge).
class ThrustAllocator {
 public:
  static constexpr int kMaxChannels = 16;
  /// Throws std::invalid_argument for no channels, too many, a zero direction or thrust.
  explicit ThrustAllocator(const std::vector<ThrusterChannel>& channels);
  int channel_count() const { return int(channels_.size()); }
  const ThrusterChannel& channel(int i) const { return channels_[i]; }
  /// Fractions in [-1, 1] into fractions[0..channel_count). Never allocates.
  void Allocate(const Wrench& desired, double* fractions) const;
  /// The wrench that fractions produce, about O in S.
  Wrench Achieved(const double* fractions) const;

 private:
  std::vector<ThrusterChannel> channels_;
  Eigen::MatrixXd B_;     ///< 6 × n
  Eigen::MatrixXd pinv_;  ///< n × 6
};

enum class GuidanceMode { kOff, kHold, kStation, kLanding, kDepart };
std::string_view GuidanceModeName(GuidanceMode mode);

enum class VerticalReference { kNone, kDepth, kAltitude };

struct HoldGoal {
  VerticalReference vertical = VerticalReference::kDepth;
  double depth = 0;      ///< of O [m]
  double altitude = 10;  ///< of O above the seabed [m]
  bool hold_heading = true;
  double heading = 0;  ///< ψ [rad]
  bool hold_speed = true;
  double speed = 0;  ///< surge through the water [m/s]
};

/// The hatch seat the guidance lands on, in NED.
struct SeatTarget {
  Vector3 center_ned = Vector3::Zero();    ///< centre of the seat face [m]
  Vector3 normal_ned = -Vector3::UnitZ();  ///< unit, out of the seat (up for a seat on deck)
  Vector3 velocity_ned = Vector3::Zero();  ///< of the seat (a moving submarine) [m/s]
  EulerAngles attitude;                    ///< submarine's φ (list), θ (trim), ψ (heading)
};

struct AutopilotSettings {
  double position_bandwidth = 0.3;       ///< ω_n of the translational loops [rad/s]
  double attitude_bandwidth = 0.4;       ///< ω_n of the yaw and pitch loops [rad/s]
  double damping_ratio = 1.0;            ///< ζ of every loop
  double integral_time = 15.0;           ///< T_i of the translational integrators [s]
  double integral_limit = 0.2;           ///< |∫e|/T_i bound per axis [m]: anti-windup
  double reference_deceleration = 0.02;  ///< the reference's acceleration and braking [m/s^2]
  double speed_gain = 0.5;               ///< surge speed-hold gain [1/s]
  double transit_speed = 0.6;            ///< speed of the guidance reference when far [m/s]
  double standoff = 2.5;                 ///< hover point: rim this far above the seat [m]
  double capture_radius = 0.08;          ///< rim within this of the hover point to descend [m]
  double capture_heading = 0.035;        ///< heading within this to descend [rad]
  double capture_attitude = 0.026;       ///< roll and pitch within this of the target [rad]
  double capture_time = 3.0;             ///< all of that held this long [s]
  double descent_speed = 0.15;           ///< along the seat normal [m/s]
  double press_force = 1500.0;           ///< after touch-down, push the skirt onto the seat [N]
  double ascent_speed = 0.25;            ///< Depart [m/s]
};

/// What the autopilot reads each update.
struct AutopilotInputs {
  const VehicleState* state = nullptr;
  Matrix6 mass_matrix = Matrix6::Identity();  ///< M_RB + M_A about O, S
  double gravity = 9.81;                      ///< [m/s^2]
  double density = 1025.0;                    ///< [kg/m^3]
  double altitude = 0;                        ///< of O above the seabed [m]
  Vector3 rim_S = Vector3::Zero();            ///< controlled point for Landing, from O, S
  bool rim_contact = false;                   ///< rim touching the seat
  bool sealed = false;                        ///< skirt dry and holding (thrusters stop)
};

struct AutopilotOutputs {
  Wrench desired;  ///< about O, S
  double fractions[ThrustAllocator::kMaxChannels] = {};
  double roll_target = 0;   ///< for the trim system [rad]
  double pitch_target = 0;  ///< [rad]
};

class Autopilot {
 public:
  Autopilot(const AutopilotSettings& settings, const ThrustAllocator& allocator);

  void SetOff();
  void SetHold(const HoldGoal& goal);
  /// Station keeping of O at a NED position [m] and heading [rad].
  void SetStation(const Vector3& position_ned, double heading);
  /// Approach and land the rim on the seat.
  void SetLanding(const SeatTarget& seat);
  /// Keep the seat up to date (a moving submarine); does not change the mode.
  void UpdateSeat(const SeatTarget& seat) { seat_ = seat; }
  /// Climb off the seat back to the hover point.
  void SetDepart();

  /// Computes the controls for one substep of dt [s]. Never throws or allocates.
  void Update(double dt, const AutopilotInputs& in, AutopilotOutputs* out);

  GuidanceMode mode() const { return mode_; }
  /// Landing progress: 0 approach, 1 descent, 2 touched down.
  int landing_stage() const { return stage_; }
  const AutopilotSettings& settings() const { return settings_; }
  const ThrustAllocator& allocator() const { return allocator_; }
  /// Heading of the seat the DSRV lines up with [rad] (the submarine's, or its reverse,
  /// whichever is nearer the DSRV's heading when the landing started).
  double landing_heading() const { return landing_heading_; }

 private:
  void StationControl(double dt, const AutopilotInputs& in, const Vector3& point_S,
                      const Vector3& goal_ned, const Vector3& goal_velocity_ned, double heading,
                      double pitch, bool control_pitch, double max_speed, Wrench* tau);
  Wrench Restoring(const AutopilotInputs& in) const;

  AutopilotSettings settings_;
  ThrustAllocator allocator_;
  GuidanceMode mode_ = GuidanceMode::kOff;
  HoldGoal hold_;
  Vector3 station_ned_ = Vector3::Zero();
  double station_heading_ = 0;
  SeatTarget seat_;
  double landing_heading_ = 0;
  int stage_ = 0;
  double captured_for_ = 0;
  bool reference_valid_ = false;
  Vector3 reference_ned_ = Vector3::Zero();  ///< moving reference of the controlled point
  Vector3 reference_velocity_ = Vector3::Zero();
  bool integrate_always_ = false;
  Vector3 integral_ = Vector3::Zero();  ///< ∫ position error, NED [m·s]
  double depth_integral_ = 0;
};

/// Shift of the centre of gravity (y, x in S) [m] that makes a vehicle with its CG `bg` [m] below
/// its CB rest at roll φ and pitch θ when neutrally buoyant: r_G − r_B parallel to gravity in S,
/// y = bg·tan φ, x = −bg·tan θ / cos φ.
Eigen::Vector2d TrimFeedForward(double bg, double roll, double pitch);

}  // namespace avalon
