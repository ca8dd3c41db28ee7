#include "report/gear_plots.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>

namespace zg::report {
namespace {

double input_period(const gear::GearDesign& d) { return d.tooth_pitch(); }
double fast_period(const gear::GearDesign& d) { return 2 * d.L / d.fast.poles; }

// The curve over [-P/2, P/2), closed (its first point repeated a period on), x scaled.
PlotSeries periodic_series(const std::string& name, const gear::ForceCurve& c, double period, double x_scale) {
  std::vector<std::pair<double, double>> pts;
  for (size_t k = 0; k < c.shift.size(); ++k) {
    const double x = c.shift[k] - period * std::floor(c.shift[k] / period + 0.5);
    pts.push_back({x, c.force[k]});
  }
  std::sort(pts.begin(), pts.end());
  if (!pts.empty()) pts.push_back({pts.front().first + period, pts.front().second});
  PlotSeries s;
  s.name = name;
  for (const auto& [x, f] : pts) s.x.push_back(x * x_scale), s.y.push_back(f);
  return s;
}

double image(double x, double period) { return x - period * std::floor(x / period + 0.5); }

// An interpolation error a plot shows: 1 % of the curve's peak.
constexpr double kVisibleError = 1e-2;

// The fast stage's direct solves as a line only where they lie closer together than the
// fast curve's samples (a gap of a sample spacing or more lifts the pen): there they show
// the ripple the samples leave unresolved, elsewhere the samples' line says as much.
PlotSeries direct_solves_series(const gear::GearFigures& g, double period) {
  std::vector<std::pair<double, double>> pts;
  for (const auto& [x, f] : g.fast_solves) pts.push_back({image(x, period), f});
  std::sort(pts.begin(), pts.end());
  const double spacing = g.fast_curve.shift.empty() ? period : period / g.fast_curve.shift.size();
  PlotSeries s;
  s.name = "F_fast, direct solves on the cell's mesh";
  for (size_t k = 0; k < pts.size(); ++k) {
    if (k > 0 && pts[k].first - pts[k - 1].first >= 0.99 * spacing) s.x.push_back(std::nan("")), s.y.push_back(std::nan(""));
    s.x.push_back(pts[k].first * 1e3), s.y.push_back(pts[k].second);
  }
  return s;
}

}  // namespace

LinePlot curves_overview(const gear::GearDesign& d, const gear::GearFigures& g) {
  LinePlot p;
  p.title = "Force-shift curves (device forces), each over its own period";
  p.x_label = fmt::format("shift / period of the moving stage [-] (input: tooth pitch {:.2f} mm; fast: pole-pair pitch {:.2f} mm)",
                          input_period(d) * 1e3, fast_period(d) * 1e3);
  p.y_label = "axial force on the moving stage [N]";
  p.series = {periodic_series("input moved, fast locked", g.input_curve, input_period(d), 1 / input_period(d)),
              periodic_series("fast moved, input locked", g.fast_curve, fast_period(d), 1 / fast_period(d))};
  p.x_range = std::pair<double, double>{-0.5, 0.5};
  return p;
}

LinePlot stage_curve(const gear::GearDesign& d, const gear::GearFigures& g, GearStage stage) {
  LinePlot p;
  const bool input = stage == GearStage::input;
  const double P = input ? input_period(d) : fast_period(d);
  p.title = input ? fmt::format("Input stage moved, fast stage locked (device forces, {:.0f} C)", g.temperature_C)
                  : fmt::format("Fast stage moved, input locked (device forces, {:.0f} C)", g.temperature_C);
  p.x_label = input ? "input shift [mm]" : "fast-stage shift [mm]";
  p.y_label = input ? "axial force on the input [N]" : "axial force on the fast stage [N]";
  std::string name = input ? "F_input" : "F_fast";
  if (!input && !g.fast_solves.empty()) {
    name += fmt::format(", {} samples", g.fast_curve.shift.size());
    if (g.fast_curve_error > kVisibleError)
      name += fmt::format(" ({:.0f} % of its peak unresolved)", 100 * g.fast_curve_error);
  }
  p.series = {periodic_series(name, input ? g.input_curve : g.fast_curve, P, 1e3)};
  if (!input && !g.fast_solves.empty()) {
    p.series.push_back(direct_solves_series(g, P));
    // Below the negative shifts, where a stable fast stage's force is positive: clear of the
    // curve and of the stroke's labels along the top.
    p.legend_bottom_left = true;
  }
  p.x_range = std::pair<double, double>{-0.5 * P * 1e3, 0.5 * P * 1e3};
  if (input) {
    p.markers.push_back({image(g.input_equilibrium, P) * 1e3, "equilibrium"});
    if (g.stall_force > 0)
      p.markers.push_back({image(g.stall_shift, P) * 1e3, fmt::format("stall {:.0f} N", g.stall_force)});
  } else {
    p.markers.push_back({image(g.fast_equilibrium, P) * 1e3, "equilibrium"});
    if (g.working_amplitude > 0 && g.working_amplitude < 0.5 * P) {
      const double x0 = image(g.fast_equilibrium, P);
      p.markers.push_back({(x0 - g.working_amplitude) * 1e3, "-X"});
      p.markers.push_back({(x0 + g.working_amplitude) * 1e3, fmt::format("+X = {:.1f} mm", g.working_amplitude * 1e3)});
    }
  }
  return p;
}

LinePlot amplitude_plot(const gear::GearDesign& d, const gear::GearFigures& g) {
  (void)d;
  LinePlot p;
  p.title = fmt::format("Tuning against amplitude: f_n from k_a effective, m_a = {:.3f} kg; slip at {:.1f} mm",
                        g.masses.fast, g.amplitude_curve.amplitude.empty() ? 0.0 : g.amplitude_curve.amplitude.back() * 1e3);
  p.x_label = "fast-stage amplitude relative to the input [mm]";
  p.y_label = "natural frequency [Hz]";
  p.x_scale = AxisScale::log;
  p.legend_bottom_left = true;  // the markers' labels run along the top
  PlotSeries s;
  s.name = "f_n(X) = sqrt(k_a,eff(X) / m_a) / 2 pi";
  const auto& c = g.amplitude_curve;
  for (size_t i = 0; i < c.amplitude.size(); ++i) {
    s.x.push_back(c.amplitude[i] * 1e3);
    s.y.push_back(c.k_effective[i] > 0 ? std::sqrt(c.k_effective[i] / g.masses.fast) / (2 * M_PI) : std::nan(""));
  }
  p.series = {s};
  const double n = std::abs(g.ratio_kinematic);
  if (g.working_amplitude > 0)
    p.markers.push_back({g.working_amplitude * 1e3, fmt::format("working {:.2f} mm", g.working_amplitude * 1e3)});
  if (n > 0) p.markers.push_back({n * 0.7, fmt::format("n x 0.7 mm = {:.2f} mm (resonance test)", n * 0.7)});
  return p;
}

std::string amplitude_csv(const gear::GearFigures& g) {
  std::string out = "fast_amplitude_mm,k_a_effective_N_per_mm,natural_frequency_Hz\n";
  const auto& c = g.amplitude_curve;
  for (size_t i = 0; i < c.amplitude.size(); ++i) {
    const double k = c.k_effective[i];
    out += fmt::format("{:.6g},{:.8g},{}\n", c.amplitude[i] * 1e3, k * 1e-3,
                       k > 0 && g.masses.fast > 0 ? fmt::format("{:.8g}", std::sqrt(k / g.masses.fast) / (2 * M_PI)) : "");
  }
  return out;
}

LinePlot device_static_test_plot(const gear::GearDesign& d, const gear::GearFigures& g) {
  const gear::DeviceStaticTest& t = g.device;
  LinePlot p;
  p.title = fmt::format("Static test on the full device: fast stage locked, input moved ({:.0f} C)", g.temperature_C);
  p.x_label = "input shift [mm]";
  p.y_label = "force [N]";
  PlotSeries in{"input force, device", {}, {}}, fast{"fast-stage force, device", {}, {}};
  for (size_t k = 0; k < t.shift.size(); ++k) {
    in.x.push_back(t.shift[k] * 1e3), in.y.push_back(t.f_input[k]);
    fast.x.push_back(t.shift[k] * 1e3), fast.y.push_back(t.f_fast[k]);
  }
  p.series = {in, fast};
  if (!g.input_curve.force.empty() && !g.fast_force_vs_input.force.empty() && !t.shift.empty()) {
    const gear::TrigInterpolant ci(g.input_curve, d.tooth_pitch()), cf(g.fast_force_vs_input, d.tooth_pitch());
    PlotSeries a{"input force, cell x periods", {}, {}, true}, b{"fast-stage force, cell x periods", {}, {}, true};
    const double x0 = t.shift.front(), x1 = t.shift.back();
    for (int k = 0; k <= 200; ++k) {
      const double x = x0 + (x1 - x0) * k / 200;
      a.x.push_back(x * 1e3), a.y.push_back(ci.value(x));
      b.x.push_back(x * 1e3), b.y.push_back(cf.value(x));
    }
    p.series.push_back(a);
    p.series.push_back(b);
  }
  p.markers = {{(t.equilibrium - t.half_range) * 1e3, "-range"}, {(t.equilibrium + t.half_range) * 1e3, "+range"},
               {t.stall_shift * 1e3, fmt::format("stall {:.0f} N", t.stall_force)}};
  p.legend_bottom_left = true;
  return p;
}

std::string device_static_test_csv(const gear::GearFigures& g) {
  const gear::DeviceStaticTest& t = g.device;
  std::string out = "input_shift_mm,input_force_N,fast_force_N\n";
  for (size_t k = 0; k < t.shift.size(); ++k)
    out += fmt::format("{:.6f},{:.9g},{:.9g}\n", t.shift[k] * 1e3, t.f_input[k], t.f_fast[k]);
  return out;
}

}  // namespace zg::report
