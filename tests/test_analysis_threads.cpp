// The gear analysis on two threads gives the same figures as on one, bit for bit: every
// sliding study solves the same positions in the same order whichever thread runs it, so
// warm starts (and so every iterate) are the same. Small n = 4 cell, draft mesh, few samples.
// And the input stage alone (what a stall-only sizing evaluation runs) gives the whole
// analysis's input figures bit for bit: the same steps on the same study, before any other.
#include <gtest/gtest.h>

#include <string>

#include "gear/gear_analysis.hpp"
#include "gear/gear_design.hpp"

using namespace zg;

TEST(AnalysisThreads, TwoThreadsGiveTheFiguresOfOne) {
  gear::GearDesign d = gear::load_gear_design(std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml");
  d.mesh_quality = zg::gear::MeshPreset::Draft;
  gear::AnalysisOptions o;
  o.input_steps = 16;
  o.fast_step = 5e-3;
  o.max_doublings = 0;
  o.temperature_points = 2;
  o.threads = 1;
  const gear::GearFigures a = gear::analyze_gear(d, o);
  o.threads = 2;
  const gear::GearFigures b = gear::analyze_gear(d, o);
  EXPECT_EQ(a.threads, 1);
  EXPECT_EQ(b.threads, 2);
  EXPECT_EQ(a.input_curve.force, b.input_curve.force);
  EXPECT_EQ(a.fast_curve.force, b.fast_curve.force);
  EXPECT_EQ(a.stall_force, b.stall_force);
  EXPECT_EQ(a.k_input, b.k_input);
  EXPECT_EQ(a.k_a, b.k_a);
  EXPECT_EQ(a.k_a_effective, b.k_a_effective);
  EXPECT_EQ(a.ratio_displacement, b.ratio_displacement);
  EXPECT_EQ(a.fast_stall_force, b.fast_stall_force);
  EXPECT_EQ(a.fast_equilibrium, b.fast_equilibrium);
  EXPECT_EQ(a.c_a, b.c_a);
  EXPECT_EQ(a.stall_vs_T, b.stall_vs_T);
  EXPECT_EQ(a.demag_min_margin, b.demag_min_margin);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.newton_iterations, b.newton_iterations);
  o.fast_stage = false;
  const gear::GearFigures c = gear::analyze_gear(d, o);
  EXPECT_EQ(c.input_curve.force, a.input_curve.force);
  EXPECT_EQ(c.stall_force, a.stall_force);
  EXPECT_EQ(c.stall_shift, a.stall_shift);
  EXPECT_EQ(c.k_input, a.k_input);
  EXPECT_EQ(c.stall_vs_T, a.stall_vs_T);
  EXPECT_TRUE(c.fast_curve.force.empty());
  EXPECT_EQ(c.k_a, 0.0);
  EXPECT_LT(c.positions, a.positions / 2);
}
