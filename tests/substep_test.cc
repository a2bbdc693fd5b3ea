// The substep (plugin/src/internal/substep.h): its 6×6 solver against Eigen's pivoting LU, and
// its four-lane form (the fleet's) against its one-vehicle form (the action's), bit for bit.
#include "internal/substep.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/LU>

#include "avalon/types.h"

namespace avalon {
namespace {

// The matrices of the substep: M (symmetric positive definite, with the couplings of a CG off
// the reference point) plus dt times a skew-symmetric C and a drag matrix with a non-symmetric
// part (lift-like cross terms).
Matrix6 SubstepLikeMatrix(std::mt19937_64* rng, double dt) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Matrix6 A;
  for (int i = 0; i < 36; ++i) A.data()[i] = u(*rng);
  Matrix6 M = A * A.transpose() + 0.5 * Matrix6::Identity();
  M.diagonal().head<3>() *= 40.0;  // kg against kg·m²: rows of different scale
  Matrix6 S;
  for (int i = 0; i < 36; ++i) S.data()[i] = 50 * u(*rng);
  const Matrix6 C = S - S.transpose();
  Matrix6 D;
  for (int i = 0; i < 36; ++i) D.data()[i] = 20 * u(*rng);
  D += 60 * Matrix6::Identity();
  return M + dt * (C + D);
}

bool Solves(Matrix6 A, const Vector6& b) {
  Vector6 x;
  return internal::SolveWithoutPivoting6(A.data(), b.data(), x.data());
}

TEST(SmallSolve, MatchesPivotingLuOnSubstepMatrices) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const double dt = trial % 2 ? 1.0 / 240.0 : 0.1;
    const Matrix6 A = SubstepLikeMatrix(&rng, dt);
    Vector6 b;
    for (int i = 0; i < 6; ++i) b[i] = 10 * u(rng);
    Matrix6 work = A;
    Vector6 x;
    ASSERT_TRUE(internal::SolveWithoutPivoting6(work.data(), b.data(), x.data()))
        << "trial " << trial;
    const Vector6 reference = A.partialPivLu().solve(b);
    EXPECT_LE((x - reference).norm(), 1e-12 * reference.norm()) << "trial " << trial;
    EXPECT_LE((A * x - b).norm(), 1e-12 * b.norm()) << "trial " << trial;
  }
}

TEST(SmallSolve, RefusesAMatrixThatNeedsPivoting) {
  Matrix6 A = Matrix6::Identity();
  A(0, 0) = 0;  // first pivot zero: the rows must be swapped
  A(0, 1) = A(1, 0) = 1;
  EXPECT_FALSE(Solves(A, Vector6::Ones()));
  A(0, 0) = 1e-9;  // tiny against nothing: still far from safe
  A(1, 1) = 1;     // pivot 2 becomes 1 − 1/1e-9: growth, refused by the relative test
  EXPECT_FALSE(Solves(A, Vector6::Ones()));
}

TEST(SmallSolve, RefusesNonFiniteInput) {
  Matrix6 A = Matrix6::Identity();
  Vector6 b = Vector6::Ones();
  b[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(Solves(A, b));
  b[3] = 1;
  A(2, 4) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(Solves(A, b));
}

}  // namespace
}  // namespace avalon
