// Sparse symmetric positive definite solves behind one small interface. The symbolic
// analysis (ordering, elimination tree) is done once per sparsity pattern; each Newton step
// only refactorises numerically.
//   - CHOLMOD supernodal (SuiteSparse, through Eigen's CholmodSupport, on OpenBLAS):
//     fastest on large systems, where dense supernodal kernels pay off;
//   - Eigen SimplicialLDLT: less overhead, fastest on small and mid-size systems.
// `Auto` picks by the number of unknowns at a crossover measured by bench/bench_solve and
// bench/bench_gear_sweep.
#pragma once
#include <Eigen/Sparse>
#include <cstddef>
#include <memory>
#include <string>

namespace zg::solver {

class SymmetricSolver {
 public:
  virtual ~SymmetricSolver() = default;
  // Lower triangle of the matrix; analyse its pattern once, refactor per values.
  virtual void analyze(const Eigen::SparseMatrix<double>& lower) = 0;
  virtual void factorize(const Eigen::SparseMatrix<double>& lower) = 0;
  virtual Eigen::VectorXd solve(const Eigen::VectorXd& b) const = 0;
  virtual std::string name() const = 0;
  virtual bool factorized() const = 0;  // holds a numeric factorisation
  virtual size_t factor_bytes() const = 0;  // memory its factorisation holds (0 before one)
};

enum class SolverChoice { Auto, Cholmod, EigenLDLT };

// Unknown counts at and above which Auto uses CHOLMOD supernodal (per element order).
int cholmod_crossover(int order);
std::unique_ptr<SymmetricSolver> make_symmetric_solver(SolverChoice choice, int unknowns, int order);
SolverChoice parse_solver_choice(const std::string& s);  // "auto", "cholmod", "ldlt"

}  // namespace zg::solver
