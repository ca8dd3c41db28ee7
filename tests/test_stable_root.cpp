// Where a released stage settles (gear/gear_equilibrium.hpp stable_root), against a force
// with a known stable zero: F(x) = -F0 tanh((x - x*) / w), slope -F0 / w there.
// Given a stiffness k larger than the true one (the prototype's displacement ratio: the cell's
// k_a against a shallower slope with the input held at its stroke's end), steps of F / k
// approach x* from one side at the linear rate 1 - k_true / k, so reaching xtol from x0
// takes ln(|x0 - x*| / xtol) / ln(1 / (1 - k_true / k)) solves; the secant steps that take
// over after the second solve converge superlinearly: asserted at most half that count, the
// zero within xtol. Given a k too small, the first step overshoots and regula falsi in the
// bracket finds it to the same tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "gear/gear_equilibrium.hpp"

namespace {
constexpr double F0 = 300.0, w = 2e-3, x_star = 1.234e-3;
double force(double x) { return -F0 * std::tanh((x - x_star) / w); }
// stable_root on that force from x0 with stiffness k, to 1e-8 m; counts the solves.
double settle(double x0, double k, int& solves, bool& ok) {
  solves = 0;
  return zg::gear::stable_root(
      [&](double s) {
        ++solves;
        return force(s);
      },
      x0, k, 10 * w, 1e-12 * F0, 1e-8, ok);
}
}  // namespace

TEST(StableRoot, SecantStepsApproachFromOneSideSuperlinearly) {
  const double k_true = F0 / w, k = 2.4 * k_true, x0 = x_star - 0.3 * w, xtol = 1e-8;
  int solves = 0;
  bool ok = false;
  const double x = settle(x0, k, solves, ok);
  const double linear = std::log(std::abs(x0 - x_star) / xtol) / std::log(1 / (1 - k_true / k));
  std::printf("%d solves (steps of F/k alone: %.1f), |x - x*| = %.2e m\n", solves, linear, std::abs(x - x_star));
  EXPECT_TRUE(ok);
  EXPECT_LT(std::abs(x - x_star), xtol);
  EXPECT_LE(solves, linear / 2);
}

TEST(StableRoot, AStepPastTheZeroIsBracketedAndRefined) {
  const double k_true = F0 / w, xtol = 1e-8;
  int solves = 0;
  bool ok = false;
  const double x = settle(x_star + 0.2 * w, 0.4 * k_true, solves, ok);
  std::printf("%d solves, |x - x*| = %.2e m\n", solves, std::abs(x - x_star));
  EXPECT_TRUE(ok);
  EXPECT_LT(std::abs(x - x_star), xtol);
}
