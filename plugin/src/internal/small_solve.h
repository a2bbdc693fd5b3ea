// Solving the 6×6 system of the action's substep, fast.
//
// The substep solves (M + dt (C − H)) x = b (hydrodynamics_action.cc). M is symmetric positive
// definite, C is skew-symmetric and H is a drag matrix, so the symmetric part of the matrix is
// positive definite for any sensible substep. Gaussian elimination then needs no pivoting: every
// Schur complement keeps a positive definite symmetric part, so every pivot is positive (Golub &
// Van Loan 2013 §4.4.1). Eigen's PartialPivLU is general and costs about 1,600 instructions for
// 6×6; this fixed-size elimination about 400. A pivot that is not positive, or that shrinks or
// grows by more than 10⁶ against its diagonal entry, shows a matrix outside that class (an
// unstable coefficient set at a huge substep): the caller then solves with partial pivoting.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace avalon::internal {

/// Solves A x = b by Gaussian elimination without pivoting. Returns false, leaving *x
/// unspecified, when a pivot is not within [10⁻⁶, 10⁶] times its (positive) diagonal entry in A,
/// or the result is not finite; the caller should then solve with pivoting.
template <int N>
bool SolveWithoutPivoting(Eigen::Matrix<double, N, N> A, const Eigen::Matrix<double, N, 1>& b,
                          Eigen::Matrix<double, N, 1>* x) {
  constexpr double kPivotRange = 1e6;
  Eigen::Matrix<double, N, 1>& y = *x;
  y = b;
  const Eigen::Matrix<double, N, 1> diagonal = A.diagonal();
  double inverse_pivot[N];
  // Column-oriented (A is column-major), fully unrolled for the small N this is meant for.
#pragma GCC unroll 8
  for (int k = 0; k < N; ++k) {
    const double pivot = A(k, k);
    if (!(pivot > 0 && pivot * kPivotRange >= diagonal[k] && pivot <= kPivotRange * diagonal[k]))
      return false;
    inverse_pivot[k] = 1.0 / pivot;
#pragma GCC unroll 8
    for (int i = k + 1; i < N; ++i) A(i, k) *= inverse_pivot[k];  // the multipliers l_ik
#pragma GCC unroll 8
    for (int j = k + 1; j < N; ++j) {
      const double a_kj = A(k, j);
#pragma GCC unroll 8
      for (int i = k + 1; i < N; ++i) A(i, j) -= A(i, k) * a_kj;
    }
#pragma GCC unroll 8
    for (int i = k + 1; i < N; ++i) y[i] -= A(i, k) * y[k];
  }
#pragma GCC unroll 8
  for (int k = N - 1; k >= 0; --k) {
    y[k] *= inverse_pivot[k];
#pragma GCC unroll 8
    for (int i = 0; i < k; ++i) y[i] -= A(i, k) * y[k];
  }
  return y.allFinite();
}

}  // namespace avalon::internal
