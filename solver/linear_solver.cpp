#include "solver/linear_solver.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <stdexcept>

namespace zg::solver {
namespace {

template <class Factor>
class EigenBackedSolver : public SymmetricSolver {
 public:
  explicit EigenBackedSolver(std::string name) : name_(std::move(name)) {}
  void analyze(const Eigen::SparseMatrix<double>& lower) override { f_.analyzePattern(lower); }
  void factorize(const Eigen::SparseMatrix<double>& lower) override {
    factorized_ = false;
    f_.factorize(lower);
    if (f_.info() != Eigen::Success)
      throw std::runtime_error(name_ + ": factorisation failed (matrix not positive definite?)");
    factorized_ = true;
  }
  bool factorized() const override { return factorized_; }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const override {
    Eigen::VectorXd x = f_.solve(b);
    if (f_.info() != Eigen::Success) throw std::runtime_error(name_ + ": solve failed");
    return x;
  }
  std::string name() const override { return name_; }

 protected:
  const Factor& factor() const { return f_; }

 private:
  std::string name_;
  Factor f_;
  bool factorized_ = false;
};

// Eigen's AMD ordering of a symmetric matrix. Eigen's AMDOrdering forms A^T + A of what it is
// given (a transpose and a sparse sum), but the simplicial Cholesky hands it the full
// symmetric matrix already, whose pattern that sum repeats: this calls the same minimum
// degree routine on (a copy of) the matrix itself, which it works in. The same permutation
// (compared at every analysis of the prototype cell's), the symbolic analysis 32.6 -> 28.4 ms
// at 53 k unknowns and 39.8 -> 35.0 ms at 65 k (one thread; every new band connectivity pays
// one).
struct SymmetricAmdOrdering {
  using PermutationType = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;
  template <class MatrixType>
  void operator()(const MatrixType& symmetric, PermutationType& perm) const {
    Eigen::SparseMatrix<typename MatrixType::Scalar, Eigen::ColMajor, int> work = symmetric;
    Eigen::internal::minimum_degree_ordering(work, perm);
  }
};

using Cholmod = Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower>;
using Ldlt = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, SymmetricAmdOrdering>;

// Eigen's simplicial LDL^T with its solve done here on the factor's arrays. Eigen's backward
// substitution (through L^T, a row view of L's columns) sums each row into one accumulator,
// so every multiply-subtract waits for the one before: a chain of dependent additions, about
// half of the solve's profile samples on the prototype cell (the solves were 19 % of the
// analysis's thread time, most of them CG's preconditioner applications). Four accumulators
// break the chain (the same solves timed both ways in one run: 16-22 % less time); the
// forward substitution, a scatter per column, is done as Eigen does it.
class LdltSolver : public EigenBackedSolver<Ldlt> {
 public:
  LdltSolver() : EigenBackedSolver<Ldlt>("eigen-simplicial-ldlt") {}
  size_t factor_bytes() const override {
    if (!factorized()) return 0;
    const auto& L = factor().matrixL().nestedExpression();
    // L's values and row indices, its column starts, D and the two permutations.
    return static_cast<size_t>(L.nonZeros()) * (sizeof(double) + sizeof(int)) +
           static_cast<size_t>(L.cols()) * (sizeof(double) + 3 * sizeof(int));
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const override {
    const Ldlt& f = factor();
    if (f.info() != Eigen::Success) throw std::runtime_error(name() + ": solve failed");
    const auto& L = f.matrixL().nestedExpression();  // strictly lower, unit diagonal implied
    const int n = static_cast<int>(L.cols());
    const int* col = L.outerIndexPtr();
    const int* len = L.innerNonZeroPtr();  // null when compressed
    const int* row = L.innerIndexPtr();
    const double* val = L.valuePtr();
    const bool permuted = f.permutationP().size() > 0;
    Eigen::VectorXd y = permuted ? Eigen::VectorXd(f.permutationP() * b) : b;
    double* yp = y.data();
    for (int j = 0; j < n; ++j) {  // L y = P b
      const double yj = yp[j];
      if (yj == 0) continue;
      const int end = len ? col[j] + len[j] : col[j + 1];
      for (int p = col[j]; p < end; ++p) yp[row[p]] -= val[p] * yj;
    }
    y.array() /= f.vectorD().array();
    for (int j = n - 1; j >= 0; --j) {  // L^T z = D^-1 y, in place
      const int end = len ? col[j] + len[j] : col[j + 1];
      int p = col[j];
      double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
      for (; p + 3 < end; p += 4) {
        s0 += val[p] * yp[row[p]];
        s1 += val[p + 1] * yp[row[p + 1]];
        s2 += val[p + 2] * yp[row[p + 2]];
        s3 += val[p + 3] * yp[row[p + 3]];
      }
      for (; p < end; ++p) s0 += val[p] * yp[row[p]];
      yp[j] -= (s0 + s1) + (s2 + s3);
    }
    if (permuted) return f.permutationPinv() * y;
    return y;
  }
};

// CHOLMOD supernodal: its factor, and the workspace it keeps, are what its own bookkeeping
// counts in use (each solver has its cholmod_common).
class CholmodSolver : public EigenBackedSolver<Cholmod> {
 public:
  CholmodSolver() : EigenBackedSolver<Cholmod>("cholmod-supernodal") {}
  size_t factor_bytes() const override {
    // Eigen's cholmod() accessor is non-const, although this only reads its count.
    return factorized() ? const_cast<Cholmod&>(factor()).cholmod().memory_inuse : 0;
  }
};

}  // namespace

// Measured per factorisation, one thread, OpenBLAS: on bench/bench_solve's rings CHOLMOD
// supernodal overtakes SimplicialLDLT at ~51-56 k unknowns for P2 and ~95 k for P1; on the
// gear cells, which is what zgear solves (bench/bench_gear_sweep ... cholmod|ldlt, the
// prototype cell, P2), not before ~100 k: 60 k unknowns 93 ms (LDLT) against 135 ms, 84 k
// 244 against 269 ms, 102 k 366 against 327 ms.
int cholmod_crossover(int /*order*/) { return 100000; }

std::unique_ptr<SymmetricSolver> make_symmetric_solver(SolverChoice choice, int unknowns, int order) {
  if (choice == SolverChoice::Auto)
    choice = unknowns >= cholmod_crossover(order) ? SolverChoice::Cholmod : SolverChoice::EigenLDLT;
  if (choice == SolverChoice::Cholmod) return std::make_unique<CholmodSolver>();
  return std::make_unique<LdltSolver>();
}

SolverChoice parse_solver_choice(const std::string& s) {
  if (s == "auto") return SolverChoice::Auto;
  if (s == "cholmod") return SolverChoice::Cholmod;
  if (s == "ldlt") return SolverChoice::EigenLDLT;
  throw std::invalid_argument("unknown linear solver '" + s + "' (auto, cholmod, ldlt)");
}

}  // namespace zg::solver
