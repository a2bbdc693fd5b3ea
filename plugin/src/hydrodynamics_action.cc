#include "avalon/hydrodynamics_action.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <LinearMath/btIDebugDraw.h>
#include <Eigen/LU>

#include "avalon/added_mass.h"
#include "avalon/frames.h"
#include "avalon/water.h"
#include "internal/small_solve.h"

namespace avalon {
namespace {

constexpr int kPayloadCapacity = 32;

// Picks which factor of a term is taken at the end of the substep (implicit) when the term is
// written as a matrix times ν_r: the velocity of the term's own degree of freedom if it has one
// (so Xu|u| becomes damping on u), else a velocity that also appears as |·|, else the last plain
// velocity. -1 for terms with no plain velocity factor (pure control terms): those are explicit.
int ChooseImplicitFactor(const HydroTerm& term) {
  int last_plain = -1;
  for (int i = 0; i < term.factor_count; ++i) {
    const TermFactor& f = term.factors[i];
    if (f.kind != TermFactor::Kind::kVelocity) continue;
    if (f.index == term.output) return i;
    last_plain = i;
  }
  for (int i = 0; i < term.factor_count; ++i) {
    const TermFactor& f = term.factors[i];
    if (f.kind != TermFactor::Kind::kVelocity) continue;
    for (int j = 0; j < term.factor_count; ++j) {
      if (term.factors[j].kind == TermFactor::Kind::kAbsVelocity &&
          term.factors[j].index == f.index) {
        return i;
      }
    }
  }
  return last_plain;
}

double AbsorbedTranslationalAddedMass(const Matrix6& M_A, AddedMassAbsorption absorption) {
  const Vector3 d = M_A.diagonal().head<3>();
  switch (absorption) {
    case AddedMassAbsorption::kNone:
      return 0.0;
    case AddedMassAbsorption::kMinimum:
      return d.minCoeff();
    case AddedMassAbsorption::kMean:
      return d.mean();
    case AddedMassAbsorption::kMaximum:
      return d.maxCoeff();
    case AddedMassAbsorption::kSurge:
      return d[0];
    case AddedMassAbsorption::kSway:
      return d[1];
    case AddedMassAbsorption::kHeave:
      return d[2];
  }
  return 0.0;
}

// A(row.., col..) += k S(a), for a 3×3 block of A.
template <class Matrix>
void AddSkew(double k, const Vector3& a, int row, int col, Matrix* A) {
  Matrix& M = *A;
  M(row + 1, col + 0) += k * a.z();
  M(row + 2, col + 0) -= k * a.y();
  M(row + 0, col + 1) -= k * a.z();
  M(row + 2, col + 1) += k * a.x();
  M(row + 0, col + 2) += k * a.y();
  M(row + 1, col + 2) -= k * a.x();
}

// A += k C_RB(ω): the rigid-body Coriolis-centripetal matrix about O, independent of the linear
// velocity (Fossen 2011 eq. 3.57), blocks m S(ω), −m S(ω)S(r_g), m S(r_g)S(ω), −S(I_o ω), with
// S(a)S(b) = b aᵀ − (a·b) I. Skew-symmetric, so νᵀ C_RB ν = 0.
template <class Matrix>
void AddRigidBodyCoriolis(double k, double m, const Vector3& r_g, const Matrix3& I_o,
                          const Vector3& w, Matrix* A) {
  const double k_m = k * m;
  AddSkew(k_m, w, 0, 0, A);
  const double w_dot_r = w.dot(r_g);
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      const double sw_sr = r_g[i] * w[j] - (i == j ? w_dot_r : 0.0);  // (S(ω)S(r_g))_ij
      (*A)(i, 3 + j) -= k_m * sw_sr;
      (*A)(3 + j, i) += k_m * sw_sr;
    }
  }
  AddSkew(-k, I_o * w, 3, 3, A);
}

// A += k C_A(ν_r): the added-mass Coriolis-centripetal matrix (Fossen 2011 eq. 6.43). With a1, a2
// the linear and angular parts of M_A ν_r, C_A = [0 −S(a1); −S(a1) −S(a2)]. Skew-symmetric; its
// −S(a1) ν1 block is the Munk moment.
template <class Matrix>
void AddAddedMassCoriolis(double k, const Matrix6& M_A, const Vector6& nu_r, Matrix* A) {
  const Vector6 a = M_A * nu_r;
  AddSkew(-k, a.head<3>(), 0, 3, A);
  AddSkew(-k, a.head<3>(), 3, 0, A);
  AddSkew(-k, a.tail<3>(), 3, 3, A);
}

// exp(dt S(ω)) x, by Rodrigues' formula with half-angle factors (accurate at small angles):
// x + (sin θ/θ) a×x + ((1 − cos θ)/θ²) a×(a×x), a = ω dt, θ = |a|.
Vector3 RotateByAngularVelocity(const Vector3& w, double dt, const Vector3& x) {
  const Vector3 a = dt * w;
  const double angle = a.norm();
  if (!(angle > 0)) return x;
  // Per substep the angle is small: below 0.1 rad the Taylor series to x⁷ and x⁸ are exact to
  // rounding (the next terms are below 1e-17 relative) and skip the libm calls.
  const double half = 0.5 * angle;
  double sin_half, cos_half;
  if (half < 0.05) {
    const double h2 = half * half;
    sin_half = half * (1 - h2 / 6 * (1 - h2 / 20 * (1 - h2 / 42)));
    cos_half = 1 - h2 / 2 * (1 - h2 / 12 * (1 - h2 / 30 * (1 - h2 / 56)));
  } else {
    sin_half = std::sin(half);
    cos_half = std::cos(half);
  }
  const double k1 = 2 * sin_half * cos_half / angle;            // sin θ / θ
  const double k2 = 2 * sin_half * sin_half / (angle * angle);  // (1 − cos θ) / θ²
  const Vector3 a_x = a.cross(x);
  return x + k1 * a_x + k2 * a.cross(a_x);
}

}  // namespace

HydrodynamicsAction::HydrodynamicsAction(btRigidBody* body, const VehicleModel& model,
                                         const Water& water, const HydrodynamicsSettings& settings)
    : body_(body), model_(model), water_(water), settings_(settings) {
  if (body_ == nullptr) throw std::invalid_argument("HydrodynamicsAction: body is null");
  if (body_->isStaticOrKinematicObject() || body_->getInvMass() == 0) {
    throw std::invalid_argument("HydrodynamicsAction: the body must be dynamic (mass > 0)");
  }
  ValidateVehicleModel(model_);

  added_mass_O_ = model_.AddedMassAtOrigin();
  p_BoO_B_ = model_.p_BoO_B();
  body_axes_are_sname_ = model_.R_BS == Matrix3::Identity();

  // What Bullet holds, about its origin (the nominal CG): the dry mass plus the absorbed part of
  // the translational added mass, and the diagonal of the rigid-body plus added inertia in B's
  // axes. Only contacts see these; free motion is integrated here with the full matrix.
  const Vector3& r_g = model_.mass.center_of_gravity;
  const Matrix6 added_mass_G = TransportAddedMass(added_mass_O_, -r_g);
  bullet_mass_ =
      model_.mass.mass + AbsorbedTranslationalAddedMass(added_mass_G, model_.added_mass.absorption);
  const Matrix3 I_G_B = model_.R_BS * (model_.mass.inertia + added_mass_G.block<3, 3>(3, 3)) *
                        model_.R_BS.transpose();
  bullet_inertia_B_ = I_G_B.diagonal();
  body_->setMassProps(btScalar(bullet_mass_), ToBullet(bullet_inertia_B_));
  body_->updateInertiaTensor();

  // Take over gravity (applied here with the dry mass), damping, the gyroscopic term and sleeping.
  saved_flags_ = body_->getFlags();
  body_->setFlags((saved_flags_ | BT_DISABLE_WORLD_GRAVITY) &
                  ~(BT_ENABLE_GYROSCOPIC_FORCE_EXPLICIT |
                    BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_WORLD |
                    BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY));
  body_->setGravity(btVector3(0, 0, 0));
  body_->setDamping(0, 0);
  body_->setActivationState(DISABLE_DEACTIVATION);

  hull_ =
      std::make_unique<SubmergedHull>(model_.hydrostatics.displaced_volume,
                                      model_.R_BS * (model_.hydrostatics.center_of_buoyancy - r_g));

  std::vector<std::pair<CompiledTerm, double>> compiled_terms[HydroTerm::kMaxFactors + 1];
  for (const HydroTerm& term : model_.terms) {
    CompiledTerm compiled;
    const int implicit = ChooseImplicitFactor(term);
    compiled.implicit = implicit >= 0;
    // Implicit terms sum into H(output, velocity), column-major; explicit ones after H.
    compiled.sum = std::uint8_t(implicit >= 0 ? 6 * term.factors[implicit].index + term.output
                                              : kTermSumExplicit + term.output);
    int count = 0;
    for (int i = 0; i < term.factor_count; ++i) {
      if (i == implicit) continue;
      const TermFactor& f = term.factors[i];
      const int base = f.kind == TermFactor::Kind::kVelocity      ? kValueVelocity
                       : f.kind == TermFactor::Kind::kAbsVelocity ? kValueAbsVelocity
                                                                  : kValueControl;
      compiled.slots[count++] = std::uint8_t(base + f.index);
    }
    for (int i = count; i < HydroTerm::kMaxFactors; ++i) compiled.slots[i] = kValueOne;
    compiled_terms[count].emplace_back(compiled, term.coefficient);
  }
  // Grouped by their number of factors, so each group's loop multiplies exactly that many.
  for (int count = 0; count <= HydroTerm::kMaxFactors; ++count) {
    for (const auto& [compiled, coefficient] : compiled_terms[count]) {
      terms_.push_back(compiled);
      term_coefficients_.push_back(coefficient);
    }
    terms_end_[count] = int(terms_.size());
  }
  scaled_coefficients_.resize(terms_.size());

  // Trapezoid-rule weights of the cross-flow stations.
  const auto& st = model_.cross_flow.stations;
  station_weights_.assign(st.size(), 0.0);
  for (size_t i = 0; i + 1 < st.size(); ++i) {
    const double half = 0.5 * (st[i + 1].x - st[i].x);
    station_weights_[i] += half;
    station_weights_[i + 1] += half;
  }

  effector_output_.point_masses.reserve(kPayloadCapacity);
  UpdateMassProperties(effector_output_.point_masses);
  RefreshState();
}

HydrodynamicsAction::~HydrodynamicsAction() {
  body_->setFlags(saved_flags_);
  if (!(saved_flags_ & BT_DISABLE_WORLD_GRAVITY)) body_->setGravity(ToBullet(water_.gravity_W()));
}

void HydrodynamicsAction::SetHull(std::unique_ptr<Hull> hull) {
  if (!hull) throw std::invalid_argument("HydrodynamicsAction::SetHull: hull is null");
  if (!(hull->volume() > 0))
    throw std::invalid_argument("HydrodynamicsAction::SetHull: hull volume must be positive");
  hull_ = std::move(hull);
  hull_is_always_submerged_ = dynamic_cast<const SubmergedHull*>(hull_.get()) != nullptr;
  RefreshState();
}

void HydrodynamicsAction::AddEffectorImpl(std::unique_ptr<Effector> effector) {
  if (!effector) throw std::invalid_argument("HydrodynamicsAction::AddEffector: effector is null");
  effectors_.push_back(std::move(effector));
  effector_wrenches_.emplace_back();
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
  const Matrix6 M_RB = mass_matrix_ - added_mass_O_;
  return 0.5 * state_.nu.dot(M_RB * state_.nu) + 0.5 * state_.nu_r.dot(added_mass_O_ * state_.nu_r);
}

void HydrodynamicsAction::ReadBodyVelocity(Vector3* v_W, Vector3* w_W) const {
  const btVector3& v = body_->getLinearVelocity();
  const btVector3& w = body_->getAngularVelocity();
  if (shadow_valid_ && v == stored_v_W_ && w == stored_w_W_) {
    *v_W = shadow_v_W_;
    *w_W = shadow_w_W_;
  } else {
    *v_W = ToEigen(v);
    *w_W = ToEigen(w);
  }
}

void HydrodynamicsAction::ReadState(VehicleState* s, BodyReading* body) const {
  const btTransform& X_WB = body_->getWorldTransform();
  body->R_WB = ToEigen(X_WB.getBasis());
  body->p_WB = ToEigen(X_WB.getOrigin());
  ReadBodyVelocity(&body->v_W, &body->w_W);
  s->time = water_.time();
  s->R_WS = body_axes_are_sname_ ? body->R_WB : Matrix3(body->R_WB * model_.R_BS);
  const NedFrame& ned = water_.ned();
  s->R_NS = ned.R_WN().transpose() * s->R_WS;
  const Vector3& p_BoO_W = body->p_BoO_W = body->R_WB * p_BoO_B_;
  s->p_WoO_W = body->p_WB + p_BoO_W;
  s->position_ned = ned.PositionNed(s->p_WoO_W);
  s->depth = s->position_ned.z();
  const Vector3 v_O_W = body->v_W + body->w_W.cross(p_BoO_W);
  s->nu.head<3>() = s->R_WS.transpose() * v_O_W;
  s->nu.tail<3>() = s->R_WS.transpose() * body->w_W;
  s->current_S = s->R_NS.transpose() * water_.CurrentNed(s->depth);  // = R_SW Current_W(p_WoO_W)
  s->nu_r = s->nu;
  s->nu_r.head<3>() -= s->current_S;
}

void HydrodynamicsAction::RefreshState() {
  if (diagnostics_pending_) wrenches();  // they belong to the velocity the last substep ended with
  BodyReading body;
  ReadState(&state_, &body);  // mass and CG stay as the last substep (or the constructor) left them
  UpdateHydrostatics(body.R_WB, body.p_WB, &state_);
}

void HydrodynamicsAction::UpdateHydrostatics(const Matrix3& R_WB, const Vector3& p_WB,
                                             VehicleState* s) const {
  if (hull_is_always_submerged_) {
    s->wetted_fraction = 1;
    s->submerged_volume = model_.hydrostatics.displaced_volume;
    s->center_of_buoyancy = model_.hydrostatics.center_of_buoyancy;
    return;
  }
  // The hull gives the submerged part; its shift of the centroid is added to the model's stated CB.
  const SubmergedVolume sub = hull_->Submerged(R_WB, p_WB, water_);
  s->wetted_fraction = std::clamp(sub.volume / hull_->volume(), 0.0, 1.0);
  s->submerged_volume = model_.hydrostatics.displaced_volume * s->wetted_fraction;
  s->center_of_buoyancy = model_.hydrostatics.center_of_buoyancy +
                          model_.R_BS.transpose() * (sub.centroid_B - hull_->centroid_B());
}

void HydrodynamicsAction::UpdateMassProperties(const std::vector<PointMass>& payloads) {
  // Dry mass plus point payloads about O: M_RB (Fossen 2011 eq. 3.44) with the combined CG and
  // inertia (parallel-axis theorem for each point mass).
  const MassProperties& dry = model_.mass;
  double m = dry.mass;
  Vector3 first_moment = dry.mass * dry.center_of_gravity;
  Matrix3 I_o = dry.inertia - dry.mass * Skew(dry.center_of_gravity) * Skew(dry.center_of_gravity);
  for (const PointMass& p : payloads) {
    m += p.mass;
    first_moment += p.mass * p.position;
    I_o -= p.mass * Skew(p.position) * Skew(p.position);
  }
  const Vector3 r_g = first_moment / m;
  inertia_O_ = I_o;
  mass_matrix_.block<3, 3>(0, 0) = m * Matrix3::Identity();
  mass_matrix_.block<3, 3>(0, 3) = -m * Skew(r_g);
  mass_matrix_.block<3, 3>(3, 0) = m * Skew(r_g);
  mass_matrix_.block<3, 3>(3, 3) = I_o;
  mass_matrix_ += added_mass_O_;
  state_.mass = m;
  state_.center_of_gravity = r_g;
}

void HydrodynamicsAction::SumTerms(const Vector6& nu_r, const double* coefficients,
                                   double* sums) const {
  // The coefficient terms, written as H(ν_r) ν_r with one factor of each term kept for the end of
  // the substep (ChooseImplicitFactor); terms without a velocity factor are explicit.
  double values[kValueCount];  // the factors a term can have
  for (int i = 0; i < 6; ++i) {
    values[kValueVelocity + i] = nu_r[i];
    values[kValueAbsVelocity + i] = std::abs(nu_r[i]);
  }
  for (int i = 0; i < kControlSlots; ++i) values[kValueControl + i] = controls_[i];
  values[kValueOne] = 1.0;
  const CompiledTerm* t = terms_.data();
  const double* c = coefficients;
  for (const CompiledTerm* end = terms_.data() + terms_end_[0]; t != end; ++t, ++c) {
    sums[t->sum] += *c;
  }
  for (const CompiledTerm* end = terms_.data() + terms_end_[1]; t != end; ++t, ++c) {
    sums[t->sum] += *c * values[t->slots[0]];
  }
  for (const CompiledTerm* end = terms_.data() + terms_end_[2]; t != end; ++t, ++c) {
    sums[t->sum] += *c * values[t->slots[0]] * values[t->slots[1]];
  }
  for (const CompiledTerm* end = terms_.data() + terms_end_[3]; t != end; ++t, ++c) {
    sums[t->sum] += *c * values[t->slots[0]] * values[t->slots[1]] * values[t->slots[2]];
  }
  for (const CompiledTerm* end = terms_.data() + terms_end_[4]; t != end; ++t, ++c) {
    sums[t->sum] +=
        *c * values[t->slots[0]] * values[t->slots[1]] * values[t->slots[2]] * values[t->slots[3]];
  }
}

void HydrodynamicsAction::AddCrossFlow(const Vector6& nu_r, double scale, double* H_data) const {
  // Zehner's cross-flow drag (Appendix C, cf_sway/cf_heave/cf_pitch/cf_yaw): at station x the
  // flow (v + x r, w − x q) meets drag ½ρ(C_dy h (v+xr)² + C_dz b (w−xq)²) per metre along the
  // local flow direction; trapezoid rule along the hull. Each station adds −k [1 x]ᵀ[1 x] to the
  // sway-yaw block and −k [1 −x]ᵀ[1 −x] to the heave-pitch block: dissipative by construction.
  const auto& stations = model_.cross_flow.stations;
  if (stations.empty()) return;
  Eigen::Map<Matrix6> H(H_data);
  const double half_rho = 0.5 * water_.density();
  for (size_t i = 0; i < stations.size(); ++i) {
    const CrossFlowStation& st = stations[i];
    const double v_l = nu_r[kSway] + st.x * nu_r[kYaw];
    const double w_l = nu_r[kHeave] - st.x * nu_r[kPitch];
    const double speed = std::sqrt(v_l * v_l + w_l * w_l);
    if (!(speed > 1e-12)) continue;
    const double k = scale * half_rho * station_weights_[i] *
                     (model_.cross_flow.drag_coefficient_y * st.height * v_l * v_l +
                      model_.cross_flow.drag_coefficient_z * st.breadth * w_l * w_l) /
                     speed;
    const double x = st.x;
    H(kSway, kSway) -= k;
    H(kSway, kYaw) -= k * x;
    H(kYaw, kSway) -= k * x;
    H(kYaw, kYaw) -= k * x * x;
    H(kHeave, kHeave) -= k;
    H(kHeave, kPitch) += k * x;
    H(kPitch, kHeave) += k * x;
    H(kPitch, kPitch) -= k * x * x;
  }
}

void HydrodynamicsAction::updateAction(btCollisionWorld*, btScalar bullet_dt) {
  const double dt = double(bullet_dt);
  if (!(dt > 0)) return;
  diagnostics_pending_ = false;  // superseded: this substep overwrites what they were made of

  VehicleState& s = state_;
  BodyReading body;
  ReadState(&s, &body);
  const Matrix3& R_WB = body.R_WB;

  // Effectors: actuators, ballast, payloads, the skirt (without any, the output stays empty).
  EffectorOutput& out = effector_output_;
  if (!effectors_.empty()) {
    out.wrench = Wrench{};
    out.contact_wrench = Wrench{};
    out.point_masses.clear();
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
    UpdateMassProperties(out.point_masses);
    has_payloads_ = !out.point_masses.empty();
  }
  const double m = s.mass;
  const Vector3& r_g = s.center_of_gravity;

  // Hydrostatics (Zehner 1993 Eq 10-11): weight at the CG, buoyancy at the centre of the submerged
  // volume.
  UpdateHydrostatics(R_WB, body.p_WB, &s);
  const Vector3 g_S = s.R_WS.transpose() * water_.gravity_W();
  const Vector3 weight = m * g_S;
  const Vector3 buoyancy = -water_.density() * s.submerged_volume * g_S;
  wrenches_.weight = {weight, r_g.cross(weight)};
  wrenches_.buoyancy = {buoyancy, s.center_of_buoyancy.cross(buoyancy)};
  wrenches_.effectors = out.wrench;
  wrenches_.contact = out.contact_wrench;
  Vector6 tau;
  tau << weight + buoyancy + out.wrench.force,
      wrenches_.weight.moment + wrenches_.buoyancy.moment + out.wrench.moment;

  // Hydrodynamic coefficient terms and cross-flow drag (SumTerms, AddCrossFlow).
  const Vector6 nu_r = s.nu_r;
  damping_scale_ = settings_.scale_damping_with_wetted_fraction ? s.wetted_fraction : 1.0;
  if (dt != scaled_for_dt_ || damping_scale_ != scaled_for_damping_scale_) {
    // Implicit terms go into the matrix as −dt·H, explicit ones into the right side as +dt·τ.
    for (size_t i = 0; i < terms_.size(); ++i) {
      const double k = dt * damping_scale_ * term_coefficients_[i];
      scaled_coefficients_[i] = terms_[i].implicit ? -k : k;
    }
    scaled_for_dt_ = dt;
    scaled_for_damping_scale_ = damping_scale_;
  }
  // work = [M − dt H(ν_r) (column-major), dt × explicit terms]: the terms sum straight into it.
  double work[kTermSumCount];
  Eigen::Map<Matrix6> lhs(work);
  lhs = mass_matrix_;
  for (int i = kTermSumExplicit; i < kTermSumCount; ++i) work[i] = 0;
  SumTerms(nu_r, scaled_coefficients_.data(), work);
  AddCrossFlow(nu_r, -dt * damping_scale_, work);

  // Linearly implicit step:  (M + dt (C(ν_r) − H(ν_r))) ν_r⁺ = M ν_r + dt τ.
  // With C skew-symmetric, ν⁺ᵀ C ν⁺ = 0, so the Coriolis terms cannot add energy; with H a drag
  // matrix the step cannot reverse a velocity (docs/integration.md). C is the sum of C_RB (in the
  // relative-velocity form, valid for an irrotational current, Fossen 2011 §10.3) and C_A; its
  // blocks are added to the matrix directly.
  const Matrix6& M = mass_matrix_;
  AddRigidBodyCoriolis(dt, m, r_g, inertia_O_, nu_r.tail<3>(), &lhs);
  if (model_.added_mass.coriolis) AddAddedMassCoriolis(dt, added_mass_O_, nu_r, &lhs);
  const Vector6 rhs = M * nu_r + dt * tau + Eigen::Map<const Vector6>(work + kTermSumExplicit);
  Vector6 nu_r_next;
  if (!internal::SolveWithoutPivoting<6>(lhs, rhs, &nu_r_next)) {
    nu_r_next = Matrix6(lhs).partialPivLu().solve(rhs);
  }
  if (!nu_r_next.allFinite()) return;  // bad input upstream (an effector's NaN): leave the body

  // The remaining diagnostics are computed when asked for (wrenches()).
  nu_r_start_ = nu_r;
  substep_dt_ = dt;
  diagnostics_pending_ = true;

  // Back to Bullet. Bullet will next rotate the body by exp(dt S(ω)); express the new body-frame
  // velocity with that orientation so the next substep reads back exactly ν_r⁺
  // (docs/integration.md).
  // With R = exp(dt S(ω⁺)) the rotation Bullet applies, R_WS⁺ = R R_WS and O sits at R p_BoO_W
  // from the body origin; since R ω⁺ = ω⁺, the body origin's velocity
  //   R R_WS ν⁺_lin + v_current − ω⁺ × R p_BoO_W  =  R (R_WS ν⁺_lin − ω⁺ × p_BoO_W) + v_current.
  const Vector3 w_next_W = s.R_WS * nu_r_next.tail<3>();
  const Vector3 current_W = s.R_WS * s.current_S;
  const Vector3 v_B_next_W =
      RotateByAngularVelocity(w_next_W, dt,
                              s.R_WS * nu_r_next.head<3>() - w_next_W.cross(body.p_BoO_W)) +
      current_W;

  // Bullet's inertia in W is R_WB diag(I) R_WBᵀ.
  Vector3 impulse_W = bullet_mass_ * (v_B_next_W - body.v_W);
  Vector3 angular_impulse_W =
      R_WB * bullet_inertia_B_.cwiseProduct(R_WB.transpose() * (w_next_W - body.w_W));
  shadow_v_W_ = v_B_next_W;
  shadow_w_W_ = w_next_W;
  // Contact-borne forces go in with Bullet's mass, about the body origin.
  if (!out.contact_wrench.force.isZero(0) || !out.contact_wrench.moment.isZero(0)) {
    const Vector3 contact_force_W = s.R_WS * out.contact_wrench.force;
    const Vector3 contact_moment_W =
        s.R_WS * out.contact_wrench.moment + body.p_BoO_W.cross(contact_force_W);
    impulse_W += dt * contact_force_W;
    angular_impulse_W += dt * contact_moment_W;
    shadow_v_W_ += dt * contact_force_W / bullet_mass_;
    shadow_w_W_ +=
        R_WB * (R_WB.transpose() * (dt * contact_moment_W)).cwiseQuotient(bullet_inertia_B_);
  }
  body_->applyCentralImpulse(ToBullet(impulse_W));
  body_->applyTorqueImpulse(ToBullet(angular_impulse_W));
  stored_v_W_ = body_->getLinearVelocity();
  stored_w_W_ = body_->getAngularVelocity();
  // With linear or angular factors (a user's 2-D constraint) Bullet scales the impulse; then the
  // stored velocity is the only truth.
  shadow_valid_ = body_->getLinearFactor() == btVector3(1, 1, 1) &&
                  body_->getAngularFactor() == btVector3(1, 1, 1);

  s.nu_r = nu_r_next;
  s.nu = nu_r_next;
  s.nu.head<3>() += s.current_S;
}

const WrenchBreakdown& HydrodynamicsAction::wrenches() const {
  if (diagnostics_pending_) {
    // The forces of the last substep, with the velocity it ended with.
    const Vector6& nu_r_next = state_.nu_r;
    double sums[kTermSumCount] = {};
    SumTerms(nu_r_start_, term_coefficients_.data(), sums);
    AddCrossFlow(nu_r_start_, 1.0, sums);
    const Matrix6 H = damping_scale_ * Eigen::Map<const Matrix6>(sums);
    const Vector6 explicit_terms =
        damping_scale_ * Eigen::Map<const Vector6>(sums + kTermSumExplicit);
    Matrix6 C_RB = Matrix6::Zero();
    AddRigidBodyCoriolis(1.0, state_.mass, state_.center_of_gravity, inertia_O_,
                         nu_r_start_.tail<3>(), &C_RB);
    Matrix6 C_A = Matrix6::Zero();
    if (model_.added_mass.coriolis) AddAddedMassCoriolis(1.0, added_mass_O_, nu_r_start_, &C_A);
    wrenches_.damping = Wrench::FromVector(H * nu_r_next + explicit_terms);
    wrenches_.rigid_body_coriolis = Wrench::FromVector(-C_RB * nu_r_next);
    wrenches_.added_mass_coriolis = Wrench::FromVector(-C_A * nu_r_next);
    wrenches_.added_mass_inertia =
        Wrench::FromVector(-added_mass_O_ * (nu_r_next - nu_r_start_) / substep_dt_);
    diagnostics_pending_ = false;
  }
  return wrenches_;
}

void HydrodynamicsAction::debugDraw(btIDebugDraw* drawer) {
  if (drawer == nullptr) return;
  const VehicleState& s = state_;
  const WrenchBreakdown& w = wrenches();
  const Vector3 cg_W = s.PointWorld(s.center_of_gravity);
  const Vector3 cb_W = s.PointWorld(s.center_of_buoyancy);
  const double size = 0.1 * std::cbrt(model_.hydrostatics.displaced_volume);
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
