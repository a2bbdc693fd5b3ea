#include "avalon/docking/trim_controller.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "avalon/actuators/trim.h"
#include "avalon/docking/autopilot.h"

namespace avalon {

TrimController::TrimController(std::vector<TrimSystem*> trims, const VehicleState& s0)
    : trims_(std::move(trims)) {
  for (const TrimSystem* trim : trims_) manual_.push_back(trim->forward_fraction());
  // Trim authority: the largest CG shift across and along the hull, against the righting arm.
  const double bg = (s0.center_of_gravity - s0.center_of_buoyancy).z();
  double dy = 0, dx = 0;
  for (const TrimSystem* trim : trims_) {
    const Vector3 span = trim->settings().forward_position - trim->settings().aft_position;
    dy += 0.5 * trim->settings().mass * std::abs(span.y());
    dx += 0.5 * trim->settings().mass * std::abs(span.x());
  }
  const double mass0 = std::max(1.0, s0.mass);
  roll_authority_ = bg > 0 ? std::atan(dy / mass0 / bg) : 0.5 * M_PI;
  pitch_authority_ = bg > 0 ? std::atan(dx / mass0 / bg) : 0.5 * M_PI;
  bg_ = bg;
  reach_x_ = dx / mass0;
}

double TrimController::PitchAuthorityAt(double roll) const {
  if (!(bg_ > 0)) return 0.5 * M_PI;
  return std::atan(reach_x_ * std::cos(roll) / bg_);
}

bool TrimController::Has(std::string_view name) const {
  return std::any_of(trims_.begin(), trims_.end(),
                     [&](const TrimSystem* t) { return t->name() == name; });
}

void TrimController::SetManual(std::string_view name, double forward_fraction) {
  for (size_t i = 0; i < trims_.size(); ++i) {
    if (trims_[i]->name() == name) manual_[i] = forward_fraction;
  }
}

void TrimController::HoldManual() {
  for (size_t i = 0; i < trims_.size(); ++i) trims_[i]->SetForwardFraction(manual_[i]);
}

void TrimController::Update(double dt, const VehicleState& s, double roll_target,
                            double pitch_target, bool integrate, const Eigen::Vector2d& held_moment,
                            double gravity) {
  if (trims_.empty()) return;
  // Move the CG to where the target attitude is the equilibrium (TrimFeedForward), with integral
  // action on the attitude error for what the feed-forward does not know.
  const Vector3 gb = s.center_of_gravity - s.center_of_buoyancy;
  const double bg = std::max(0.0, gb.z());
  // The attitude without the thrusters' held moment M: the restoring moment −W·BG·Δ would have
  // to carry it, Δ = −M/(W·BG). Integrating the error of that attitude moves the CG until the
  // thrusters hold nothing in the mean. Integrating the measured attitude alone, a steady moment
  // the thrusters carried (the rescue mission's transit wound the integral up) stayed hidden and
  // came back as a 4 deg tilt when the thrusters let go on the seat.
  const double stiffness = s.mass * gravity * bg;  // [N·m/rad]
  const Eigen::Vector2d unheld =
      stiffness > 0 ? Eigen::Vector2d(held_moment / stiffness) : Eigen::Vector2d::Zero();
  const double e_roll = roll_target - (s.attitude().roll - unheld.x());
  const double e_pitch = pitch_target - (s.attitude().pitch - unheld.y());
  // Slow next to the trim's transfer rate and the roll period, so the loop does not hunt.
  constexpr double kTrimIntegralTime = 60.0;  // [s]
  constexpr double kTrimIntegralLimit = 0.1;  // [rad]
  // A split within this of its command counts as reached: 1.5 kg of the 1500 kg fore-and-aft
  // mercury, a tenth of a degree of trim.
  constexpr double kTrimSettledFraction = 1e-3;
  // Conditional integration (anti-windup): only while every trim system has reached its commanded
  // split. While the mercury is still on its way the error is the transfer's lag, which the
  // feed-forward already answers; integrating it overshot a 30 deg list by 5 deg.
  bool slewing = false;
  for (const TrimSystem* trim : trims_) {
    slewing = slewing || std::abs(trim->target_forward_fraction() - trim->forward_fraction()) >
                             kTrimSettledFraction;
  }
  // The integral answers the mean attitude, not the roll oscillation: the error is low-passed
  // first. The DSRV's free roll (5.7 s period) is barely damped, and an integral of the raw roll
  // error, a force a quarter period behind the roll, pumps energy into it (third-order loop
  // s^3 + 2 zeta w s^2 + w^2 s + w^2/T_i, stable only for zeta > 1/(2 w T_i) = 0.008): the list
  // mercury grew a 0.4 deg roll to 2.9 deg on the rescue mission's transit and hover, past the
  // landing's capture. Through a filter much slower than the roll, the loop's answer lags the
  // roll by half a period instead and adds no energy; the filter is fast next to T_i.
  //
  // The filter, like the integral, starts only once the mercury has arrived. While it travels,
  // the thrusters hold nearly all the trim moment (up to 110 kN·m for a 33.75 deg trim, an
  // "unheld" error of 60-90 deg). The filter still held -27 deg of that lag when the transfer
  // ended, and the integral wound 5 deg the wrong way. The thrusters then held 8 kN·m against it,
  // and when they let go on the seat the DSRV pitched 3-5 deg onto the rim's edge.
  constexpr double kTrimErrorFilterTime = 20.0;  // [s]
  if (slewing) {
    filtered_error_.setZero();
  } else {
    filtered_error_ += std::min(1.0, dt / kTrimErrorFilterTime) *
                       (Eigen::Vector2d(e_roll, e_pitch) - filtered_error_);
  }
  if (integrate && !slewing) integral_ += dt / kTrimIntegralTime * filtered_error_;
  integral_ = integral_.cwiseMax(-kTrimIntegralLimit).cwiseMin(kTrimIntegralLimit);
  const Eigen::Vector2d want =
      TrimFeedForward(bg, roll_target + integral_.x(), pitch_target + integral_.y());
  // Required shift of the CG in S (x, y) and the trim moment that gives it.
  const Vector3 shift(want.y() - gb.x(), want.x() - gb.y(), 0);
  const Vector3 moment = s.mass * shift;
  for (TrimSystem* trim : trims_) {
    const Vector3 span = trim->settings().forward_position - trim->settings().aft_position;
    const double reach = trim->settings().mass * span.squaredNorm();
    if (!(reach > 0)) continue;
    trim->SetForwardFraction(trim->forward_fraction() + moment.dot(span) / reach);
  }
}

}  // namespace avalon
