#include "avalon/effector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "avalon/water.h"

namespace avalon {

Vector3 EffectorContext::FlowAt(const Vector3& p_OP_S) const {
  const Vector3 v = state.nu.head<3>();
  const Vector3 w = state.nu.tail<3>();
  return state.current_S - (v + w.cross(p_OP_S));
}

double EffectorContext::DepthAt(const Vector3& p_OP_S) const {
  return water.Depth(state.PointWorld(p_OP_S));
}

double EffectorContext::PressureAt(const Vector3& p_OP_S) const {
  return water.density() * water.gravity_magnitude() * std::max(0.0, DepthAt(p_OP_S));
}

Payload::Payload(std::string_view name, double mass, const Vector3& position) : name_(name) {
  Set(mass, position);
  stepped_mass_ = mass_;
}

void Payload::Set(double mass, const Vector3& position) {
  if (!(mass >= 0) || !std::isfinite(mass) || !position.allFinite()) {
    throw std::invalid_argument("payload '" + name_ + "': mass must be >= 0 and position finite");
  }
  mass_ = mass;
  position_ = position;
}

void Payload::Step(const EffectorContext&, EffectorOutput* out) {
  // A change of mass since the last substep crossed the hull, at the payload's point.
  if (mass_ != stepped_mass_) out->mass_exchanges.push_back({mass_ - stepped_mass_, position_});
  stepped_mass_ = mass_;
  if (mass_ > 0) out->point_masses.push_back({mass_, position_});
}

}  // namespace avalon
