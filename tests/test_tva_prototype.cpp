// Issue 4, test 5: the identities between the prototype's measured figures (Table 2, section 4),
// read from the shipped designs/ztva-prototype-absorber.yaml, and its forced-input response
// (eqs. 7-15, the paper's Figs. 15 and 17).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tva/peak_search.hpp"
#include "tva/tva_study.hpp"
#include "tva/ztva_alone.hpp"
#include "tva/ztva_parameters.hpp"

using namespace zg::tva;

namespace {
ZtvaParameters prototype() {
  return read_ztva_parameters(std::string(ZGEAR_SOURCE_DIR) + "/designs/ztva-prototype-absorber.yaml");
}
}  // namespace

TEST(TvaPrototype, ShippedFileHoldsThePublishedFigures) {
  const ZtvaParameters p = prototype();
  EXPECT_DOUBLE_EQ(p.n, 7);
  EXPECT_NEAR(p.k_a, 45e3, 1e-9);
  EXPECT_NEAR(p.m_a, 3.3, 1e-12);
  EXPECT_NEAR(p.zeta, 0.18, 1e-12);
  EXPECT_NEAR(p.total_mass(), 9.3, 1e-12);
  EXPECT_NEAR(p.structural_mass, 6.0, 1e-12);
  EXPECT_NEAR(p.classic_equivalent_mass(), 161.7, 1e-9);
  EXPECT_NEAR(*p.stall_force_at_temperature(), 4670, 1e-9);
  EXPECT_NEAR(*p.envelope.outer_diameter, 0.082, 1e-12);
  EXPECT_NEAR(*p.fast_stroke_limit(), 0.035, 1e-12);  // assumed n x 5 mm, see the file
}

TEST(TvaPrototype, GearRatioFromStiffnesses) {
  // Eq. 24: k_in = n^2 k_a. 6.8^2 x 45 = 2080.8 N/mm against the measured 2080 +- 10.
  ZtvaParameters p = prototype();
  p.n = 6.8;
  EXPECT_NEAR(p.input_stiffness_from_gear(), 2080.8e3, 1e-6);
  EXPECT_NEAR(p.input_stiffness_from_gear() / *p.k_in, 1.0, 0.001);
  // Inverted: sqrt(2080 / 45) = 6.7987, the paper's 6.8.
  EXPECT_NEAR(gear_ratio_from_stiffnesses(*p.k_in, p.k_a), 6.7987, 1e-4);
  // The design n = 7 would give 2205 N/mm, 6 % above the measurement.
  EXPECT_NEAR(prototype().input_stiffness_from_gear(), 2205e3, 1e-6);
}

TEST(TvaPrototype, NaturalFrequencies) {
  // sqrt(45000 / 3.3) / 2 pi = 116.775 / 6.28319 = 18.585 Hz.
  EXPECT_NEAR(natural_frequency_Hz(45e3, 3.3), 18.585, 1e-3);
  EXPECT_NEAR(prototype().natural_frequency_Hz(), 18.585, 1e-3);
  // Eq. 25: 17.5 / sqrt(1 - 0.18^2) = 17.5 / 0.983667 = 17.790 Hz, the paper's "18 +- 1 Hz".
  EXPECT_NEAR(undamped_from_damped_frequency(17.5, 0.18), 17.790, 1e-3);
  EXPECT_NEAR(undamped_from_damped_frequency(17.5, 0.18), 18.0, 1.0);
}

TEST(TvaPrototype, ForcedInputResponseFig15AndFig17) {
  const ZtvaParameters p = prototype();
  const ZtvaDynamics z = dynamics_of(p);
  const double fa = p.natural_frequency_Hz();
  // |X_a / (n X)| peaks at 1 / (2 zeta sqrt(1 - zeta^2)) = 1 / (0.36 x 0.983667) = 2.82391,
  // at f_a sqrt(1 - 2 zeta^2) = 18.585 x 0.967058 = 17.973 Hz.
  const Peak pk = highest_peak(
      [&](double f) { return std::abs(respond_to_forced_input(z, 2 * M_PI * f).displacement_ratio); },
      PeakScan{1, 50, 4001, 1e-12});
  EXPECT_NEAR(pk.value, 2.82391, 1e-5);
  EXPECT_NEAR(pk.x, 17.973, 1e-3);
  EXPECT_NEAR(pk.x, displacement_peak_frequency(fa, 0.18), 1e-6);
  // Eq. 14 at r = 1 and 0.7 mm: n^2 k_a X sqrt(1 + 4 zeta^2) / (2 zeta)
  //   = 2205e3 x 0.7e-3 x 1.062826 / 0.36 = 4556.9 N; eq. 15 adds the Coulomb force.
  const double w_a = 2 * M_PI * fa;
  EXPECT_NEAR(input_force_amplitude_with_friction(z, w_a, 0.7e-3, 0.0), 4556.9, 0.1);
  EXPECT_NEAR(input_force_amplitude_with_friction(z, w_a, 0.7e-3, 150.0), 4706.9, 0.1);
  // Far above resonance the fast stage stands still and the input feels n^2 k_a X = 1543.5 N.
  EXPECT_NEAR(input_force_amplitude_with_friction(z, 100 * w_a, 0.7e-3, 0.0), 1543.5, 1.0);
  // The input force equals n times the fast-stage force (ideal gear, eq. 13).
  const auto r = respond_to_forced_input(z, 0.8 * w_a);
  EXPECT_LT(std::abs(r.input_force - 7.0 * r.fast_stage_force), 1e-9 * std::abs(r.input_force));
}
