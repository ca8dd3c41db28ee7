// Krylov Newton steps: conjugate gradients preconditioned by a nearby factorisation
// (solver/preconditioned_cg.hpp) and Newton's use of them (NewtonOptions::krylov).
//
// What is asserted comes from CG's theory, not from the code's own numbers: with the
// matrix's own factorisation as preconditioner CG is exact after one iteration; with the
// factorisation of K0 for K = K0 + (a change of rank k) the preconditioned matrix is the
// identity plus rank k, so CG terminates within k + 1 iterations; and a Newton solve whose
// steps are taken by CG to 2 % converges to the same discrete solution as the one that
// factorises every step, with fewer factorisations.
#include <gtest/gtest.h>

#include <cstdio>

#include "fem_fixtures.hpp"
#include "solver/preconditioned_cg.hpp"

using namespace zg;

namespace {

// A 2D five-point Laplacian on an m x m grid plus a diagonal shift: SPD, lower triangle.
Eigen::SparseMatrix<double> laplacian(int m, double shift) {
  std::vector<Eigen::Triplet<double>> t;
  const auto id = [m](int i, int j) { return i * m + j; };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      t.emplace_back(id(i, j), id(i, j), 4.0 + shift);
      if (i > 0) t.emplace_back(id(i, j), id(i - 1, j), -1.0);
      if (j > 0) t.emplace_back(id(i, j), id(i, j - 1), -1.0);
    }
  Eigen::SparseMatrix<double> K(m * m, m * m);
  K.setFromTriplets(t.begin(), t.end());
  return K;
}

Eigen::VectorXd ramp(int n) {
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b[i] = 1.0 + 0.01 * (i % 17) - 0.3 * (i % 5 == 0);
  return b;
}

}  // namespace

TEST(PreconditionedCg, ItsOwnFactorisationSolvesInOneIteration) {
  const auto K = laplacian(20, 0.1);
  auto M = solver::make_symmetric_solver(solver::SolverChoice::EigenLDLT, K.rows(), 2);
  M->analyze(K);
  M->factorize(K);
  Eigen::VectorXd x;
  const solver::CgReport r = solver::preconditioned_cg(K, *M, ramp(K.rows()), x, {1e-12, 10, true});
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_LT(r.relative_residual, 1e-12);
}

// K = K0 + sum over k = 5 unknowns of c e_i e_i^T: M^-1 K = I + rank 5, so CG ends within 6
// iterations (in exact arithmetic; n = 400 leaves round-off far below the tolerance). Its
// residual may grow on the way (measured: 5.2 times ||b|| after three iterations), so the
// early give-up is off here; with it on, CG gives up and says so.
TEST(PreconditionedCg, ARankKChangeTakesAtMostKPlusOneIterations) {
  const auto K0 = laplacian(20, 0.1);
  Eigen::SparseMatrix<double> K = K0;
  for (int i : {3, 57, 120, 211, 399}) K.coeffRef(i, i) += 50.0 + i;
  auto M = solver::make_symmetric_solver(solver::SolverChoice::EigenLDLT, K.rows(), 2);
  M->analyze(K0);
  M->factorize(K0);
  const Eigen::VectorXd b = ramp(K.rows());
  Eigen::VectorXd x;
  const solver::CgReport r = solver::preconditioned_cg(K, *M, b, x, {1e-10, 50, false});
  std::printf("rank-5 change: %d iterations, relative residual %.2e\n", r.iterations, r.relative_residual);
  Eigen::VectorXd xe;
  const solver::CgReport early = solver::preconditioned_cg(K, *M, b, xe, {1e-10, 50, true});
  EXPECT_FALSE(early.converged);
  EXPECT_LT(early.iterations, r.iterations);
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.iterations, 6);
  auto direct = solver::make_symmetric_solver(solver::SolverChoice::EigenLDLT, K.rows(), 2);
  direct->analyze(K);
  direct->factorize(K);
  const Eigen::VectorXd xd = direct->solve(b);
  EXPECT_LT((x - xd).norm() / xd.norm(), 1e-8);
}

// A preconditioner far from the matrix (the Laplacian without its shift for a matrix whose
// diagonal is ten times larger) within 3 iterations: CG reports it has not converged (the
// caller then factorises) and never claims more iterations than allowed.
TEST(PreconditionedCg, AFarPreconditionerIsReportedUnconverged) {
  const auto K0 = laplacian(20, 0.0);
  const auto K = laplacian(20, 36.0);
  auto M = solver::make_symmetric_solver(solver::SolverChoice::EigenLDLT, K.rows(), 2);
  M->analyze(K0);
  M->factorize(K0);
  Eigen::VectorXd x;
  const solver::CgReport r = solver::preconditioned_cg(K, *M, ramp(K.rows()), x, {1e-10, 3, true});
  EXPECT_FALSE(r.converged);
  EXPECT_LE(r.iterations, 3);
  EXPECT_GT(r.relative_residual, 1e-10);
}

// The saturated washer (test_newton.cpp: |B| above 2 T) solved to a relative residual of
// 1e-10 with every step factorised and with Krylov steps after the first: both converge, to
// the same field (measured 1.1e-9 apart; asserted 5e-9), the Krylov solve with fewer
// factorisations (measured 6 -> 3, and 4 CG steps of 27 iterations in all).
TEST(KrylovNewton, ReachesTheFactorisedSolutionWithFewerFactorisations) {
  study::StudyOptions opt;
  opt.force_check = false;
  study::MagnetostaticStudy s(zg::testing::saturated_washer(), opt);
  s.setup();
  solver::NewtonOptions direct;
  direct.residual_tol = 1e-10;
  solver::NewtonOptions krylov = direct;
  krylov.krylov = true;
  Eigen::VectorXd xd, xk;
  const solver::NewtonReport rd = solver::NewtonSolver(s.system(), direct).solve(xd);
  const solver::NewtonReport rk = solver::NewtonSolver(s.system(), krylov).solve(xk);
  const double diff = (xk - xd).norm() / xd.norm();
  std::printf("factorised: %d steps, %d factorisations; Krylov: %d steps, %d factorisations, %d CG steps (%d "
              "iterations); relative difference of the fields %.2e\n",
              rd.iterations, rd.factorizations, rk.iterations, rk.factorizations, rk.krylov_steps,
              rk.krylov_iterations, diff);
  ASSERT_TRUE(rd.converged) << rd.message;
  ASSERT_TRUE(rk.converged) << rk.message;
  EXPECT_GT(rk.krylov_steps, 0);
  EXPECT_LT(rk.factorizations, rd.factorizations);
  EXPECT_LT(diff, 5e-9);
}
