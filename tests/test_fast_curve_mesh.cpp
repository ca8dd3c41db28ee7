// Issue 9: the curves on a mesh of their own (AnalysisOptions::fast_curve_mesh; coarse by
// default when the cell is finer). The fast curve only places the fast stage's direct solves
// (the stable point, the stencil, the stall's parabola), which stay on the cell's mesh; so
// the figures they give must be the same whichever mesh the curve was sampled on, to the
// solves' own settling (Newton's force tolerance, 1e-5, on differences of 0.1-1 mm), while
// the curve's own figures (the gearing harmonic) move by the coarse mesh's force error (6e-4
// on the prototype against a refined mesh). k_a effective is where the curve's mesh enters
// on purpose: its quadrature there plus that of the difference from the cell's mesh on
// half the points (a control variate), against the whole quadrature on the cell's mesh
// when the curve shares it: the difference is 0.14 % of the figure here, and the
// difference's 32-point rule is within 1e-4 of its converged value.
// gear-n4-compact at draft (its own fast step, resolving the ripple), two temperatures.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "gear/gear_analysis.hpp"
#include "gear/gear_design.hpp"

using namespace zg;

TEST(FastCurveMesh, DirectSolvedFiguresDoNotDependOnTheCurvesMesh) {
  gear::GearDesign d = gear::load_gear_design(std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml");
  d.mesh_quality = zg::gear::MeshPreset::Draft;
  gear::AnalysisOptions o;
  o.input_steps = 16;
  o.max_doublings = 0;
  o.temperature_points = 2;
  o.damping = false;
  const gear::GearFigures apart = gear::analyze_gear(d, o);  // the default: the curve on coarse
  o.fast_curve_mesh = gear::MeshPreset::Draft;
  const gear::GearFigures same = gear::analyze_gear(d, o);
  EXPECT_EQ(apart.fast_curve_mesh, gear::MeshPreset::Coarse);
  EXPECT_EQ(same.fast_curve_mesh, gear::MeshPreset::Draft);
  const auto rel = [](double a, double b) { return std::abs(a / b - 1); };
  std::printf("k_a %.6f / %.6f N/mm, k_a eff %.6f / %.6f N/mm, fast stall %.4f / %.4f N, k_a gearing %.5f / %.5f "
              "N/mm, fast equilibrium %.6f / %.6f mm, positions %d / %d\n",
              apart.k_a * 1e-3, same.k_a * 1e-3, apart.k_a_effective * 1e-3, same.k_a_effective * 1e-3,
              apart.fast_stall_force, same.fast_stall_force, apart.k_a_gearing * 1e-3, same.k_a_gearing * 1e-3,
              apart.fast_equilibrium * 1e3, same.fast_equilibrium * 1e3, apart.positions, same.positions);
  ASSERT_GT(apart.k_a, 0);
  ASSERT_GT(apart.k_a_effective, 0);
  // The stable point, converged to 1e-4 of the curve's spacing either way.
  EXPECT_NEAR(apart.fast_equilibrium, same.fast_equilibrium, 2e-4 * 2 * d.L / d.fast.poles / apart.fast_curve.shift.size());
  // The stencil's differences over h/16 settle to Newton's force tolerance (1e-5 of the largest
  // force, the fast stall) at each point: k_a to ~1.5 x that over its step (the five-point
  // weights' sum, 18/12), here ~1.4e-4 of k_a; twice that bound.
  const double h_stencil = 2 * d.L / d.fast.poles / apart.fast_curve.shift.size() / 16;
  const double k_settling = 1.5 * 1e-5 * same.fast_stall_force / h_stencil / same.k_a;
  std::printf("stencil step %.4f mm: k_a settles to %.2e\n", h_stencil * 1e3, k_settling);
  EXPECT_LT(rel(apart.k_a, same.k_a), 2 * k_settling);
  EXPECT_LT(rel(apart.k_a_effective, same.k_a_effective), 1e-4);
  EXPECT_LT(rel(apart.fast_stall_force, same.fast_stall_force), 1e-4);
  EXPECT_LT(rel(apart.natural_frequency_effective, same.natural_frequency_effective), 1e-4);
  // The input stage's: its curve is on that mesh too (twenty-seventh session), and its
  // figures are direct solves on the cell's mesh which the curve only starts. The stall, a
  // parabola's vertex through three solves each settled to 1e-5 of the largest force: to
  // ~1e-5; k_in, over its stencil's step, as k_a over its; the static test's k_a,test, solved
  // where its largest slope lies (2.8 mm off the stable point here), as k_in.
  std::printf("stall %.4f / %.4f N, k_in %.5f / %.5f N/mm, k_a,test %.5f / %.5f N/mm\n", apart.stall_force,
              same.stall_force, apart.k_input * 1e-3, same.k_input * 1e-3, apart.k_a_test * 1e-3, same.k_a_test * 1e-3);
  EXPECT_LT(rel(apart.stall_force, same.stall_force), 1e-4);
  const double k_in_settling = 1.5 * 1e-5 * same.stall_force / same.k_input_stencil_step / same.k_input;
  EXPECT_LT(rel(apart.k_input, same.k_input), 2 * k_in_settling);
  const double k_test_settling = 1.5 * 1e-5 * same.stall_force / same.k_input_stencil_step / same.k_input_test;
  EXPECT_LT(rel(apart.k_input_test, same.k_input_test), 2 * k_test_settling);
  // The curve's own figure: the coarse mesh's force error, not more.
  EXPECT_LT(rel(apart.k_a_gearing, same.k_a_gearing), 2e-3);
  EXPECT_GT(rel(apart.k_a_gearing, same.k_a_gearing), 0);  // it was solved on another mesh
}
