// `zgear analyze --check` compares figures by their relative change; the demagnetisation
// margin crosses zero (H.M_hat minus the knee), so its change is measured against the working
// point it is read from. A margin that moves from +1 to -1 kA/m at a working point of
// -1250 kA/m moved that point by 0.16 %: converged at the 0.2 % tolerance, where its change
// relative to itself (200 %) would say nothing.
#include <gtest/gtest.h>

#include "gear/convergence_check.hpp"

using namespace zg;

TEST(ConvergenceCheck, TheDemagnetisationMarginChangesRelativeToItsWorkingPoint) {
  gear::GearFigures a, b;
  a.stall_force = 1000, b.stall_force = 1001;
  a.demag_min_margin = 1e3, b.demag_min_margin = -1e3;
  a.demag_worst_field = -1249e3, b.demag_worst_field = -1251e3;
  const gear::ConvergenceCheck c = gear::compare_figures(a, b, 2e-3);
  ASSERT_EQ(c.figures.size(), 2u);
  EXPECT_NEAR(c.figures[0].change, 1.0 / 1001, 1e-12);
  EXPECT_NEAR(c.figures[1].change, -2e3 / 1251e3, 1e-12);
  EXPECT_TRUE(c.converged());
  b.demag_min_margin = -4e3;  // the working point 0.4 % off
  EXPECT_FALSE(gear::compare_figures(a, b, 2e-3).converged());
}
