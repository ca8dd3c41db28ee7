// The sparse symmetric solves (solver/linear_solver.hpp): Eigen's simplicial LDL^T with its
// substitutions done on the factor's arrays, and CHOLMOD supernodal.
//
// Asserted from the definition of a solve, not from either solver's output: x solves K x = b
// when the residual K x - b is at round-off (a few 1e-16 times ||K|| ||x||), on a matrix
// whose fill gives the factor columns of every length (the four-way unrolled sum's remainder
// included) and whose unknowns the ordering permutes; the two solvers, both at round-off,
// then agree with each other to the system's conditioning.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "solver/linear_solver.hpp"

using namespace zg;

namespace {

// A nine-point stencil on an m x m grid with a varying diagonal: SPD, its lower triangle.
Eigen::SparseMatrix<double> stencil_matrix(int m) {
  std::vector<Eigen::Triplet<double>> t;
  const auto id = [m](int i, int j) { return i * m + j; };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      t.emplace_back(id(i, j), id(i, j), 8.5 + 0.5 * ((i * 7 + j * 3) % 5));
      if (i > 0) t.emplace_back(id(i, j), id(i - 1, j), -1.0);
      if (j > 0) t.emplace_back(id(i, j), id(i, j - 1), -1.0);
      if (i > 0 && j > 0) t.emplace_back(id(i, j), id(i - 1, j - 1), -0.5);
      if (i > 0 && j + 1 < m) t.emplace_back(id(i, j), id(i - 1, j + 1), -0.5);
    }
  Eigen::SparseMatrix<double> K(m * m, m * m);
  K.setFromTriplets(t.begin(), t.end());
  return K;
}

Eigen::VectorXd rhs(int n) {
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b[i] = 1.0 + 0.37 * ((i * 13) % 11) - 2.0 * (i % 7 == 0);
  return b;
}

double relative_residual(const Eigen::SparseMatrix<double>& lower, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
  const Eigen::VectorXd r = lower.selfadjointView<Eigen::Lower>() * x - b;
  return r.norm() / b.norm();
}

}  // namespace

TEST(LinearSolver, LdltSolvesToRoundOff) {
  const auto K = stencil_matrix(40);
  auto s = solver::make_symmetric_solver(solver::SolverChoice::EigenLDLT, K.rows(), 2);
  s->analyze(K);
  s->factorize(K);
  const Eigen::VectorXd b = rhs(K.rows());
  const Eigen::VectorXd x = s->solve(b);
  EXPECT_LT(relative_residual(K, x, b), 1e-14);
  // Refactorised with other values on the same pattern: the solve follows the new factor.
  Eigen::SparseMatrix<double> K2 = K;
  for (int k = 0; k < K2.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K2, k); it; ++it)
      if (it.row() == it.col()) it.valueRef() += 3.0;
  s->factorize(K2);
  EXPECT_LT(relative_residual(K2, s->solve(b), b), 1e-14);
}

TEST(LinearSolver, LdltAndCholmodAgree) {
  const auto K = stencil_matrix(30);
  auto l = solver::make_symmetric_solver(solver::SolverChoice::EigenLDLT, K.rows(), 2);
  auto c = solver::make_symmetric_solver(solver::SolverChoice::Cholmod, K.rows(), 2);
  for (auto* s : {l.get(), c.get()}) s->analyze(K), s->factorize(K);
  const Eigen::VectorXd b = rhs(K.rows());
  const Eigen::VectorXd xl = l->solve(b), xc = c->solve(b);
  EXPECT_LT(relative_residual(K, xc, b), 1e-14);
  // The matrix is diagonally dominant (condition number below ~10): both within 1e-14.
  EXPECT_LT((xl - xc).norm() / xc.norm(), 1e-14);
}

// What a factorisation holds (the sliding studies keep their analyses within a byte budget by
// it): nothing before one; at least K's own lower triangle (the factor's pattern contains it)
// and far below a dense triangle; the two solvers' own bookkeeping (LDL^T from its factor's
// arrays, CHOLMOD from its allocator's count, padded supernodes and workspace included) of the
// same matrix within a small factor of each other.
TEST(LinearSolver, FactorBytesCountWhatTheFactorisationHolds) {
  const auto K = stencil_matrix(60);
  const double n = K.rows(), lower_entries = K.nonZeros();
  auto l = solver::make_symmetric_solver(solver::SolverChoice::EigenLDLT, K.rows(), 2);
  auto c = solver::make_symmetric_solver(solver::SolverChoice::Cholmod, K.rows(), 2);
  for (auto* s : {l.get(), c.get()}) {
    EXPECT_EQ(s->factor_bytes(), 0u) << s->name();
    s->analyze(K), s->factorize(K);
  }
  const double bl = l->factor_bytes(), bc = c->factor_bytes();
  std::printf("n %.0f, K's lower entries %.0f: LDL^T %.0f bytes, CHOLMOD %.0f bytes (dense triangle %.0f)\n", n,
              lower_entries, bl, bc, 4 * n * (n + 1));
  for (double b : {bl, bc}) {
    EXPECT_GT(b, lower_entries * sizeof(double));
    EXPECT_LT(b, 0.1 * 4 * n * (n + 1));  // a tenth of a dense triangle's doubles
  }
  EXPECT_LT(std::max(bl, bc) / std::min(bl, bc), 2.0);  // measured 1.16
}
