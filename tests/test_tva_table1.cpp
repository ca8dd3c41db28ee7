// Issue 4, test 1: the paper's Table 1 (classic TVA and Z-TVA for the 5000 kg engine), and the
// closed-form optima rebuilt numerically from the fixed-point construction they rest on.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "tva/coupled_response.hpp"
#include "tva/optimum_tuning.hpp"

using namespace zg::tva;

namespace {

HostStructure undamped_engine() {
  HostStructure h;
  h.m = 5000;
  h.k = 4.8e7;
  h.zeta = 0;
  return h;
}

// |X k/F| of the undamped host with an absorber of mass ratio mu, tuned (f, zeta).
double host_gain(bool grounded, double mu, double g, double f, double zeta) {
  const HostStructure h = undamped_engine();
  const double w = g * h.omega_n();
  if (grounded) return std::abs(respond_with_ztva(h, tune_ztva(h, 1.0, mu * h.m, {f, zeta}), w).x) * h.k;
  return std::abs(respond_with_classic(h, tune_classic(h, mu * h.m, {f, zeta}), w).x) * h.k;
}

double bisect(const std::function<double(double)>& fn, double a, double b) {
  double fa = fn(a);
  for (int i = 0; i < 200 && b - a > 1e-14; ++i) {
    const double m = 0.5 * (a + b), fm = fn(m);
    if ((fm > 0) == (fa > 0)) { a = m; fa = fm; } else { b = m; }
  }
  return 0.5 * (a + b);
}

// Fixed-point method done numerically, without the closed forms: find where two curves of very
// different damping cross (the fixed points), then at each the damping that makes the curve
// horizontal there; the optimum zeta^2 is the mean of the two.
double fixed_point_damping(bool grounded, double mu, double f, double lo, double mid, double hi) {
  auto crossing = [&](double g) { return host_gain(grounded, mu, g, f, 0.02) - host_gain(grounded, mu, g, f, 2.0); };
  double mean_z2 = 0;
  for (auto [a, b] : {std::pair{lo, mid}, std::pair{mid, hi}}) {
    const double gp = bisect(crossing, a, b);
    auto slope = [&](double z) {
      const double d = 1e-6;
      return host_gain(grounded, mu, gp + d, f, z) - host_gain(grounded, mu, gp - d, f, z);
    };
    const double z = bisect(slope, 0.01, 0.5);
    mean_z2 += z * z / 2;
  }
  return std::sqrt(mean_z2);
}

}  // namespace

TEST(TvaTable1, MassRatiosAndGearRatio) {
  const double m = 5000, m_a = 3.3, n = 7;
  EXPECT_NEAR(m_a / m, 0.00066, 1e-12);            // Table 1: mu of the Z-TVA
  EXPECT_NEAR(n * n * m_a, 161.7, 1e-9);           // classic TVA inertial mass, Table 1
  EXPECT_NEAR(n * n * m_a / m, 0.032, 5e-4);       // Table 1 prints 0.032 (exact: 0.03234)
  EXPECT_NEAR(n * n * m_a / m, 0.03234, 1e-12);
}

TEST(TvaTable1, ClassicDenHartogClosedForm) {
  const double mu = 161.7 / 5000;  // 0.03234
  const Tuning t = den_hartog_tuning(mu);
  // 1 / 1.03234 = 0.968673 (hand value); Table 1: 0.969.
  EXPECT_NEAR(t.frequency_ratio, 0.969, 5e-4);
  EXPECT_NEAR(t.frequency_ratio, 0.968673, 1e-6);
  // Own-frequency zeta = sqrt(3 * 0.03234 / (8 * 1.03234)) = 0.108386; Table 1 prints 0.11.
  EXPECT_NEAR(t.damping_ratio, 0.11, 5e-3);
  EXPECT_NEAR(t.damping_ratio, 0.108386, 1e-6);
  // Den Hartog's host-referred form sqrt(3 mu / (8 (1+mu)^3)) = 0.104991 = own zeta x f.
  EXPECT_NEAR(den_hartog_host_referenced_damping(mu), 0.104991, 1e-6);
  EXPECT_NEAR(den_hartog_host_referenced_damping(mu), t.damping_ratio * t.frequency_ratio, 1e-12);
}

TEST(TvaTable1, ZtvaGroundedDamperClosedForm) {
  // With the rounded mu_e = 0.032 of Table 1: f = 1/sqrt(0.968) = 1.016395 -> 1.016.
  EXPECT_NEAR(grounded_damper_tuning(0.032).frequency_ratio, 1.016, 5e-4);
  EXPECT_NEAR(grounded_damper_tuning(0.032).damping_ratio, 0.110432, 1e-6);
  // With the exact mu_e = 49 * 3.3 / 5000 = 0.03234: f = 1.016573 (rounds to 1.017, the table's
  // 1.016 used the rounded ratio) and zeta = sqrt(0.09702 / 7.87064) = 0.111026 -> Table's 0.111.
  const Tuning t = grounded_damper_tuning(0.03234);
  EXPECT_NEAR(t.frequency_ratio, 1.016573, 1e-6);
  EXPECT_NEAR(t.frequency_ratio, 1.016, 1e-3);
  EXPECT_NEAR(t.damping_ratio, 0.111, 5e-4);
  EXPECT_NEAR(t.damping_ratio, 0.111026, 1e-6);
}

TEST(TvaTable1, ClosedFormsRebuiltFromFixedPoints) {
  for (double mu : {0.01, 0.03234, 0.1}) {
    const Tuning dh = den_hartog_tuning(mu);
    const Tuning gr = grounded_damper_tuning(mu);
    // Equal fixed-point heights at the closed-form f (the defining property of f_opt).
    const auto pc = classic_fixed_points(mu, dh.frequency_ratio);
    EXPECT_NEAR(host_gain(false, mu, pc[0], dh.frequency_ratio, 0.1),
                host_gain(false, mu, pc[1], dh.frequency_ratio, 0.1), 1e-9 * (1 + 2 / mu));
    const auto pg = grounded_fixed_points(mu, gr.frequency_ratio);
    EXPECT_NEAR(host_gain(true, mu, pg[0], gr.frequency_ratio, 0.1),
                host_gain(true, mu, pg[1], gr.frequency_ratio, 0.1), 1e-9 * (1 + 2 / mu));
    // The damping: numerically rebuilt zeta agrees with the closed forms to 1e-5.
    EXPECT_NEAR(fixed_point_damping(false, mu, dh.frequency_ratio, 0.5, dh.frequency_ratio, 1.6),
                dh.damping_ratio, 1e-5)
        << "mu = " << mu;
    EXPECT_NEAR(fixed_point_damping(true, mu, gr.frequency_ratio, 0.5, gr.frequency_ratio, 1.6),
                gr.damping_ratio, 1e-5)
        << "mu = " << mu;
  }
}
