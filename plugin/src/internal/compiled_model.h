// What the hydrodynamics action and the fleet derive once from a VehicleModel, and the way both
// take over a Bullet body and read its velocity back.
//
// Frames as in substep.h: W world, B Bullet body (origin at the nominal CG), S SNAME about O.
#pragma once

#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <LinearMath/btVector3.h>

#include "avalon/effector.h"
#include "avalon/types.h"
#include "avalon/vehicle_model.h"
#include "avalon/vehicle_state.h"
#include "avalon/water.h"
#include "internal/substep.h"

namespace avalon {
class Water;
}

namespace avalon::internal {

/// The coefficients of a compiled model scaled for one substep length and damping scale
/// (CompiledModel::SetDampingScale): −dt·s·c (implicit terms) or dt·s·c (explicit).
struct ScaledCoefficients {
  std::vector<double> values;  ///< sized by FillConstants, never resized in a substep
  double dt = 0;               ///< what values are scaled for
  double damping_scale = 0;
};

/// What the hydrodynamics action and the fleet derive once from a VehicleModel. Immutable once
/// built, so any number of actions may share one (SharedModel).
class CompiledModel {
 public:
  /// For water of density ρ [kg/m³] (the cross-flow stations hold ½ρ). Throws
  /// std::invalid_argument (ValidateVehicleModel) for an invalid model.
  CompiledModel(const VehicleModel& model, double density);

  const VehicleModel& model() const { return model_; }
  const Matrix6& added_mass_O() const { return added_mass_O_; }  ///< M_A about O, S
  const Vector3& p_BoO_B() const { return p_BoO_B_; }            ///< O in B
  bool body_axes_are_sname() const { return body_axes_are_sname_; }
  /// Dry mass plus the absorbed added mass, fully submerged.
  double bullet_mass() const { return bullet_dry_mass_ + bullet_added_mass_; }
  /// Diagonal, B, fully submerged.
  const Vector3& bullet_inertia_B() const { return bullet_inertia_B_; }

  /// Fills *c for a substep of dt from the model and the water, with the dry mass and the fully
  /// submerged hull, and sizes *scaled; c's pointers point into this object and *scaled.
  void FillConstants(const Water& water, double dt, ScaledCoefficients* scaled,
                     SubstepConstants* c) const;
  /// Sets c's mass, CG, inertia about O and M = M_RB + f M_A from the dry mass plus point payloads
  /// (positions from O, S), with f = c->added_mass_scale.
  void SetMassProperties(const PointMass* payloads, int count, SubstepConstants* c) const;
  /// Sets c's added mass to f times the model's (f in [0, 1], the hull's submerged fraction): M_A,
  /// the Coriolis parts and Bullet's mass and inertia. M and M⁻¹ follow at the next
  /// SetMassProperties.
  void SetAddedMassScale(double f, SubstepConstants* c) const;
  /// Sets c's coefficients (from *scaled) and cross-flow scale for dt and the damping scale s (the
  /// wetted fraction, or 1), re-scaling *scaled only when dt or s changed since its last scaling.
  /// c must be the constants *scaled was last set into (FillConstants, or an exact copy of both):
  /// then an unchanged dt and s leave nothing to do.
  void SetDampingScale(double dt, double damping_scale, ScaledCoefficients* scaled,
                       SubstepConstants* c) const {
    if (dt == scaled->dt && damping_scale == scaled->damping_scale) return;
    ScaleCoefficients(dt, damping_scale, scaled);
    c->dt = dt;
    c->scaled_coefficients = scaled->values.data();
    c->cross_flow_scale = -dt * damping_scale;
  }

  // The terms unscaled, for the diagnostics (SumTerms, AddCrossFlow in substep.h).
  const CompiledTerm* terms() const { return terms_.data(); }
  const int* terms_end() const { return terms_end_; }
  const double* coefficients() const { return coefficients_.data(); }
  const CompiledStation* stations() const { return stations_.data(); }
  int station_count() const { return int(stations_.size()); }

 private:
  void ScaleCoefficients(double dt, double damping_scale, ScaledCoefficients* scaled) const;

  VehicleModel model_;
  Matrix6 added_mass_O_;
  Vector3 p_BoO_B_;
  bool body_axes_are_sname_;
  double bullet_dry_mass_;
  double bullet_added_mass_;  ///< the absorbed part of the added mass, fully submerged
  Vector3 bullet_inertia_B_;
  Vector3 bullet_added_inertia_B_;  ///< the added part of bullet_inertia_B_
  Matrix6 M_A_coriolis_;  ///< M_A − diag(ā, ā, ā, ā_r, ā_r, ā_r) (SubstepConstants)
  double added_mass_isotropic_ = 0;
  std::vector<CompiledTerm> terms_;  ///< those with n factors end at terms_end_[n]
  int terms_end_[5] = {};
  std::vector<double> coefficients_;  ///< of terms_
  std::vector<CompiledStation> stations_;
};

/// True if a and b are the same model, field by field, every number compared bit for bit (so
/// that sharing a compiled model never changes a result). A field added to VehicleModel must be
/// compared here; one left out would let different models share.
bool SameModel(const VehicleModel& a, const VehicleModel& b);

/// One model compiled once, with the substep constants of its plain case in one water: always
/// submerged (the model's ∇ and CB, f = 1) and without payloads. Every HydrodynamicsAction of that
/// model and water shares one (SharedModelFor), so that a thousand actions of one vehicle read one
/// copy of the terms, the coefficients and the mass matrices each substep instead of a thousand
/// (docs/integration.md, "Where the actions' extra world-step time goes"). An action whose hull
/// breaks the surface or that carries payloads steps with constants of its own.
///
/// The actions sharing it write only dt and the damping scale of 1 into it (SetDampingScale, the
/// same values for every action of a world): they must be stepped from one thread at a time, as
/// the Water they share already must be.
struct SharedModel {
  SharedModel(const VehicleModel& model, const Water& water);
  SharedModel(const SharedModel&) = delete;
  SharedModel& operator=(const SharedModel&) = delete;

  CompiledModel compiled;
  ScaledCoefficients scaled;
  SubstepConstants constants;
  // The water it was made for, and what the constants hold of it: a new Water at the address of
  // one destroyed is matched only if it is the same water.
  const Water* water;
  double density;
  Vector3 gravity_W;
  Matrix3 R_WN;
  Vector3 ned_origin_W;
};

/// The SharedModel of this model in this water: an existing one if an action still holds it,
/// else a new one. Thread-safe. Throws std::invalid_argument (ValidateVehicleModel) for an
/// invalid model.
std::shared_ptr<SharedModel> SharedModelFor(const VehicleModel& model, const Water& water);

/// The velocity a body was last given, in double, and what Bullet stored of it. When Bullet's
/// velocity is still exactly what was stored (no contact, no user change), the substep continues
/// from the double values, so a single-precision Bullet does not round away velocity changes below
/// its resolution (slow approaches to a terminal or current velocity). It also keeps the body-frame
/// velocity ν_r⁺ the step ended with: read back through Bullet's single-precision rotation of the
/// body, the world-frame velocity would turn by that rotation's rounding, and kinetic energy would
/// drift by about 1e-8 per substep.
struct VelocityShadow {
  enum class Reading {
    kBullet,   ///< no shadow (first substep, RefreshState): Bullet's velocity as it is
    kOwn,      ///< Bullet holds what the action gave
    kOutside,  ///< Bullet holds what the action gave plus changes made by others since
  };
  double v_W[3] = {};
  double w_W[3] = {};
  double nu_r[6] = {};       ///< ν_r⁺ in the body's next S axes, when has_nu_r
  double current_W[3] = {};  ///< the current ν_r⁺ was relative to, W
  bool has_nu_r = false;
  btVector3 stored_v_W{0, 0, 0};
  btVector3 stored_w_W{0, 0, 0};
  bool valid = false;

  /// The body's velocity (of its origin, W): the shadow's if Bullet still holds what it stored,
  /// else Bullet's.
  Reading Read(const btRigidBody& body, double* v_W, double* w_W) const;
  /// After the impulses: remembers v_W, w_W (what the body should now hold), what it holds and,
  /// unless null, ν_r⁺ (S) relative to current_W (W).
  void Remember(const btRigidBody& body, const double* v_W, const double* w_W,
                const double* nu_r = nullptr, const double* current_W = nullptr);
};

/// The velocity ν (over ground, S) a substep starts from, after ReadKinematics filled l's pose
/// and l->nu from Bullet's velocity. kOwn: the shadow's. kOutside: the shadow's, plus the changes
/// others made, re-mapped through M = M_RB + M_A (issue #13 item 3, docs/integration.md): a
/// change Δ that Bullet made with its diagonal mass M_bt is the generalised impulse J = M_bt Δ
/// (about the body origin, W), which moves the vehicle by M⁻¹ J (about O, S). This holds for
/// every change: a user's force or impulse, a joint, a spring, and contacts, whose impulses then
/// converge over the following substeps to what the full mass needs (docs/integration.md).
void ResolveVelocity(const VelocityShadow& shadow, VelocityShadow::Reading reading,
                     const SubstepConstants& c, SubstepLanes<double>* l);

/// The current a vehicle's last substep read, to tell when the water has accelerated.
struct CurrentMemory {
  double current_W[3] = {};  ///< at O, W
  double depth = 0;          ///< of O [m]
  std::uint64_t revision = 0;
  bool valid = false;
};

/// Adds to tau (S, about O) the force (ρ∇ + M_A)·a_c of the water's acceleration over the last
/// substep (issue #13 item 9): the pressure gradient that accelerates the water accelerates the
/// displaced volume (Froude–Krylov, ρ∇ at the centre of buoyancy), and the entrained water's
/// momentum M_A Δu comes with it. Δu = u(now, z_prev) − u(then, z_prev) is the change at the depth
/// O was at, so moving through a sheared profile is not taken for an acceleration of the water.
/// Nothing to do while water.current_revision() is unchanged. Then remembers the current read now.
void AddCurrentAcceleration(const SubstepConstants& c, const Water& water, double dt,
                            const double* R_WS, const double* current_W, double depth,
                            CurrentMemory* memory, double* tau);
/// AddCurrentAcceleration, with the still-water case inline: only the reading is remembered.
/// Returns false in that case (tau is untouched).
inline bool MeetCurrentAcceleration(const SubstepConstants& c, const Water& water, double dt,
                                    const double* R_WS, const double* current_W, double depth,
                                    CurrentMemory* memory, double* tau) {
  if (memory->valid && memory->revision == water.current_revision()) {
    std::memcpy(memory->current_W, current_W, sizeof(memory->current_W));
    memory->depth = depth;
    return false;
  }
  AddCurrentAcceleration(c, water, dt, R_WS, current_W, depth, memory, tau);
  return true;
}

/// Reads a body for a substep: R_WB column-major, the origin's position, and its velocity
/// through the shadow [m, m/s, rad/s], W.
VelocityShadow::Reading ReadBody(const btRigidBody& body, const VelocityShadow& shadow,
                                 double* R_WB, double* p_WB, double* v_W, double* w_W);

/// One vehicle's reading for a substep (the action's, and the fleet's state()): the body through
/// the shadow, ReadKinematics, ResolveVelocity, the current at O's depth and RelativeVelocity.
/// `known_current_W`, unless null, is the current at O (W) when the caller knows it already (a
/// uniform current unchanged since it was last read).
void ReadVehicle(const btRigidBody& body, const VelocityShadow& shadow, const SubstepConstants& c,
                 const Water& water, SubstepLanes<double>* l,
                 const double* known_current_W = nullptr);
/// Sets the clock, pose, velocities and current of *s from a reading.
void SetStateFromReading(const SubstepLanes<double>& l, const Water& water, VehicleState* s);

/// Kinetic energy of body and entrained water, ½ νᵀ M_RB ν + ½ ν_rᵀ M_A ν_r [J], with c's mass
/// matrices (M_RB = M − M_A).
double KineticEnergy(const SubstepConstants& c, const Vector6& nu, const Vector6& nu_r);

/// Takes over a body's dynamics: its mass and diagonal inertia, no Bullet gravity (weight is
/// applied with the dry mass), no damping, no gyroscopic term, never sleeping. Returns its flags,
/// for ReleaseBody. Throws std::invalid_argument if the body is null, static or kinematic.
int TakeOverBody(btRigidBody* body, double mass, const Vector3& inertia_B, const char* who);
/// Gives the body back its flags and, unless they disabled it, the water's gravity.
void ReleaseBody(btRigidBody* body, int saved_flags, const Water& water);

// Inline: they run per vehicle per substep.

/// x, y and z of a and b are the same bits (Bullet's == also compares the unused w).
inline bool SameBits(const btVector3& a, const btVector3& b) {
  return std::memcmp(a.m_floats, b.m_floats, 3 * sizeof(btScalar)) == 0;
}

inline VelocityShadow::Reading VelocityShadow::Read(const btRigidBody& body, double* v_W,
                                                    double* w_W) const {
  const btVector3& v = body.getLinearVelocity();
  const btVector3& w = body.getAngularVelocity();
  const bool own = SameBits(v, stored_v_W) && SameBits(w, stored_w_W);
  if (valid && own) {
    for (int i = 0; i < 3; ++i) {
      v_W[i] = this->v_W[i];
      w_W[i] = this->w_W[i];
    }
    return Reading::kOwn;
  }
  for (int i = 0; i < 3; ++i) {
    v_W[i] = double(v[i]);
    w_W[i] = double(w[i]);
  }
  return valid ? Reading::kOutside : Reading::kBullet;
}

inline void VelocityShadow::Remember(const btRigidBody& body, const double* v_W, const double* w_W,
                                     const double* nu_r, const double* current_W) {
  // memcpy: the sources never overlap the shadow, and the compiler need not check that they don't.
  std::memcpy(this->v_W, v_W, sizeof(this->v_W));
  std::memcpy(this->w_W, w_W, sizeof(this->w_W));
  has_nu_r = nu_r != nullptr;
  if (has_nu_r) {
    std::memcpy(this->nu_r, nu_r, sizeof(this->nu_r));
    std::memcpy(this->current_W, current_W, sizeof(this->current_W));
  }
  stored_v_W = body.getLinearVelocity();
  stored_w_W = body.getAngularVelocity();
  // With linear or angular factors (a user's 2-D constraint) Bullet scales the impulse; then the
  // stored velocity is the only truth.
  const btVector3 one(1, 1, 1);
  valid = SameBits(body.getLinearFactor(), one) && SameBits(body.getAngularFactor(), one);
}

inline VelocityShadow::Reading ReadBody(const btRigidBody& body, const VelocityShadow& shadow,
                                        double* R_WB, double* p_WB, double* v_W, double* w_W) {
  const btTransform& X_WB = body.getWorldTransform();
  const btMatrix3x3& R = X_WB.getBasis();
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) R_WB[i + 3 * j] = double(R[i][j]);
    p_WB[j] = double(X_WB.getOrigin()[j]);
  }
  return shadow.Read(body, v_W, w_W);
}

}  // namespace avalon::internal
