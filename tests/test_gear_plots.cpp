// The analysis's curve pictures (report/gear_plots.hpp): each stage's curve on its own period
// (the input's tooth pitch is a seventh of the fast stage's pitch on the prototype: on one
// shift axis the input curve was a squiggle in the corner), closed over the period and
// centred on zero; the per-stage plots mark the equilibrium, the stall and the stroke.
#include <gtest/gtest.h>

#include <cmath>

#include "gear/gear_design.hpp"
#include "report/gear_plots.hpp"

using namespace zg;

namespace {
// A sine-like curve sampled over [0, P) as the analysis stores it.
gear::ForceCurve sampled(double period, int n, double amplitude) {
  gear::ForceCurve c;
  for (int k = 0; k < n; ++k) {
    c.shift.push_back(period * k / n);
    c.force.push_back(-amplitude * std::sin(2 * M_PI * k / n));
  }
  return c;
}
// The prototype design with sine-like curves over its two periods in place of solved ones.
gear::GearFigures with_curves(const gear::GearDesign& d) {
  gear::GearFigures g;
  g.input_curve = sampled(d.tooth_pitch(), 24, 5000);
  g.fast_curve = sampled(2 * d.L / d.fast.poles, 44, 700);
  return g;
}
const std::string kPrototype = std::string(ZGEAR_SOURCE_DIR) + "/designs/ztva-prototype.yaml";
}  // namespace

TEST(GearPlots, EachCurveOnItsOwnPeriodClosedAndCentred) {
  const gear::GearDesign d = gear::load_gear_design(kPrototype);
  const gear::GearFigures g = with_curves(d);
  const report::LinePlot p = report::curves_overview(d, g);
  ASSERT_EQ(p.series.size(), 2u);
  for (const auto& s : p.series) {
    ASSERT_GE(s.x.size(), 3u);
    EXPECT_NEAR(s.x.front(), -0.5, 1e-12) << s.name;  // the sample at P/2 maps to -P/2
    EXPECT_NEAR(s.x.back() - s.x.front(), 1.0, 1e-12) << s.name;  // closed over one period
    EXPECT_EQ(s.y.back(), s.y.front()) << s.name;
    for (size_t k = 1; k < s.x.size(); ++k) EXPECT_GT(s.x[k], s.x[k - 1]) << s.name;
  }
  EXPECT_NE(p.x_label.find("14.00 mm"), std::string::npos) << p.x_label;
  EXPECT_NE(p.x_label.find("98.00 mm"), std::string::npos) << p.x_label;
}

TEST(GearPlots, StagePlotsMarkEquilibriumStallAndStroke) {
  const gear::GearDesign d = gear::load_gear_design(kPrototype);
  gear::GearFigures g = with_curves(d);
  const double ls = d.tooth_pitch(), lf = 2 * d.L / d.fast.poles;
  g.stall_force = 5000, g.stall_shift = ls / 4 + ls;  // an image one pitch on: shown at ls / 4
  g.fast_equilibrium = 0, g.working_amplitude = 7e-3;
  const report::LinePlot in = report::stage_curve(d, g, report::GearStage::input);
  ASSERT_EQ(in.markers.size(), 2u);
  EXPECT_NEAR(in.markers[0].x, 0.0, 1e-9);
  EXPECT_NEAR(in.markers[1].x, ls / 4 * 1e3, 1e-9);
  EXPECT_NE(in.markers[1].label.find("5000 N"), std::string::npos);
  const report::LinePlot fast = report::stage_curve(d, g, report::GearStage::fast);
  ASSERT_EQ(fast.markers.size(), 3u);
  EXPECT_NEAR(fast.markers[1].x, -7.0, 1e-9);
  EXPECT_NEAR(fast.markers[2].x, 7.0, 1e-9);
  EXPECT_NEAR(fast.x_range->first, -lf / 2 * 1e3, 1e-9);
}

// The fast plot's direct solves: drawn only where they lie closer than the curve's samples
// (a gap of a sample spacing lifts the pen: NaN), wrapped onto the plotted period; the
// samples' legend gives their unresolved share once it is visible (above 1 % of the peak).
TEST(GearPlots, FastPlotShowsTheDirectSolvesWhereTheyAreDenser) {
  const gear::GearDesign d = gear::load_gear_design(kPrototype);
  gear::GearFigures g = with_curves(d);
  const double lf = 2 * d.L / d.fast.poles, h = lf / 44;  // the samples' spacing
  for (int k = -4; k <= 4; ++k) g.fast_solves.push_back({k * h / 8, -100.0 * k});  // a stencil at 0
  g.fast_solves.push_back({lf / 4, 700});            // the peak, alone
  g.fast_solves.push_back({lf / 4 + h / 10, 699});   // and its neighbour
  g.fast_solves.push_back({lf - h / 8, 100});        // an image of -h / 8, a period on
  g.fast_curve_error = 0.043;
  report::LinePlot p = report::stage_curve(d, g, report::GearStage::fast);
  ASSERT_EQ(p.series.size(), 2u);
  EXPECT_EQ(p.series[0].name, "F_fast, 44 samples (4 % of its peak unresolved)");
  const report::PlotSeries& s = p.series[1];
  // -h/8 twice (the image wraps onto it), the stencil, a break, the peak's two points.
  ASSERT_EQ(s.x.size(), 9u + 1 + 1 + 2);
  EXPECT_NEAR(s.x[0], -h / 2 * 1e3, 1e-9);
  EXPECT_NEAR(s.x[9], h / 2 * 1e3, 1e-9);
  EXPECT_NEAR(s.x[4], -h / 8 * 1e3, 1e-9);
  EXPECT_NEAR(s.x[3], -h / 8 * 1e3, 1e-9);
  EXPECT_TRUE(std::isnan(s.x[10]) && std::isnan(s.y[10]));
  EXPECT_NEAR(s.x[11], lf / 4 * 1e3, 1e-9);
  g.fast_curve_error = 0.009;  // not visible on the plot: no share named
  EXPECT_EQ(report::stage_curve(d, g, report::GearStage::fast).series[0].name, "F_fast, 44 samples");
  g.fast_solves.clear();  // none (an input-only analysis): the curve alone, as before
  EXPECT_EQ(report::stage_curve(d, g, report::GearStage::fast).series.size(), 1u);
}

// The amplitude curve of a real analysis (n = 4 gear, coarse): its value at the working
// amplitude, from the grid of direct solves through cubic Hermite pieces, against the
// describing quadrature's own direct solves at x0 + X sin t (two independent paths; measured
// 1.7e-4 here, 3.3e-5 on the prototype), and what amplitude.png and amplitude.csv are made of.
TEST(GearPlots, AmplitudeCurveAgreesWithTheQuadratureAtTheWorkingAmplitude) {
  gear::GearDesign d = gear::load_gear_design(std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml");
  d.mesh_quality = zg::gear::MeshPreset::Coarse;
  gear::AnalysisOptions o;
  o.temperature_sweep = false;
  o.amplitude_curve = true;
  const gear::GearFigures g = gear::analyze_gear(d, o);
  const auto& c = g.amplitude_curve;
  ASSERT_GT(c.amplitude.size(), 30u);
  std::printf("grid %.3f mm, %zu amplitudes up to %.2f mm; at the working amplitude %.2f mm: %.4e from the quadrature\n",
              g.amplitude_grid_step * 1e3, c.amplitude.size(), c.amplitude.back() * 1e3, g.working_amplitude * 1e3,
              g.amplitude_curve_check);
  EXPECT_LT(g.amplitude_curve_check, 1e-3);
  EXPECT_GT(g.amplitude_curve_check, 0.0);  // a real comparison, not the same number
  EXPECT_NEAR(c.amplitude.front(), 1e-4, 1e-12);
  const report::LinePlot p = report::amplitude_plot(d, g);
  ASSERT_EQ(p.series.size(), 1u);
  EXPECT_EQ(p.series[0].x.size(), c.amplitude.size());
  const std::string csv = report::amplitude_csv(g);
  EXPECT_EQ(csv.rfind("fast_amplitude_mm,k_a_effective_N_per_mm,natural_frequency_Hz\n", 0), 0u);
}
