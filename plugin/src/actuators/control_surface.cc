#include "avalon/actuators/control_surface.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "avalon/water.h"

namespace avalon {
namespace {

constexpr double kPi = 3.141592653589793;

// Weight of the attached-flow (linear) branch: 1 well before stall, 0 well after it.
double AttachedWeight(const LiftCurve& curve, double alpha_eff) {
  return 1.0 / (1.0 + std::exp((std::abs(alpha_eff) - curve.stall_angle) / curve.stall_width));
}

// α folded into [−π/2, π/2]: a surface in reverse flow lifts like one in forward flow.
double FoldAngle(double alpha) {
  if (alpha > kPi / 2) return alpha - kPi;
  if (alpha < -kPi / 2) return alpha + kPi;
  return alpha;
}

}  // namespace

double LiftCurve::Lift(double alpha) const {
  const double a = FoldAngle(alpha);
  const double w = AttachedWeight(*this, a);
  // Linear thin-aerofoil lift before stall; the flat plate's normal force resolved normal to the
  // flow after it, C_L = C_N sin α cos α (Hoerner 1985 ch. 3).
  return w * lift_slope * a + (1.0 - w) * post_stall_normal * std::sin(alpha) * std::cos(alpha);
}

double LiftCurve::Drag(double alpha) const {
  const double a = FoldAngle(alpha);
  const double w = AttachedWeight(*this, a);
  const double cl = lift_slope * a;
  const double s = std::sin(alpha);
  return zero_lift_drag + w * induced_drag_factor * cl * cl + (1.0 - w) * post_stall_normal * s * s;
}

void ValidateControlSurfaceSettings(const ControlSurfaceSettings& s) {
  auto require = [&](bool ok, const char* message) {
    if (!ok) throw std::invalid_argument("control surface '" + s.name + "': " + message);
  };
  require(s.position.allFinite(), "position must be finite");
  require(s.hinge_axis.allFinite() && s.hinge_axis.norm() > 1e-9, "hinge_axis must be non-zero");
  require(s.chord_axis.allFinite() && s.chord_axis.norm() > 1e-9, "chord_axis must be non-zero");
  require(s.hinge_axis.normalized().cross(s.chord_axis.normalized()).norm() > 1e-3,
          "chord_axis must not be parallel to hinge_axis");
  require(std::isfinite(s.area) && s.area > 0, "area must be > 0");
  const LiftCurve& c = s.curve;
  require(std::isfinite(c.lift_slope), "lift_slope must be finite");
  require(std::isfinite(c.stall_angle) && c.stall_angle > 0, "stall_angle must be > 0");
  require(std::isfinite(c.stall_width) && c.stall_width > 0, "stall_width must be > 0");
  require(std::isfinite(c.zero_lift_drag) && c.zero_lift_drag >= 0, "zero_lift_drag must be >= 0");
  require(std::isfinite(c.induced_drag_factor) && c.induced_drag_factor >= 0,
          "induced_drag_factor must be >= 0");
  require(std::isfinite(c.post_stall_normal) && c.post_stall_normal > 0,
          "post_stall_normal must be > 0");
}

ControlSurface::ControlSurface(const ControlSurfaceSettings& settings)
    : settings_(settings), servo_(settings.servo) {
  ValidateControlSurfaceSettings(settings_);
  hinge_ = settings_.hinge_axis.normalized();
  chord0_ = (settings_.chord_axis - settings_.chord_axis.dot(hinge_) * hinge_).normalized();
}

Vector3 ControlSurface::ForceFor(double deflection, const Vector3& flow_S, double density,
                                 double* alpha_out) const {
  // Chord turned right-handed about the hinge by δ (Rodrigues, with c0 ⟂ h); normal n = h × c.
  const Vector3 side = hinge_.cross(chord0_);
  const Vector3 chord = std::cos(deflection) * chord0_ + std::sin(deflection) * side;
  const Vector3 normal = hinge_.cross(chord);
  // Only the flow in the surface's section plane makes lift: drop the spanwise part.
  const Vector3 flow = flow_S - flow_S.dot(hinge_) * hinge_;
  const double speed2 = flow.squaredNorm();
  if (alpha_out) *alpha_out = 0;
  if (speed2 < 1e-12) return Vector3::Zero();
  const double alpha = std::atan2(flow.dot(normal), -flow.dot(chord));
  if (alpha_out) *alpha_out = alpha;
  const double speed = std::sqrt(speed2);
  const Vector3 flow_dir = flow / speed;
  const double q_area = 0.5 * density * speed2 * settings_.area;
  // Lift ⟂ flow, on the side the normal faces the flow; drag along the flow.
  return q_area * (settings_.curve.Lift(alpha) * flow_dir.cross(hinge_) +
                   settings_.curve.Drag(alpha) * flow_dir);
}

void ControlSurface::Step(const EffectorContext& ctx, EffectorOutput* out) {
  servo_.Step(ctx.dt);
  const Vector3& p = settings_.position;
  // A surface out of the water makes no force (air forces neglected).
  if (ctx.DepthAt(p) < 0) {
    force_.setZero();
    alpha_ = 0;
    return;
  }
  force_ = ForceFor(servo_.angle(), ctx.FlowAt(p), ctx.water.density(), &alpha_);
  out->AddForceAt(force_, p);
}

}  // namespace avalon
