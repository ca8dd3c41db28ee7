// The converse problem: the Z-TVA a host needs. For the engine and the prototype's effective mass
// ratio it must give back m_a = 3.3 kg at n = 7, and a k_a tuned to the host (not the 45 N/mm of
// the prototype, which was built for 18 Hz).
#include <gtest/gtest.h>

#include <cmath>

#include "tva/sizing.hpp"
#include "tva_fixtures.hpp"

using namespace zg::tva;

namespace {
HostStructure engine() { return zg::test::engine_host(0.01); }
}  // namespace

TEST(TvaSizing, GearRatioFixed) {
  const HostStructure h = engine();
  const ZtvaSizing s = size_ztva_for_gear_ratio(h, 0.03234, 7);
  EXPECT_NEAR(s.m_a, 3.3, 1e-12);
  EXPECT_NEAR(s.classic_equivalent_mass, 161.7, 1e-9);
  // k_a = m_a (f w_n)^2 with f = 1.01566 and w_n = sqrt(9600) = 97.980 rad/s: 32.68 N/mm.
  EXPECT_NEAR(s.k_a, 3.3 * std::pow(s.tuning.frequency_ratio * std::sqrt(9600.0), 2), 1e-6);
  EXPECT_NEAR(s.k_a, 32.68e3, 0.05e3);
  EXPECT_NEAR(s.k_in, 49 * s.k_a, 1e-6);
  EXPECT_NEAR(s.c_a, 2 * s.tuning.damping_ratio * std::sqrt(s.k_a * s.m_a), 1e-9);
  EXPECT_NEAR(s.absorber_frequency_Hz, s.tuning.frequency_ratio * 15.5939, 1e-3);
  EXPECT_NEAR(s.host_peak, 6.7498, 1e-3);
  // Loads per newton of excitation: the input carries about the whole force near resonance, and
  // the fast stage moves n times the equivalent absorber's motion.
  EXPECT_GT(s.loads.input_force, 0.9);
  EXPECT_LT(s.loads.input_force, 1.1);
  EXPECT_GT(s.loads.fast_displacement, 7 * s.loads.input_displacement);
}

TEST(TvaSizing, FastMassFixedAndTargetPeak) {
  const HostStructure h = engine();
  const ZtvaSizing s = size_ztva_for_fast_mass(h, 0.03234, 3.3);
  EXPECT_NEAR(s.n, 7.0, 1e-12);
  // The effective mass ratio that just reaches the case study's peak is its own mu_e.
  EXPECT_NEAR(mass_ratio_for_peak(h, s.host_peak), 0.03234, 0.03234 * 1e-3);
  EXPECT_THROW(mass_ratio_for_peak(h, 0.5), std::invalid_argument);
  EXPECT_THROW(size_ztva_for_fast_mass(h, 0.03234, 200.0), std::invalid_argument);  // n < 1
}
