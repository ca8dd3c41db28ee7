#include "solver/newton_solver.hpp"

#include "solver/preconditioned_cg.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

namespace zg::solver {
namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
// Forces are followed from this relative residual on (each evaluation costs about a tenth
// of a residual assembly).
constexpr double kForceWatch = 1e-2;
// Krylov steps on this solve's own factorisation are tried from this relative residual on.
// Above it the last Newton step moved the steel's working points too far for the Jacobian it
// was factorised at: on the prototype cell (one thread, every try logged) CG converged in 2
// of 43 tries at a residual of 1e-3 or more, 84 of 114 below it; a failed try costs three CG
// iterations (one solve each) before the factorisation it did not save. (gear-n11's CHOLMOD
// studies converge more of those tries, 17 of 22, and factorise more without them, but its
// solves fall 1 734 -> 1 331: 32.9 against 35.4 s with the watch off, the same binary.)
constexpr double kKrylovWatch = 1e-3;
double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}
}  // namespace

NewtonSolver::NewtonSolver(const MagnetostaticSystem& system, NewtonOptions options)
    : sys_(system), opt_(options) {
  lin_ = make_symmetric_solver(opt_.linear_solver, system.num_dofs(), system.space().order);
  name_ = lin_->name();
  const auto t0 = std::chrono::steady_clock::now();
  lin_->analyze(system.pattern());
  t_analyze_ = seconds_since(t0);
  analysed_ = true;
}

NewtonSolver::NewtonSolver(const MagnetostaticSystem& system, NewtonOptions options,
                           std::shared_ptr<SymmetricSolver> analysed)
    : sys_(system), opt_(options), lin_(std::move(analysed)) {
  if (!lin_) lin_ = make_symmetric_solver(opt_.linear_solver, system.num_dofs(), system.space().order);
  else analysed_ = true;
  name_ = lin_->name();
}

NewtonReport NewtonSolver::solve(Eigen::VectorXd& x, const ForceFunctional& forces) {
  using clock = std::chrono::steady_clock;
  NewtonReport rep;
  rep.linear_solver = name_;
  const int n = sys_.num_dofs();
  if (x.size() != n) x = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd R, Rt;
  SparseMatrix K = sys_.pattern(), Kt = sys_.pattern();

  auto t0 = clock::now();
  sys_.assemble(Eigen::VectorXd::Zero(n), R, nullptr);
  const double scale = R.norm();
  own_fresh_ = false;
  const bool held = opt_.krylov && held_ && held_->factorized();
  bool use_chord = (opt_.chord_steps || opt_.chord_only) && !opt_.krylov && lin_->factorized() && !sys_.is_linear();
  bool have_K = !use_chord;
  sys_.assemble(x, R, use_chord ? nullptr : &K);
  // A start worse than none (a warm start from a configuration far away: measured 14 times
  // the sources' residual after a jump of the fast stage) is dropped for a cold one.
  if (R.norm() > scale && scale > 0) {
    x.setZero();
    sys_.assemble(x, R, use_chord ? nullptr : &K);
    rep.cold_start = true;
  }
  rep.time_assemble += seconds_since(t0);
  if (scale == 0) {  // no sources: the field is zero
    x.setZero();
    rep.converged = true;
    rep.residual_history.push_back(0);
    return rep;
  }
  const bool check_forces = forces && !sys_.is_linear();
  const bool local = opt_.local_corrections && !sys_.is_linear();
  // A local correction at x (R: its residual), on the Jacobian Kx at x when held (updated
  // with the step), else on the sub-block assembled from the set's elements alone.
  SparseMatrix Kloc;
  Eigen::VectorXd Rl, Rdummy;
  auto local_correct = [&](Eigen::VectorXd& xc, Eigen::VectorXd& Rc, SparseMatrix* Kx) {
    if (!local || Rc.norm() <= opt_.residual_tol * scale) return;
    const auto tl = clock::now();
    if (!correction_) correction_ = std::make_unique<LocalCorrection>(sys_.pattern());
    const std::vector<int> set = correction_->select(Rc);
    if (!set.empty()) {
      const std::vector<int> elements = sys_.elements_touching(set);
      const SparseMatrix* Kuse = Kx;
      if (!Kx) {
        if (Kloc.nonZeros() != sys_.pattern().nonZeros()) Kloc = sys_.pattern();
        std::fill(Kloc.valuePtr(), Kloc.valuePtr() + Kloc.nonZeros(), 0.0);
        Rdummy.setZero(n);
        sys_.assemble_elements(xc, elements, Rdummy, &Kloc);
        Kuse = &Kloc;
      }
      Eigen::VectorXd dl;
      if (LocalCorrection::step(*Kuse, Rc, set, dl)) {
        const Eigen::VectorXd xl = xc + dl;
        Rl = Rc;
        sys_.update(xc, xl, elements, Rl, Kx);  // K in place: undone if the step is refused
        if (Rl.norm() < Rc.norm()) {
          xc = xl;
          std::swap(Rc, Rl);
          rep.local_corrections++;
        } else if (Kx) {
          Rdummy.setZero(n);
          sys_.update(xl, xc, elements, Rdummy, Kx);
        }
      }
    }
    rep.time_local += seconds_since(tl);
  };
  std::vector<double> f_prev;
  bool have_prev = false;
  double rel_prev = 0, change_prev = 0;
  for (int it = 0;; ++it) {
    const double rel = R.norm() / scale;
    rep.residual_history.push_back(rel);
    rep.residual = rel;
    if (!std::isfinite(rel)) {
      rep.message = "residual is not finite";
      return rep;
    }
    if (check_forces && rel < kForceWatch) {
      std::vector<double> f = forces(x);
      // The forces' error after this iterate, estimated from their last change d and the
      // iteration's contraction rho (the larger of the residual's and the forces' own
      // change ratio, at most 1/2): rho / (1 - rho) d, which is d itself at rho = 1/2.
      // Settled when that is below force_tol of the largest force (or a nanonewton, when
      // every force is zero or there are no bodies).
      bool settled = false;
      if (have_prev) {
        double d = 0;
        for (size_t i = 0; i < f.size(); ++i) d = std::max(d, std::abs(f[i] - f_prev[i]));
        double rho = rel_prev > 0 ? rel / rel_prev : 1.0;
        if (change_prev > 0) rho = std::max(rho, d / change_prev);
        rho = std::min(rho, 0.5);
        settled = rho / (1 - rho) * d <= std::max(opt_.force_tol * max_abs(f), 1e-9);
        change_prev = d;
      }
      f_prev = std::move(f);
      have_prev = true;
      rel_prev = rel;
      if (rel < opt_.residual_tol && settled) break;
    } else if (rel < opt_.residual_tol) {
      break;
    }
    if (it == opt_.max_iterations) {
      std::ostringstream m;
      m << "Newton did not converge in " << it << " iterations; relative residual history:";
      for (double h : rep.residual_history) m << ' ' << h;
      rep.message = m.str();
      return rep;
    }
    // Chord step: reuse the factorisation already held (the previous position's Jacobian
    // of the same pattern) while it keeps cutting the residual fast; else a Newton step.
    const bool chord = use_chord;
    if (!chord && opt_.chord_only) {
      rep.message = "chord steps stalled";
      return rep;
    }
    Eigen::VectorXd dx;
    if (chord) {
      t0 = clock::now();
      dx = lin_->solve(-R);
      rep.time_solve += seconds_since(t0);
      rep.solves++;
    } else {
      if (!have_K) {
        t0 = clock::now();
        sys_.assemble(x, R, &K);
        rep.time_assemble += seconds_since(t0);
      }
      bool stepped = false;
      const SymmetricSolver* M = own_fresh_ ? lin_.get() : held ? held_.get() : nullptr;
      if (opt_.krylov && M && !sys_.is_linear() && (!own_fresh_ || rel < kKrylovWatch)) {
        t0 = clock::now();
        const CgReport cg = preconditioned_cg(K, *M, -R, dx, {opt_.krylov_tolerance, opt_.krylov_max_iterations, true});
        rep.time_solve += seconds_since(t0);
        rep.krylov_iterations += cg.iterations;
        rep.solves += cg.iterations;
        stepped = cg.converged;
        if (stepped) rep.krylov_steps++;
        if (stepped && !own_fresh_) rep.krylov_on_held++;
      }
      if (!stepped) {
        if (!analysed_) {
          t0 = clock::now();
          lin_->analyze(sys_.pattern());
          t_analyze_ = seconds_since(t0);
          rep.time_analyze += t_analyze_;
          analysed_ = true;
        }
        t0 = clock::now();
        lin_->factorize(K);
        rep.time_factorize += seconds_since(t0);
        rep.factorizations++;
        own_fresh_ = true;
        t0 = clock::now();
        dx = lin_->solve(-R);
        rep.time_solve += seconds_since(t0);
        rep.solves++;
      }
    }
    rep.iterations++;
    if (chord) {
      const Eigen::VectorXd xt = x + dx;
      t0 = clock::now();
      sys_.assemble(xt, Rt, nullptr);
      rep.time_assemble += seconds_since(t0);
      // Keep a chord step that halves the residual (it cost no factorisation); if it cut
      // less than 5-fold, refactorise for the next one.
      const double ratio = Rt.norm() / R.norm();
      if (ratio < 0.5) {
        x = xt;
        std::swap(R, Rt);
        have_K = false;
        use_chord = ratio < 0.2 || opt_.chord_only;
      } else {
        use_chord = false;  // too slow (or worse): refactorise at the current point
        have_K = false;
      }
      continue;
    }
    // Step, with a backtracking line search on the energy when the residual grows.
    double t = 1;
    double pi0 = std::nan("");
    const double slope = R.dot(dx);  // directional derivative of the energy (< 0)
    // With chord steps allowed, the next step first tries this factorisation again (a
    // modified Newton step costs a residual and a solve, no factorisation): the Jacobian
    // is then only needed if that fails, so it is not assembled here.
    // (Measured on the prototype cell: chord steps followed by local corrections save a
    // factorisation in four but cost more in assemblies and local steps than they save.)
    const bool next_chord = opt_.chord_steps && !sys_.is_linear() && !local;
    for (int cut = 0;; ++cut) {
      const Eigen::VectorXd xt = x + t * dx;
      t0 = clock::now();
      sys_.assemble(xt, Rt, next_chord ? nullptr : &Kt);
      rep.time_assemble += seconds_since(t0);
      bool accept = Rt.norm() < R.norm() || sys_.is_linear() || cut == 12;
      if (!accept) {
        if (std::isnan(pi0)) pi0 = sys_.energy(x);
        accept = sys_.energy(xt) <= pi0 + 1e-4 * t * slope;
      }
      if (accept) {
        x = xt;
        std::swap(R, Rt);
        if (!next_chord) std::swap(K, Kt);
        have_K = !next_chord;
        use_chord = next_chord;
        local_correct(x, R, next_chord ? nullptr : &K);
        break;
      }
      t *= 0.5;
      rep.line_search_cuts++;
    }
  }
  rep.converged = true;
  return rep;
}

}  // namespace zg::solver
