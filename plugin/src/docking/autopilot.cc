#include "avalon/docking/autopilot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace avalon {
namespace {

double WrapAngle(double angle) { return std::remainder(angle, 2.0 * M_PI); }

Vector3 ClampNorm(const Vector3& v, double limit) {
  const double n = v.norm();
  return n > limit && n > 0 ? Vector3(v * (limit / n)) : v;
}

}  // namespace

ThrustAllocator::ThrustAllocator(const std::vector<ThrusterChannel>& channels)
    : channels_(channels) {
  const int n = int(channels.size());
  if (n == 0 || n > kMaxChannels) {
    throw std::invalid_argument("ThrustAllocator: needs 1 to 16 channels");
  }
  B_.resize(6, n);
  for (int i = 0; i < n; ++i) {
    const ThrusterChannel& c = channels[i];
    if (!(c.direction.norm() > 0) || !(c.max_thrust > 0) || !c.position.allFinite()) {
      throw std::invalid_argument("ThrustAllocator: channel with zero direction or thrust");
    }
    channels_[i].direction = c.direction.normalized();
    const Vector3 f = channels_[i].direction * c.max_thrust;
    B_.col(i) << f, c.position.cross(f);
  }
  // Pseudo-inverse through the SVD, dropping directions the thrusters cannot act in (roll).
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(B_, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  Eigen::VectorXd s_inv = Eigen::VectorXd::Zero(s.size());
  const double cutoff = 1e-9 * (s.size() > 0 ? s(0) : 1.0);
  for (int i = 0; i < s.size(); ++i) s_inv(i) = s(i) > cutoff ? 1.0 / s(i) : 0.0;
  pinv_ = svd.matrixV() * s_inv.asDiagonal() * svd.matrixU().transpose();
}

void ThrustAllocator::Allocate(const Wrench& desired, double* fractions) const {
  const int n = channel_count();
  const Vector6 tau = desired.ToVector();
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxChannels, 1> f(n);
  f.noalias() = pinv_ * tau;
  for (int i = 0; i < n; ++i)
    fractions[i] = std::isfinite(f(i)) ? std::clamp(f(i), -1.0, 1.0) : 0.0;
}

Wrench ThrustAllocator::Achieved(const double* fractions) const {
  Vector6 tau = Vector6::Zero();
  for (int i = 0; i < channel_count(); ++i) tau += B_.col(i) * fractions[i];
  return Wrench::FromVector(tau);
}

std::string_view GuidanceModeName(GuidanceMode mode) {
  switch (mode) {
    case GuidanceMode::kOff:
      return "off";
    case GuidanceMode::kHold:
      return "hold";
    case GuidanceMode::kStation:
      return "station";
    case GuidanceMode::kLanding:
      return "landing";
    case GuidanceMode::kDepart:
      return "depart";
  }
  return "?";
}

Eigen::Vector2d TrimFeedForward(double bg, double roll, double pitch) {
  return {bg * std::tan(roll), -bg * std::tan(pitch) / std::cos(roll)};
}

Autopilot::Autopilot(const AutopilotSettings& settings, const ThrustAllocator& allocator)
    : settings_(settings), allocator_(allocator) {
  if (!(settings.position_bandwidth > 0) || !(settings.attitude_bandwidth > 0) ||
      !(settings.damping_ratio > 0) || !(settings.integral_time > 0) ||
      !(settings.transit_speed > 0) || !(settings.descent_speed > 0) ||
      !(settings.ascent_speed > 0) || !(settings.standoff > 0)) {
    throw std::invalid_argument("AutopilotSettings: bandwidths, times and speeds must be > 0");
  }
}

void Autopilot::SetOff() { mode_ = GuidanceMode::kOff; }

void Autopilot::SetHold(const HoldGoal& goal) {
  mode_ = GuidanceMode::kHold;
  hold_ = goal;
  integral_.setZero();
  depth_integral_ = 0;
}

void Autopilot::SetStation(const Vector3& position_ned, double heading) {
  mode_ = GuidanceMode::kStation;
  station_ned_ = position_ned;
  station_heading_ = heading;
  reference_valid_ = false;
  integral_.setZero();
}

void Autopilot::SetLanding(const SeatTarget& seat) {
  mode_ = GuidanceMode::kLanding;
  integrate_always_ = false;
  seat_ = seat;
  landing_heading_ = seat.attitude.yaw;
  stage_ = 0;
  captured_for_ = 0;
  reference_valid_ = false;
  integral_.setZero();
}

void Autopilot::SetDepart() {
  mode_ = GuidanceMode::kDepart;
  reference_valid_ = false;
  integral_.setZero();
}

Wrench Autopilot::Restoring(const AutopilotInputs& in) const {
  // Weight less buoyancy about O, S: what the thrusters must hold against (Fossen 2011 eq. 4.6).
  const VehicleState& s = *in.state;
  const Vector3 down_S = s.R_NS.transpose() * Vector3::UnitZ();
  Wrench w;
  w.AddForceAt(s.mass * in.gravity * down_S, s.center_of_gravity);
  w.AddForceAt(-in.density * in.gravity * s.submerged_volume * down_S, s.center_of_buoyancy);
  return w;
}

void Autopilot::StationControl(double dt, const AutopilotInputs& in, const Vector3& point_S,
                               const Vector3& goal_ned, const Vector3& goal_velocity_ned,
                               double heading, double pitch, bool control_pitch, double max_speed,
                               Wrench* tau) {
  const VehicleState& s = *in.state;
  const double wn = settings_.position_bandwidth;
  const double wa = settings_.attitude_bandwidth;
  const double zeta = settings_.damping_ratio;
  const Vector3 p_ned = s.position_ned + s.R_NS * point_S;
  const Vector3 omega = s.nu.tail<3>();
  const Vector3 v_ned = s.R_NS * (s.nu.head<3>() + omega.cross(point_S));
  // The reference moves towards the goal at a limited speed (plus the goal's own motion).
  if (!reference_valid_) {
    reference_ned_ = p_ned;
    reference_velocity_.setZero();
    reference_valid_ = true;
  }
  // The reference accelerates and brakes at a bounded rate, so that a heavy vehicle on small
  // thrusters can follow it: towards the goal at up to √(2 a d), never faster than max_speed.
  const double accel = settings_.reference_deceleration;
  reference_ned_ += goal_velocity_ned * dt;
  const Vector3 to_goal = goal_ned - reference_ned_;
  const double distance = to_goal.norm();
  const double speed = std::min(max_speed, std::sqrt(2.0 * accel * distance));
  const Vector3 wanted = distance > 1e-9 ? Vector3(to_goal * (speed / distance)) : Vector3::Zero();
  reference_velocity_ += ClampNorm(wanted - reference_velocity_, accel * dt);
  reference_ned_ += ClampNorm(reference_velocity_ * dt, distance);
  const Vector3 v_ref = goal_velocity_ned + reference_velocity_;
  // PID with critical damping: a = ωn² e + 2ζωn ė + ωn²/T_i ∫e, scaled by the vehicle's mass
  // (rigid body and added) along each body axis.
  const Vector3 e = reference_ned_ - p_ned;
  // Integrate once the reference has arrived and the vehicle has caught up with it (or on the
  // slow final descent), so neither the transit nor the vehicle's lag behind the stopped reference
  // winds the integrator up: a 25 m approach ended 0.9 m behind its reference, the lag wound 1.7
  // m·s into the sway integral, and it carried the rim 9 cm past the seat's axis on the descent.
  constexpr double kCaughtUpSpeed = 0.02;  // relative to the reference [m/s]
  if (integrate_always_ ||
      ((goal_ned - reference_ned_).norm() < 1e-6 && (v_ref - v_ned).norm() < kCaughtUpSpeed))
    integral_ += e * dt;
  const double limit = settings_.integral_limit * settings_.integral_time;
  integral_ = integral_.cwiseMax(-limit).cwiseMin(limit);
  const Vector3 a_ned =
      wn * wn * e + 2 * zeta * wn * (v_ref - v_ned) + wn * wn / settings_.integral_time * integral_;
  const Vector3 a_S = s.R_NS.transpose() * a_ned;
  const Matrix3 M_lin = in.mass_matrix.topLeftCorner<3, 3>();
  tau->force = M_lin * a_S;
  // Heading and (optionally) pitch, PD on the Euler angle errors.
  const Matrix3 M_ang = in.mass_matrix.bottomRightCorner<3, 3>();
  const double e_psi = WrapAngle(heading - s.attitude().yaw);
  tau->moment.z() = M_ang(2, 2) * (wa * wa * e_psi - 2 * zeta * wa * omega.z());
  if (control_pitch) {
    const double e_theta = pitch - s.attitude().pitch;
    tau->moment.y() = M_ang(1, 1) * (wa * wa * e_theta - 2 * zeta * wa * omega.y());
  }
}

void Autopilot::Update(double dt, const AutopilotInputs& in, AutopilotOutputs* out) {
  const VehicleState& s = *in.state;
  Wrench tau;
  out->roll_target = 0;
  out->pitch_target = 0;
  const double wn = settings_.position_bandwidth;
  const double wa = settings_.attitude_bandwidth;
  const double zeta = settings_.damping_ratio;
  bool active = true;
  bool compensate = true;
  bool compensate_moment = true;  // only while pitch and yaw are controlled
  switch (mode_) {
    case GuidanceMode::kOff:
      active = false;
      break;
    case GuidanceMode::kHold: {
      // Depth or altitude: PID on the depth error, as a vertical force in NED.
      double e_depth = 0;
      if (hold_.vertical == VerticalReference::kDepth) e_depth = hold_.depth - s.depth;
      if (hold_.vertical == VerticalReference::kAltitude) e_depth = in.altitude - hold_.altitude;
      const double w_down = (s.R_NS * s.nu.head<3>()).z();
      if (hold_.vertical != VerticalReference::kNone) {
        depth_integral_ = std::clamp(depth_integral_ + e_depth * dt, -20.0, 20.0);
        const double a_down = wn * wn * std::clamp(e_depth, -2.0, 2.0) - 2 * zeta * wn * w_down +
                              wn * wn / settings_.integral_time * depth_integral_;
        tau.force += in.mass_matrix(2, 2) * (s.R_NS.transpose() * Vector3(0, 0, a_down));
      }
      if (hold_.hold_heading) {
        const double e_psi = WrapAngle(hold_.heading - s.attitude().yaw);
        tau.moment.z() = in.mass_matrix(5, 5) * (wa * wa * e_psi - 2 * zeta * wa * s.nu(5));
      }
      // Pitch level (the hover thrusters), so depth changes do not tilt the vehicle.
      tau.moment.y() =
          in.mass_matrix(4, 4) * (-wa * wa * s.attitude().pitch - 2 * zeta * wa * s.nu(4));
      if (hold_.hold_speed) {
        const double e_u = hold_.speed - s.nu_r(0);
        integral_.x() = std::clamp(integral_.x() + e_u * dt, -50.0, 50.0);
        tau.force.x() += in.mass_matrix(0, 0) *
                         (settings_.speed_gain * e_u + settings_.speed_gain * 0.1 * integral_.x());
      }
      break;
    }
    case GuidanceMode::kStation:
      StationControl(dt, in, Vector3::Zero(), station_ned_, Vector3::Zero(), station_heading_, 0,
                     true, settings_.transit_speed, &tau);
      break;
    case GuidanceMode::kLanding:
    case GuidanceMode::kDepart: {
      out->roll_target = seat_.attitude.roll;
      out->pitch_target = seat_.attitude.pitch;
      // The guidance moves O to where it is when the rim is on its goal at the target attitude:
      // steering the rim itself would couple roll (which no thruster controls) into sway.
      const Vector3 rim_target_ned = RotationFromEuler(seat_.attitude) * in.rim_S;
      const Vector3 hover = seat_.center_ned + settings_.standoff * seat_.normal_ned;
      const Vector3 hover_O = hover - rim_target_ned;
      const Vector3 seat_O = seat_.center_ned - rim_target_ned;
      if (mode_ == GuidanceMode::kDepart) {
        StationControl(dt, in, Vector3::Zero(), hover_O, seat_.velocity_ned, landing_heading_,
                       seat_.attitude.pitch, true, settings_.ascent_speed, &tau);
        break;
      }
      if (in.sealed) {
        // The seal holds the DSRV: thrusters stop.
        active = false;
        compensate = false;
        integral_.setZero();
        break;
      }
      if (stage_ == 0) {
        StationControl(dt, in, Vector3::Zero(), hover_O, seat_.velocity_ned, landing_heading_,
                       seat_.attitude.pitch, true, settings_.transit_speed, &tau);
        const bool captured =
            (s.position_ned - hover_O).norm() < settings_.capture_radius &&
            std::abs(WrapAngle(landing_heading_ - s.attitude().yaw)) < settings_.capture_heading &&
            std::abs(s.attitude().roll - seat_.attitude.roll) < settings_.capture_attitude &&
            std::abs(s.attitude().pitch - seat_.attitude.pitch) < settings_.capture_attitude;
        captured_for_ = captured ? captured_for_ + dt : 0;
        if (captured_for_ >= settings_.capture_time) stage_ = 1;
      } else if (stage_ == 1) {
        integrate_always_ = true;
        StationControl(dt, in, Vector3::Zero(), seat_O, seat_.velocity_ned, landing_heading_,
                       seat_.attitude.pitch, true, settings_.descent_speed, &tau);
        if (in.rim_contact) stage_ = 2;
      } else {
        // Touched down: friction holds the rim where it landed. Press along the normal, and keep
        // only the integrator's estimate of the current's drag across it (frozen): a sideways
        // correction from the hull axis would heel the DSRV about its rim and open the gap.
        integrate_always_ = false;
        const Vector3 n_S = s.R_NS.transpose() * seat_.normal_ned;
        // Heading still held: differential sway thrust makes no net side force, so no heel.
        const double yaw_moment =
            in.mass_matrix(5, 5) *
            (wa * wa * WrapAngle(landing_heading_ - s.attitude().yaw) - 2 * zeta * wa * s.nu(5));
        // Plus velocity matching with the seat (a moving submarine): damping only, no position
        // term to fight the friction with.
        const Vector3 v_O_ned = s.R_NS * s.nu.head<3>();
        const Vector3 a_bias_S =
            s.R_NS.transpose() * (wn * wn / settings_.integral_time * integral_ +
                                  2 * zeta * wn * (seat_.velocity_ned - v_O_ned));
        tau = Wrench();
        tau.force = in.mass_matrix.topLeftCorner<3, 3>() * a_bias_S;
        tau.force -= tau.force.dot(n_S) * n_S;
        tau.force -= settings_.press_force * n_S;
        tau.moment.z() = yaw_moment;
        // Leave the hydrostatic righting moment alone: cancelling it without a pitch loop
        // would let the DSRV tip over about the rim.
        compensate_moment = false;
      }
      break;
    }
  }
  if (compensate && active) {
    const Wrench restoring = Restoring(in);
    tau.force -= restoring.force;
    if (compensate_moment) {
      tau.moment.y() -= restoring.moment.y();
      tau.moment.z() -= restoring.moment.z();
    }
  }
  if (!active) tau = Wrench();
  out->desired = tau;
  if (active) {
    allocator_.Allocate(tau, out->fractions);
  } else {
    for (int i = 0; i < allocator_.channel_count(); ++i) out->fractions[i] = 0;
  }
}

}  // namespace avalon
