// Issue 4, test 4: the transmitted force. The library computes F_T = F - m x'' - m_a x_a''
// (momentum balance); here it is rebuilt from the forces that actually reach the ground: the
// mount k x + c x', the stator's reaction (n - 1) F_fast and the eddy damper c_a x_a'. The
// response itself is checked against the equations of motion.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "tva/coupled_response.hpp"
#include "tva_fixtures.hpp"

using namespace zg::tva;
using cd = std::complex<double>;

namespace {
HostStructure engine() { return zg::test::engine_host(0.01); }
}  // namespace

TEST(TvaMomentum, ZtvaTransmittedForceIsTheSumOfGroundForces) {
  const HostStructure h = engine();
  for (const ZtvaDynamics& z : {ZtvaDynamics{7, 3.3, 45e3, 0.18 * 2 * std::sqrt(45e3 * 3.3), DamperReference::stator},
                                ZtvaDynamics{7, 3.3, 32.7e3, 84.0, DamperReference::stator},
                                ZtvaDynamics{3.5, 13.2, 30e3, 120.0, DamperReference::stator}}) {
    for (double f = 0.5; f < 80; f += 0.25) {
      const double w = 2 * M_PI * f;
      const cd jw(0, w);
      const auto r = respond_with_ztva(h, z, w);
      // Equations of motion, residuals per newton of force.
      const cd host_eq = (h.k - h.m * w * w + jw * h.c()) * r.x + z.n * z.k_a * (z.n * r.x - r.x_a);
      const cd fast_eq = (z.k_a - z.m_a * w * w + jw * z.c_a) * r.x_a - z.k_a * z.n * r.x;
      EXPECT_LT(std::abs(host_eq - 1.0), 1e-10) << f;
      EXPECT_LT(std::abs(fast_eq) * (1 / (z.k_a * std::abs(r.x_a) + 1e-300)), 1e-9) << f;
      // Ground forces: mount, stator reaction of the gear, damper to the stator.
      const cd fast_force = z.k_a * (z.n * r.x - r.x_a);
      const cd ground = (h.k + jw * h.c()) * r.x + (z.n - 1) * fast_force + jw * z.c_a * r.x_a;
      EXPECT_LT(std::abs(r.transmitted - ground), 1e-10 * std::max(1.0, std::abs(ground))) << f;
    }
  }
}

TEST(TvaMomentum, ClassicTransmittedForceIsTheMountForce) {
  // The classic absorber touches only the host: all force reaches the ground through k and c.
  const HostStructure h = engine();
  const ClassicTva c{161.7, 5.8e6, 6.5e3};
  for (double f = 0.5; f < 80; f += 0.25) {
    const double w = 2 * M_PI * f;
    const auto r = respond_with_classic(h, c, w);
    const cd mount = cd(h.k, w * h.c()) * r.x;
    EXPECT_LT(std::abs(r.transmitted - mount), 1e-10 * std::max(1.0, std::abs(mount))) << f;
  }
}

TEST(TvaMomentum, WithoutAbsorberTransmissibilityIsTheTextbookOne) {
  // |F_T / F| = sqrt(1 + (2 zeta g)^2) / sqrt((1 - g^2)^2 + (2 zeta g)^2).
  const HostStructure h = engine();
  for (double g : {0.3, 0.9, 1.0, 1.1, 2.5}) {
    const double expected = std::sqrt(1 + std::pow(2 * h.zeta * g, 2)) /
                            std::sqrt(std::pow(1 - g * g, 2) + std::pow(2 * h.zeta * g, 2));
    EXPECT_NEAR(std::abs(respond_without_absorber(h, g * h.omega_n()).transmitted), expected, 1e-10 * expected);
  }
}
