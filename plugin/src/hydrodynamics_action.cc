#include "avalon/hydrodynamics_action.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <utility>

#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <LinearMath/btIDebugDraw.h>

#include "avalon/frames.h"
#include "avalon/water.h"
#include "internal/compiled_model.h"
#include "internal/mass_change.h"
#include "internal/substep.h"

namespace avalon {

// What an action keeps between substeps is small: the lanes of a substep live on the stack, the
// compiled model and the constants of the plain case are shared by every action of the model and
// water (internal::SharedModel). A thousand actions of one vehicle then touch about a kilobyte
// each per substep, not four (docs/integration.md, "Where the actions' extra world-step time
// goes").
struct HydrodynamicsAction::Substep {
  // Constants of the action's own: a hull that breaks the surface (hydrostatics, added mass and
  // damping scaled by the wetted fraction) or payloads (the mass matrix).
  struct Own {
    internal::ScaledCoefficients scaled;
    internal::SubstepConstants constants;
  };
  explicit Substep(std::shared_ptr<internal::SharedModel> m)
      : shared(std::move(m)),
        compiled(shared->compiled),
        constants(&shared->constants),
        scaled(&shared->scaled) {}

  bool owns_constants() const { return own && constants == &own->constants; }
  /// Allocates the own constants, outside the substep (SetHull, AddEffector).
  void PrepareOwn() {
    if (own) return;
    own = std::make_unique<Own>();
    own->scaled.values.resize(size_t(compiled.terms_end()[4]));
  }
  /// Steps with the own constants from now on, starting from a copy of those in use: no
  /// allocation (PrepareOwn sized them).
  void UseOwn() {
    if (owns_constants()) return;
    own->constants = *constants;
    std::copy(scaled->values.begin(), scaled->values.end(), own->scaled.values.begin());
    own->scaled.dt = scaled->dt;
    own->scaled.damping_scale = scaled->damping_scale;
    own->constants.scaled_coefficients = own->scaled.values.data();
    constants = &own->constants;
    scaled = &own->scaled;
  }

  std::shared_ptr<internal::SharedModel> shared;
  const internal::CompiledModel& compiled;
  internal::SubstepConstants* constants;  ///< &shared->constants, or &own->constants
  internal::ScaledCoefficients* scaled;   ///< the coefficients constants points to
  std::unique_ptr<Own> own;
  internal::VelocityShadow shadow;
  internal::CurrentMemory current;
  // What wrenches() needs of the last substep's lanes: the velocity it started from, and τ when
  // the current's acceleration added to it (else τ is the effectors' wrench).
  double nu_r_start[6] = {};
  double tau[6] = {};
  bool current_accelerated = false;
};

namespace {

constexpr int kPayloadCapacity = 32;

Vector3 Vec3(const double* x) { return Vector3(x[0], x[1], x[2]); }

// Keeps the first fault (VehicleState::fault) with its time and value.
void LatchFault(StateFault fault, double value, VehicleState* s) {
  if (s->fault != StateFault::kNone) return;
  s->fault = fault;
  s->fault_time = s->time;
  s->fault_value = value;
}

// A state beyond what the model declares it is good for (ModelLimits), or not finite. The
// negated comparisons catch NaN.
void CheckLimits(const ModelLimits& limits, const internal::SubstepConstants& c, VehicleState* s) {
  // Within both limits (the common case) without a square root (c holds the limits squared);
  // NaN fails the comparison.
  const double speed2 = s->nu_r.head<3>().squaredNorm();
  const double rate2 = s->nu_r.tail<3>().squaredNorm();
  if (speed2 <= c.max_speed_squared && rate2 <= c.max_angular_rate_squared) return;
  const double speed = s->nu_r.head<3>().norm();
  const double rate = s->nu_r.tail<3>().norm();
  if (!std::isfinite(speed) || !std::isfinite(rate)) {
    LatchFault(StateFault::kNonFinite, 0, s);
  } else if (!(speed <= limits.max_speed)) {
    LatchFault(StateFault::kSpeed, speed, s);
  } else if (!(rate <= limits.max_angular_rate)) {
    LatchFault(StateFault::kAngularRate, rate, s);
  }
}
Matrix3 Mat3(const double* x) { return Eigen::Map<const Matrix3>(x); }

}  // namespace

HydrodynamicsAction::HydrodynamicsAction(btRigidBody* body, const VehicleModel& model,
                                         const Water& water, const HydrodynamicsSettings& settings)
    : body_(body), water_(water), settings_(settings) {
  if (body_ == nullptr) throw std::invalid_argument("HydrodynamicsAction: body is null");
  substep_ = std::make_unique<Substep>(internal::SharedModelFor(model, water_));
  const internal::CompiledModel& compiled = substep_->compiled;
  saved_flags_ = internal::TakeOverBody(body_, compiled.bullet_mass(), compiled.bullet_inertia_B(),
                                        "HydrodynamicsAction");
  const VehicleModel& m = compiled.model();
  hull_ = std::make_unique<SubmergedHull>(
      m.hydrostatics.displaced_volume,
      m.R_BS * (m.hydrostatics.center_of_buoyancy - m.mass.center_of_gravity));

  const internal::SubstepConstants& c = *substep_->constants;
  mass_matrix_ = Eigen::Map<const Matrix6>(c.M);
  state_.mass = c.mass;
  state_.center_of_gravity = Vec3(c.r_g);
  effector_output_.point_masses.reserve(kPayloadCapacity);
  effector_output_.mass_exchanges.reserve(kPayloadCapacity);
  RefreshState();
}

// The body and the water may be gone by now (any teardown order is allowed): touch neither.
HydrodynamicsAction::~HydrodynamicsAction() = default;

btRigidBody* HydrodynamicsAction::Release() {
  btRigidBody* body = body_;
  if (body != nullptr) internal::ReleaseBody(body, saved_flags_, water_);
  body_ = nullptr;
  diagnostics_pending_ = false;
  return body;
}

const VehicleModel& HydrodynamicsAction::model() const { return substep_->compiled.model(); }

void HydrodynamicsAction::SetHull(std::unique_ptr<Hull> hull) {
  if (!hull) throw std::invalid_argument("HydrodynamicsAction::SetHull: hull is null");
  if (!(hull->volume() > 0))
    throw std::invalid_argument("HydrodynamicsAction::SetHull: hull volume must be positive");
  hull_ = std::move(hull);
  hull_is_always_submerged_ = dynamic_cast<const SubmergedHull*>(hull_.get()) != nullptr;
  if (!hull_is_always_submerged_) {
    substep_->PrepareOwn();
    substep_->UseOwn();
  }
  if (body_ != nullptr) RefreshState();
}

void HydrodynamicsAction::AddEffectorImpl(std::unique_ptr<Effector> effector) {
  if (!effector) throw std::invalid_argument("HydrodynamicsAction::AddEffector: effector is null");
  effectors_.push_back(std::move(effector));
  effector_wrenches_.emplace_back();
  substep_->PrepareOwn();  // for payloads it may carry
}

Effector* HydrodynamicsAction::FindEffector(std::string_view name) const {
  for (const auto& e : effectors_) {
    if (e->name() == name) return e.get();
  }
  return nullptr;
}

void HydrodynamicsAction::SetControl(ControlSlot slot, double value) {
  if (slot >= kControlSlots) throw std::invalid_argument("SetControl: no such control slot");
  if (!std::isfinite(value)) throw std::invalid_argument("SetControl: value must be finite");
  if (diagnostics_pending_) wrenches();  // they belong to the controls of the last substep
  controls_[slot] = value;
}

double HydrodynamicsAction::KineticEnergy() const {
  return internal::KineticEnergy(*substep_->constants, state_.nu, state_.nu_r);
}

void HydrodynamicsAction::ReadState(Lanes* l) {
  Substep& k = *substep_;
  // A uniform current that has not changed since the last substep read it is what it read.
  const bool known = k.current.valid && k.current.revision == water_.current_revision() &&
                     water_.settings().current.profile.empty();
  internal::ReadVehicle(*body_, k.shadow, *k.constants, water_, l,
                        known ? k.current.current_W : nullptr);
  internal::SetStateFromReading(*l, water_, &state_);
}

void HydrodynamicsAction::RefreshState() {
  if (body_ == nullptr) {
    throw std::logic_error("HydrodynamicsAction::RefreshState: the action has released its body");
  }
  if (diagnostics_pending_) wrenches();  // they belong to the velocity the last substep ended with
  // The body as it is now, velocity included: what was set by hand is not an outside impulse.
  substep_->shadow.valid = false;
  Lanes l;
  ReadState(&l);  // mass and CG stay as the last substep (or the constructor) left them
  UpdateHydrostatics(l);
  UpdateAddedMass(false, &l);  // the velocity is taken as it is
}

void HydrodynamicsAction::UpdateHydrostatics(const Lanes& l) {
  VehicleState& s = state_;
  const VehicleModel& model = substep_->compiled.model();
  if (hull_is_always_submerged_) {
    s.wetted_fraction = 1;
    s.submerged_volume = model.hydrostatics.displaced_volume;
    s.center_of_buoyancy = model.hydrostatics.center_of_buoyancy;
  } else {
    // The hull gives the submerged part; its shift of the centroid is added to the model's CB.
    const SubmergedVolume sub = hull_->Submerged(Mat3(l.R_WB), Vec3(l.p_WB), water_);
    s.wetted_fraction = std::clamp(sub.volume / hull_->volume(), 0.0, 1.0);
    s.submerged_volume = model.hydrostatics.displaced_volume * s.wetted_fraction;
    s.center_of_buoyancy = model.hydrostatics.center_of_buoyancy +
                           model.R_BS.transpose() * (sub.centroid_B - hull_->centroid_B());
  }
  // Shared constants hold the model's ∇ and CB already (a hull that breaks the surface has its
  // own constants: SetHull).
  if (substep_->owns_constants()) {
    internal::SubstepConstants& c = *substep_->constants;
    c.buoyant_mass = water_.density() * s.submerged_volume;
    for (int i = 0; i < 3; ++i) c.r_b[i] = s.center_of_buoyancy[i];
  }
}

void HydrodynamicsAction::UpdateAddedMass(bool conserve, Lanes* lanes) {
  Substep& k = *substep_;
  const double f = settings_.scale_added_mass_with_wetted_fraction ? state_.wetted_fraction : 1.0;
  // Always, for a hull that never breaks the surface (so shared constants are never written).
  if (f == k.constants->added_mass_scale) return;
  k.UseOwn();  // already, for a hull that breaks the surface (SetHull)
  internal::SubstepConstants& c = *k.constants;
  // Added mass through the surface (docs/integration.md): M_A scales with the submerged fraction.
  const double f_old = c.added_mass_scale;
  const Vector6 M_old_nu_r = Eigen::Map<const Matrix6>(c.M) * state_.nu_r;
  k.compiled.SetAddedMassScale(f, &c);
  const std::vector<PointMass>& payloads = effector_output_.point_masses;
  k.compiled.SetMassProperties(payloads.data(), int(payloads.size()), &c);
  mass_matrix_ = Eigen::Map<const Matrix6>(c.M);
  // Never energy from nothing. Entering (f grows), the water newly entrained starts at rest
  // relative to the current, so the momentum M ν_r of body and entrained water is kept and the
  // body slows (von Kármán's water entry): ½ pᵀ M⁻¹ p falls as M grows. Leaving (f falls), the
  // water left behind keeps its own momentum and the body keeps its velocity: ½ ν_rᵀ M ν_r falls.
  if (conserve && f > f_old) {
    const Vector6 nu_r = Eigen::Map<const Matrix6>(c.M_inverse) * M_old_nu_r;
    Lanes& l = *lanes;
    for (int i = 0; i < 6; ++i) l.nu_r[i] = l.nu[i] = nu_r[i];
    for (int i = 0; i < 3; ++i) l.nu[i] += state_.current_S[i];
    state_.nu_r = nu_r;
    state_.nu = Eigen::Map<const Vector6>(l.nu);
  }
  // Bullet's mass and inertia hold the absorbed part of the scaled added mass, so that they
  // nowhere exceed M (contacts, docs/integration.md). The velocity impulses of this substep use
  // them.
  body_->setMassProps(btScalar(c.bullet_mass),
                      btVector3(btScalar(c.bullet_inertia_B[0]), btScalar(c.bullet_inertia_B[1]),
                                btScalar(c.bullet_inertia_B[2])));
  body_->updateInertiaTensor();
}

void HydrodynamicsAction::updateAction(btCollisionWorld*, btScalar bullet_dt) {
  const double dt = double(bullet_dt);
  if (!(dt > 0) || body_ == nullptr) return;
  diagnostics_pending_ = false;  // superseded: this substep overwrites what they were made of

  Substep& k = *substep_;
  Lanes l;  // on the stack: one set of lines for every action of a world
  VehicleState& s = state_;
  ReadState(&l);

  // Effectors: actuators, ballast, payloads, the skirt (without any, the output stays empty).
  EffectorOutput& out = effector_output_;
  if (!effectors_.empty()) {
    out.wrench = Wrench{};
    out.contact_wrench = Wrench{};
    out.point_masses.clear();
    out.mass_exchanges.clear();
    const EffectorContext ctx{dt, s, water_};
    for (size_t i = 0; i < effectors_.size(); ++i) {
      const Wrench before = out.wrench + out.contact_wrench;
      effectors_[i]->Step(ctx, &out);
      const Wrench after = out.wrench + out.contact_wrench;
      effector_wrenches_[i] = {after.force - before.force, after.moment - before.moment};
    }
  }
  // Without payloads the mass matrix stays what the last payload-free substep left.
  if (!out.point_masses.empty() || has_payloads_) {
    k.UseOwn();  // prepared when the effectors were added
    internal::SubstepConstants& c = *k.constants;
    const Matrix6 M_old = Eigen::Map<const Matrix6>(c.M);
    k.compiled.SetMassProperties(out.point_masses.data(), int(out.point_masses.size()), &c);
    // Momentum, not velocity, survives a change of mass (internal/mass_change.h). The first
    // substep only establishes the payloads the body started with; an unchanged matrix with
    // nothing crossing the hull keeps ν as it is.
    const bool changed =
        !out.mass_exchanges.empty() || std::memcmp(M_old.data(), c.M, sizeof(double) * 36) != 0;
    if (masses_established_ && changed) {
      const Vector6 nu_r = internal::ConserveMomentum(
          M_old, Eigen::Map<const Matrix6>(c.M), out.mass_exchanges.data(),
          int(out.mass_exchanges.size()), s.current_S, s.nu_r);
      for (int i = 0; i < 6; ++i) l.nu_r[i] = l.nu[i] = nu_r[i];
      for (int i = 0; i < 3; ++i) l.nu[i] += s.current_S[i];
      s.nu_r = nu_r;
      s.nu = Eigen::Map<const Vector6>(l.nu);
    }
    mass_matrix_ = Eigen::Map<const Matrix6>(c.M);
    s.mass = c.mass;
    s.center_of_gravity = Vec3(c.r_g);
    has_payloads_ = !out.point_masses.empty();
  }
  // A hull that never breaks the surface keeps the hydrostatics and the added mass RefreshState
  // set (both independent of payloads).
  if (!hull_is_always_submerged_) {
    UpdateHydrostatics(l);
    UpdateAddedMass(masses_established_, &l);
  }
  const internal::SubstepConstants& c = *k.constants;
  masses_established_ = true;
  damping_scale_ = settings_.scale_damping_with_wetted_fraction ? s.wetted_fraction : 1.0;
  k.compiled.SetDampingScale(dt, damping_scale_, k.scaled, k.constants);
  // memcpy: the lanes (on the stack) never overlap the action, and the compiler need not check.
  std::memcpy(l.controls, controls_, sizeof(l.controls));
  std::memcpy(l.tau, out.wrench.force.data(), 3 * sizeof(double));
  std::memcpy(l.tau + 3, out.wrench.moment.data(), 3 * sizeof(double));
  k.current_accelerated = internal::MeetCurrentAcceleration(c, water_, dt, l.R_WS, l.current_W,
                                                            l.position_ned[2], &k.current, l.tau);

  // The step (internal/substep.h): hydrostatics, terms, cross-flow, Coriolis, the implicit solve.
  internal::Step(c, &l);
  if (!l.ok) {  // bad input upstream (an effector's NaN): leave the body, and say so
    LatchFault(StateFault::kNonFinite, 0, &s);
    return;
  }

  // The diagnostics are computed when asked for (wrenches()), from what they need of the lanes.
  substep_dt_ = dt;
  diagnostics_pending_ = true;
  std::memcpy(k.nu_r_start, l.nu_r, sizeof(k.nu_r_start));
  if (k.current_accelerated) std::memcpy(k.tau, l.tau, sizeof(k.tau));

  const bool has_contact_wrench = !effectors_.empty() && (!out.contact_wrench.force.isZero(0) ||
                                                          !out.contact_wrench.moment.isZero(0));
  // The step's ν_r⁺ (ApplyWithContactWrench adds the in-flight contact impulse to the lanes only).
  s.nu_r = Eigen::Map<const Vector6>(l.nu_r_next);
  if (!has_contact_wrench) {
    body_->applyCentralImpulse(
        btVector3(btScalar(l.impulse_W[0]), btScalar(l.impulse_W[1]), btScalar(l.impulse_W[2])));
    body_->applyTorqueImpulse(btVector3(btScalar(l.angular_impulse_W[0]),
                                        btScalar(l.angular_impulse_W[1]),
                                        btScalar(l.angular_impulse_W[2])));
    k.shadow.Remember(*body_, l.v_next_W, l.w_next_W, l.nu_r_next, l.current_W);
  } else {
    ApplyWithContactWrench(&l);
  }
  s.nu = s.nu_r;
  s.nu.head<3>() += s.current_S;
  CheckLimits(k.compiled.model().limits, c, &s);
}

void HydrodynamicsAction::ApplyWithContactWrench(Lanes* lanes) {
  Substep& k = *substep_;
  const internal::SubstepConstants& c = *k.constants;
  Lanes& l = *lanes;
  const VehicleState& s = state_;
  const EffectorOutput& out = effector_output_;
  const double dt = c.dt;
  Vector3 impulse_W = Vec3(l.impulse_W);
  Vector3 angular_impulse_W = Vec3(l.angular_impulse_W);
  Vector3 v_next_W = Vec3(l.v_next_W);
  Vector3 w_next_W = Vec3(l.w_next_W);
  // A contact-borne force F goes into Bullet with Bullet's mass, about the body origin, so the
  // contact solver sees it and returns the impulse −F·dt in full. The action's own velocity
  // takes it as the outside impulse it is, through the full M (ResolveVelocity): the next
  // substep re-maps that return through M too, and the two cancel exactly. Kept out of the
  // own velocity, the return was credited at M_bt/M of what went in, and the seal's 2 MN left a
  // sealed DSRV with a state velocity of 0.44 m/s that Bullet's body never had
  // (tests/scenario/mesh_world_test.cc, the 60 s sealed check).
  {
    const Matrix3 R_WB = Mat3(l.R_WB);
    const Vector3 contact_force_W = s.R_WS * out.contact_wrench.force;
    const Vector3 contact_moment_W =
        s.R_WS * out.contact_wrench.moment + Vec3(l.p_BoO_W).cross(contact_force_W);
    impulse_W += dt * contact_force_W;
    angular_impulse_W += dt * contact_moment_W;
    v_next_W += dt * contact_force_W / c.bullet_mass;
    w_next_W +=
        R_WB * (R_WB.transpose() * (dt * contact_moment_W)).cwiseQuotient(Vec3(c.bullet_inertia_B));
    const Vector6 J_S = dt * out.contact_wrench.ToVector();  // about O, S
    const Vector6 dnu = Eigen::Map<const Matrix6>(c.M_inverse) * J_S;
    for (int i = 0; i < 6; ++i) l.nu_r_next[i] += dnu[i];
  }
  body_->applyCentralImpulse(ToBullet(impulse_W));
  body_->applyTorqueImpulse(ToBullet(angular_impulse_W));
  // Bullet holds v_next_W, w_next_W; the action's own velocity is ν_r⁺ with the contact-borne
  // impulse, which the contact returns in the next substep. Until then it is in flight: the state
  // (set by updateAction before this) is the step's ν_r⁺ without it.
  k.shadow.Remember(*body_, v_next_W.data(), w_next_W.data(), l.nu_r_next, l.current_W);
}

const WrenchBreakdown& HydrodynamicsAction::wrenches() const {
  if (diagnostics_pending_) {
    // The forces of the last substep, with the velocity it ended with.
    const internal::CompiledModel& compiled = substep_->compiled;
    const internal::SubstepConstants& c = *substep_->constants;
    const VehicleState& s = state_;
    // What the substep kept of its lanes, and the effectors' output, stay as it left them until
    // the next substep (or RefreshState, which asks for these first).
    const Vector6 nu_r_start = Eigen::Map<const Vector6>(substep_->nu_r_start);
    wrenches_.effectors = effector_output_.wrench;
    wrenches_.contact = effector_output_.contact_wrench;
    // The step's τ is the effectors' wrench plus the current's acceleration (updateAction).
    wrenches_.current_acceleration =
        substep_->current_accelerated
            ? Wrench::FromVector(
                  Eigen::Map<const Vector6>(substep_->tau) -
                  (Vector6() << effector_output_.wrench.force, effector_output_.wrench.moment)
                      .finished())
            : Wrench{};
    const Vector3 g_S = s.R_WS.transpose() * water_.gravity_W();
    const Vector3 weight = s.mass * g_S;
    const Vector3 buoyancy = -water_.density() * s.submerged_volume * g_S;
    wrenches_.weight = {weight, s.center_of_gravity.cross(weight)};
    wrenches_.buoyancy = {buoyancy, s.center_of_buoyancy.cross(buoyancy)};

    const Vector6& nu_r_next = s.nu_r;
    double sums[internal::kTermSumCount] = {};
    internal::SumTerms(compiled.terms(), compiled.terms_end(), compiled.coefficients(),
                       nu_r_start.data(), controls_, sums);
    internal::AddCrossFlow(compiled.stations(), compiled.station_count(), 1.0, nu_r_start.data(),
                           sums);
    const Matrix6 H = damping_scale_ * Eigen::Map<const Matrix6>(sums);
    const Vector6 explicit_terms =
        damping_scale_ * Eigen::Map<const Vector6>(sums + internal::kTermSumExplicit);
    Matrix6 C_RB = Matrix6::Zero();
    internal::AddRigidBodyCoriolis(1.0, c.mass, c.mass, c.r_g, c.I_o_coriolis,
                                   nu_r_start.data() + 3, C_RB.data());
    Matrix6 C_A = Matrix6::Zero();
    if (c.added_mass_coriolis) {
      internal::AddAddedMassCoriolis(1.0, c.M_A_coriolis, c.added_mass_isotropic, nu_r_start.data(),
                                     C_A.data());
    }
    wrenches_.damping = Wrench::FromVector(H * nu_r_next + explicit_terms);
    // The Coriolis terms act on the substep's mean velocity (trapezoidal rule, substep.h).
    const Vector6 nu_r_mean = 0.5 * (nu_r_start + nu_r_next);
    wrenches_.rigid_body_coriolis = Wrench::FromVector(-C_RB * nu_r_mean);
    wrenches_.added_mass_coriolis = Wrench::FromVector(-C_A * nu_r_mean);
    wrenches_.added_mass_inertia = Wrench::FromVector(-Eigen::Map<const Matrix6>(c.M_A) *
                                                      (nu_r_next - nu_r_start) / substep_dt_);
    diagnostics_pending_ = false;
  }
  return wrenches_;
}

void HydrodynamicsAction::debugDraw(btIDebugDraw* drawer) {
  if (drawer == nullptr || body_ == nullptr) return;
  const VehicleState& s = state_;
  const WrenchBreakdown& w = wrenches();
  const Vector3 cg_W = s.PointWorld(s.center_of_gravity);
  const Vector3 cb_W = s.PointWorld(s.center_of_buoyancy);
  const double size = 0.1 * std::cbrt(model().hydrostatics.displaced_volume);
  drawer->drawSphere(ToBullet(cg_W), btScalar(size), btVector3(1, 0.2f, 0.2f));
  drawer->drawSphere(ToBullet(cb_W), btScalar(size), btVector3(0.2f, 0.4f, 1));
  const double k = settings_.debug_force_scale;
  auto arrow = [&](const Vector3& from_W, const Vector3& force_S, const btVector3& color) {
    const Vector3 to_W = from_W + k * (s.R_WS * force_S);
    drawer->drawLine(ToBullet(from_W), ToBullet(to_W), color);
  };
  arrow(cg_W, w.weight.force, btVector3(1, 0.2f, 0.2f));
  arrow(cb_W, w.buoyancy.force, btVector3(0.2f, 0.4f, 1));
  arrow(s.p_WoO_W, w.damping.force, btVector3(1, 1, 0.2f));
  arrow(s.p_WoO_W, w.effectors.force, btVector3(0.2f, 1, 0.2f));
  arrow(s.p_WoO_W, w.added_mass_coriolis.force, btVector3(1, 0.2f, 1));
}

}  // namespace avalon
