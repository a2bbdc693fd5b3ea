#include "internal/compiled_model.h"

#include <algorithm>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <utility>

#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "avalon/added_mass.h"
#include "avalon/frames.h"
#include "avalon/water.h"
#include "internal/bullet_range.h"

namespace avalon::internal {

static_assert(kSubstepControls == kControlSlots, "the substep's control lanes are ControlSlot's");
static_assert(kValueOne == kValueControl + kControlSlots, "value slots: ν_r, |ν_r|, controls, 1");
static_assert(HydroTerm::kMaxFactors == 4, "CompiledTerm holds four factor slots");

namespace {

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

// The median of three numbers: one of them, so it is exactly the common value of an isotropic
// (three equal) or axisymmetric (two equal) diagonal.
double Median(double a, double b, double c) {
  return std::max(std::min(a, b), std::min(std::max(a, b), c));
}

void Copy(const Matrix3& m, double* out) {
  for (int i = 0; i < 9; ++i) out[i] = m.data()[i];
}
void Copy(const Vector3& v, double* out) {
  for (int i = 0; i < 3; ++i) out[i] = v[i];
}

}  // namespace

void SolveWithPivoting6(const double* A, const double* b, double* x) {
  Eigen::Map<Vector6> result(x);
  result = Eigen::Map<const Matrix6>(A).partialPivLu().solve(Eigen::Map<const Vector6>(b));
}

CompiledModel::CompiledModel(const VehicleModel& model, double density) : model_(model) {
  ValidateVehicleModel(model_);
  added_mass_O_ = model_.AddedMassAtOrigin();
  p_BoO_B_ = model_.p_BoO_B();
  body_axes_are_sname_ = model_.R_BS == Matrix3::Identity();

  // What Bullet holds, about its origin (the nominal CG): the dry mass plus the absorbed part of
  // the translational added mass, and the diagonal of the rigid-body plus added inertia in B's
  // axes. Only contacts see these; free motion is integrated with the full matrix.
  const Vector3& r_g = model_.mass.center_of_gravity;
  const Matrix6 added_mass_G = TransportAddedMass(added_mass_O_, -r_g);
  bullet_dry_mass_ = model_.mass.mass;
  bullet_added_mass_ = AbsorbedTranslationalAddedMass(added_mass_G, model_.added_mass.absorption);
  const Matrix3 I_G_B = model_.R_BS * (model_.mass.inertia + added_mass_G.block<3, 3>(3, 3)) *
                        model_.R_BS.transpose();
  bullet_inertia_B_ = I_G_B.diagonal();
  bullet_added_inertia_B_ =
      (model_.R_BS * added_mass_G.block<3, 3>(3, 3) * model_.R_BS.transpose()).diagonal();
  // The isotropic parts of M_A, written apart in C_A (AddAddedMassCoriolis).
  const Vector6 d = added_mass_O_.diagonal();
  const double linear = Median(d[0], d[1], d[2]), angular = Median(d[3], d[4], d[5]);
  M_A_coriolis_ = added_mass_O_;
  M_A_coriolis_.diagonal() -=
      (Vector6() << linear, linear, linear, angular, angular, angular).finished();
  added_mass_isotropic_ = linear;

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
  // Grouped by their number of factors, so each group's loop multiplies exactly that many. Within
  // a group, terms that add into the same sum are spread apart (one of each sum in turn): back to
  // back, each would wait for the previous one's store.
  for (int count = 0; count <= HydroTerm::kMaxFactors; ++count) {
    std::vector<std::pair<CompiledTerm, double>>& group = compiled_terms[count];
    std::stable_sort(group.begin(), group.end(),
                     [](const auto& a, const auto& b) { return a.first.sum < b.first.sum; });
    std::vector<bool> taken(group.size(), false);
    for (size_t placed = 0; placed < group.size();) {
      int last_sum = -1;
      for (size_t i = 0; i < group.size(); ++i) {
        if (taken[i] || group[i].first.sum == last_sum) continue;
        taken[i] = true;
        last_sum = group[i].first.sum;
        terms_.push_back(group[i].first);
        coefficients_.push_back(group[i].second);
        ++placed;
      }
    }
    terms_end_[count] = int(terms_.size());
  }

  // The cross-flow stations with their trapezoid-rule weights and ½ρ folded in.
  const CrossFlow& cf = model_.cross_flow;
  std::vector<double> weights(cf.stations.size(), 0.0);
  for (size_t i = 0; i + 1 < cf.stations.size(); ++i) {
    const double half = 0.5 * (cf.stations[i + 1].x - cf.stations[i].x);
    weights[i] += half;
    weights[i + 1] += half;
  }
  for (size_t i = 0; i < cf.stations.size(); ++i) {
    const CrossFlowStation& st = cf.stations[i];
    const double k = 0.5 * density * weights[i];
    stations_.push_back(
        {st.x, k * cf.drag_coefficient_y * st.height, k * cf.drag_coefficient_z * st.breadth});
  }
}

void CompiledModel::FillConstants(const Water& water, double dt, ScaledCoefficients* scaled,
                                  SubstepConstants* c) const {
  c->body_axes_are_sname = body_axes_are_sname_;
  Copy(model_.R_BS, c->R_BS);
  Copy(water.ned().R_WN(), c->R_WN);
  Copy(water.ned().origin_W(), c->ned_origin_W);
  Copy(p_BoO_B_, c->p_BoO_B);
  Copy(water.gravity_W(), c->gravity_W);
  c->added_mass_coriolis = model_.added_mass.coriolis;
  c->max_speed_squared = model_.limits.max_speed * model_.limits.max_speed;
  c->max_angular_rate_squared = model_.limits.max_angular_rate * model_.limits.max_angular_rate;
  SetAddedMassScale(1.0, c);
  SetMassProperties(nullptr, 0, c);
  c->buoyant_mass = water.density() * model_.hydrostatics.displaced_volume;
  Copy(model_.hydrostatics.center_of_buoyancy, c->r_b);
  c->terms = terms_.data();
  for (int i = 0; i <= HydroTerm::kMaxFactors; ++i) c->terms_end[i] = terms_end_[i];
  c->stations = stations_.data();
  c->station_count = int(stations_.size());
  scaled->values.assign(terms_.size(), 0.0);
  scaled->dt = scaled->damping_scale = 0;
  SetDampingScale(dt, 1.0, scaled, c);
}

void CompiledModel::SetAddedMassScale(double f, SubstepConstants* c) const {
  // f = 1 gives the model's values bit for bit (1·x = x): the fleet and always-submerged hulls.
  c->added_mass_scale = f;
  for (int i = 0; i < 36; ++i) {
    c->M_A[i] = f * added_mass_O_.data()[i];
    c->M_A_coriolis[i] = f * M_A_coriolis_.data()[i];
  }
  c->added_mass_isotropic = f * added_mass_isotropic_;
  c->bullet_mass = bullet_dry_mass_ + f * bullet_added_mass_;
  for (int i = 0; i < 3; ++i) {
    const double dry = bullet_inertia_B_[i] - bullet_added_inertia_B_[i];
    c->bullet_inertia_B[i] = f == 1 ? bullet_inertia_B_[i] : dry + f * bullet_added_inertia_B_[i];
  }
}

void CompiledModel::SetMassProperties(const PointMass* payloads, int count,
                                      SubstepConstants* c) const {
  // Dry mass plus point payloads about O: M_RB (Fossen 2011 eq. 3.44) with the combined CG and
  // inertia (parallel-axis theorem for each point mass).
  const MassProperties& dry = model_.mass;
  double m = dry.mass;
  Vector3 first_moment = dry.mass * dry.center_of_gravity;
  Matrix3 I_o = dry.inertia - dry.mass * Skew(dry.center_of_gravity) * Skew(dry.center_of_gravity);
  for (int i = 0; i < count; ++i) {
    const PointMass& p = payloads[i];
    m += p.mass;
    first_moment += p.mass * p.position;
    I_o -= p.mass * Skew(p.position) * Skew(p.position);
  }
  const Vector3 r_g = first_moment / m;
  Matrix6 M;
  M.block<3, 3>(0, 0) = m * Matrix3::Identity();
  M.block<3, 3>(0, 3) = -m * Skew(r_g);
  M.block<3, 3>(3, 0) = m * Skew(r_g);
  M.block<3, 3>(3, 3) = I_o;
  M += Eigen::Map<const Matrix6>(c->M_A);
  // Exactly symmetric (the model is checked to 1e-6): the substep's trapezoidal step reads
  // M − ½dt C as the transpose of M + ½dt C (AssembleStep).
  M = (0.5 * (M + M.transpose())).eval();
  const Matrix6 M_inverse = M.llt().solve(Matrix6::Identity());
  for (int i = 0; i < 36; ++i) c->M_inverse[i] = M_inverse.data()[i];
  c->mass = m;
  Copy(r_g, c->r_g);
  Copy(I_o, c->I_o);
  // The isotropic part of I_o, written apart in C_RB (AddRigidBodyCoriolis).
  Matrix3 I_o_coriolis = I_o;
  I_o_coriolis.diagonal().array() -= Median(I_o(0, 0), I_o(1, 1), I_o(2, 2));
  Copy(I_o_coriolis, c->I_o_coriolis);
  for (int i = 0; i < 36; ++i) c->M[i] = M.data()[i];
}

void CompiledModel::ScaleCoefficients(double dt, double damping_scale,
                                      ScaledCoefficients* scaled) const {
  // Implicit terms go into the matrix as −dt·H, explicit ones into the right side as +dt·τ.
  for (size_t i = 0; i < terms_.size(); ++i) {
    const double k = dt * damping_scale * coefficients_[i];
    scaled->values[i] = terms_[i].implicit ? -k : k;
  }
  scaled->dt = dt;
  scaled->damping_scale = damping_scale;
}

namespace {

template <class A>
bool SameBitsOf(const A& a, const A& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * size_t(a.size())) == 0;
}
bool SameBitsOf(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

bool SameTerm(const HydroTerm& a, const HydroTerm& b) {
  if (a.output != b.output || !SameBitsOf(a.coefficient, b.coefficient) ||
      a.factor_count != b.factor_count || a.name != b.name) {
    return false;
  }
  for (int i = 0; i < a.factor_count; ++i) {
    if (a.factors[i].kind != b.factors[i].kind || a.factors[i].index != b.factors[i].index) {
      return false;
    }
  }
  return true;
}

}  // namespace

bool SameModel(const VehicleModel& a, const VehicleModel& b) {
  if (a.name != b.name || a.source != b.source || !SameBitsOf(a.R_BS, b.R_BS)) return false;
  if (!SameBitsOf(a.mass.mass, b.mass.mass) ||
      !SameBitsOf(a.mass.center_of_gravity, b.mass.center_of_gravity) ||
      !SameBitsOf(a.mass.inertia, b.mass.inertia)) {
    return false;
  }
  if (!SameBitsOf(a.hydrostatics.displaced_volume, b.hydrostatics.displaced_volume) ||
      !SameBitsOf(a.hydrostatics.center_of_buoyancy, b.hydrostatics.center_of_buoyancy)) {
    return false;
  }
  if (!SameBitsOf(a.added_mass.matrix, b.added_mass.matrix) ||
      !SameBitsOf(a.added_mass.reference_point, b.added_mass.reference_point) ||
      a.added_mass.coriolis != b.added_mass.coriolis ||
      a.added_mass.absorption != b.added_mass.absorption) {
    return false;
  }
  if (a.terms.size() != b.terms.size()) return false;
  for (size_t i = 0; i < a.terms.size(); ++i) {
    if (!SameTerm(a.terms[i], b.terms[i])) return false;
  }
  const CrossFlow &fa = a.cross_flow, &fb = b.cross_flow;
  if (fa.stations.size() != fb.stations.size() ||
      !SameBitsOf(fa.drag_coefficient_y, fb.drag_coefficient_y) ||
      !SameBitsOf(fa.drag_coefficient_z, fb.drag_coefficient_z)) {
    return false;
  }
  for (size_t i = 0; i < fa.stations.size(); ++i) {
    if (!SameBitsOf(fa.stations[i].x, fb.stations[i].x) ||
        !SameBitsOf(fa.stations[i].breadth, fb.stations[i].breadth) ||
        !SameBitsOf(fa.stations[i].height, fb.stations[i].height)) {
      return false;
    }
  }
  return SameBitsOf(a.reference_density, b.reference_density) &&
         SameBitsOf(a.limits.max_speed, b.limits.max_speed) &&
         SameBitsOf(a.limits.max_angular_rate, b.limits.max_angular_rate);
}

SharedModel::SharedModel(const VehicleModel& model, const Water& water)
    : compiled(model, water.density()),
      water(&water),
      density(water.density()),
      gravity_W(water.gravity_W()),
      R_WN(water.ned().R_WN()),
      ned_origin_W(water.ned().origin_W()) {
  compiled.FillConstants(water, 0.0, &scaled, &constants);
}

std::shared_ptr<SharedModel> SharedModelFor(const VehicleModel& model, const Water& water) {
  static std::mutex mutex;
  static std::vector<std::weak_ptr<SharedModel>> models;
  const std::lock_guard<std::mutex> lock(mutex);
  // Forget the models no action holds any more.
  models.erase(std::remove_if(models.begin(), models.end(),
                              [](const std::weak_ptr<SharedModel>& m) { return m.expired(); }),
               models.end());
  for (const std::weak_ptr<SharedModel>& weak : models) {
    std::shared_ptr<SharedModel> m = weak.lock();
    if (m && m->water == &water && SameBitsOf(m->density, water.density()) &&
        SameBitsOf(m->gravity_W, water.gravity_W()) && SameBitsOf(m->R_WN, water.ned().R_WN()) &&
        SameBitsOf(m->ned_origin_W, water.ned().origin_W()) &&
        SameModel(m->compiled.model(), model)) {
      return m;
    }
  }
  auto m = std::make_shared<SharedModel>(model, water);
  models.push_back(m);
  return m;
}

namespace {

// ν (over ground, S) of a body-origin velocity v, ω (W): R_WSᵀ (v + ω × p_BoO), R_WSᵀ ω.
void BodyVelocity(const double* R_WS, const double* p_BoO_W, const double* v_W, const double* w_W,
                  double* nu) {
  double w_x_p[3], v_O_W[3];
  Cross(w_W, p_BoO_W, w_x_p);
  for (int i = 0; i < 3; ++i) v_O_W[i] = v_W[i] + w_x_p[i];
  MultiplyTransposed3(R_WS, v_O_W, nu);
  MultiplyTransposed3(R_WS, w_W, nu + 3);
}

}  // namespace

void ResolveVelocity(const VelocityShadow& shadow, VelocityShadow::Reading reading,
                     const SubstepConstants& c, SubstepLanes<double>* l) {
  using Reading = VelocityShadow::Reading;
  if (reading == Reading::kBullet) return;
  // The velocity the action left, in this substep's axes.
  double nu[6];
  if (shadow.has_nu_r) {
    double current_S[3];
    MultiplyTransposed3(l->R_WS, shadow.current_W, current_S);
    for (int i = 0; i < 3; ++i) {
      nu[i] = shadow.nu_r[i] + current_S[i];
      nu[3 + i] = shadow.nu_r[3 + i];
    }
  } else {
    BodyVelocity(l->R_WS, l->p_BoO_W, shadow.v_W, shadow.w_W, nu);
  }
  if (reading == Reading::kOutside) {
    // What others changed: Bullet's velocity now less what it held after the action's impulses.
    double dv_W[3], dw_W[3];
    for (int i = 0; i < 3; ++i) {
      dv_W[i] = l->v_W[i] - double(shadow.stored_v_W[i]);
      dw_W[i] = l->w_W[i] - double(shadow.stored_w_W[i]);
    }
    // As the generalised impulse Bullet gave it: J = M_bt Δ about the body origin, W.
    double J_W[3], L_W[3], dw_B[3];
    for (int i = 0; i < 3; ++i) J_W[i] = c.bullet_mass * dv_W[i];
    {
      MultiplyTransposed3(l->R_WB, dw_W, dw_B);
      for (int i = 0; i < 3; ++i) dw_B[i] *= c.bullet_inertia_B[i];
      Multiply3(l->R_WB, dw_B, L_W);
      // About O: L_O = L_B − p_BoO × J; then in S, and Δν = M⁻¹ J.
      double p_x_J[3], L_O_W[3], J_S[6], dnu[6];
      Cross(l->p_BoO_W, J_W, p_x_J);
      for (int i = 0; i < 3; ++i) L_O_W[i] = L_W[i] - p_x_J[i];
      MultiplyTransposed3(l->R_WS, J_W, J_S);
      MultiplyTransposed3(l->R_WS, L_O_W, J_S + 3);
      for (int i = 0; i < 6; ++i) {
        dnu[i] = 0;
        for (int j = 0; j < 6; ++j) dnu[i] += c.M_inverse[i + 6 * j] * J_S[j];
      }
      for (int i = 0; i < 6; ++i) nu[i] += dnu[i];
    }
  }
  for (int i = 0; i < 6; ++i) l->nu[i] = nu[i];
}

void ReadVehicle(const btRigidBody& body, const VelocityShadow& shadow, const SubstepConstants& c,
                 const Water& water, SubstepLanes<double>* l, const double* known_current_W) {
  const VelocityShadow::Reading reading = ReadBody(body, shadow, l->R_WB, l->p_WB, l->v_W, l->w_W);
  ReadKinematics(c, l, !(reading == VelocityShadow::Reading::kOwn && shadow.has_nu_r));
  ResolveVelocity(shadow, reading, c, l);
  if (known_current_W != nullptr) {
    for (int i = 0; i < 3; ++i) l->current_W[i] = known_current_W[i];
  } else {
    const Vector3 current_W = water.ned().R_WN() * water.CurrentNed(l->position_ned[2]);
    for (int i = 0; i < 3; ++i) l->current_W[i] = current_W[i];
  }
  RelativeVelocity(l);
}

void AddCurrentAcceleration(const SubstepConstants& c, const Water& water, double dt,
                            const double* R_WS, const double* current_W, double depth,
                            CurrentMemory* memory, double* tau) {
  if (memory->valid && memory->revision != water.current_revision() && dt > 0) {
    const Vector3 now_W = water.ned().R_WN() * water.CurrentNed(memory->depth);
    double du_W[3], du_S[3], buoyancy_moment[3];
    for (int i = 0; i < 3; ++i) du_W[i] = now_W[i] - memory->current_W[i];
    MultiplyTransposed3(R_WS, du_W, du_S);
    Cross(c.r_b, du_S, buoyancy_moment);
    for (int i = 0; i < 6; ++i) {
      double J = c.M_A[i] * du_S[0] + c.M_A[i + 6] * du_S[1] + c.M_A[i + 12] * du_S[2];
      J += c.buoyant_mass * (i < 3 ? du_S[i] : buoyancy_moment[i - 3]);
      tau[i] += J / dt;
    }
  }
  for (int i = 0; i < 3; ++i) memory->current_W[i] = current_W[i];
  memory->depth = depth;
  memory->revision = water.current_revision();
  memory->valid = true;
}

void SetStateFromReading(const SubstepLanes<double>& l, const Water& water, VehicleState* s) {
  s->time = water.time();
  s->R_WS = Eigen::Map<const Matrix3>(l.R_WS);
  s->R_NS = water.ned().R_WN().transpose() * s->R_WS;
  s->p_WoO_W = Eigen::Map<const Vector3>(l.p_WoO_W);
  s->position_ned = Eigen::Map<const Vector3>(l.position_ned);
  s->depth = l.position_ned[2];
  s->nu = Eigen::Map<const Vector6>(l.nu);
  s->nu_r = Eigen::Map<const Vector6>(l.nu_r);
  s->current_S = Eigen::Map<const Vector3>(l.current_S);
}

double KineticEnergy(const SubstepConstants& c, const Vector6& nu, const Vector6& nu_r) {
  const Eigen::Map<const Matrix6> M(c.M), M_A(c.M_A);
  const Matrix6 M_RB = M - M_A;
  return 0.5 * nu.dot(M_RB * nu) + 0.5 * nu_r.dot(M_A * nu_r);
}

int TakeOverBody(btRigidBody* body, double mass, const Vector3& inertia_B, const char* who) {
  if (body == nullptr) throw std::invalid_argument(std::string(who) + ": body is null");
  if (body->isStaticOrKinematicObject() || body->getInvMass() == 0) {
    throw std::invalid_argument(std::string(who) +
                                ": the body must be dynamic: Bullet holds it as static or "
                                "kinematic (a mass of 0 or infinity, or a kinematic flag)");
  }
  const MagnitudeRange invertible = BulletInvertibleRange();
  if (!invertible.Contains(mass)) {
    throw std::invalid_argument(std::string(who) + ": Bullet's mass for the body (the dry mass " +
                                "and the added mass it absorbs), " +
                                OutsideBulletRange(mass, invertible, "a mass", " kg"));
  }
  body->setMassProps(btScalar(mass), ToBullet(inertia_B));
  body->updateInertiaTensor();
  // Take over gravity (applied with the dry mass), damping, the gyroscopic term and sleeping.
  const int saved_flags = body->getFlags();
  body->setFlags((saved_flags | BT_DISABLE_WORLD_GRAVITY) &
                 ~(BT_ENABLE_GYROSCOPIC_FORCE_EXPLICIT | BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_WORLD |
                   BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY));
  body->setGravity(btVector3(0, 0, 0));
  body->setDamping(0, 0);
  body->setActivationState(DISABLE_DEACTIVATION);
  return saved_flags;
}

void ReleaseBody(btRigidBody* body, int saved_flags, const Water& water) {
  body->setFlags(saved_flags);
  if (!(saved_flags & BT_DISABLE_WORLD_GRAVITY)) body->setGravity(ToBullet(water.gravity_W()));
}

}  // namespace avalon::internal
