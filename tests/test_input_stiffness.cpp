// k_in is the input force's slope at the stable point. From the input curve's interpolant it
// carries the sliding band's error at every sample position off the band's lattice, weighted
// by harmonic order; from the staggered stencil on the lattice (x0 -+ S/2, -+ 3S/2, where the
// four points carry one band error) it does not. The check's refinement (mesh sizes halved,
// twice the samples) then moves k_in by the mesh's share alone: on the prototype cell at
// draft, the input stage by itself, the stencil moved +0.06 % where the curve's slope moved
// +0.22 % (zgear analyze --check); the stencil's change is asserted within 1e-3, the
// curve's printed beside it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "gear/convergence_check.hpp"
#include "gear/gear_analysis.hpp"
#include "gear/gear_design.hpp"

using namespace zg;

namespace {

gear::GearDesign prototype_cell() {
  gear::GearDesign d = gear::load_gear_design(std::string(ZGEAR_SOURCE_DIR) + "/designs/ztva-prototype.yaml");
  d.scope = gear::Scope::Cell;
  return d;
}

gear::AnalysisOptions input_stage_alone() {
  gear::AnalysisOptions o;
  o.fast_stage = false;
  o.temperature_sweep = false;
  return o;
}

}  // namespace

TEST(InputStiffness, TheBandLatticeStencilConvergesUnderRefinement) {
  const gear::GearDesign d = prototype_cell();
  gear::AnalysisOptions o = input_stage_alone();
  const gear::GearFigures a = gear::analyze_gear(d, o), b = gear::analyze_gear(d, gear::refined_options(o));
  ASSERT_TRUE(a.k_input_on_band_lattice);
  ASSERT_TRUE(b.k_input_on_band_lattice);
  const double change = (b.k_input - a.k_input) / b.k_input;
  const double curve_change = (b.k_input_curve - a.k_input_curve) / b.k_input_curve;
  std::printf("k_in: stencil %.3f -> %.3f N/mm (%+.3f %%; S %.4f -> %.4f mm), the curve's slope %.3f -> %.3f N/mm "
              "(%+.3f %%); %d + %d positions, %.1f + %.1f s\n",
              a.k_input * 1e-3, b.k_input * 1e-3, 100 * change, a.k_input_stencil_step * 1e3, b.k_input_stencil_step * 1e3,
              a.k_input_curve * 1e-3, b.k_input_curve * 1e-3, 100 * curve_change, a.positions, b.positions, a.time_s, b.time_s);
  std::printf("the fast force's slope against the input at the stable point: stencil %.3f -> %.3f N/mm (%+.3f %%), "
              "the curve's %.3f -> %.3f N/mm (%+.3f %%)\n",
              a.fast_slope_vs_input * 1e-3, b.fast_slope_vs_input * 1e-3, 100 * (b.fast_slope_vs_input / a.fast_slope_vs_input - 1),
              a.fast_slope_vs_input_curve * 1e-3, b.fast_slope_vs_input_curve * 1e-3,
              100 * (b.fast_slope_vs_input_curve / a.fast_slope_vs_input_curve - 1));
  EXPECT_LT(std::abs(change), 1e-3);
}

// The static test's k_a,test is the largest slope of the fast stage's force against the
// input, n times k_a's share. From the input curve's interpolant of that force alone it moved
// +0.31 % on the prototype when the curve's 40 samples became 48 (the band's error off its
// lattice, as in k_in); corrected at the stable point by the slope k_in's stencil's solves
// give (the largest slope is there on this mirror-symmetric cell), it must not depend on the
// samples beyond the stencil's own Newton tolerance.
TEST(InputStiffness, TheStaticTestsFastSlopeDoesNotDependOnTheInputCurvesSamples) {
  const gear::GearDesign d = prototype_cell();
  gear::AnalysisOptions o = input_stage_alone();
  o.input_steps = 40;
  const gear::GearFigures a = gear::analyze_gear(d, o);
  o.input_steps = 48;
  const gear::GearFigures b = gear::analyze_gear(d, o);
  ASSERT_GT(a.k_a_test, 0);
  const double change = b.k_a_test / a.k_a_test - 1;
  const double curve_change = b.fast_slope_vs_input_curve / a.fast_slope_vs_input_curve - 1;
  const double stencil_change = b.fast_slope_vs_input / a.fast_slope_vs_input - 1;
  std::printf("k_a,test %.4f -> %.4f N/mm (%+.4f %%) with 40 -> 48 samples; the interpolant's fast-force slope at the "
              "stable point %.3f -> %.3f N/mm (%+.3f %%), the stencil's %.3f -> %.3f N/mm (%+.5f %%)\n",
              a.k_a_test * 1e-3, b.k_a_test * 1e-3, 100 * change, a.fast_slope_vs_input_curve * 1e-3,
              b.fast_slope_vs_input_curve * 1e-3, 100 * curve_change, a.fast_slope_vs_input * 1e-3,
              b.fast_slope_vs_input * 1e-3, 100 * stencil_change);
  // Measured 0 to 1e-6: the same stencil points, Newton's force tolerance (1e-5 of the
  // force) over the stencil's span allowing up to ~2.5e-4.
  EXPECT_LT(std::abs(change), 3e-4);
}
