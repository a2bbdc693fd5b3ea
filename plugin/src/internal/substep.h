// The substep of the hydrodynamics, written once for one vehicle (T = double, the action) and for
// four at a time (T = Pack4, the fleet): lanes.h.
//
// Frames: W the Bullet world, B the Bullet body (origin at the nominal CG), S the SNAME body frame
// (x forward, y starboard, z down) about the vehicle's reference point O, N the water's NED frame.
// Matrices are column-major arrays (element (i, j) at i + rows·j), as Eigen stores them.
//
// A substep, per vehicle (hydrodynamics_action.h states the equations):
//   ReadKinematics   body pose and velocity → R_WS, O's position and NED position, ν
//   (the caller evaluates the current at each vehicle's depth)
//   RelativeVelocity current in W → current in S, ν_r
//   (the action runs its effectors here)
//   Step             hydrostatics, coefficient terms, cross-flow drag, C_RB, C_A, the linearly
//                    implicit solve for ν_r⁺, and the velocity Bullet must be given for it
#pragma once

#include <cstdint>

#include "internal/lanes.h"

namespace avalon::internal {

/// A coefficient term compiled for the substep: its coefficient times up to four factors (slots
/// into the values of ValueSlot; unused slots hold kValueOne), summed into the implicit matrix
/// H(output, v) when velocity v is kept for the end of the substep, else into the explicit terms.
struct CompiledTerm {
  bool implicit = false;
  std::uint8_t sum = 0;  ///< index into the sums: H column-major [0, 36), explicit [36, 42)
  std::uint8_t slots[4] = {};
};

enum ValueSlot : std::uint8_t {
  kValueVelocity = 0,     // ν_r
  kValueAbsVelocity = 6,  // |ν_r|
  kValueControl = 12,     // the control inputs (ControlSlot)
  kValueOne = 15,
  kValueCount
};
constexpr int kSubstepControls = 3;  ///< ControlSlot's kControlSlots (compiled_model.cc checks)
constexpr int kTermSumExplicit = 36;
constexpr int kTermSumCount = 42;

/// One cross-flow station, ready for the substep: its x, and ½ρ·w·C_dy·h and ½ρ·w·C_dz·b with w
/// its trapezoid weight.
struct CompiledStation {
  double x = 0;
  double lateral = 0;
  double vertical = 0;
};

/// What is the same for every vehicle of a substep: the compiled model, the water, the substep.
struct SubstepConstants {
  // Frames.
  bool body_axes_are_sname = true;  ///< R_BS is the identity
  double R_BS[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  double R_WN[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  double ned_origin_W[3] = {};
  double p_BoO_B[3] = {};  ///< O in B
  double gravity_W[3] = {};
  // Mass and hydrostatics (dry mass plus payloads, submerged part of the hull). The added mass is
  // the model's times added_mass_scale, the submerged fraction of the hull (docs/integration.md,
  // "Added mass through the surface"): M_A, M_A_coriolis, added_mass_isotropic, M, M_inverse and
  // Bullet's mass and inertia below all hold the scaled added mass.
  double added_mass_scale = 1;  ///< f in [0, 1]
  double M[36] = {};            ///< M_RB + f M_A about O, S, exactly symmetric
  double M_A[36] = {};          ///< f times the model's, about O, S
  double M_inverse[36] = {};    ///< M⁻¹, for velocity changes made outside the action
  bool added_mass_coriolis = true;
  // The Coriolis matrices are written with the isotropic parts split off (AddRigidBodyCoriolis,
  // AddAddedMassCoriolis): ā the median of M_A's translational diagonal, ā_r of its rotational.
  double M_A_coriolis[36] = {};     ///< M_A − diag(ā, ā, ā, ā_r, ā_r, ā_r), S
  double added_mass_isotropic = 0;  ///< ā [kg]
  double mass = 0;                  ///< [kg]
  double r_g[3] = {};               ///< r_OG, S
  double I_o[9] = {};               ///< rigid-body inertia about O, S
  double I_o_coriolis[9] = {};      ///< I_o − ī·1, ī the median of I_o's diagonal, S
  double buoyant_mass = 0;          ///< ρ ∇ of the submerged part [kg]
  double r_b[3] = {};               ///< r_OB, S
  // Coefficient terms, grouped by the number of factors: those with n end at terms_end[n].
  const CompiledTerm* terms = nullptr;
  int terms_end[5] = {};
  const double* scaled_coefficients = nullptr;  ///< −dt·s·c (implicit) or dt·s·c (explicit)
  const CompiledStation* stations = nullptr;
  int station_count = 0;
  double cross_flow_scale = 0;  ///< −dt·s (s: the damping scale, the wetted fraction or 1)
  // The model's limits, squared (ModelLimits: max_speed, max_angular_rate).
  double max_speed_squared = 0;
  double max_angular_rate_squared = 0;
  // The substep and Bullet's mass properties.
  double dt = 0;
  double bullet_mass = 0;
  double bullet_inertia_B[3] = {};  ///< diagonal, about the body origin, B
};

/// The per-vehicle quantities of a substep, one lane per vehicle. Aligned to the lane's size in
/// every translation unit: without AVX, GCC aligns a Pack4 to 16 bytes only, and the AVX kernels'
/// aligned loads would fault on lanes the baseline build allocated.
template <class T>
struct alignas(sizeof(T)) SubstepLanes {
  using Mask = typename LaneInfo<T>::Mask;
  // Input: the body as Bullet holds it.
  T R_WB[9];
  T p_WB[3];
  T v_W[3];  ///< of the body origin
  T w_W[3];
  // ReadKinematics.
  T R_WS[9];
  T p_BoO_W[3];  ///< O from the body origin, W
  T p_WoO_W[3];
  T position_ned[3];
  T nu[6];  ///< over ground, S
  // Input: the current at O, W. RelativeVelocity: the current in S and ν_r.
  T current_W[3];
  T current_S[3];
  T nu_r[6];
  // Input: control inputs, and the effectors' wrench about O in S.
  T controls[kSubstepControls];
  T tau[6];
  // Step: ν_r⁺, what Bullet must hold for it, and the impulses that give it that. `ok` is false
  // in a lane whose ν_r⁺ is not finite (bad input upstream): its body must be left alone.
  T nu_r_next[6];
  T v_next_W[3];
  T w_next_W[3];
  T impulse_W[3];
  T angular_impulse_W[3];
  Mask ok;
  Mask within_limits;  ///< ok, and ν_r⁺ within the model's limits (CheckLimits; the fleet only)
};

/// Solves one vehicle's A x = b with partial pivoting (A column-major 6×6): the fallback when
/// elimination without pivoting refuses a pivot. Defined in compiled_model.cc.
void SolveWithPivoting6(const double* A, const double* b, double* x);

namespace {  // internal linkage: lanes.h

// y = A x and y = Aᵀ x for a column-major 3×3 A of lanes (or of constants).
template <class A, class X, class Y>
void Multiply3(const A* M, const X* x, Y* y) {
  for (int i = 0; i < 3; ++i) y[i] = M[i] * x[0] + M[i + 3] * x[1] + M[i + 6] * x[2];
}
template <class A, class X, class Y>
void MultiplyTransposed3(const A* M, const X* x, Y* y) {
  for (int i = 0; i < 3; ++i) y[i] = M[3 * i] * x[0] + M[3 * i + 1] * x[1] + M[3 * i + 2] * x[2];
}
template <class A, class B, class C>
void Cross(const A* a, const B* b, C* c) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

// A(row.., col..) += k S(a) for a 3×3 block of the column-major 6×6 A.
template <class T, class K>
void AddSkew(K k, const T* a, int row, int col, T* A) {
  A[(row + 1) + 6 * (col + 0)] += k * a[2];
  A[(row + 2) + 6 * (col + 0)] -= k * a[1];
  A[(row + 0) + 6 * (col + 1)] -= k * a[2];
  A[(row + 2) + 6 * (col + 1)] += k * a[0];
  A[(row + 0) + 6 * (col + 2)] += k * a[1];
  A[(row + 1) + 6 * (col + 2)] -= k * a[0];
}

/// A += k C_RB(ω): the rigid-body Coriolis-centripetal matrix about O, independent of the linear
/// velocity (Fossen 2011 eq. 3.57), blocks m S(ω), −m S(ω)S(r_g), m S(r_g)S(ω), −S(I_o ω), with
/// S(a)S(b) = b aᵀ − (a·b) I. Skew-symmetric, so νᵀ C_RB ν = 0. A is a column-major 6×6.
///
/// The last block is written −S((I_o − ī·1) ω) (I_aniso = I_o − ī·1): S(ī ω) ω = 0, so C_RB(ν) ν
/// is the same for any ī, but a linearly implicit step multiplies C_RB(ν) by another velocity ν⁺,
/// and −S(ī ω) ν⁺ would be a spurious moment ī ν⁺ × ω. With ī the median of the diagonal, an
/// isotropic (or, about its axis, an axisymmetric) inertia gives exactly no gyroscopic moment.
///
/// linear_mass is m, or m + ā when the step folds C_A's isotropic block ā S(ω) into this one.
template <class T>
void AddRigidBodyCoriolis(double k, double m, double linear_mass, const double* r_g,
                          const double* I_aniso, const T* w, T* A) {
  const double k_m = k * m;
  AddSkew(k * linear_mass, w, 0, 0, A);
  const T w_dot_r = w[0] * r_g[0] + w[1] * r_g[1] + w[2] * r_g[2];
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      T sw_sr = r_g[i] * w[j];  // (S(ω)S(r_g))_ij
      if (i == j) sw_sr -= w_dot_r;
      A[i + 6 * (3 + j)] -= k_m * sw_sr;
      A[(3 + j) + 6 * i] += k_m * sw_sr;
    }
  }
  T I_w[3];
  Multiply3(I_aniso, w, I_w);
  AddSkew(-k, I_w, 3, 3, A);
}

/// A += k C_A(ν_r): the added-mass Coriolis-centripetal matrix (Fossen 2011 eq. 6.43). With a1, a2
/// the linear and angular parts of M_A ν_r, C_A = [0 −S(a1); −S(a1) −S(a2)]. Skew-symmetric; its
/// −S(a1) ν1 block is the Munk moment.
///
/// The isotropic parts are split off as for C_RB: ā·1 of the translational block is written in
/// the form C_RB uses for m·1 (ā S(ω) in the force rows, no moment), ā_r·1 of the rotational block
/// is dropped (S(ā_r ω) ω = 0). C_A(ν) ν is unchanged, C_A stays skew-symmetric, and a sphere's
/// C_A(ν) ν⁺ is exactly the force ā ω × v⁺ and no moment: the exact Munk moment of a sphere is 0.
/// M_A_coriolis is M_A − diag(ā, ā, ā, ā_r, ā_r, ā_r) (SubstepConstants).
template <class T>
void AddAddedMassCoriolis(double k, const double* M_A_coriolis, double isotropic, const T* nu_r,
                          T* A) {
  T a[6];
  for (int i = 0; i < 6; ++i) {
    a[i] = M_A_coriolis[i] * nu_r[0];
    for (int j = 1; j < 6; ++j) a[i] += M_A_coriolis[i + 6 * j] * nu_r[j];
  }
  if (isotropic != 0) AddSkew(k * isotropic, nu_r + 3, 0, 0, A);
  AddSkew(-k, a, 0, 3, A);
  AddSkew(-k, a, 3, 0, A);
  AddSkew(-k, a + 3, 3, 3, A);
}

/// sums[0, 36) += the implicit terms' H(ν_r) column-major, sums[36, 42) += the explicit terms,
/// each term's coefficient taken from `coefficients` (in the order of `terms`).
template <class T>
void SumTerms(const CompiledTerm* terms, const int* terms_end, const double* coefficients,
              const T* nu_r, const T* controls, T* sums) {
  T values[kValueCount];  // the factors a term can have
  for (int i = 0; i < 6; ++i) {
    values[kValueVelocity + i] = nu_r[i];
    values[kValueAbsVelocity + i] = Abs(nu_r[i]);
  }
  for (int i = 0; i < kSubstepControls; ++i) values[kValueControl + i] = controls[i];
  values[kValueOne] = Splat<T>(1.0);
  const CompiledTerm* t = terms;
  const double* c = coefficients;
  for (const CompiledTerm* end = terms + terms_end[0]; t != end; ++t, ++c) sums[t->sum] += *c;
  for (const CompiledTerm* end = terms + terms_end[1]; t != end; ++t, ++c) {
    sums[t->sum] += *c * values[t->slots[0]];
  }
  for (const CompiledTerm* end = terms + terms_end[2]; t != end; ++t, ++c) {
    sums[t->sum] += *c * values[t->slots[0]] * values[t->slots[1]];
  }
  for (const CompiledTerm* end = terms + terms_end[3]; t != end; ++t, ++c) {
    sums[t->sum] += *c * values[t->slots[0]] * values[t->slots[1]] * values[t->slots[2]];
  }
  for (const CompiledTerm* end = terms + terms_end[4]; t != end; ++t, ++c) {
    sums[t->sum] +=
        *c * values[t->slots[0]] * values[t->slots[1]] * values[t->slots[2]] * values[t->slots[3]];
  }
}

/// Adds scale × the cross-flow drag's H(ν_r) to the column-major 6×6 H. Zehner's cross-flow drag
/// (Appendix C, cf_sway/cf_heave/cf_pitch/cf_yaw): at station x the flow (v + x r, w − x q) meets
/// drag ½ρ(C_dy h (v+xr)² + C_dz b (w−xq)²) per metre along the local flow direction; trapezoid
/// rule along the hull. Each station adds −k [1 x]ᵀ[1 x] to the sway-yaw block and −k [1 −x]ᵀ[1 −x]
/// to the heave-pitch block: dissipative by construction.
template <class T>
void AddCrossFlow(const CompiledStation* stations, int count, double scale, const T* nu_r, T* H) {
  for (int i = 0; i < count; ++i) {
    const CompiledStation& st = stations[i];
    const T v_l = nu_r[1] + st.x * nu_r[5];
    const T w_l = nu_r[2] - st.x * nu_r[4];
    const T speed = Sqrt(v_l * v_l + w_l * w_l);
    const auto flowing = Greater(speed, Splat<T>(1e-12));
    if (!Any(flowing)) continue;
    const T drag = (st.lateral * (v_l * v_l) + st.vertical * (w_l * w_l)) /
                   Select(flowing, speed, Splat<T>(1.0));
    const T k = Select(flowing, scale * drag, Splat<T>(0.0));
    const double x = st.x;
    H[1 + 6 * 1] -= k;
    H[1 + 6 * 5] -= k * x;
    H[5 + 6 * 1] -= k * x;
    H[5 + 6 * 5] -= k * (x * x);
    H[2 + 6 * 2] -= k;
    H[2 + 6 * 4] += k * x;
    H[4 + 6 * 2] += k * x;
    H[4 + 6 * 4] -= k * (x * x);
  }
}

/// Solves A x = b (A column-major 6×6, destroyed) by Gaussian elimination without pivoting, lane
/// by lane. The result is false in a lane where a pivot is not within [10⁻⁶, 10⁶] times its
/// (positive) diagonal entry, or x is not finite: that lane must be solved with pivoting.
///
/// The substep's matrix M + dt (½C − H) has M symmetric positive definite, C skew-symmetric and H
/// a drag matrix, so its symmetric part M − dt (H + Hᵀ)/2 is positive definite for any sensible
/// substep, whatever the weight on C (a skew part never enters the symmetric part). Elimination
/// then needs no pivoting: every Schur complement keeps a positive definite symmetric part, so
/// every pivot is positive (Golub & Van Loan 2013 §4.4.1). Eigen's PartialPivLU costs about 1,600
/// instructions for one 6×6; this about 400. A refused pivot shows a matrix outside that class (an
/// unstable coefficient set at a huge substep).
template <class T>
typename LaneInfo<T>::Mask SolveWithoutPivoting6(T* A, const T* b, T* x) {
  constexpr int N = 6;
  constexpr double kPivotRange = 1e6;
  T diagonal[N];
  for (int k = 0; k < N; ++k) diagonal[k] = A[k + N * k];
  for (int i = 0; i < N; ++i) x[i] = b[i];
  auto ok = Greater(Splat<T>(1.0), Splat<T>(0.0));
  T inverse_pivot[N];
  // Column-oriented (A is column-major), fully unrolled.
#pragma GCC unroll 8
  for (int k = 0; k < N; ++k) {
    const T pivot = A[k + N * k];
    ok = And(ok, Greater(pivot, Splat<T>(0.0)));
    ok = And(ok, GreaterEqual(pivot * kPivotRange, diagonal[k]));
    ok = And(ok, LessEqual(pivot, kPivotRange * diagonal[k]));
    inverse_pivot[k] = 1.0 / pivot;
#pragma GCC unroll 8
    for (int i = k + 1; i < N; ++i) A[i + N * k] *= inverse_pivot[k];  // the multipliers l_ik
#pragma GCC unroll 8
    for (int j = k + 1; j < N; ++j) {
      const T a_kj = A[k + N * j];
#pragma GCC unroll 8
      for (int i = k + 1; i < N; ++i) A[i + N * j] -= A[i + N * k] * a_kj;
    }
#pragma GCC unroll 8
    for (int i = k + 1; i < N; ++i) x[i] -= A[i + N * k] * x[k];
  }
#pragma GCC unroll 8
  for (int k = N - 1; k >= 0; --k) {
    x[k] *= inverse_pivot[k];
#pragma GCC unroll 8
    for (int i = 0; i < k; ++i) x[i] -= A[i + N * k] * x[k];
  }
  for (int i = 0; i < N; ++i) ok = And(ok, IsFinite(x[i]));
  return ok;
}

/// exp(dt S(ω)) x, by Rodrigues' formula x + (sin θ/θ) a×x + ((1 − cos θ)/θ²) a×(a×x) with
/// a = ω dt, θ = |a|, in half-angle form: with h = θ/2, s = sin h / h and c = cos h the two factors
/// are s·c and s²/2, free of the division by θ that loses accuracy at small angles.
template <class T>
void RotateByAngularVelocity(const T* w, double dt, const T* x, T* y) {
  const T a[3] = {dt * w[0], dt * w[1], dt * w[2]};
  const T h2 = 0.25 * (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);  // h²
  // Per substep the angle is small: below h = 0.05 the Taylor series to h⁶ and h⁸ are exact to
  // rounding (the next terms are below 1e-17 relative) and need neither libm nor a division.
  constexpr double k1_6 = 1.0 / 6, k1_20 = 1.0 / 20, k1_42 = 1.0 / 42;
  constexpr double k1_12 = 1.0 / 12, k1_30 = 1.0 / 30, k1_56 = 1.0 / 56;
  T s = 1 - h2 * k1_6 * (1 - h2 * k1_20 * (1 - h2 * k1_42));
  T c = 1 - h2 * 0.5 * (1 - h2 * k1_12 * (1 - h2 * k1_30 * (1 - h2 * k1_56)));
  const auto small = Less(h2, Splat<T>(0.05 * 0.05));
  if (!All(small)) {
    for (int i = 0; i < LaneInfo<T>::kWidth; ++i) {
      if (GetLane(small, i)) continue;
      const double h = std::sqrt(GetLane(h2, i));
      SetLane(&s, i, std::sin(h) / h);
      SetLane(&c, i, std::cos(h));
    }
  }
  const T k1 = s * c;          // sin θ / θ
  const T k2 = 0.5 * (s * s);  // (1 − cos θ) / θ²
  T a_x[3], a_a_x[3];
  Cross(a, x, a_x);
  Cross(a, a_x, a_a_x);
  for (int i = 0; i < 3; ++i) y[i] = x[i] + k1 * a_x[i] + k2 * a_a_x[i];
}

/// l->within_limits: the lanes whose step was finite and whose ν_r⁺ is within the model's limits
/// (|v_r| ≤ max_speed, |ω| ≤ max_angular_rate, compared squared; NaN compares false).
template <class T>
void CheckWithinLimits(const SubstepConstants& c, SubstepLanes<T>* l) {
  const T* nu = l->nu_r_next;
  const T speed2 = nu[0] * nu[0] + nu[1] * nu[1] + nu[2] * nu[2];
  const T rate2 = nu[3] * nu[3] + nu[4] * nu[4] + nu[5] * nu[5];
  l->within_limits = And(l->ok, And(LessEqual(speed2, Splat<T>(c.max_speed_squared)),
                                    LessEqual(rate2, Splat<T>(c.max_angular_rate_squared))));
}

/// R_WS, O's position in W and NED, and ν (over ground, S) from the body's pose and velocity.
/// Without `velocity`, ν is left to the caller (the action's body-frame shadow).
template <class T>
void ReadKinematics(const SubstepConstants& c, SubstepLanes<T>* l, bool velocity = true) {
  if (c.body_axes_are_sname) {
    for (int i = 0; i < 9; ++i) l->R_WS[i] = l->R_WB[i];
  } else {
    for (int j = 0; j < 3; ++j) Multiply3(l->R_WB, c.R_BS + 3 * j, l->R_WS + 3 * j);
  }
  Multiply3(l->R_WB, c.p_BoO_B, l->p_BoO_W);
  T from_origin[3];
  for (int i = 0; i < 3; ++i) {
    l->p_WoO_W[i] = l->p_WB[i] + l->p_BoO_W[i];
    from_origin[i] = l->p_WoO_W[i] - c.ned_origin_W[i];
  }
  MultiplyTransposed3(c.R_WN, from_origin, l->position_ned);
  if (!velocity) return;
  T w_x_p[3], v_O_W[3];
  Cross(l->w_W, l->p_BoO_W, w_x_p);
  for (int i = 0; i < 3; ++i) v_O_W[i] = l->v_W[i] + w_x_p[i];
  MultiplyTransposed3(l->R_WS, v_O_W, l->nu);
  MultiplyTransposed3(l->R_WS, l->w_W, l->nu + 3);
}

/// The current in S and ν_r = ν − [current; 0] (thesis Eq 20).
template <class T>
void RelativeVelocity(SubstepLanes<T>* l) {
  MultiplyTransposed3(l->R_WS, l->current_W, l->current_S);
  for (int i = 0; i < 3; ++i) l->nu_r[i] = l->nu[i] - l->current_S[i];
  for (int i = 3; i < 6; ++i) l->nu_r[i] = l->nu[i];
}

/// The linear system of the substep's step (Step): work = [M + dt (½C(ν_r) − H(ν_r)) column-major,
/// dt × the explicit terms], rhs = (M − ½dt C(ν_r)) ν_r + dt (g + τ) + dt τ_explicit.
template <class T>
void AssembleStep(const SubstepConstants& c, const SubstepLanes<T>& l, T* work, T* rhs) {
  const double dt = c.dt;
  // Hydrostatics (Zehner 1993 Eq 10-11): weight at the CG, buoyancy at the centre of the submerged
  // volume; plus the effectors' wrench.
  T g_S[3];
  MultiplyTransposed3(l.R_WS, c.gravity_W, g_S);
  T weight[3], buoyancy[3], weight_moment[3], buoyancy_moment[3], tau[6];
  for (int i = 0; i < 3; ++i) {
    weight[i] = c.mass * g_S[i];
    buoyancy[i] = -c.buoyant_mass * g_S[i];
  }
  Cross(c.r_g, weight, weight_moment);
  Cross(c.r_b, buoyancy, buoyancy_moment);
  for (int i = 0; i < 3; ++i) {
    tau[i] = weight[i] + buoyancy[i] + l.tau[i];
    tau[3 + i] = weight_moment[i] + buoyancy_moment[i] + l.tau[3 + i];
  }

  // The Coriolis terms by the trapezoidal rule, C(ν_r) (ν_r + ν_r⁺)/2: with C skew-symmetric and
  // M symmetric, (ν_r⁺ + ν_r)ᵀ M (ν_r⁺ − ν_r) = −½dt (ν_r⁺ + ν_r)ᵀ C (ν_r⁺ + ν_r) = 0, so the step
  // keeps ½νᵀMν exactly (backward Euler would take about ω²dt/2 of it per unit time). C is the
  // sum of C_RB (in the relative-velocity form, valid for an irrotational current, Fossen 2011
  // §10.3) and C_A. work starts as W = M + ½dt C; its transpose is M − ½dt C, so the right side's
  // (M − ½dt C) ν_r costs what M ν_r did.
  const T* nu_r = l.nu_r;
  for (int i = 0; i < 36; ++i) work[i] = Splat<T>(c.M[i]);
  // C_A's isotropic block ā S(ω) goes in with C_RB's m S(ω).
  const double linear_mass = c.added_mass_coriolis ? c.mass + c.added_mass_isotropic : c.mass;
  AddRigidBodyCoriolis(0.5 * dt, c.mass, linear_mass, c.r_g, c.I_o_coriolis, nu_r + 3, work);
  if (c.added_mass_coriolis) AddAddedMassCoriolis(0.5 * dt, c.M_A_coriolis, 0.0, nu_r, work);
  for (int i = 0; i < 6; ++i) {
    T W_t_nu = work[6 * i] * nu_r[0];
    for (int j = 1; j < 6; ++j) W_t_nu += work[j + 6 * i] * nu_r[j];
    rhs[i] = W_t_nu + dt * tau[i];
  }

  // The damping stays fully implicit: the terms sum straight into work (− dt H(ν_r)) and dt × the
  // explicit terms after it. With H a drag matrix the step cannot reverse a velocity
  // (docs/integration.md).
  for (int i = kTermSumExplicit; i < kTermSumCount; ++i) work[i] = Splat<T>(0.0);
  SumTerms(c.terms, c.terms_end, c.scaled_coefficients, nu_r, l.controls, work);
  AddCrossFlow(c.stations, c.station_count, c.cross_flow_scale, nu_r, work);
  for (int i = 0; i < 6; ++i) rhs[i] += work[kTermSumExplicit + i];
}

/// The substep's dynamics: ν_r⁺ from the linearly implicit step, trapezoidal in C
///   (M + dt (½C(ν_r) − H(ν_r))) ν_r⁺ = (M − ½dt C(ν_r)) ν_r + dt (g + τ) + dt τ_explicit,
/// then the velocity Bullet must hold for it and the impulses that give it.
template <class T>
void Step(const SubstepConstants& c, SubstepLanes<T>* l) {
  const double dt = c.dt;
  T work[kTermSumCount], rhs[6];
  AssembleStep(c, *l, work, rhs);
  l->ok = SolveWithoutPivoting6(work, rhs, l->nu_r_next);
  if (!All(l->ok)) {
    // Lanes outside the class the elimination is for (it consumed work): assemble again and solve
    // them with partial pivoting.
    AssembleStep(c, *l, work, rhs);
    for (int lane = 0; lane < LaneInfo<T>::kWidth; ++lane) {
      if (GetLane(l->ok, lane)) continue;
      double A[36], b[6], x[6];
      for (int i = 0; i < 36; ++i) A[i] = GetLane(work[i], lane);
      for (int i = 0; i < 6; ++i) b[i] = GetLane(rhs[i], lane);
      SolveWithPivoting6(A, b, x);
      for (int i = 0; i < 6; ++i) SetLane(&l->nu_r_next[i], lane, x[i]);
    }
    l->ok = IsFinite(l->nu_r_next[0]);
    for (int i = 1; i < 6; ++i) l->ok = And(l->ok, IsFinite(l->nu_r_next[i]));
  }

  // Back to Bullet. Bullet will next rotate the body by R = exp(dt S(ω⁺)); express the new
  // velocity with that orientation so the next substep reads back exactly ν_r⁺
  // (docs/integration.md). R_WS⁺ = R R_WS and O sits at R p_BoO_W from the body origin; since
  // R ω⁺ = ω⁺, the body origin's velocity
  //   R R_WS ν⁺_lin + v_current − ω⁺ × R p_BoO_W  =  R (R_WS ν⁺_lin − ω⁺ × p_BoO_W) + v_current.
  T v_O[3], w_x_p[3], relative[3], rotated[3];
  Multiply3(l->R_WS, l->nu_r_next + 3, l->w_next_W);
  Multiply3(l->R_WS, l->nu_r_next, v_O);
  Cross(l->w_next_W, l->p_BoO_W, w_x_p);
  for (int i = 0; i < 3; ++i) relative[i] = v_O[i] - w_x_p[i];
  RotateByAngularVelocity(l->w_next_W, dt, relative, rotated);
  for (int i = 0; i < 3; ++i) {
    l->v_next_W[i] = rotated[i] + l->current_W[i];
    l->impulse_W[i] = c.bullet_mass * (l->v_next_W[i] - l->v_W[i]);
  }
  // Bullet's inertia in W is R_WB diag(I) R_WBᵀ.
  T dw_W[3], dw_B[3];
  for (int i = 0; i < 3; ++i) dw_W[i] = l->w_next_W[i] - l->w_W[i];
  MultiplyTransposed3(l->R_WB, dw_W, dw_B);
  for (int i = 0; i < 3; ++i) dw_B[i] = c.bullet_inertia_B[i] * dw_B[i];
  Multiply3(l->R_WB, dw_B, l->angular_impulse_W);
}

}  // namespace
}  // namespace avalon::internal
