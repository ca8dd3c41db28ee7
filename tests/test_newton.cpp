// FEM engine, test 4: Newton-Raphson on a saturated case converges quadratically near the
// solution, and a solve that does not converge says so (with its residual history) instead
// of returning a number.
//
// The case: an axially magnetised N48H-like ring (Br 1.39 T) with a thin AISI 1010 washer
// on its face. The magnet's flux has to turn radially inside the 1 mm washer, which drives
// it far into saturation (|B| well above 2 T next to the magnet's edges).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "fem_fixtures.hpp"
#include "solver/vtu_writer.hpp"

using namespace zg;

namespace {

constexpr double mm = 1e-3;

using zg::testing::max_b_in_label;

}  // namespace

// Newton directly on the discrete system (residual criterion only, no force criterion),
// driven to residual_tol = 1e-12, above the round-off floor of the relative residual
// (measured 2.2e-14: driven to 1e-14 it stalls there at 2.1-2.3e-14).
// Measured (P2, 1 mm, 14283 unknowns; |B| max 2.29 T in the washer), r_k:
//   1, 0.25, 2.1e-2, 2.7e-3, 4.4e-4, 3.3e-5, 1.8e-6, 2.0e-8, 2.9e-12, 2.5e-14 (floor)
// r_{k+1} / r_k^2 over the steps with r_k < 1e-3: 1.7e2, 1.6e3, 6.3e3, 7.2e3 -> C ~ 7e3
// (the constant is large because the relative residual is normalised by the source vector:
// the quadratic regime starts at r ~ 1 / C ~ 1e-4). Asserted, for every step with
// r_k < 1e-3 whose successor is above 1e-12 (a hundred times the floor, where round-off no
// longer decides): r_{k+1} <= C r_k^2 with C = 3e4; the order estimated from the last three
// such residuals, log(r_{k+1}/r_k) / log(r_k/r_{k-1}), >= 1.8 (measured 1.97; linear
// convergence gives 1); at least two such steps; converged with final residual < 1e-9.
// Full Newton steps throughout (0 line-search cuts measured; driven into the floor, the
// energy test then cuts steps, which is harmless).
TEST(Newton, QuadraticConvergenceOnASaturatedCase) {
  study::StudyOptions opt;
  opt.force_check = false;
  study::MagnetostaticStudy s(zg::testing::saturated_washer(), opt);
  s.setup();
  solver::NewtonOptions nopt;
  nopt.residual_tol = 1e-12;
  nopt.local_corrections = false;  // Newton's own convergence (test_local_correction: with them)
  solver::NewtonSolver newton(s.system(), nopt);
  Eigen::VectorXd x;
  const solver::NewtonReport rep = newton.solve(x);
  const auto& h = rep.residual_history;
  const double bmax = max_b_in_label(s.system(), x, 1);
  std::printf("unknowns %d, %d Newton steps, %d line-search cuts, converged %d; |B| max in the washer %.3f T\n",
              s.result().unknowns, rep.iterations, rep.line_search_cuts, rep.converged, bmax);
  for (size_t k = 0; k < h.size(); ++k)
    std::printf("  k %2zu  r_k %.3e  r_k / r_{k-1} %.3e  r_k / r_{k-1}^2 %.3e\n", k, h[k], k > 0 ? h[k] / h[k - 1] : 0.0,
                k > 0 ? h[k] / (h[k - 1] * h[k - 1]) : 0.0);
  ASSERT_TRUE(rep.converged) << rep.message;
  EXPECT_GT(bmax, 1.8);  // the case is saturated
  EXPECT_LT(h.back(), 1e-9);
  const double C = 3e4, floor_guard = 1e-12;
  std::vector<double> tail;  // residuals of the quadratic regime, above the floor
  for (size_t k = 0; k + 1 < h.size(); ++k) {
    if (h[k] >= 1e-3 || h[k + 1] <= floor_guard) continue;
    EXPECT_LE(h[k + 1], C * h[k] * h[k]) << "step " << k << ": r_k = " << h[k] << ", r_{k+1} = " << h[k + 1];
    if (tail.empty()) tail.push_back(h[k]);
    tail.push_back(h[k + 1]);
  }
  ASSERT_GE(tail.size(), 3u);
  const size_t n = tail.size();
  const double order = std::log(tail[n - 1] / tail[n - 2]) / std::log(tail[n - 2] / tail[n - 3]);
  std::printf("observed order from the last three residuals above the floor: %.2f\n", order);
  EXPECT_GE(order, 1.8);
}

// A solve cut short (max_iterations = 2) reports converged = false, its three residuals
// (iterates 0, 1, 2) and a message carrying them; the study turns it into a
// std::runtime_error whose text holds the same history — never a silently wrong number.
TEST(Newton, NonConvergedSolveIsAnErrorWithItsHistory) {
  study::StudyOptions opt;
  opt.force_check = false;
  opt.newton.max_iterations = 2;
  {
    study::MagnetostaticStudy s(zg::testing::saturated_washer(2 * mm), opt);
    s.setup();
    solver::NewtonSolver newton(s.system(), opt.newton);
    Eigen::VectorXd x;
    solver::NewtonReport rep;
    ASSERT_NO_THROW(rep = newton.solve(x));
    EXPECT_FALSE(rep.converged);
    EXPECT_EQ(rep.iterations, 2);
    ASSERT_EQ(rep.residual_history.size(), 3u);
    EXPECT_EQ(rep.residual_history[0], 1.0);
    EXPECT_GT(rep.residual_history[2], opt.newton.residual_tol);
    EXPECT_EQ(rep.residual, rep.residual_history.back());
    EXPECT_NE(rep.message.find("did not converge"), std::string::npos) << rep.message;
    for (double r : rep.residual_history) {
      std::ostringstream v;
      v << r;
      EXPECT_NE(rep.message.find(v.str()), std::string::npos) << "missing " << v.str() << " in: " << rep.message;
    }
  }
  study::MagnetostaticStudy s(zg::testing::saturated_washer(2 * mm), opt);
  s.setup();
  bool thrown = false;
  try {
    s.solve();
  } catch (const std::runtime_error& e) {
    thrown = true;
    const std::string what = e.what();
    std::printf("study error: %s\n", what.c_str());
    EXPECT_NE(what.find("did not converge"), std::string::npos) << what;
    const auto& hist = s.result().newton.residual_history;
    EXPECT_FALSE(s.result().newton.converged);
    ASSERT_EQ(hist.size(), 3u);
    for (double r : hist) {
      std::ostringstream v;
      v << r;
      EXPECT_NE(what.find(v.str()), std::string::npos) << "missing " << v.str() << " in: " << what;
    }
  }
  EXPECT_TRUE(thrown) << "a non-converged study must throw std::runtime_error";
}
