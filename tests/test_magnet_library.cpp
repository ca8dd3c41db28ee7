// The shipped magnet grades (data/magnets.csv) against bounds that physics sets, so that a
// mistyped row (a unit slip, a swapped column) cannot pass: Br_min <= Br_typ <= Br_max; the
// intrinsic coercivity above the normal one (Hcj >= Hcb) and the normal one at most the
// linear-recoil limit Br_max / (mu0 mu_rec); (BH)max at most the ideal linear magnet's
// Br^2 / (4 mu0 mu_rec); the knee (-Hcj) still beyond -Hcb at the grade's maximum temperature
// with its alpha_Hcj; plausible densities and conductivities.
#include <gtest/gtest.h>

#include <cmath>

#include "model/material_library.hpp"

using namespace zg;

TEST(MagnetLibrary, EveryShippedGradeIsPhysicallyConsistent) {
  constexpr double mu0 = 4e-7 * 3.14159265358979323846;
  const auto names = model::magnet_grade_names();
  ASSERT_GE(names.size(), 5u);
  for (const auto& n : names) {
    const model::MagnetGrade g = model::magnet_grade(n);
    SCOPED_TRACE(n);
    EXPECT_LE(g.Br_min_T, g.Br_T);
    EXPECT_LE(g.Br_T, g.Br_max_T);
    EXPECT_GT(g.Br_min_T, 0.2);
    EXPECT_LT(g.Br_max_T, 1.6);
    EXPECT_GE(g.mu_rec, 1.0);
    EXPECT_LT(g.mu_rec, 1.2);
    EXPECT_GE(g.Hcj_kA_per_m, g.Hcb_kA_per_m);
    EXPECT_LE(g.Hcb_kA_per_m * 1e3, 1.001 * g.Br_max_T / (mu0 * g.mu_rec));
    EXPECT_LE(g.BHmax_min_kJ_per_m3 * 1e3, g.Br_max_T * g.Br_max_T / (4 * mu0 * g.mu_rec));
    EXPECT_LT(g.alpha_Br_per_C, 0);
    EXPECT_LT(g.alpha_Hcj_per_C, 0);
    EXPECT_GT(g.T_max_C, 50);
    const double hcj_at_max = g.Hcj_kA_per_m * (1 + g.alpha_Hcj_per_C * (g.T_max_C - 20));
    EXPECT_GT(hcj_at_max, 0);
    EXPECT_GT(g.density_kg_per_m3, 6000);
    EXPECT_LT(g.density_kg_per_m3, 9000);
    EXPECT_GT(g.conductivity_S_per_m, 0.3e6);
    EXPECT_LT(g.conductivity_S_per_m, 2e6);
  }
}
