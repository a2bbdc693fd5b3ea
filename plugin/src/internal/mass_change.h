// What a change of a vehicle's mass does to its velocity: momentum is conserved, not velocity.
//
// Frames: S, the SNAME body frame about O; ν = [u v w p q r] over ground, ν_r through the water,
// ν_c = [v_current_S; 0] (a uniform, irrotational current). docs/vehicles.md ("Mass changes").
#pragma once

#include <Eigen/Cholesky>

#include "avalon/effector.h"
#include "avalon/types.h"

namespace avalon::internal {

/// The rigid-body mass matrix of a point mass m at r from O, S (Fossen 2011 eq. 3.44 with I_g = 0):
/// [m·1, −m S(r); m S(r), −m S(r)²]. Its product with ν is the point's momentum [p; r × p] when it
/// moves with the body.
inline Matrix6 PointMassMatrix(double m, const Vector3& r) {
  const Matrix3 S = Skew(r);
  Matrix6 M;
  M.block<3, 3>(0, 0) = m * Matrix3::Identity();
  M.block<3, 3>(0, 3) = -m * S;
  M.block<3, 3>(3, 0) = m * S;
  M.block<3, 3>(3, 3) = -m * S * S;
  return M;
}

/// ν_r just after the mass matrix went from M_old to M_new (both M_RB + M_A about O, S; M_A the
/// same in both), conserving the generalised momentum of body, entrained water and the mass that
/// crossed the hull:
///   M_RB ν + M_A ν_r  +  Σ_in E_i ν_c  −  Σ_out D_j ν  =  M'_RB ν' + M_A ν'_r,
/// E_i, D_j the point-mass matrices of `exchanges` (mass > 0 taken in from the sea, arriving with
/// the water's velocity; mass < 0 put out, leaving with the body's velocity at its point). Any
/// other difference between M_old and M_new is internal (trim, rescuees against ballast) and
/// changes no momentum. Solved for ν'_r:
///   M' ν'_r = M ν_r + (M − M' + E) ν_c − D ν.
/// Fixed-size Eigen: no allocation.
inline Vector6 ConserveMomentum(const Matrix6& M_old, const Matrix6& M_new,
                                const PointMass* exchanges, int count, const Vector3& current_S,
                                const Vector6& nu_r) {
  Vector6 nu_c = Vector6::Zero();
  nu_c.head<3>() = current_S;
  const Vector6 nu = nu_r + nu_c;
  Matrix6 E = Matrix6::Zero(), D = Matrix6::Zero();
  for (int i = 0; i < count; ++i) {
    const PointMass& x = exchanges[i];
    if (x.mass > 0) E += PointMassMatrix(x.mass, x.position);
    if (x.mass < 0) D += PointMassMatrix(-x.mass, x.position);
  }
  const Vector6 b = M_old * nu_r + (M_old - M_new + E) * nu_c - D * nu;
  return Eigen::LLT<Matrix6>(M_new).solve(b);
}

}  // namespace avalon::internal
