#include "avalon/actuators/control_plane.h"

#include "avalon/hydrodynamics_action.h"

namespace avalon {

ControlPlane::ControlPlane(const ControlPlaneSettings& settings)
    : settings_(settings), servo_(settings.servo) {}

void ControlPlane::Bind(HydrodynamicsAction* action) { action_ = action; }

void ControlPlane::Step(const EffectorContext& ctx, EffectorOutput*) {
  servo_.Step(ctx.dt);
  // The servo's angle is always finite and within its limit, so SetControl cannot throw here.
  if (action_) action_->SetControl(settings_.slot, servo_.angle());
}

}  // namespace avalon
