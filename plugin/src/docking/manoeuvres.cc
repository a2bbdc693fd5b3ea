#include "avalon/docking/manoeuvres.h"

#include <cmath>
#include <stdexcept>

#include "avalon/docking/vehicle_rig.h"
#include "avalon/vehicle.h"

namespace avalon {
namespace {

constexpr double kPi = 3.141592653589793;

double WrapAngle(double a) { return std::remainder(a, 2 * kPi); }

// One substep, with the pitch hold (if any) setting the stern plane and, while steering straight,
// the heading hold setting the rudder.
void StepHeld(VehicleRig& rig, const ManoeuvreSettings& s, bool hold_pitch,
              bool hold_heading = false) {
  const VehicleState& st = rig.state();
  if (hold_pitch && (s.pitch_hold_gain != 0 || s.pitch_rate_hold_gain != 0)) {
    rig.vehicle().SetSternPlane(s.pitch_hold_gain * st.attitude().pitch +
                                s.pitch_rate_hold_gain * st.nu(4));
  }
  if (hold_heading && (s.heading_hold_gain != 0 || s.heading_rate_hold_gain != 0)) {
    rig.vehicle().SetRudder(s.heading_hold_gain * WrapAngle(st.attitude().yaw - s.heading) +
                            s.heading_rate_hold_gain * st.nu(5));
  }
  rig.Step(s.time_step);
}

void RunHeld(VehicleRig& rig, const ManoeuvreSettings& s, double seconds, bool hold_pitch,
             bool hold_heading) {
  const long steps = std::lround(seconds / s.time_step);
  for (long i = 0; i < steps; ++i) StepHeld(rig, s, hold_pitch, hold_heading);
}

// A rig running straight at the set rpm for the approach time.
std::unique_ptr<VehicleRig> Approach(const ManoeuvreSettings& s, bool hold) {
  if (!(s.time_step > 0) || !(s.approach_time >= 0) || !(s.max_time > 0))
    throw std::invalid_argument("manoeuvre: time_step and max_time must be > 0");
  VehicleRigSettings rig_settings;
  rig_settings.position_ned = Vector3(0, 0, s.depth);
  rig_settings.attitude.yaw = s.heading;
  rig_settings.water.density = s.water_density;
  Vehicle vehicle = LoadVehicle(s.vehicle_file, s.configuration);
  if (s.trim_neutral)
    vehicle.model.hydrostatics.displaced_volume = vehicle.model.mass.mass / s.water_density;
  auto rig = std::make_unique<VehicleRig>(std::move(vehicle), rig_settings);
  const double rpm = s.rpm != 0 ? s.rpm : rig->vehicle().roles().cruise_rpm;
  if (!(rpm != 0)) throw std::invalid_argument("manoeuvre: no rpm given and no cruise_rpm role");
  Vector6 nu = Vector6::Zero();
  nu(0) = s.initial_speed;
  rig->SetVelocity(nu);
  rig->vehicle().SetPropulsionRpm(rpm);
  RunHeld(*rig, s, s.approach_time, hold, true);
  if (s.heading_hold_gain != 0 || s.heading_rate_hold_gain != 0) rig->vehicle().SetRudder(0);
  return rig;
}

// Heading (or pitch) change since execution, unwrapped step by step.
struct Unwrapper {
  double origin = 0, last = 0, total = 0;
  void Reset(double angle) { origin = last = angle, total = 0; }
  double Update(double angle) {
    total += WrapAngle(angle - last);
    last = angle;
    return total;
  }
};

ZigZagResult ZigZag(const ManoeuvreSettings& s, double deflection, double switch_angle,
                    int reversals, bool vertical) {
  auto rig = Approach(s, !vertical);
  ZigZagResult result;
  result.rudder = deflection;
  result.switch_angle = switch_angle;
  auto set = [&](double angle) {
    vertical ? rig->vehicle().SetSternPlane(angle) : rig->vehicle().SetRudder(angle);
  };
  auto angle_now = [&] {
    return vertical ? rig->state().attitude().pitch : rig->state().attitude().yaw;
  };
  const double speed0 = rig->state().SpeedThroughWater();
  Unwrapper unwrap;
  unwrap.Reset(angle_now());
  double sign = 1;  // present deflection sign
  set(deflection);
  double direction = 0;   // sign of the response to the present deflection, once known
  double peak = 0;        // extreme of direction·angle since the last reversal
  bool tracking = false;  // looking for the overshoot peak after a reversal
  double peak_time = 0;
  std::vector<double> reversal_times;
  int done = 0;
  bool finite = true;
  for (double t = 0; t < s.max_time && done < reversals; t += s.time_step) {
    StepHeld(*rig, s, !vertical);
    const double a = unwrap.Update(angle_now());
    if (!std::isfinite(a)) {
      finite = false;
      break;
    }
    if (direction == 0 && std::abs(a) >= switch_angle) direction = a > 0 ? 1 : -1;
    if (direction == 0) continue;
    // After a reversal, the angle keeps going the old way for a while: its peak is the overshoot.
    if (tracking) {
      if (-direction * a > peak) {
        peak = -direction * a;
        peak_time = t;
      } else if (-direction * a < peak - 1e-9) {
        result.overshoots.push_back(peak - switch_angle);
        result.overshoot_times.push_back(peak_time - reversal_times.back());
        tracking = false;
        ++done;
      }
    }
    if (!tracking && direction * a >= switch_angle) {
      sign = -sign;
      set(sign * deflection);
      reversal_times.push_back(t);
      direction = -direction;
      tracking = true;
      peak = -direction * a;
      peak_time = t;
    }
  }
  if (reversal_times.size() >= 3) {
    result.period = (reversal_times.back() - reversal_times.front()) /
                    (0.5 * double(reversal_times.size() - 1));
  }
  const double speed = rig->state().SpeedThroughWater();
  bool bounded = !result.overshoots.empty();
  for (double o : result.overshoots) bounded = bounded && std::isfinite(o) && o < kPi / 2;
  result.stable = finite && bounded && speed > 0.3 * speed0;
  return result;
}

}  // namespace

StraightLineResult RunStraightLine(const ManoeuvreSettings& settings) {
  ManoeuvreSettings s = settings;
  const double tail = std::min(10.0, s.approach_time / 2);
  s.approach_time -= tail;
  auto rig = Approach(s, true);
  const double u_before = rig->state().nu_r(0);
  const double depth_before = rig->state().depth;
  RunHeld(*rig, s, tail, true, true);
  const VehicleState& st = rig->state();
  StraightLineResult r;
  r.speed = st.SpeedThroughWater();
  r.surge = st.nu_r(0);
  r.roll = st.attitude().roll;
  r.pitch = st.attitude().pitch;
  r.depth_rate = tail > 0 ? (st.depth - depth_before) / tail : 0;
  r.speed_change = std::abs(st.nu_r(0) - u_before);
  return r;
}

TurningCircleResult RunTurningCircle(const ManoeuvreSettings& s, double rudder) {
  auto rig = Approach(s, true);
  TurningCircleResult r;
  r.rudder = rudder;
  const VehicleState& st = rig->state();
  const Vector3 start = st.position_ned;
  const double depth0 = st.depth;
  const double psi0 = st.attitude().yaw;
  // Axes of the approach: along and across the initial heading (across = to starboard).
  const Vector3 along(std::cos(psi0), std::sin(psi0), 0);
  const Vector3 across(-std::sin(psi0), std::cos(psi0), 0);
  Unwrapper unwrap;
  unwrap.Reset(psi0);
  rig->vehicle().SetRudder(rudder);
  bool at90 = false;
  for (double t = 0; t < s.max_time; t += s.time_step) {
    StepHeld(*rig, s, true);
    const double turned = std::abs(unwrap.Update(st.attitude().yaw));
    const Vector3 d = st.position_ned - start;
    if (!at90 && turned >= kPi / 2) {
      r.advance = d.dot(along);
      r.transfer = std::abs(d.dot(across));
      at90 = true;
    }
    if (!r.reached_180 && turned >= kPi) {
      r.tactical_diameter = std::abs(d.dot(across));
      r.reached_180 = true;
    }
    if (turned >= 2 * kPi) break;
  }
  r.steady_turn_rate = st.nu(5);
  r.steady_speed = st.SpeedThroughWater();
  r.steady_radius = std::abs(r.steady_turn_rate) > 1e-9
                        ? r.steady_speed / std::abs(r.steady_turn_rate)
                        : INFINITY;
  r.steady_roll = st.attitude().roll;
  r.depth_change = st.depth - depth0;
  return r;
}

ZigZagResult RunHorizontalZigZag(const ManoeuvreSettings& settings, double rudder,
                                 double switch_heading, int reversals) {
  return ZigZag(settings, rudder, switch_heading, reversals, false);
}

ZigZagResult RunVerticalZigZag(const ManoeuvreSettings& settings, double stern_plane,
                               double switch_pitch, int reversals) {
  return ZigZag(settings, stern_plane, switch_pitch, reversals, true);
}

}  // namespace avalon
