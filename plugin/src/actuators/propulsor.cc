#include "avalon/actuators/propulsor.h"

#include <cmath>
#include <stdexcept>

namespace avalon {
namespace {

const ThrusterSettings& CheckedThruster(const VectoredPropulsorSettings& settings) {
  const Vector3 d = settings.thruster.direction.normalized();
  if (!((d - Vector3::UnitX()).norm() < 1e-9))
    throw std::invalid_argument("propulsor '" + settings.thruster.name +
                                "': direction at zero angles must be +x");
  return settings.thruster;
}

}  // namespace

VectoredPropulsor::VectoredPropulsor(const VectoredPropulsorSettings& settings)
    : thruster_(CheckedThruster(settings)),
      azimuth_(settings.azimuth),
      elevation_(settings.elevation) {}

void VectoredPropulsor::Step(const EffectorContext& ctx, EffectorOutput* out) {
  // Slew the shroud, then point the thrust axis: d = (cos ε cos α, cos ε sin α, −sin ε).
  azimuth_.Step(ctx.dt);
  elevation_.Step(ctx.dt);
  const double a = azimuth_.angle();
  const double e = elevation_.angle();
  thruster_.SetDirection(
      Vector3(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), -std::sin(e)));
  thruster_.Step(ctx, out);
}

}  // namespace avalon
