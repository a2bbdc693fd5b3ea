// Effectors: anything that pushes on a vehicle or changes its mass — thrusters, control planes,
// ballast and trim, the mating skirt, a test's spring. The hydrodynamics action steps each one once
// per Bullet substep and applies what it returns.
//
// All vectors are in the SNAME body frame S, positions from the reference point O (frames.h).
#pragma once

#include <string_view>
#include <vector>

#include "avalon/types.h"
#include "avalon/vehicle_state.h"

namespace avalon {

class Water;

/// What an effector sees during one substep.
struct EffectorContext {
  double dt = 0;              ///< substep [s]
  const VehicleState& state;  ///< at the start of the substep
  const Water& water;

  /// Velocity of the water relative to a body point (the flow that point meets) [m/s], S:
  /// v_current − (v + ω × p). Uses the current at O (a uniform current over the body).
  Vector3 FlowAt(const Vector3& p_OP_S) const;
  /// Depth of a body point below the mean free surface [m].
  double DepthAt(const Vector3& p_OP_S) const;
  /// Water pressure at a body point, hydrostatic, gauge [Pa].
  double PressureAt(const Vector3& p_OP_S) const;
};

/// A mass carried by the vehicle (ballast water, trim mercury, rescuees) [kg] at a point [m], S.
struct PointMass {
  double mass = 0;
  Vector3 position = Vector3::Zero();
};

/// What effectors return. Cleared by the action before each substep; capacity is reserved so the
/// substep path does not allocate.
struct EffectorOutput {
  /// Wrench about O in S. It goes through the full mass matrix (rigid body plus added mass) like
  /// every hydrodynamic force: use it for thrust, fin lift, springs.
  Wrench wrench;
  /// Wrench about O in S applied with Bullet's own mass, as an ordinary impulse. Use it only for a
  /// force that acts through a contact (the seal's pressure holding the skirt on its seat), so
  /// that the contact solver returns it in full; see docs/integration.md, "What Bullet holds, and
  /// why".
  Wrench contact_wrench;
  std::vector<PointMass> point_masses;
  /// Mass that crossed the hull this substep [kg] at a point [m], S: > 0 taken in from the sea
  /// (it arrives with the water's velocity, so the vehicle feels the reaction −ṁ·v_r there),
  /// < 0 put out (it leaves with the body's own velocity there). Every other change of
  /// point_masses from one substep to the next is internal (trim, rescuees against ballast) and
  /// conserves the vehicle's momentum (docs/vehicles.md, "Mass changes").
  std::vector<PointMass> mass_exchanges;

  void AddForceAt(const Vector3& force, const Vector3& p_OP) { wrench.AddForceAt(force, p_OP); }
};

class Effector {
 public:
  virtual ~Effector() = default;
  /// A short name for logs ("fwd_vertical_thruster").
  virtual std::string_view name() const = 0;
  /// Advances the effector's own dynamics by ctx.dt and adds its contribution to *out.
  /// Called once per substep; must not throw or allocate.
  virtual void Step(const EffectorContext& ctx, EffectorOutput* out) = 0;
};

/// A mass the vehicle carries, settable at run time (people taken aboard, a dropped weight).
/// A change of its mass crosses the hull: a lighter payload leaves with the body's velocity, a
/// heavier one arrives at rest in the water (EffectorOutput::mass_exchanges); moving it is
/// internal.
class Payload final : public Effector {
 public:
  explicit Payload(std::string_view name, double mass = 0,
                   const Vector3& position = Vector3::Zero());
  void Set(double mass, const Vector3& position);
  double mass() const { return mass_; }
  const Vector3& position() const { return position_; }

  std::string_view name() const override { return name_; }
  void Step(const EffectorContext& ctx, EffectorOutput* out) override;

 private:
  std::string name_;
  double mass_;
  Vector3 position_;
  double stepped_mass_;  ///< the mass of the last Step
};

}  // namespace avalon
