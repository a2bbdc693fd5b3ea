// A control plane whose forces are coefficient terms of the vehicle model (Prestero's Yuudr,
// Healey's Zds): this effector only moves the angle, within its deflection and rate limits, and
// hands it to the action with HydrodynamicsAction::SetControl(slot, δ). It adds no wrench itself.
#pragma once

#include <string>
#include <string_view>

#include "avalon/actuators/servo.h"
#include "avalon/coefficients.h"
#include "avalon/effector.h"

namespace avalon {

class HydrodynamicsAction;

struct ControlPlaneSettings {
  std::string name = "rudder";
  ControlSlot slot = kRudder;  ///< which δ of the coefficient terms it drives
  ServoSettings servo;
};

class ControlPlane final : public Effector {
 public:
  explicit ControlPlane(const ControlPlaneSettings& settings);

  /// The action whose control input this plane sets; not owned. AttachVehicle binds it.
  void Bind(HydrodynamicsAction* action);
  /// Deflection command δ [rad]; throws std::invalid_argument for NaN/inf.
  void SetAngle(double angle) { servo_.SetCommand(angle); }
  double angle() const { return servo_.angle(); }
  const ControlPlaneSettings& settings() const { return settings_; }

  std::string_view name() const override { return settings_.name; }
  /// Steps the servo and sets the action's control slot (takes effect from this substep on when
  /// the action evaluates its terms after the effectors, else from the next).
  void Step(const EffectorContext& ctx, EffectorOutput* out) override;

 private:
  ControlPlaneSettings settings_;
  Servo servo_;
  HydrodynamicsAction* action_ = nullptr;
};

}  // namespace avalon
