// Stiffnesses from direct force solves (gear/local_stiffness.hpp), against closed forms for
// a force with a gearing harmonic and a short cogging ripple, the prototype fast stage's
// shape: F(x) = -a sin(k1 x) - b sin(k2 x), k1 = 2 pi / 98 mm, k2 = 2 pi / 1.75 mm, b = a / 250.
//   describing function: k_eff(X) = 2 a J1(k1 X) / X + 2 b J1(k2 X) / X  (each term's first
//   Fourier coefficient along X sin t); local: a k1 + b k2.
// The trapezoid rule in t converges spectrally once M > 2 k2 X (the ripple's phase excursion):
// asserted to 1e-9 relative with its measured change within tol, and the doubling stopping
// as soon as the change is within tol. The five-point stencil's error is
// (k delta)^4 / 30 of each term: asserted within 1.2 x that bound.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "gear/local_stiffness.hpp"

namespace {
constexpr double a = 250.0, b = 1.0;
const double k1 = 2 * M_PI / 0.098, k2 = 2 * M_PI / 1.75e-3;
double force(double x) { return -a * std::sin(k1 * x) - b * std::sin(k2 * x); }
double keff_exact(double X) {
  return 2 * a * std::cyl_bessel_j(1.0, k1 * X) / X + 2 * b * std::cyl_bessel_j(1.0, k2 * X) / X;
}
}  // namespace

TEST(LocalStiffness, DescribingFunctionByQuadratureMatchesBessel) {
  int calls = 0;
  const zg::gear::ForceAt F = [&](double x) {
    ++calls;
    return force(x);
  };
  const double X = 7e-3;  // k2 X = 25: M must exceed ~50 before the ripple is resolved
  const auto d = zg::gear::describing_stiffness_by_solves(F, 0.0, X, 32, 1e-6, 3);
  ASSERT_TRUE(d.converged);
  EXPECT_NEAR(d.k, keff_exact(X), 1e-9 * keff_exact(X));
  EXPECT_EQ(d.solves, d.points / 2);  // t and pi - t share a solve; sin t = 0 needs none
  EXPECT_EQ(calls, d.solves);
  EXPECT_GE(d.points, 64);
  // Under-resolved (m0 = 16, no doubling): not converged, and says so.
  const auto c = zg::gear::describing_stiffness_by_solves(force, 0.0, X, 16, 1e-6, 0);
  EXPECT_FALSE(c.converged);
  EXPECT_GT(c.change, 1e-6);
}

TEST(LocalStiffness, SmoothForceConvergesWithoutDoubling) {
  const auto s = [](double x) { return -a * std::sin(k1 * x); };
  for (double X : {1e-3, 7e-3, 20e-3}) {
    const auto d = zg::gear::describing_stiffness_by_solves(s, 0.0, X, 32, 1e-9, 2);
    EXPECT_TRUE(d.converged) << X;
    EXPECT_EQ(d.points, 32) << X;
    const double exact = 2 * a * std::cyl_bessel_j(1.0, k1 * X) / X;
    EXPECT_NEAR(d.k, exact, 1e-12 * exact) << X;
  }
}

TEST(LocalStiffness, FivePointStencilErrorIsFourthOrder) {
  const double exact = a * k1 + b * k2;
  for (double delta : {0.14e-3, 0.07e-3}) {
    const auto s = zg::gear::local_stiffness(force, 0.0, delta);
    const double bound = (a * k1 * std::pow(k1 * delta, 4) + b * k2 * std::pow(k2 * delta, 4)) / 30;
    EXPECT_LE(std::abs(s.k - exact), 1.2 * bound) << delta;
    EXPECT_GE(s.uncertainty, std::abs(s.k - exact)) << delta;  // the central difference is worse
    EXPECT_EQ(s.solves, 4);
  }
}

// The staggered four-point stencil (points S apart, at x -+ S/2 and -+ 3S/2): its error is
// (3/640) (k S)^4 of each term, asserted within 1.2 x that bound; exact for a quartic.
TEST(LocalStiffness, StaggeredStencilErrorIsFourthOrder) {
  const double exact = a * k1 + b * k2;
  for (double S : {0.19e-3, 0.096e-3}) {
    const auto s = zg::gear::local_stiffness_staggered(force, 0.0, S);
    const double bound = 3.0 / 640 * (a * k1 * std::pow(k1 * S, 4) + b * k2 * std::pow(k2 * S, 4));
    std::printf("S %.3f mm: k %.6f, exact %.6f N/m, error %.2e (bound %.2e)\n", S * 1e3, s.k, exact,
                std::abs(s.k - exact), bound);
    EXPECT_LE(std::abs(s.k - exact), 1.2 * bound) << S;
    EXPECT_GE(s.uncertainty, std::abs(s.k - exact)) << S;
    EXPECT_EQ(s.solves, 4);
  }
  const auto quartic = [](double x) { return 3 - 2 * x + 5 * x * x - 7 * x * x * x + 11 * x * x * x * x; };
  const auto q = zg::gear::local_stiffness_staggered(quartic, 0.3, 0.05);
  const double dq = -(-2 + 10 * 0.3 - 21 * 0.09 + 44 * 0.027);
  EXPECT_NEAR(q.k, dq, 1e-12 * std::abs(dq));
}

// The control variate of k_a effective (gear_analysis_effective.cpp): the quadrature of a force
// known on a cheap mesh, converged on many points, plus that of the small difference from the
// expensive one on a quarter of the points. Here the "cheap" force is the closed form's off
// by 1 % and a spurious 0.3 N harmonic: the difference's 16-point rule, which cannot resolve
// the ripple (k2 X = 25), errs by 1 % of what the 16-point rule errs on the force itself,
// and its change is measured against the whole figure (`scale`), not against the small
// difference.
TEST(LocalStiffness, ControlVariateErrsByTheDifferencesShareOfTheFewPointRule) {
  const double X = 7e-3, eps = 0.01;
  const auto cheap = [&](double x) { return (1 - eps) * force(x) - 0.3 * std::sin(k1 * x); };
  const auto diff = [&](double x) { return force(x) - cheap(x); };
  const auto dc = zg::gear::describing_stiffness_by_solves(cheap, 0.0, X, 64, 1e-12, 3);
  ASSERT_TRUE(dc.converged);
  const auto dd = zg::gear::describing_stiffness_by_solves(diff, 0.0, X, 16, 1.0, 0, std::abs(dc.k));
  const auto plain16 = zg::gear::describing_stiffness_by_solves(force, 0.0, X, 16, 1.0, 0);
  const double exact = keff_exact(X), error16 = std::abs(plain16.k - exact);
  std::printf("k_eff exact %.6f N/m; 16 points %.6f (error %.2e); control variate %.6f (error %.2e)\n", exact,
              plain16.k, error16, dc.k + dd.k, std::abs(dc.k + dd.k - exact));
  ASSERT_GT(error16, 1e-3 * exact);  // the ripple is not resolved by 16 points
  EXPECT_LE(std::abs(dc.k + dd.k - exact), 1.05 * eps * error16 + 1e-9 * exact);
  const auto dd8 = zg::gear::describing_stiffness_by_solves(diff, 0.0, X, 8, 1.0, 0);
  EXPECT_NEAR(dd.change, std::abs(dd.k - dd8.k) / std::abs(dc.k), 1e-12);
  EXPECT_EQ(dd.solves, 8);
}
