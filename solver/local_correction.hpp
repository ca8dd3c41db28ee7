// Nonlinear elimination of local saturation (after Cai and Keyes's nonlinearly
// preconditioned Newton): once Newton has the bulk of the field, what is left of the
// residual sits at a few tens of nodes around saturated steel corners, and a global Newton
// step only shrinks it about four-fold (measured on the prototype cell: 2e-2 -> 4e-3 -> 1e-3
// -> 2e-4). A Newton step restricted to those nodes and their neighbourhood — a small
// factorisation of the Jacobian's sub-block, the rest of the field held — removes most of
// it, and the next global step converges as Newton should.
#pragma once
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <vector>

namespace zg::solver {

struct LocalCorrectionOptions {
  double fraction = 0.9;     // the nodes holding this share of ||R||^2 ...
  int rings = 2;             // ... grown by this many element neighbourhoods
  double max_share = 0.25;   // skip when the set would exceed this share of the unknowns
};

class LocalCorrection {
 public:
  // From the lower triangle of the Jacobian's pattern (the unknowns' adjacency).
  explicit LocalCorrection(const Eigen::SparseMatrix<double>& lower_pattern, LocalCorrectionOptions o = {});
  // The unknowns to correct for residual R: empty if the set would be too large.
  std::vector<int> select(const Eigen::VectorXd& R) const;
  // The step on `set` solving K_SS dx_S = -R_S (K: lower triangle at the current iterate);
  // zero elsewhere. Returns false if the sub-block is not positive definite.
  static bool step(const Eigen::SparseMatrix<double>& K, const Eigen::VectorXd& R, const std::vector<int>& set,
                   Eigen::VectorXd& dx);

 private:
  LocalCorrectionOptions opt_;
  std::vector<int> start_, adjacent_;  // symmetric adjacency, compressed by row
};

}  // namespace zg::solver
