// Issue 4, test 2: the numeric minimax optimum (NLopt) meets the equal-peak condition when the
// host has no structural damping, for both absorbers; with the host's 1 % damping it beats the
// closed forms, which assume an undamped host.
#include <gtest/gtest.h>

#include <cmath>

#include "tva/optimum_tuning.hpp"
#include "tva_fixtures.hpp"

using namespace zg::tva;

namespace {
HostStructure engine(double zeta) { return zg::test::engine_host(zeta); }

void expect_two_equal_peaks(const NumericOptimum& o, double tolerance) {
  ASSERT_EQ(o.peaks.size(), 2u) << "an equal-peak optimum has exactly two maxima";
  EXPECT_FALSE(o.peaks[0].at_boundary);
  EXPECT_FALSE(o.peaks[1].at_boundary);
  EXPECT_NEAR(o.peaks[0].value / o.peaks[1].value, 1.0, tolerance);
  EXPECT_LT(o.peaks[0].x, o.tuning.frequency_ratio);
  EXPECT_GT(o.peaks[1].x, o.tuning.frequency_ratio);
}
}  // namespace

TEST(TvaEqualPeak, ClassicNumericOptimumUndampedHost) {
  const HostStructure h = engine(0.0);
  const double mu = 161.7 / h.m;
  const NumericOptimum o = optimise_classic(h, 161.7);
  expect_two_equal_peaks(o, 0.005);  // the 0.5 %
  expect_two_equal_peaks(o, 1e-5);   // what it actually reaches
  // The curve always passes through the fixed points, so no tuning gets below their common
  // height at f = 1/(1+mu): 1 / |1 - (1+mu) u_P| = sqrt(1 + 2/mu) = 7.9274 (Den Hartog).
  EXPECT_GE(o.peak, std::sqrt(1 + 2 / mu) * (1 - 1e-9));
  EXPECT_NEAR(o.peak, std::sqrt(1 + 2 / mu), 0.001 * o.peak);
  EXPECT_NEAR(o.tuning.frequency_ratio, den_hartog_tuning(mu).frequency_ratio, 1e-3);
  EXPECT_NEAR(o.tuning.damping_ratio, den_hartog_tuning(mu).damping_ratio, 2e-3);
}

TEST(TvaEqualPeak, ZtvaNumericOptimumUndampedHost) {
  const HostStructure h = engine(0.0);
  const NumericOptimum o = optimise_ztva(h, 7, 3.3);
  expect_two_equal_peaks(o, 0.005);
  expect_two_equal_peaks(o, 1e-5);
  // Fixed-point height at f^2 = 1/(1-mu): 1/|S| with S = 1 + mu f^2 - u_P, u_P the smaller root
  // of u^2 - (1 + (1+mu) f^2) u + f^2 + mu f^4 / 2 = 0 (derived independently in the source).
  const double mu = 49 * 3.3 / 5000, f2 = 1 / (1 - mu);
  const double b = 1 + (1 + mu) * f2, c = f2 + mu * f2 * f2 / 2;
  const double u = (b - std::sqrt(b * b - 4 * c)) / 2;
  const double height = 1 / std::abs(1 + mu * f2 - u);  // 7.6097
  EXPECT_GE(o.peak, height * (1 - 1e-9));
  // The exact minimax peak (7.6434) is 0.44 % above it: the fixed-point method is a looser
  // approximation for the grounded damper than for Den Hartog's absorber (0.05 %).
  EXPECT_NEAR(o.peak, height, 0.005 * o.peak);
  EXPECT_NEAR(o.peak, 7.6434, 1e-3);
  // The exact optimum damping is about 1.5 % above the fixed-point formula's 0.1110.
  EXPECT_NEAR(o.tuning.frequency_ratio, grounded_damper_tuning(mu).frequency_ratio, 1e-3);
  EXPECT_NEAR(o.tuning.damping_ratio, grounded_damper_tuning(mu).damping_ratio, 3e-3);
}

TEST(TvaEqualPeak, StructuralDampingIncludedBeatsClosedForms) {
  const HostStructure h = engine(0.01);
  const double mu = 161.7 / h.m;
  const NumericOptimum c = optimise_classic(h, 161.7);
  const NumericOptimum z = optimise_ztva(h, 7, 3.3);
  const MinimaxOptions o;
  auto peak_at = [&](const TunedResponse& r, const Tuning& t) {
    return highest_peak([&](double g) { return r(g, t); }, o.scan).value;
  };
  EXPECT_LE(c.peak, peak_at(classic_host_response(h, 161.7), den_hartog_tuning(mu)) + 1e-12);
  EXPECT_LE(z.peak, peak_at(ztva_host_response(h, 7, 3.3), grounded_damper_tuning(mu)) + 1e-12);
  expect_two_equal_peaks(c, 0.005);
  expect_two_equal_peaks(z, 0.005);
  // Values found (and cross-checked by a nested golden-section search outside this code):
  // classic 6.9861 at f = 0.9661, zeta = 0.1101; Z-TVA 6.7498 at f = 1.0157, zeta = 0.1146.
  EXPECT_NEAR(c.peak, 6.9861, 1e-3);
  EXPECT_NEAR(z.peak, 6.7498, 1e-3);
}
