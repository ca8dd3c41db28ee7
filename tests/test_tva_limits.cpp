// Issue 4, test 3: limits of the Z-TVA model. n = 1 with the damper moved across the spring is
// the classic TVA; without damping the host stands still at the absorber frequency, and the
// undamped-host fixed points do not move with the absorber damping.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "tva/coupled_response.hpp"
#include "tva/optimum_tuning.hpp"
#include "tva/ztva_alone.hpp"
#include "tva_fixtures.hpp"

using namespace zg::tva;

namespace {
HostStructure engine(double zeta) { return zg::test::engine_host(zeta); }
double rel(std::complex<double> a, std::complex<double> b) { return std::abs(a - b) / std::abs(b); }
}  // namespace

TEST(TvaLimits, UnitGearRatioWithDamperToHostIsTheClassicTva) {
  const HostStructure h = engine(0.01);
  const ZtvaDynamics z{1.0, 161.7, 5.8e6, 6.5e3, DamperReference::virtual_stage};
  const ClassicTva c{161.7, 5.8e6, 6.5e3};
  for (double f = 1; f < 60; f += 0.37) {
    const double w = 2 * M_PI * f;
    const auto a = respond_with_ztva(h, z, w);
    const auto b = respond_with_classic(h, c, w);
    EXPECT_LT(rel(a.x, b.x), 1e-12) << f;
    EXPECT_LT(rel(a.x_a, b.x_a), 1e-12) << f;
    EXPECT_LT(rel(a.transmitted, b.transmitted), 1e-12) << f;
    EXPECT_LT(rel(a.absorber_force, b.absorber_force), 1e-12) << f;
  }
}

TEST(TvaLimits, ReflectedMassStiffnessAndGroundedDamperGiveTheSameHostResponse) {
  // y = x_a / n: a Z-TVA and a grounded-damper absorber of n^2 m_a, n^2 k_a, n^2 c_a move the
  // host identically, whatever n (eq. 16).
  const HostStructure h = engine(0.01);
  const ZtvaDynamics z7{7, 3.3, 45e3, 0.18 * 2 * std::sqrt(45e3 * 3.3), DamperReference::stator};
  const ZtvaDynamics z1{1, 49 * 3.3, 49 * 45e3, 49 * z7.c_a, DamperReference::stator};
  for (double f = 1; f < 60; f += 0.37) {
    const double w = 2 * M_PI * f;
    EXPECT_LT(rel(respond_with_ztva(h, z7, w).x, respond_with_ztva(h, z1, w).x), 1e-12);
    EXPECT_LT(rel(respond_with_ztva(h, z7, w).x_a, 7.0 * respond_with_ztva(h, z1, w).x_a), 1e-12);
  }
}

TEST(TvaLimits, UndampedAbsorberStopsTheHostAtItsOwnFrequency) {
  const HostStructure h = engine(0.0);
  const ZtvaDynamics z{7, 3.3, 45e3, 0.0, DamperReference::stator};
  const double w_a = std::sqrt(45e3 / 3.3);  // 18.585 Hz
  EXPECT_LT(std::abs(respond_with_ztva(h, z, w_a).x) * h.k, 1e-9);
  EXPECT_LT(std::abs(respond_with_classic(h, classic_equivalent(z), w_a).x) * h.k, 1e-9);
  // ...and the absorber then carries the whole force: n^2 k_a (x - y) = -F at the host.
  EXPECT_NEAR(std::abs(respond_with_ztva(h, z, w_a).absorber_force), 1.0, 1e-9);
  // Forced input without damping: X_a / (n X) = 1 / (1 - r^2); r = 0.5 gives 4/3.
  EXPECT_NEAR(respond_to_forced_input(z, 0.5 * w_a).displacement_ratio.real(), 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(respond_to_forced_input(z, 0.5 * w_a).displacement_ratio.imag(), 0.0, 1e-12);
}

TEST(TvaLimits, FixedPointsDoNotDependOnAbsorberDamping) {
  const HostStructure h = engine(0.0);
  const double mu = 0.03234, f = 1.02;
  for (const bool grounded : {false, true}) {
    const auto g = grounded ? grounded_fixed_points(mu, f) : classic_fixed_points(mu, f);
    for (double gp : g) {
      auto gain = [&](double zeta) {
        const double w = gp * h.omega_n();
        return grounded ? std::abs(respond_with_ztva(h, tune_ztva(h, 7, mu * h.m / 49, {f, zeta}), w).x) * h.k
                        : std::abs(respond_with_classic(h, tune_classic(h, mu * h.m, {f, zeta}), w).x) * h.k;
      };
      const double u = gp * gp;
      // Heights with the absorber locked: to the ground (grounded) or to the host (classic).
      const double locked = grounded ? 1 / std::abs(1 + mu * f * f - u) : 1 / std::abs(1 - (1 + mu) * u);
      for (double zeta : {0.01, 0.1, 0.5, 5.0}) EXPECT_NEAR(gain(zeta), locked, 1e-9 * locked);
    }
  }
}
