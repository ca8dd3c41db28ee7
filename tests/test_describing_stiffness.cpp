// The effective (first-harmonic) stiffness of a periodic force curve, against the closed
// form for a pure sinusoid: F = -A sin(k x) gives k_eff(X) = 2 A J1(k X) / X, which tends to
// the local stiffness A k as X -> 0.
#include <gtest/gtest.h>

#include <cmath>

#include "gear/gear_analysis.hpp"

TEST(DescribingStiffness, SinusoidMatchesBesselClosedForm) {
  const double A = 1000, lambda = 0.098, k = 2 * M_PI / lambda;
  zg::gear::ForceCurve c;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const double x = lambda * i / n;
    c.shift.push_back(x);
    c.force.push_back(-A * std::sin(k * x));
  }
  for (double X : {1e-4, 2e-3, 7e-3, 20e-3}) {
    const double exact = 2 * A * std::cyl_bessel_j(1.0, k * X) / X;
    EXPECT_NEAR(zg::gear::describing_stiffness(c, lambda, 0.0, X), exact, 1e-4 * A * k) << X;
  }
  // Small amplitude: the local stiffness.
  EXPECT_NEAR(zg::gear::describing_stiffness(c, lambda, 0.0, 1e-5), A * k, 1e-4 * A * k);
}
