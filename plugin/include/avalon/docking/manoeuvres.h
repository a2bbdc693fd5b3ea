// Standard manoeuvres (docs/references.md §4; Fossen's MSS turncircle/zigzag definitions): each one
// builds its own Bullet world, puts the vehicle on a body at depth, runs it and reports figures.
// Positions are NED from the point where the manoeuvre is executed; headings relative to the
// heading at execution. Angles [rad], lengths [m], times [s] after execution.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace avalon {

struct ManoeuvreSettings {
  std::filesystem::path vehicle_file;
  std::string configuration;  ///< "" = the file's default
  double depth = 50;          ///< start depth of O [m]
  double heading = 0;         ///< start heading ψ [rad], 0 north (the figures do not depend on it)
  double time_step = 0.01;    ///< Bullet fixed substep [s]
  double rpm = 0;             ///< propulsion [rev/min]; 0 = the roles' cruise_rpm
  double initial_speed = 0;   ///< surge at the start of the approach [m/s]
  double approach_time = 100;   ///< straight run before execution, fins at zero [s]
  double water_density = 1025;  ///< [kg/m³] (REMUS 100's published figures use 1030)
  /// Pitch hold for the straight line, turning circle and horizontal zig-zag: stern plane
  /// δs = k_θ θ + k_q q (a positive δs pitches the bow down), as the depth-keeping autopilot of a
  /// vehicle whose pitch is unstable with fixed planes (REMUS 100). 0 and 0 = planes held at zero.
  double pitch_hold_gain = 0;       ///< k_θ [rad/rad]
  double pitch_rate_hold_gain = 0;  ///< k_q [rad/(rad/s)]
  /// Heading hold during the approach and the straight line: rudder δr = k_ψ (ψ − ψ0) + k_r r
  /// (a positive δr turns to port), for a vehicle that is directionally unstable with the rudder
  /// fixed (REMUS 100). Released when the manoeuvre is executed.
  double heading_hold_gain = 0;       ///< k_ψ [rad/rad]
  double heading_rate_hold_gain = 0;  ///< k_r [rad/(rad/s)]
  /// Trim the vehicle neutral before the run: displaced volume = dry mass / ρ (the vehicle's
  /// stated CB kept). For a model whose published buoyancy cannot be trimmed by its planes
  /// (REMUS 100: B − W = 9 N at the CB), as a vehicle is ballasted before a trial.
  bool trim_neutral = false;
  double max_time = 600;  ///< after execution [s]
};

struct StraightLineResult {
  double speed = 0;         ///< through the water at the end [m/s]
  double surge = 0;         ///< u [m/s]
  double roll = 0;          ///< φ [rad]
  double pitch = 0;         ///< θ [rad]
  double depth_rate = 0;    ///< [m/s], + down
  double speed_change = 0;  ///< |Δu| over the last 10 s [m/s]: small means steady
};

struct TurningCircleResult {
  double rudder = 0;             ///< [rad]
  double advance = 0;            ///< forward travel at 90° heading change [m]
  double transfer = 0;           ///< lateral travel at 90° [m]
  double tactical_diameter = 0;  ///< lateral travel at 180° [m]
  double steady_turn_rate = 0;   ///< r at the end [rad/s] (sign: + starboard)
  double steady_radius = 0;      ///< U / |r| [m]
  double steady_speed = 0;       ///< [m/s]
  double steady_roll = 0;        ///< [rad]
  double depth_change = 0;       ///< [m], + deeper
  bool reached_180 = false;      ///< the tactical diameter was reached within max_time
};

struct ZigZagResult {
  double rudder = 0;                    ///< [rad]
  double switch_angle = 0;              ///< heading (or pitch) that reverses the surface [rad]
  std::vector<double> overshoots;       ///< angle beyond the switch after each reversal [rad]
  std::vector<double> overshoot_times;  ///< when each overshoot peaked [s]
  double period = 0;                    ///< mean time between reversals of the same sign [s]
  bool stable = false;                  ///< finite, overshoots bounded (< 90°), speed kept
};

/// Steady straight-line run at the given rpm, fins at zero, for approach_time.
StraightLineResult RunStraightLine(const ManoeuvreSettings& settings);
/// Turning circle: after the approach, rudder `rudder` [rad] (sign as the SNAME rudder: +
/// turns to port) held until 360° or max_time.
TurningCircleResult RunTurningCircle(const ManoeuvreSettings& settings, double rudder);
/// Horizontal zig-zag δ/ψ_s: rudder ±δ reversed when the heading change passes ∓ψ_s; runs
/// `reversals` reversals.
ZigZagResult RunHorizontalZigZag(const ManoeuvreSettings& settings, double rudder,
                                 double switch_heading, int reversals = 4);
/// Vertical zig-zag (meander): stern plane ±δ reversed when the pitch passes ∓θ_s.
ZigZagResult RunVerticalZigZag(const ManoeuvreSettings& settings, double stern_plane,
                               double switch_pitch, int reversals = 4);

}  // namespace avalon
