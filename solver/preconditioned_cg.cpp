#include "solver/preconditioned_cg.hpp"

#include <algorithm>
#include <cmath>

namespace zg::solver {

CgReport preconditioned_cg(const Eigen::SparseMatrix<double>& lower, const SymmetricSolver& M, const Eigen::VectorXd& b,
                           Eigen::VectorXd& x, const CgOptions& o) {
  CgReport rep;
  x.setZero(b.size());
  const double bn = b.norm();
  if (bn == 0) {
    rep.converged = true;
    return rep;
  }
  const auto K = lower.selfadjointView<Eigen::Lower>();
  Eigen::VectorXd r = b, z = M.solve(r), p = z, q(b.size());
  rep.iterations = 1;
  double rz = r.dot(z);
  for (;;) {
    q.noalias() = K * p;
    const double pq = p.dot(q);
    if (!(pq > 0) || !(rz > 0)) break;  // breakdown: not positive definite along p
    const double alpha = rz / pq;
    x.noalias() += alpha * p;
    r.noalias() -= alpha * q;
    rep.relative_residual = r.norm() / bn;
    if (rep.relative_residual <= o.rel_tol) {
      rep.converged = true;
      break;
    }
    if (rep.iterations >= o.max_iterations) break;
    if (o.give_up_early && rep.iterations >= 3) {
      const double rate = std::min(std::pow(rep.relative_residual, 1.0 / rep.iterations), 0.999);
      if (std::log(o.rel_tol) / std::log(rate) > o.max_iterations) break;
    }
    z = M.solve(r);
    rep.iterations++;
    const double rz_new = r.dot(z);
    p = z + (rz_new / rz) * p;
    rz = rz_new;
  }
  return rep;
}

}  // namespace zg::solver
