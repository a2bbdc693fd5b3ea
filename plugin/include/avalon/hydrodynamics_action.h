// HydrodynamicsAction: makes a Bullet rigid body a submerged vehicle.
//
//   avalon::Water water({}, avalon::ToEigen(world->getGravity()));
//   avalon::VehicleModel model = avalon::LoadVehicleModel("assets/vehicles/remus100.toml");
//   avalon::HydrodynamicsAction action(body, model, water);
//   world->addAction(&water);    // only needed for a time-varying current
//   world->addAction(&action);
//
// Once per Bullet substep the action reads the body's pose and velocity, and integrates the
// vehicle's equations of motion in the SNAME frame about its reference point O (Fossen 2011
// eq. 8.3, relative velocity form):
//     (M_RB + M_A) ν̇_r + C_RB(ν_r) ν_r + C_A(ν_r) ν_r + D(ν_r) ν_r + g(η) = τ
// over the substep with a linearly implicit step that cannot reverse a velocity through quadratic
// drag and never adds kinetic energy through the Coriolis terms (docs/integration.md). It applies
// the resulting velocity change to the body as impulses, so nothing accumulates across substeps
// and results do not depend on how stepSimulation is chunked. Contacts are solved by Bullet
// between substeps, with Bullet's mass (dry mass plus the absorbed part of the added mass).
//
// On construction the action takes over the body's dynamics: it sets the body's mass and inertia,
// turns off Bullet's gravity for it (weight is applied here with the dry mass), Bullet's damping
// (hydrodynamic damping replaces it), Bullet's gyroscopic term (C_RB replaces it) and deactivation
// (a sleeping body would ignore the current).
//
// Actions of one model in one Water share one compiled model and the constants of its plain case
// (always submerged, no payloads), so a thousand actions of one vehicle read one copy of them each
// substep (docs/integration.md, "Speed"). An action whose hull breaks the surface or that carries
// payloads steps with constants of its own; nothing else changes. Actions sharing a Water are
// stepped from one thread at a time, as the Water itself requires.
//
// Lifetime: the action never owns the body, and its destructor never touches the body or the
// water, so the action, the body, the water and the world may be destroyed in any order (the
// action must be out of the world, world->removeAction, before the world next steps). To go on
// simulating the body without the action, call Release() first: it gives the body back Bullet's
// gravity and its flags, and detaches the action. A destroyed action that was not released leaves
// the body as the last substep left it (no Bullet gravity, damping or sleeping).
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include <BulletDynamics/Dynamics/btActionInterface.h>

#include "avalon/effector.h"
#include "avalon/hull.h"
#include "avalon/types.h"
#include "avalon/vehicle_model.h"
#include "avalon/vehicle_state.h"

class btRigidBody;

namespace avalon {

class Water;
namespace internal {
template <class T>
struct SubstepLanes;
}

struct HydrodynamicsSettings {
  /// Scale damping and cross-flow drag by the wetted fraction when the hull breaks the surface.
  bool scale_damping_with_wetted_fraction = true;
  /// Scale the added mass (M_A, C_A, the added mass Bullet holds and the entrained water's share of
  /// the current's acceleration) by the wetted fraction: none in air, all of it fully submerged,
  /// continuous between (docs/integration.md, "Added mass through the surface").
  bool scale_added_mass_with_wetted_fraction = true;
  /// Length of debug-draw force arrows per newton [m/N].
  double debug_force_scale = 1e-3;
};

/// The generalised forces of the last substep, each about O in S [N, N·m]: the diagnostics.
struct WrenchBreakdown {
  Wrench weight;               ///< dry weight and payloads, at the CG
  Wrench buoyancy;             ///< at the CB of the submerged volume
  Wrench damping;              ///< coefficient terms and cross-flow drag
  Wrench added_mass_coriolis;  ///< −C_A(ν_r)ν_r (includes the Munk moment)
  Wrench rigid_body_coriolis;  ///< −C_RB(ν)ν
  Wrench added_mass_inertia;   ///< −M_A ν̇_r, the fluid's reaction to acceleration
  Wrench effectors;            ///< sum of the effectors' wrenches (actuators, control forces)
  Wrench contact;              ///< effectors' contact wrenches
  /// Froude–Krylov and entrained-water force of an accelerating current, (ρ∇ + M_A)·a_c (zero in
  /// a steady current; docs/integration.md).
  Wrench current_acceleration;
};

class HydrodynamicsAction : public btActionInterface {
 public:
  /// @param body a dynamic body whose origin is the vehicle's nominal CG (frames.h); not owned.
  /// @param water must outlive the action's last substep, RefreshState() or Release().
  /// Throws std::invalid_argument if the body is null or static, or the model is invalid.
  HydrodynamicsAction(btRigidBody* body, const VehicleModel& model, const Water& water,
                      const HydrodynamicsSettings& settings = {});
  /// Touches neither the body nor the water (either may already be gone): Release() first to
  /// keep simulating the body.
  ~HydrodynamicsAction() override;
  HydrodynamicsAction(const HydrodynamicsAction&) = delete;
  HydrodynamicsAction& operator=(const HydrodynamicsAction&) = delete;

  /// Replaces the hull that gives buoyancy (default: always submerged, the model's ∇ and CB).
  void SetHull(std::unique_ptr<Hull> hull);
  const Hull& hull() const { return *hull_; }

  /// Adds an effector, stepped in the order added; returns it for commands.
  template <class T>
  T* AddEffector(std::unique_ptr<T> effector) {
    T* raw = effector.get();
    AddEffectorImpl(std::move(effector));
    return raw;
  }
  /// The effector with this name, or nullptr.
  Effector* FindEffector(std::string_view name) const;
  int effector_count() const { return int(effectors_.size()); }
  Effector& effector(int i) const { return *effectors_[i]; }
  /// Wrench of effector i in the last substep, about O in S.
  const Wrench& effector_wrench(int i) const { return effector_wrenches_[i]; }

  /// Sets a control input used by the model's coefficient terms (δr, δs, δb) [rad].
  /// Throws std::invalid_argument for a non-finite value.
  void SetControl(ControlSlot slot, double value);
  double control(ControlSlot slot) const { return controls_[slot]; }

  /// Hands the body back: its flags as they were before the action (world gravity, gyroscopic
  /// term) and Bullet's gravity from the water; mass and inertia stay as the action set them
  /// (Bullet's mass includes the absorbed added mass). Afterwards the action is detached: its
  /// substeps do nothing, body() is nullptr and RefreshState() throws std::logic_error. Returns the
  /// body, or nullptr if already released.
  btRigidBody* Release();
  /// The body, or nullptr after Release().
  btRigidBody* body() const { return body_; }
  const VehicleModel& model() const;
  const Water& water() const { return water_; }
  const HydrodynamicsSettings& settings() const { return settings_; }

  /// State after the last substep (pose at the end of the substep, velocity after this action's
  /// update); before the first substep, the body as it was given.
  const VehicleState& state() const { return state_; }
  /// The forces of the last substep. The damping, Coriolis and added-mass parts are computed on
  /// the first call after a substep (a substep does not spend time on diagnostics nobody reads),
  /// so this is not safe to call from two threads at once.
  const WrenchBreakdown& wrenches() const;
  /// Mass matrix M_RB + M_A about O in S, with the payloads of the last substep.
  const Matrix6& mass_matrix() const { return mass_matrix_; }
  /// Kinetic energy of body and entrained water: ½ νᵀ M_RB ν + ½ ν_rᵀ M_A ν_r [J].
  double KineticEnergy() const;
  /// Re-reads the body's pose and velocity into state() (after moving the body by hand), and takes
  /// the velocity the body holds as its own. Without this call, a velocity set by hand is a change
  /// made from outside, which the next substep re-maps through M_RB + M_A like any other outside
  /// impulse (docs/integration.md). A velocity set by hand is a world-frame velocity: the first
  /// substep after it reads it once Bullet has already rotated the body, so the body-frame ν of
  /// that substep carries −ω×ν·dt.
  /// Throws std::logic_error after Release().
  void RefreshState();

  // btActionInterface
  void updateAction(btCollisionWorld* world, btScalar dt) override;
  void debugDraw(btIDebugDraw* drawer) override;

 private:
  // The compiled model (shared by every action of the same model and water), the substep's
  // constants (shared too, or the action's own once its hull breaks the surface or it carries
  // payloads) and the little that persists between substeps (hydrodynamics_action.cc).
  struct Substep;
  using Lanes = internal::SubstepLanes<double>;
  void AddEffectorImpl(std::unique_ptr<Effector> effector);
  /// Reads the body into state_ and *l (pose, ν, ν_r, current), outside velocity changes
  /// re-mapped through M.
  void ReadState(Lanes* l);
  /// Submerged volume, wetted fraction and centre of buoyancy of state_ for the body pose in l.
  void UpdateHydrostatics(const Lanes& l);
  /// Scales the added mass by the wetted fraction (settings_), and Bullet's mass and inertia with
  /// it. With `conserve`, a growing added mass keeps the momentum M ν_r, a shrinking one the
  /// velocity; else the velocity is kept either way.
  void UpdateAddedMass(bool conserve, Lanes* l);
  /// The end of a substep whose effectors gave a contact wrench: the step's impulses plus that
  /// wrench's, with Bullet's mass.
  void ApplyWithContactWrench(Lanes* l);

  btRigidBody* body_;
  const Water& water_;
  HydrodynamicsSettings settings_;
  std::unique_ptr<Substep> substep_;
  std::unique_ptr<Hull> hull_;
  std::vector<std::unique_ptr<Effector>> effectors_;
  std::vector<Wrench> effector_wrenches_;
  EffectorOutput effector_output_;
  double controls_[kControlSlots] = {};
  bool hull_is_always_submerged_ = true;  ///< a SubmergedHull: hydrostatics are constant
  int saved_flags_ = 0;

  // Updated each substep.
  VehicleState state_;
  Matrix6 mass_matrix_;
  bool masses_established_ = false;  ///< a substep has run: later mass changes keep momentum
  bool has_payloads_ = false;  ///< the last substep had point masses (mass_matrix_ includes them)
  // What wrenches() needs of the last substep besides its lanes (the velocity it started from)
  // and the effectors' output: its length and the damping scale (the wetted fraction, or 1).
  double damping_scale_ = 1;
  double substep_dt_ = 0;
  mutable WrenchBreakdown wrenches_;
  mutable bool diagnostics_pending_ = false;
};

}  // namespace avalon
