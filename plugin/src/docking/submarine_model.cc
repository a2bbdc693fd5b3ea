#include "avalon/docking/submarine_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace avalon {
namespace {

// The integrated part of the state: x = [n, e, d, ψ, u, r].
using State = Eigen::Matrix<double, 6, 1>;

double WrapAngle(double angle) { return std::remainder(angle, 2.0 * M_PI); }

bool Finite(const Vector3& v) { return v.allFinite(); }

}  // namespace

SubmarineModel::SubmarineModel(const SubmarineModelSettings& settings,
                               const SubmarineMotion& initial)
    : settings_(settings), motion_(initial) {
  if (!(settings.time_constant > 0) || !std::isfinite(settings.time_constant)) {
    throw std::invalid_argument("SubmarineModel: time_constant must be positive");
  }
  if (!(settings.max_speed >= 0) || !(settings.max_yaw_rate >= 0)) {
    throw std::invalid_argument("SubmarineModel: max_speed and max_yaw_rate must be >= 0");
  }
  if (!Finite(initial.position_ned) || !std::isfinite(initial.attitude.roll) ||
      !std::isfinite(initial.attitude.pitch) || !std::isfinite(initial.attitude.yaw) ||
      !std::isfinite(initial.speed) || !std::isfinite(initial.yaw_rate)) {
    throw std::invalid_argument("SubmarineModel: initial state must be finite");
  }
  if (std::abs(initial.attitude.pitch) >= 0.5 * M_PI) {
    throw std::invalid_argument("SubmarineModel: trim must be within (-90, 90) degrees");
  }
  speed_command_ = initial.speed;
  yaw_rate_command_ = initial.yaw_rate;
}

void SubmarineModel::Command(double speed, double yaw_rate) {
  if (!std::isfinite(speed) || !std::isfinite(yaw_rate)) {
    throw std::invalid_argument("SubmarineModel::Command: speed and yaw rate must be finite");
  }
  speed_command_ = std::clamp(speed, -settings_.max_speed, settings_.max_speed);
  yaw_rate_command_ = std::clamp(yaw_rate, -settings_.max_yaw_rate, settings_.max_yaw_rate);
  course_ordered_ = false;
}

void SubmarineModel::OrderSpeed(double speed) {
  if (!std::isfinite(speed)) {
    throw std::invalid_argument("SubmarineModel::OrderSpeed: speed must be finite");
  }
  speed_command_ = std::clamp(speed, -settings_.max_speed, settings_.max_speed);
}

void SubmarineModel::OrderCourse(double heading) {
  if (!std::isfinite(heading)) {
    throw std::invalid_argument("SubmarineModel::OrderCourse: course must be finite");
  }
  course_ = WrapAngle(heading);
  course_ordered_ = true;
}

double SubmarineModel::YawRateCommand(double yaw) const {
  if (!course_ordered_) return yaw_rate_command_;
  // The course law (header): r_c = k (ψ_c − ψ), the error wrapped so the boat turns the short way.
  const double r_c = course_gain() * WrapAngle(course_ - yaw);
  return std::clamp(r_c, -settings_.max_yaw_rate, settings_.max_yaw_rate);
}

Vector3 SubmarineModel::VelocityNed() const { return R_NS() * Vector3(motion_.speed, 0, 0); }

Vector3 SubmarineModel::AngularVelocityNed() const {
  return R_NS() * Vector3(0, 0, motion_.yaw_rate);
}

void SubmarineModel::Step(double dt) {
  const double roll = motion_.attitude.roll;
  const double pitch = motion_.attitude.pitch;
  const double inv_t = 1.0 / settings_.time_constant;
  const double u_c = speed_command_;
  // Right-hand side: thesis Eq 6 (velocity to NED), Eq 7 (ψ̇ with p = q = 0), Eq 21, Eq 22; r_c
  // depends on ψ while a course is ordered, so each stage evaluates it.
  auto derivative = [&](const State& x) {
    const double r_c = YawRateCommand(x(3));
    EulerAngles euler{roll, pitch, x(3)};
    const Vector3 p_dot = RotationFromEuler(euler) * Vector3(x(4), 0, 0);
    State f;
    f << p_dot, x(5) * std::cos(roll) / std::cos(pitch), (u_c - x(4)) * inv_t, (r_c - x(5)) * inv_t;
    return f;
  };
  State x;
  x << motion_.position_ned, motion_.attitude.yaw, motion_.speed, motion_.yaw_rate;
  // Heun: Euler predictor, trapezoid corrector.
  const State k1 = derivative(x);
  const State k2 = derivative(x + dt * k1);
  x += 0.5 * dt * (k1 + k2);
  motion_.position_ned = x.head<3>();
  motion_.attitude.yaw = WrapAngle(x(3));
  motion_.speed = x(4);
  motion_.yaw_rate = x(5);
}

}  // namespace avalon
