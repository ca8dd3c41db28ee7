// A solution carried between two sliding studies of the same strips meshed differently
// (study/solution_transfer.cpp): the gear analysis starts its direct solves on the cell's
// mesh from its fast curve's field on the coarse mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fem_fixtures.hpp"
#include "study/sliding_study.hpp"

using namespace zg;

namespace {
constexpr double mm = 1e-3;

// The test_sliding.cpp cell (fem_fixtures.hpp): one 20 mm period of magnets at r 10..20 mm,
// two steel teeth at r 21..25 mm sliding through a band in the 1 mm gap; mesh size h.
model::RegionsModel cell(double h, bool nonlinear) {
  model::RegionsModel m = zg::testing::sliding_teeth_cell(h);
  if (nonlinear) m.materials[1] = zg::testing::steel_1010("iron");
  return m;
}

study::StudyOptions newton() {
  study::StudyOptions o;
  o.force_check = false;
  o.newton.residual_tol = 1e-4, o.newton.force_tol = 1e-5, o.newton.krylov = true;
  return o;
}
}  // namespace

// P2 elements hold every quadratic: a quadratic field given at the coarse study's unknowns
// reads back exactly at the fine study's, in every strip, where the elements around hold no
// fixed node (A = 0 on the axis and at r_max) and no periodic image (a place on z1 stands for
// its image on z0 too, where a field that is not periodic is not the elements'). The one
// quadratic that vanishes at r = 0 and r_max, r (r_max - r), everywhere.
TEST(SolutionTransfer, QuadraticFieldsCarryExactlyBetweenMeshes) {
  study::SlidingStudy coarse(cell(1.0 * mm, false), newton(), "teeth");
  study::SlidingStudy fine(cell(0.45 * mm, false), newton(), "teeth");
  coarse.setup();
  fine.setup();
  const double R = 40 * mm;
  const auto f_r = [&](const mesh::Point& p) { return 1e3 * p.r * (R - p.r); };
  const auto f_rz = [](const mesh::Point& p) { return 0.3 + 20 * p.r + 40 * p.z - 700 * p.r * p.z + 300 * p.z * p.z; };
  for (int pass = 0; pass < 2; ++pass) {
    const auto f = [&](const mesh::Point& p) { return pass == 0 ? f_r(p) : f_rz(p); };
    const auto& from = coarse.common_places();
    Eigen::VectorXd v(static_cast<Eigen::Index>(from.size()));
    for (size_t i = 0; i < from.size(); ++i) v[static_cast<Eigen::Index>(i)] = f(from[i].at);
    const auto& to = fine.common_places();
    ASSERT_GT(to.size(), from.size());
    const Eigen::VectorXd w = coarse.field_at(v, to);
    double worst = 0;
    int checked = 0, strips = 0;
    for (size_t i = 0; i < to.size(); ++i) {
      const mesh::Point& p = to[i].at;
      if (pass == 1 && (p.z < 5 * mm || p.z > 15 * mm || p.r < 6 * mm || p.r > 30 * mm)) continue;
      worst = std::max(worst, std::abs(w[static_cast<Eigen::Index>(i)] - f(p)));
      strips = std::max(strips, to[i].strip + 1);
      ++checked;
    }
    std::printf("%s: %d of %zu places in %d strips, largest difference %.2e\n", pass == 0 ? "r (R - r)" : "f(r, z)",
                checked, to.size(), strips, worst);
    EXPECT_GT(checked, pass == 0 ? static_cast<int>(to.size()) - 1 : static_cast<int>(to.size()) / 4);
    if (pass == 0) {
      EXPECT_EQ(strips, 3);  // the stator's, the teeth's (between two bands), the air's above
    }
    EXPECT_LT(worst, 1e-12);
  }
}

// The coarse study's solution on the nonlinear cell, carried to the fine study at the same
// shift, starts its Newton closer than A = 0 does: fewer steps (2 against 4), and the same
// force to the solves' force tolerance (the start changes the path, not the answer).
TEST(SolutionTransfer, ACarriedStartTakesFewerNewtonStepsToTheSameForce) {
  const study::StudyOptions o = newton();
  study::SlidingStudy coarse(cell(1.0 * mm, true), o, "teeth");
  study::SlidingStudy cold(cell(0.45 * mm, true), o, "teeth"), warm(cell(0.45 * mm, true), o, "teeth");
  coarse.setup(), cold.setup(), warm.setup();
  const double x = 2.3 * mm;
  coarse.solve_at(x);
  const double f_cold = cold.solve_at(x)[1];
  const int steps_cold = cold.last_report().iterations;
  warm.set_warm_start(coarse.field_at(coarse.common_solution(), warm.common_places()));
  const double f_warm = warm.solve_at(x)[1];
  const solver::NewtonReport& r = warm.last_report();
  std::printf("at %.1f mm: cold %d steps (first residual %.2e), carried %d steps (first residual %.2e); force %+.7f / "
              "%+.7f N\n",
              x / mm, steps_cold, cold.last_report().residual_history.front(), r.iterations,
              r.residual_history.front(), f_cold, f_warm);
  // Its first residual is not much smaller (7e-1 of A = 0's: the coarse field misses the fine
  // mesh's own detail at corners and interfaces), but its steel's working points are nearly
  // right, and Newton's linear steps fix the rest: half the steps.
  EXPECT_LT(r.iterations, steps_cold);
  EXPECT_NEAR(f_warm, f_cold, 2 * o.newton.force_tol * std::abs(f_cold));
}
