// Conjugate gradients on a symmetric positive definite matrix, preconditioned by the
// factorisation of a nearby one. Along a sweep and between Newton iterates the Jacobian
// changes where the steel's saturation moved and in the sliding band, little elsewhere: a
// factorisation held from an earlier iterate (or the previous position) leaves the
// preconditioned matrix close to the identity, so a handful of iterations, each a sparse
// product and a pair of triangular solves (a twentieth of a factorisation on the gear
// cells), replace a numeric factorisation.
#pragma once
#include <Eigen/Sparse>

#include "solver/linear_solver.hpp"

namespace zg::solver {

struct CgReport {
  bool converged = false;
  int iterations = 0;             // preconditioner solves
  double relative_residual = 0;   // ||b - K x|| / ||b|| at the end
};

struct CgOptions {
  double rel_tol = 0.02;    // stop at ||b - K x|| <= rel_tol ||b||
  int max_iterations = 10;  // preconditioner solves
  // From the third iteration on, give up when the mean rate so far would not reach rel_tol
  // within max_iterations (a caller with a factorisation to fall back on loses less). Off
  // where CG's finite termination is wanted: the residual need not fall before it.
  bool give_up_early = true;
};

// Solves K x = b from x = 0 (K given by its lower triangle, M a factorisation of a nearby
// matrix of the same size). Stops unconverged at max_iterations, on a breakdown (a direction
// of non-positive curvature) or by giving up early. x is the last iterate.
CgReport preconditioned_cg(const Eigen::SparseMatrix<double>& lower, const SymmetricSolver& M, const Eigen::VectorXd& b,
                           Eigen::VectorXd& x, const CgOptions& o);

}  // namespace zg::solver
