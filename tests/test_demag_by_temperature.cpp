// The demagnetisation margin per temperature (report.json demagnetisation.margin_by_temperature):
// one entry per temperature solved, the overall margin their least, and falling with
// temperature (Hcj(T) falls faster than Br(T) eases the field: N48H's alpha_Hcj -0.60 %/C
// against alpha_Br -0.12 %/C); the worst point's stage shift is a periodic image in
// [-pitch/2, pitch/2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "gear/gear_analysis.hpp"
#include "gear/gear_design.hpp"

using namespace zg;

TEST(DemagByTemperature, OnePerTemperatureFallingAndTheLeastIsTheMargin) {
  gear::GearDesign d = gear::load_gear_design(std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml");
  d.mesh_quality = zg::gear::MeshPreset::Coarse;
  gear::AnalysisOptions o;
  o.input_steps = 16;
  o.fast_step = 5e-3;
  o.max_doublings = 0;
  o.temperature_points = 3;
  o.damping = false;
  const gear::GearFigures g = gear::analyze_gear(d, o);
  ASSERT_EQ(g.demag_margin_vs_T.size(), 3u);
  double least = 1e300;
  for (size_t k = 0; k < g.demag_margin_vs_T.size(); ++k) {
    std::printf("%.0f C: %.1f kA/m\n", g.demag_margin_vs_T[k].first, g.demag_margin_vs_T[k].second * 1e-3);
    least = std::min(least, g.demag_margin_vs_T[k].second);
    if (k > 0) {
      EXPECT_GT(g.demag_margin_vs_T[k].first, g.demag_margin_vs_T[k - 1].first);
      EXPECT_LT(g.demag_margin_vs_T[k].second, g.demag_margin_vs_T[k - 1].second);
    }
  }
  EXPECT_EQ(least, g.demag_min_margin);
  // "... stage at X mm, ...": |X| at most half the stage's pitch (the fast pole-pair pitch at most).
  const auto at = g.demag_worst.find(" stage at ");
  ASSERT_NE(at, std::string::npos) << g.demag_worst;
  const double x_mm = std::atof(g.demag_worst.c_str() + at + 10);
  EXPECT_LE(std::abs(x_mm), 0.5 * 2 * d.L / d.fast.poles * 1e3 + 1e-9) << g.demag_worst;
}

// A stack whose magnet gives no Hcj is unchecked, never passed: it is listed
// (demagnetisation.unchecked_stacks), a note says so, and the margin reported is the other
// stack's alone.
TEST(DemagByTemperature, AMagnetWithoutHcjIsUncheckedNotPassed) {
  gear::GearDesign d = gear::load_gear_design(std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml");
  d.mesh_quality = zg::gear::MeshPreset::Coarse;
  d.fast.magnet.Hcj = 0, d.fast.magnet.name = "N48H without Hcj";  // a material of its own
  gear::AnalysisOptions o;
  o.input_steps = 16, o.fast_step = 5e-3, o.max_doublings = 0, o.damping = false, o.temperature_sweep = false;
  const gear::GearFigures g = gear::analyze_gear(d, o);
  ASSERT_EQ(g.demag_unchecked, std::vector<std::string>{"fast"});
  EXPECT_TRUE(std::isfinite(g.demag_min_margin));  // the stator's, checked
  EXPECT_EQ(g.demag_worst.rfind("stator", 0), 0u) << g.demag_worst;
  bool said = false;
  for (const auto& n : g.notes) said = said || n.find("the fast magnets (N48H without Hcj) give no Hcj: unchecked") != std::string::npos;
  EXPECT_TRUE(said);
}

// The knee fraction reaches every solve: with the knee at Hcj(T) instead of 0.9 Hcj(T), the
// least margin at each temperature rises by exactly 0.1 Hcj(T) (every magnet of the design
// has the one grade, so the same working point stays the worst), and no stack loses more
// volume past the knee than with the lower knee.
TEST(DemagByTemperature, TheKneeFractionMovesEveryMarginByItsShareOfHcj) {
  gear::GearDesign d = gear::load_gear_design(std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml");
  d.mesh_quality = zg::gear::MeshPreset::Coarse;
  ASSERT_EQ(d.stator.magnet.name, d.fast.magnet.name);
  gear::AnalysisOptions o;
  o.input_steps = 16, o.fast_step = 5e-3, o.max_doublings = 0, o.damping = false, o.temperature_points = 3;
  const gear::GearFigures g09 = gear::analyze_gear(d, o);
  d.stator.magnet.knee_fraction = d.fast.magnet.knee_fraction = 1.0;
  const gear::GearFigures g10 = gear::analyze_gear(d, o);
  ASSERT_EQ(g09.demag_margin_vs_T.size(), 3u);
  ASSERT_EQ(g10.demag_margin_vs_T.size(), 3u);
  EXPECT_EQ(g09.demag_knee_fraction.at("stator"), 0.9);
  for (size_t k = 0; k < 3; ++k) {
    const double T = g09.demag_margin_vs_T[k].first, hcj = d.stator.magnet.Hcj_at(T);
    EXPECT_NEAR(g10.demag_margin_vs_T[k].second - g09.demag_margin_vs_T[k].second, 0.1 * hcj, 1e-9 * hcj) << T;
  }
  for (const auto& [stack, k] : g09.demag_past_knee) {
    std::printf("%s: %.4f of a magnet past 0.9 Hcj, %.4f past Hcj\n", stack.c_str(), k.share, g10.demag_past_knee.at(stack).share);
    EXPECT_LE(g10.demag_past_knee.at(stack).share, k.share);
  }
  EXPECT_EQ(g09.demag_past_knee.size(), 2u);
}

// The device's static test paired on `coarse` beside a finer cell (the default at draft) solves
// its magnets on another mesh, whose margins lie below the cell's: they must not set the
// analysis's margin (it is the cell's, here without the device's fast stage), and a note says so.
TEST(DemagByTemperature, APairedDeviceOnAnotherMeshDoesNotSetTheMargin) {
  gear::GearDesign d = gear::load_gear_design(std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml");
  d.mesh_quality = zg::gear::MeshPreset::Draft;
  gear::AnalysisOptions o;
  o.input_steps = 16, o.fast_step = 5e-3, o.max_doublings = 0;
  o.damping = false, o.temperature_sweep = false, o.displacement_ratio = false;
  const gear::GearFigures cell = gear::analyze_gear(d, o);
  o.device = true, o.device_fast_stiffness = false;
  const gear::GearFigures dev = gear::analyze_gear(d, o);
  ASSERT_TRUE(dev.device.done);
  std::printf("least margin: cell %.2f kA/m, with the device %.2f kA/m; the coarse device's own %.2f kA/m\n",
              cell.demag_min_margin * 1e-3, dev.demag_min_margin * 1e-3, dev.device.worst_margin.margin * 1e-3);
  EXPECT_LT(dev.device.worst_margin.margin, cell.demag_min_margin - 5e3);  // it would have set the margin
  EXPECT_NEAR(dev.demag_min_margin, cell.demag_min_margin, 0.5e3);  // the same cell solves, other warm starts
  bool said = false;
  for (const auto& n : dev.notes) said = said || n.find("static test ran on the coarse mesh (paired)") != std::string::npos;
  EXPECT_TRUE(said);
}
