// The stiffness-against-amplitude curve (gear/amplitude_curve.hpp) against describing
// functions with closed forms:
//  - a hardening cubic spring F = -k x - c x^3: k_eff(X) = k + 3/4 c X^2;
//  - a sinusoidal gear force F = -A sin(2 pi x / L): k_eff(X) = 2 A J1(2 pi X / L) / X;
//  - with a cogging ripple of period lambda on top, on a grid of lambda / 8 (what the gear
//    analysis solves), and on the positive half only with the odd extension.
// Tolerances: a few times the measured interpolation error of the cubic Hermite pieces.
#include <gtest/gtest.h>

#include <cmath>

#include "gear/amplitude_curve.hpp"

using namespace zg::gear;

namespace {
std::vector<double> grid(double a, double b, double h) {
  std::vector<double> x;
  for (int k = 0; a + k * h <= b + 1e-12; ++k) x.push_back(a + k * h);
  return x;
}
}  // namespace

TEST(AmplitudeCurve, CubicSpring) {
  const double k = 4e4, c = 2e8;  // N/m, N/m^3
  const auto x = grid(-0.03, 0.03, 2.5e-4);
  std::vector<double> F;
  for (double v : x) F.push_back(-k * v - c * v * v * v);
  const std::vector<double> X = {1e-4, 1e-3, 5e-3, 0.02, 0.03};
  const AmplitudeCurve a = amplitude_curve(x, F, 0.0, X, false);
  for (size_t i = 0; i < X.size(); ++i) {
    const double exact = k + 0.75 * c * X[i] * X[i];
    // Measured: 6.7e-5 at X = 0.1 mm (below the 0.25 mm grid spacing), 3e-6 elsewhere.
    EXPECT_NEAR(a.k_effective[i], exact, 2e-4 * exact) << "X = " << X[i];
  }
}

TEST(AmplitudeCurve, SinusoidWithRippleOddHalfGrid) {
  const double A = 700, L = 0.098, lambda = 1.75e-3, a_r = 1.0;  // the prototype's fast stage
  auto force = [&](double v) { return -A * std::sin(2 * M_PI * v / L) - a_r * std::sin(2 * M_PI * v / lambda); };
  const auto x = grid(0.0, 0.0245, lambda / 8);
  std::vector<double> F;
  for (double v : x) F.push_back(force(v));
  const std::vector<double> X = {1e-4, 5e-4, 2e-3, 7e-3, 0.015, 0.024};
  const AmplitudeCurve a = amplitude_curve(x, F, 0.0, X, true);
  double worst = 0;
  for (size_t i = 0; i < X.size(); ++i) {
    const double u = 2 * M_PI * X[i];
    const double exact = 2 * A * std::cyl_bessel_j(1, u / L) / X[i] + 2 * a_r * std::cyl_bessel_j(1, u / lambda) / X[i];
    worst = std::max(worst, std::abs(a.k_effective[i] - exact) / exact);
    std::printf("X %.2f mm: k_eff %.3f N/mm, exact %.3f N/mm\n", X[i] * 1e3, a.k_effective[i] * 1e-3, exact * 1e-3);
    // Measured: 1.7e-3 at X = 0.1 mm (where the ripple's slope is a sixth of k_eff), 1.5e-4
    // at 0.5 mm, below 1e-5 from 2 mm on.
    EXPECT_NEAR(a.k_effective[i], exact, 5e-3 * exact) << "X = " << X[i];
  }
  std::printf("largest relative error %.2e\n", worst);
  EXPECT_THROW(amplitude_curve(x, F, 0.0, {0.03}, true), std::invalid_argument);
}
