// The substep (plugin/src/internal/substep.h): its 6×6 solver against Eigen's pivoting LU, and
// its four-lane form (the fleet's) against its one-vehicle form (the action's), bit for bit.
#include "internal/substep.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/LU>

#include "avalon/frames.h"
#include "avalon/types.h"
#include "avalon/vehicle_file.h"
#include "avalon/water.h"
#include "internal/compiled_model.h"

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

TEST(RotateByAngularVelocity, MatchesTheExponentialMapAtSmallAndLargeAngles) {
  // exp(dt S(ω)) x against Eigen's angle-axis rotation, on both sides of the Taylor threshold.
  const Vector3 x(0.3, -1.2, 2.0);
  for (double angle : {0.0, 1e-9, 1e-4, 0.05, 0.0999, 0.1001, 0.5, 2.0, 3.1}) {
    const Vector3 axis = Vector3(1, 2, -0.5).normalized();
    const double dt = 0.01;
    const Vector3 w = angle / dt * axis;
    Vector3 y;
    internal::RotateByAngularVelocity(w.data(), dt, x.data(), y.data());
    const Vector3 expected = Eigen::AngleAxisd(angle, axis) * x;
    EXPECT_LE((y - expected).norm(), 2e-15 * x.norm()) << "angle " << angle;  // a few ulps
  }
}

// The four-lane substep (the fleet's) against the one-lane substep (the action's), on random
// vehicles of a real model: every output of every lane, bit for bit. One lane needs the pivoting
// fallback and one holds a NaN, and neither may disturb the others.
class SubstepLanesTest : public ::testing::TestWithParam<const char*> {};

TEST_P(SubstepLanesTest, FourLanesComputeExactlyWhatOneComputes) {
  using internal::Pack4;
  const Water water({}, Vector3(0, 0, -9.81));
  const internal::CompiledModel compiled(
      LoadVehicleModel(std::string(AVALON_ASSETS_DIR) + "/vehicles/" + GetParam() + ".toml"),
      water.density());
  internal::ScaledCoefficients scaled;
  internal::SubstepConstants c;
  compiled.FillConstants(water, 1.0 / 60.0, &scaled, &c);
  compiled.SetDampingScale(1.0 / 60.0, 1.0, &scaled, &c);
  // A destabilising surge term (the sign of a thrust-like coefficient, grossly overstated): where
  // |u| is large it makes the first pivot negative, and that lane must be solved with pivoting.
  std::vector<double> coefficients(c.scaled_coefficients, c.scaled_coefficients + c.terms_end[4]);
  coefficients.push_back(-2.0 * c.M[0]);  // pivot M_11 − 2 M_11 |u| < 0 for |u| > 1/2
  std::vector<internal::CompiledTerm> terms(c.terms, c.terms + c.terms_end[4]);
  internal::CompiledTerm destabilising;
  destabilising.implicit = true;
  destabilising.sum = 0;  // H(u, u)
  destabilising.slots[0] = internal::kValueAbsVelocity + 0;
  for (int i = 1; i < 4; ++i) destabilising.slots[i] = internal::kValueOne;
  // As the last one-factor term.
  terms.insert(terms.begin() + c.terms_end[1], destabilising);
  coefficients.insert(coefficients.begin() + c.terms_end[1], coefficients.back());
  coefficients.pop_back();
  for (int n = 1; n <= 4; ++n) ++c.terms_end[n];
  c.terms = terms.data();
  c.scaled_coefficients = coefficients.data();

  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int fallbacks = 0;
  for (int trial = 0; trial < 200; ++trial) {
    internal::SubstepLanes<Pack4> four{};
    internal::SubstepLanes<double> one[4] = {};
    for (int lane = 0; lane < 4; ++lane) {
      internal::SubstepLanes<double>& l = one[lane];
      const Matrix3 R = RotationFromEuler({0.5 * u(rng), 0.5 * u(rng), 3.0 * u(rng)});
      for (int i = 0; i < 9; ++i) l.R_WB[i] = R.data()[i];
      for (int i = 0; i < 3; ++i) {
        l.p_WB[i] = 50 * u(rng);
        l.v_W[i] = 2 * u(rng);
        l.w_W[i] = 0.5 * u(rng);
        l.current_W[i] = 0.3 * u(rng);
      }
      for (double& control : l.controls) control = 0.3 * u(rng);
      for (double& t : l.tau) t = 30 * u(rng);
      // Lane 1 slow in surge (the unpivoted solve takes it), lane 2 fast (the fallback), lane 3
      // poisoned in trial 7.
      if (lane == 1 || lane == 2) {
        const Vector3 forward = R * compiled.model().R_BS.col(0);  // x of S in W
        for (int i = 0; i < 3; ++i) {
          l.v_W[i] = (lane == 1 ? 1e-4 : 3.0) * forward[i];
          l.w_W[i] = 0;
          l.current_W[i] = 0;
        }
      }
      if (lane == 3 && trial == 7) l.tau[4] = std::numeric_limits<double>::quiet_NaN();
      if (lane == 0 && trial % 4 == 0) {
        for (double& w : l.w_W) w *= 80;  // over 0.1 rad a substep: the libm path of the rotation
      }
      internal::ReadKinematics(c, &l);
      internal::RelativeVelocity(&l);
      internal::Step(c, &l);
      // The same inputs into lane `lane` of the four.
      for (int i = 0; i < 9; ++i) four.R_WB[i][lane] = l.R_WB[i];
      for (int i = 0; i < 3; ++i) {
        four.p_WB[i][lane] = l.p_WB[i];
        four.v_W[i][lane] = l.v_W[i];
        four.w_W[i][lane] = l.w_W[i];
        four.current_W[i][lane] = l.current_W[i];
      }
      for (int i = 0; i < 3; ++i) four.controls[i][lane] = l.controls[i];
      for (int i = 0; i < 6; ++i) four.tau[i][lane] = l.tau[i];
    }
    internal::ReadKinematics(c, &four);
    internal::RelativeVelocity(&four);
    internal::Step(c, &four);
    for (int lane = 0; lane < 4; ++lane) {
      const internal::SubstepLanes<double>& l = one[lane];
      const std::string where = "trial " + std::to_string(trial) + " lane " + std::to_string(lane);
      auto same = [&](const Pack4* a, const double* b, int n, const char* what) {
        for (int i = 0; i < n; ++i) {
          const double x = a[i][lane], y = b[i];
          // Bits, not ==: NaN must match NaN, and −0 must not pass for +0.
          EXPECT_EQ(std::memcmp(&x, &y, sizeof x), 0)
              << where << " " << what << "[" << i << "] " << x << " vs " << y;
        }
      };
      same(four.R_WS, l.R_WS, 9, "R_WS");
      same(four.position_ned, l.position_ned, 3, "position_ned");
      same(four.nu, l.nu, 6, "nu");
      same(four.nu_r, l.nu_r, 6, "nu_r");
      same(four.nu_r_next, l.nu_r_next, 6, "nu_r_next");
      same(four.v_next_W, l.v_next_W, 3, "v_next_W");
      same(four.w_next_W, l.w_next_W, 3, "w_next_W");
      same(four.impulse_W, l.impulse_W, 3, "impulse_W");
      same(four.angular_impulse_W, l.angular_impulse_W, 3, "angular_impulse_W");
      EXPECT_EQ(four.ok[lane] != 0, l.ok) << where;
      EXPECT_EQ(l.ok, !(lane == 3 && trial == 7)) << where;
    }
    // The fast lane did need the fallback, and its answer solves the system.
    {
      internal::SubstepLanes<double> l = one[2];
      double work[internal::kTermSumCount], rhs[6];
      internal::AssembleStep(c, l, work, rhs);
      if (!(work[0] > 0)) ++fallbacks;
      const Matrix6 A = Eigen::Map<const Matrix6>(work);
      const Vector6 b = Eigen::Map<const Vector6>(rhs);
      const Vector6 x = Eigen::Map<const Vector6>(l.nu_r_next);
      EXPECT_LE((A * x - b).norm(), 1e-9 * b.norm()) << "trial " << trial;
    }
  }
  EXPECT_EQ(fallbacks, 200);
}

INSTANTIATE_TEST_SUITE_P(Models, SubstepLanesTest,
                         ::testing::Values("remus100", "dsrv", "nps_auv2"));

}  // namespace
}  // namespace avalon
