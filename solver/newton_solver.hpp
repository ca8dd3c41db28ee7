// Newton-Raphson on the magnetostatic system: the Jacobian is the symmetric second
// derivative of the energy, so each step is one Cholesky factorisation (pattern analysed
// once, in the constructor) and one solve. A step that raises the residual is accepted
// only if it lowers the energy enough (Armijo); otherwise it is halved.
// Convergence needs the relative residual below `residual_tol` and, for nonlinear
// problems when a force functional is given, the forces to have settled: their error, estimated
// from their last change and the iteration's contraction, below `force_tol`.
// A solve that does not converge reports its residual history; callers turn that into
// an error rather than a number.
#pragma once
#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "solver/linear_solver.hpp"
#include "solver/local_correction.hpp"
#include "solver/magnetostatic_system.hpp"

namespace zg::solver {

struct NewtonOptions {
  int max_iterations = 40;
  double residual_tol = 1e-9;  // ||R|| / ||sources||
  double force_tol = 1e-7;     // estimated error of any force / largest force
  SolverChoice linear_solver = SolverChoice::Auto;
  // Start with chord steps on a factorisation the linear solver already holds (a sweep's
  // previous position), refactorising when one cuts the residual less than 5-fold; after every Newton step a
  // chord step on its factorisation is tried first (modified Newton).
  bool chord_steps = false;
  // Chord steps only, on the factorisation the linear solver holds (e.g. a neighbouring
  // position's, of another band connectivity but the same unknowns): the solve gives up
  // (converged = false, x the best iterate) as soon as a step cuts the residual less than
  // 2-fold, and the caller factorises instead.
  bool chord_only = false;
  // After each Newton step, a Newton step restricted to where the residual is left
  // (solver/local_correction.hpp); replaces the chord step tried after a Newton step.
  bool local_corrections = true;
  // Newton steps after the first by conjugate gradients preconditioned with this solve's
  // newest factorisation (solver/preconditioned_cg.hpp). A step whose linear residual is not
  // below krylov_tolerance of ||R|| within krylov_max_iterations is taken by a fresh
  // factorisation instead. Replaces chord steps. (A first step on the previous position's
  // factorisation or on one at A = 0 was measured and not kept: the band's re-connection
  // alone leaves CG far from converging in 10 iterations, README, Speed, eleventh pass.)
  bool krylov = false;
  double krylov_tolerance = 0.02;
  int krylov_max_iterations = 10;
};

struct NewtonReport {
  bool converged = false;
  int iterations = 0;                     // steps (Newton and chord)
  int factorizations = 0;                 // numeric factorisations
  int solves = 0;
  std::vector<double> residual_history;   // relative residual at each iterate
  double residual = 0;
  int line_search_cuts = 0;
  int local_corrections = 0;              // accepted local steps
  int krylov_steps = 0;                   // Newton steps taken by preconditioned CG
  int krylov_iterations = 0;              // their preconditioner solves (counted in solves too)
  int krylov_on_held = 0;                 // of those steps, on the factorisation given by precondition_with
  bool cold_start = false;                // the given start was worse than zero
  double time_assemble = 0, time_factorize = 0, time_solve = 0, time_local = 0, time_analyze = 0;
  std::string linear_solver;
  std::string message;                    // why it stopped, when it did not converge
};

using ForceFunctional = std::function<std::vector<double>(const Eigen::VectorXd&)>;

class NewtonSolver {
 public:
  NewtonSolver(const MagnetostaticSystem& system, NewtonOptions options = {});
  // Reuses a linear solver whose symbolic analysis was done on this system's pattern
  // (a sliding mesh whose band kept its connectivity); with none given, the pattern is
  // analysed at the first factorisation (analysed() then says so).
  NewtonSolver(const MagnetostaticSystem& system, NewtonOptions options, std::shared_ptr<SymmetricSolver> analysed);
  // With krylov steps: the first steps too by CG, preconditioned with this factorisation (of
  // the same unknowns; the caller knows it is near, e.g. the same place at another
  // temperature), until one does not converge and this solve factorises its own Jacobian.
  void precondition_with(std::shared_ptr<const SymmetricSolver> held) { held_ = std::move(held); }
  bool analysed() const { return analysed_; }
  std::shared_ptr<SymmetricSolver> linear_solver() const { return lin_; }
  // Solves in place from the initial guess x (warm start); x is resized if empty.
  NewtonReport solve(Eigen::VectorXd& x, const ForceFunctional& forces = {});
  const std::string& linear_solver_name() const { return name_; }
  double analyze_time() const { return t_analyze_; }

 private:
  const MagnetostaticSystem& sys_;
  NewtonOptions opt_;
  std::shared_ptr<SymmetricSolver> lin_;
  std::string name_;
  double t_analyze_ = 0;
  bool analysed_ = false;
  bool own_fresh_ = false;  // lin_ was factorised during this solve
  std::shared_ptr<const SymmetricSolver> held_;  // precondition_with's, until own_fresh_
  std::unique_ptr<LocalCorrection> correction_;  // built on first use
};

}  // namespace zg::solver
