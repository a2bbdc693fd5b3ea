#include "avalon/actuators/propulsor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "avalon/water.h"

namespace avalon {
namespace {

const ThrusterSettings& CheckedThruster(const VectoredPropulsorSettings& settings) {
  const Vector3 d = settings.thruster.direction.normalized();
  if (!((d - Vector3::UnitX()).norm() < 1e-9))
    throw std::invalid_argument("propulsor '" + settings.thruster.name +
                                "': direction at zero angles must be +x");
  return settings.thruster;
}

const DuctSettings& CheckedDuct(const VectoredPropulsorSettings& settings) {
  const DuctSettings& d = settings.duct;
  const std::string who = "propulsor '" + settings.thruster.name + "': duct ";
  if (!(std::isfinite(d.diameter) && d.diameter >= 0))
    throw std::invalid_argument(who + "diameter must be >= 0");
  if (d.diameter > 0 && !(std::isfinite(d.chord) && d.chord > 0))
    throw std::invalid_argument(who + "chord must be > 0");
  if (!(std::isfinite(d.lift_slope) && d.lift_slope >= 0))
    throw std::invalid_argument(who + "lift_slope must be >= 0");
  if (!std::isfinite(d.center_of_pressure))
    throw std::invalid_argument(who + "center_of_pressure must be finite");
  return d;
}

}  // namespace

double RingWingLiftSlope(double aspect_ratio) {
  const double pi = 3.141592653589793;
  return 2 * pi * pi * aspect_ratio / (pi + std::sqrt(pi * pi + 4 * aspect_ratio * aspect_ratio));
}

VectoredPropulsor::VectoredPropulsor(const VectoredPropulsorSettings& settings)
    : thruster_(CheckedThruster(settings)),
      azimuth_(settings.azimuth),
      elevation_(settings.elevation),
      duct_(CheckedDuct(settings)) {
  if (duct_.diameter > 0) {
    duct_slope_ =
        duct_.lift_slope > 0 ? duct_.lift_slope : RingWingLiftSlope(duct_.diameter / duct_.chord);
  }
}

void VectoredPropulsor::Step(const EffectorContext& ctx, EffectorOutput* out) {
  // Slew the shroud, then point the thrust axis: d = (cos ε cos α, cos ε sin α, −sin ε).
  azimuth_.Step(ctx.dt);
  elevation_.Step(ctx.dt);
  const double a = azimuth_.angle();
  const double e = elevation_.angle();
  const Vector3 d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), -std::sin(e));
  thruster_.SetDirection(d);
  thruster_.Step(ctx, out);
  if (duct_slope_ <= 0) return;
  // The ring wing (header): N = ½ρDc C_Lα |V·d| V_⊥ at the centre of pressure, from the flow
  // there; it fades out of the water with the depth of the duct's centre, as the thrust does.
  const Vector3 p = thruster_.settings().position + duct_.center_of_pressure * d;
  const Vector3 v = ctx.FlowAt(p);
  const double v_axial = v.dot(d);
  const double half = 0.5 * duct_.diameter;
  const double wetted = std::clamp((ctx.DepthAt(p) + half) / duct_.diameter, 0.0, 1.0);
  duct_force_ = (0.5 * ctx.water.density() * duct_.diameter * duct_.chord * duct_slope_ *
                 std::abs(v_axial) * wetted) *
                (v - v_axial * d);
  out->AddForceAt(duct_force_, p);
}

}  // namespace avalon
