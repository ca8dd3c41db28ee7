// The B-H curve: monotone, C1, the right extension past the table, energy = int H dB.
#include <gtest/gtest.h>

#include <cmath>

#include "model/material_library.hpp"
#include "solver/constants.hpp"

using zg::solver::kMu0;

TEST(BHCurve, InterpolatesTableAndExtendsWithSlopeMu0) {
  const auto c = zg::model::shipped_bh_table("aisi1010");
  ASSERT_TRUE(c);
  const auto& B = c->B_table();
  const auto& H = c->H_table();
  for (size_t i = 0; i < B.size(); ++i) EXPECT_NEAR(c->H(B[i]), H[i], 1e-9 * (1 + H[i]));
  // Past the table: H grows by (B - B_last) / mu0 exactly.
  const double bl = B.back(), hl = H.back();
  EXPECT_NEAR(c->H(bl + 0.5), hl + 0.5 / kMu0, 1e-6 * hl);
  EXPECT_NEAR(c->dHdB(bl + 0.1), 1 / kMu0, 1e-9 / kMu0);
}

TEST(BHCurve, MonotoneAndContinuousSlope) {
  const auto c = zg::model::shipped_bh_table("aisi1010");
  double prev = -1;
  for (double b = 0; b < 3.0; b += 1e-3) {
    const double h = c->H(b);
    EXPECT_GT(h, prev);
    EXPECT_GT(c->dHdB(b), 0);
    prev = h;
  }
  // C1 at every table node: one-sided difference quotients agree with dH/dB.
  for (double b : c->B_table()) {
    if (b == 0) continue;
    const double e = 1e-7;
    const double left = (c->H(b) - c->H(b - e)) / e, right = (c->H(b + e) - c->H(b)) / e;
    EXPECT_NEAR(left, right, 1e-3 * std::abs(right) + 1e-3);
  }
}

TEST(BHCurve, EnergyIsIntegralOfH) {
  const auto c = zg::model::shipped_bh_table("aisi1010");
  // Independent: composite Simpson with many panels on the interpolant.
  for (double bend : {0.3, 1.2, 1.9, 2.6}) {
    const int n = 20000;
    double s = 0;
    for (int i = 0; i <= n; ++i) {
      const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      s += w * c->H(bend * i / n);
    }
    s *= bend / n / 3;
    EXPECT_NEAR(c->energy(bend), s, 1e-7 * s);
  }
}

TEST(BHCurve, ReluctivityDerivativeMatchesFiniteDifference) {
  const auto c = zg::model::shipped_bh_table("aisi1010");
  for (double b : {0.1, 0.8, 1.5, 2.0, 2.3, 2.8}) {
    double nu, dnu, nup, dummy, num, dummy2;
    const double b2 = b * b, h = 1e-6 * b2;
    c->reluctivity(b2, nu, dnu);
    c->reluctivity(b2 + h, nup, dummy);
    c->reluctivity(b2 - h, num, dummy2);
    EXPECT_NEAR(dnu, (nup - num) / (2 * h), 1e-5 * std::abs(dnu) + 1e-3);
    EXPECT_NEAR(nu, c->H(b) / b, 1e-12 * nu);
  }
}

TEST(BHCurve, RejectsNonMonotoneTable) {
  EXPECT_THROW(zg::solver::BHCurve({0, 1.0, 0.9, 1.5}, {0, 100, 200, 300}), std::invalid_argument);
  EXPECT_THROW(zg::solver::BHCurve({0, 1.0, 1.2, 1.5}, {0, 100, 90, 300}), std::invalid_argument);
}

// The segment search (bucketed): at the table's nodes and an ulp either side H is the table's
// value, and inside each segment it lies between the segment's ends, on the shipped table and
// on one whose nodes crowd into a few of the buckets.
TEST(BHCurve, NodesAndTheirNeighboursReadTheTable) {
  std::vector<double> Bc{0.0, 0.01, 0.011, 0.0111, 0.5, 0.51, 1.9, 1.95, 1.951, 2.0};
  std::vector<double> Hc{0.0, 10, 11.5, 11.7, 300, 320, 9e3, 2e4, 2.05e4, 5e4};
  const zg::solver::BHCurve crowded(Bc, Hc);
  const auto shipped = zg::model::shipped_bh_table("aisi1010");
  for (const zg::solver::BHCurve* c : {&crowded, &*shipped}) {
    const auto& B = c->B_table();
    const auto& H = c->H_table();
    for (size_t i = 1; i < B.size(); ++i) {
      EXPECT_NEAR(c->H(B[i]), H[i], 1e-12 * H[i]);
      // Within an ulp the cubic moves by its slope times an ulp: 1e-12 of H is far above that.
      EXPECT_NEAR(c->H(std::nextafter(B[i], 0.0)), H[i], 1e-12 * H[i]);
      EXPECT_NEAR(c->H(std::nextafter(B[i], 10.0)), H[i], 1e-12 * H[i]);
      // Inside a segment the monotone interpolant stays between its ends (another
      // segment's cubic, extrapolated, need not).
      for (double t : {0.1, 0.5, 0.9}) {
        const double h = c->H(B[i - 1] + t * (B[i] - B[i - 1]));
        EXPECT_GT(h, H[i - 1]);
        EXPECT_LT(h, H[i]);
      }
    }
  }
}
