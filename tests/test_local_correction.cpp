// FEM engine: Newton's local corrections (solver/local_correction.hpp).
//
// What is asserted, each from something other than the code under test:
//  - the step on a set solves the Jacobian's sub-block: on a linear system the residual of
//    the corrected unknowns vanishes (to round-off), and on every unknown it is the full
//    solve;
//  - the set is the residual's concentration grown by neighbourhoods of the pattern: a
//    residual on one unknown of a chain selects it and its neighbours, ring by ring;
//  - on the saturated washer of test_newton, Newton with local corrections converges to the
//    same field as plain Newton (the energy's unique minimiser: both driven to a relative
//    residual of 1e-12) with fewer factorisations.
#include <gtest/gtest.h>

#include <cstdio>

#include "fem_fixtures.hpp"
#include "solver/local_correction.hpp"
#include "solver/newton_solver.hpp"

using namespace zg;

namespace {

constexpr double mm = 1e-3;

// The lower triangle of a 1-D Laplacian chain with a shifted diagonal (SPD).
Eigen::SparseMatrix<double> chain(int n) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.5);
    if (i + 1 < n) t.emplace_back(i + 1, i, -1.0);
  }
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(t.begin(), t.end());
  return K;
}

}  // namespace

TEST(LocalCorrection, StepSolvesTheSubBlock) {
  const int n = 40;
  const Eigen::SparseMatrix<double> K = chain(n);
  const Eigen::SparseMatrix<double> Kfull = K.selfadjointView<Eigen::Lower>();
  const Eigen::MatrixXd Kd(Kfull);
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0), x = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd R = Kd * x - b;
  std::vector<int> set = {3, 4, 5, 17, 18, 30};
  Eigen::VectorXd dx;
  ASSERT_TRUE(solver::LocalCorrection::step(K, R, set, dx));
  const Eigen::VectorXd R1 = Kd * (x + dx) - b;
  for (int i : set) EXPECT_NEAR(R1[i], 0.0, 1e-13) << "unknown " << i;
  for (int i = 0; i < n; ++i)
    if (std::find(set.begin(), set.end(), i) == set.end()) {
      EXPECT_EQ(dx[i], 0.0);
    }
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  ASSERT_TRUE(solver::LocalCorrection::step(K, R, all, dx));
  const Eigen::VectorXd exact = Kd.ldlt().solve(b);
  EXPECT_LT((dx - exact).norm(), 1e-12 * exact.norm());
}

TEST(LocalCorrection, SetIsTheResidualGrownByRings) {
  const Eigen::SparseMatrix<double> K = chain(30);
  Eigen::VectorXd R = Eigen::VectorXd::Constant(30, 1e-3);
  R[12] = 10;  // holds all but 1e-6 of ||R||^2
  for (int rings = 0; rings <= 2; ++rings) {
    solver::LocalCorrectionOptions o;
    o.rings = rings;
    const std::vector<int> set = solver::LocalCorrection(K, o).select(R);
    std::vector<int> expected;
    for (int i = 12 - rings; i <= 12 + rings; ++i) expected.push_back(i);
    EXPECT_EQ(set, expected) << rings << " rings";
  }
  solver::LocalCorrectionOptions o;
  o.max_share = 0.05;  // one unknown of 30 is 3 %: allowed; a 5-wide set is not
  o.rings = 2;
  EXPECT_TRUE(solver::LocalCorrection(K, o).select(R).empty());
}

// Measured (P2, 1 mm, 14283 unknowns): plain Newton 9 factorisations, with local
// corrections 7 (6 local steps); the two fields agree to 6e-16 of |x|.
TEST(LocalCorrection, NewtonReachesTheSameFieldWithFewerFactorisations) {
  study::StudyOptions opt;
  opt.force_check = false;
  study::MagnetostaticStudy s(zg::testing::saturated_washer(), opt);
  s.setup();
  solver::NewtonOptions plain;
  plain.residual_tol = 1e-12;
  plain.local_corrections = false;
  solver::NewtonOptions local = plain;
  local.local_corrections = true;
  Eigen::VectorXd xp, xl;
  const solver::NewtonReport rp = solver::NewtonSolver(s.system(), plain).solve(xp);
  const solver::NewtonReport rl = solver::NewtonSolver(s.system(), local).solve(xl);
  std::printf("plain: %d factorisations; local: %d factorisations, %d local steps; |x_l - x_p| / |x_p| = %.2e\n",
              rp.factorizations, rl.factorizations, rl.local_corrections, (xl - xp).norm() / xp.norm());
  for (double h : rl.residual_history) std::printf(" %.2e", h);
  std::printf("\n");
  ASSERT_TRUE(rp.converged) << rp.message;
  ASSERT_TRUE(rl.converged) << rl.message;
  EXPECT_LT((xl - xp).norm(), 1e-9 * xp.norm());
  EXPECT_GT(rl.local_corrections, 0);
  EXPECT_LT(rl.factorizations, rp.factorizations);
}
