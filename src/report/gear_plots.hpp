// The pictures of a gear analysis's force curves (report side: figures in, plots out).
//   - curves_overview: both stages' curves against the shift as a fraction of each stage's
//     own period (the input's tooth pitch is ~1/7 of the fast stage's pitch), closed over
//     the period and centred on zero;
//   - stage_curve: one stage's curve in mm over [-period/2, period/2) with its equilibrium,
//     and the stall shift (input) or the working stroke (fast stage) marked; the fast
//     stage's with its direct solves on the cell's mesh where they lie closer than the
//     curve's samples, and the samples' unresolved share in their legend;
//   - amplitude_plot: the tuning against the fast stage's amplitude;
//   - device_static_test_plot: the paper's Fig. 10 on the full device.
#pragma once
#include <string>

#include "gear/gear_analysis.hpp"
#include "gear/gear_design.hpp"
#include "report/line_plot.hpp"

namespace zg::report {

enum class GearStage { input, fast };

LinePlot curves_overview(const gear::GearDesign& d, const gear::GearFigures& g);
LinePlot stage_curve(const gear::GearDesign& d, const gear::GearFigures& g, GearStage stage);
// f_n (from k_a effective and m_a) against the fast stage's amplitude, log axis, with the
// working amplitude and the resonance test's (n x 0.7 mm of input, the kinematic relative
// amplitude) marked, the slip amplitude in the title.
LinePlot amplitude_plot(const gear::GearDesign& d, const gear::GearFigures& g);
// amplitude.csv: fast_amplitude_mm, k_a_effective_N_per_mm, natural_frequency_Hz.
std::string amplitude_csv(const gear::GearFigures& g);
// The static test on the full device (when solved): the input's and the locked fast stage's
// forces against the input shift, the device's samples beside the cell's curves over the same
// range; device_static_test.csv: input_shift_mm, input_force_N, fast_force_N (the samples).
LinePlot device_static_test_plot(const gear::GearDesign& d, const gear::GearFigures& g);
std::string device_static_test_csv(const gear::GearFigures& g);

}  // namespace zg::report
