#include "report/line_plot.hpp"

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "report/atomic_file.hpp"

namespace zg::report {
namespace {

struct Rgb { double r, g, b; };
// Distinguishable in print and for common colour-vision deficiencies (Okabe-Ito order).
constexpr Rgb kPalette[] = {{0.00, 0.45, 0.70}, {0.84, 0.37, 0.00}, {0.00, 0.62, 0.45},
                            {0.80, 0.47, 0.65}, {0.34, 0.71, 0.91}, {0.90, 0.62, 0.00},
                            {0.00, 0.00, 0.00}, {0.60, 0.60, 0.60}};

bool usable(double v, AxisScale s) { return std::isfinite(v) && (s == AxisScale::linear || v > 0); }
double to_axis(double v, AxisScale s) { return s == AxisScale::log ? std::log10(v) : v; }

// Data extent on one axis, padded a little (linear) or to whole decades' neighbourhood (log).
std::pair<double, double> extent(const LinePlot& p, bool x_axis) {
  const AxisScale s = x_axis ? p.x_scale : p.y_scale;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& ser : p.series)
    for (size_t i = 0; i < ser.x.size(); ++i) {
      const double v = x_axis ? ser.x[i] : ser.y[i];
      if (usable(ser.x[i], p.x_scale) && usable(ser.y[i], p.y_scale)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  if (!(lo <= hi)) return s == AxisScale::log ? std::make_pair(1.0, 10.0) : std::make_pair(0.0, 1.0);
  if (s == AxisScale::log) {
    const double pad = hi / lo < 10 ? 1.5 : (x_axis ? 1.0 : 1.15);
    return {lo / pad, hi * pad};
  }
  if (hi == lo) { lo -= 0.5 * std::max(1.0, std::abs(lo)); hi += 0.5 * std::max(1.0, std::abs(hi)); }
  const double pad = x_axis ? 0.0 : 0.05 * (hi - lo);
  return {lo - pad, hi + pad};
}

std::string tick_label(double v) {
  if (v == 0) return "0";
  const double a = std::abs(v);
  if (a >= 1e5 || a < 1e-3) return fmt::format("{:.0e}", v);
  return fmt::format("{:g}", v);
}

struct Frame {  // data -> pixel mapping
  double left, right, top, bottom;
  double x0, x1, y0, y1;  // axis-space range (log10 for log axes)
  AxisScale xs, ys;
  double px(double x) const { return left + (to_axis(x, xs) - x0) / (x1 - x0) * (right - left); }
  double py(double y) const { return bottom - (to_axis(y, ys) - y0) / (y1 - y0) * (bottom - top); }
};

void draw_text(cairo_t* cr, const std::string& s, double x, double y, double align_x, double align_y,
               double size, bool rotate = false) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_save(cr);
  cairo_translate(cr, x, y);
  if (rotate) cairo_rotate(cr, -M_PI / 2);
  cairo_move_to(cr, -e.x_bearing - align_x * e.width, -e.y_bearing - align_y * e.height);
  cairo_show_text(cr, s.c_str());
  cairo_restore(cr);
}

void draw_series(cairo_t* cr, const Frame& f, const PlotSeries& s, const Rgb& c) {
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
  cairo_set_line_width(cr, 2.0);
  const double dash[] = {8.0, 5.0};
  cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0);
  bool pen_down = false;
  for (size_t i = 0; i < s.x.size(); ++i) {
    if (!usable(s.x[i], f.xs) || !usable(s.y[i], f.ys)) { pen_down = false; continue; }
    const double X = f.px(s.x[i]), Y = f.py(s.y[i]);
    if (pen_down) cairo_line_to(cr, X, Y); else cairo_move_to(cr, X, Y);
    pen_down = true;
  }
  cairo_stroke(cr);
  cairo_set_dash(cr, dash, 0, 0);
}

void draw_plot(cairo_t* cr, const LinePlot& p) {
  const double W = p.width_px, H = p.height_px;
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

  const auto xr = p.x_range.value_or(extent(p, true));
  const auto yr = p.y_range.value_or(extent(p, false));
  Frame f{90, W - 30, 50, H - 70, to_axis(xr.first, p.x_scale), to_axis(xr.second, p.x_scale),
          to_axis(yr.first, p.y_scale), to_axis(yr.second, p.y_scale), p.x_scale, p.y_scale};

  // Grid and tick labels.
  cairo_set_line_width(cr, 1.0);
  for (double t : axis_ticks(xr.first, xr.second, p.x_scale)) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, f.px(t), f.top);
    cairo_line_to(cr, f.px(t), f.bottom);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    draw_text(cr, tick_label(t), f.px(t), f.bottom + 6, 0.5, 0.0, 12);
  }
  for (double t : axis_ticks(yr.first, yr.second, p.y_scale)) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, f.left, f.py(t));
    cairo_line_to(cr, f.right, f.py(t));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    draw_text(cr, tick_label(t), f.left - 6, f.py(t), 1.0, 0.5, 12);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, f.left, f.top, f.right - f.left, f.bottom - f.top);
  cairo_stroke(cr);

  // Series, clipped to the frame.
  cairo_save(cr);
  cairo_rectangle(cr, f.left, f.top, f.right - f.left, f.bottom - f.top);
  cairo_clip(cr);
  for (size_t i = 0; i < p.series.size(); ++i)
    draw_series(cr, f, p.series[i], kPalette[i % (sizeof kPalette / sizeof kPalette[0])]);
  for (size_t i = 0; i < p.markers.size(); ++i) {
    const MarkerLine& m = p.markers[i];
    if (!usable(m.x, p.x_scale)) continue;
    cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
    const double dash[] = {3.0, 3.0};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_line_width(cr, 1.2);
    cairo_move_to(cr, f.px(m.x), f.top);
    cairo_line_to(cr, f.px(m.x), f.bottom);
    cairo_stroke(cr);
    cairo_set_dash(cr, dash, 0, 0);
    // One text row per marker, so labels of close lines do not overprint; left of its line
    // where the frame's right edge would cut it.
    cairo_set_font_size(cr, 11);
    cairo_text_extents_t ext;
    cairo_text_extents(cr, m.label.c_str(), &ext);
    const bool left_of = f.px(m.x) + 4 + ext.width > f.right;
    draw_text(cr, m.label, f.px(m.x) + (left_of ? -4 : 4), f.top + 4 + 14 * i, left_of ? 1.0 : 0.0, 0.0, 11);
  }
  cairo_restore(cr);

  // Title and axis labels.
  draw_text(cr, p.title, W / 2, 16, 0.5, 0.0, 16);
  draw_text(cr, p.x_label, (f.left + f.right) / 2, H - 28, 0.5, 0.0, 13);
  draw_text(cr, p.y_label, 22, (f.top + f.bottom) / 2, 0.5, 0.0, 13, true);

  // Legend, top right (or bottom left) inside the frame.
  if (p.series.empty()) return;
  cairo_set_font_size(cr, 12);
  double wmax = 0;
  for (const auto& s : p.series) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.name.c_str(), &e);
    wmax = std::max(wmax, e.x_advance);
  }
  const double row = 18, bw = wmax + 50, bh = row * p.series.size() + 8;
  const double bx = p.legend_bottom_left ? f.left + 8 : f.right - bw - 8;
  const double by = p.legend_bottom_left ? f.bottom - bh - 8 : f.top + 8;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
  cairo_rectangle(cr, bx, by, bw, bh);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.5, 0.5, 0.5);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  for (size_t i = 0; i < p.series.size(); ++i) {
    const double y = by + 4 + row * (i + 0.5);
    PlotSeries sample{"", {0, 1}, {0, 0}, p.series[i].dashed};
    Frame lf{bx + 6, bx + 36, y - 1, y + 1, 0, 1, -1, 1, AxisScale::linear, AxisScale::linear};
    draw_series(cr, lf, sample, kPalette[i % (sizeof kPalette / sizeof kPalette[0])]);
    cairo_set_source_rgb(cr, 0, 0, 0);
    draw_text(cr, p.series[i].name, bx + 42, y, 0.0, 0.5, 12);
  }
}

}  // namespace

std::vector<double> axis_ticks(double lo, double hi, AxisScale scale) {
  std::vector<double> t;
  if (!(hi > lo)) return t;
  if (scale == AxisScale::log) {
    const bool fine = hi / lo < 1000;
    for (int d = static_cast<int>(std::floor(std::log10(lo))); d <= std::ceil(std::log10(hi)); ++d)
      for (double m : {1.0, 2.0, 5.0}) {
        if (m != 1.0 && !fine) continue;
        const double v = m * std::pow(10.0, d);
        if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) t.push_back(v);
      }
    return t;
  }
  const double raw = (hi - lo) / 8;  // aim for 5-10 ticks
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) { step = m * mag; break; }
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step)
    t.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return t;
}

void write_line_plot_png(const LinePlot& p, const std::string& path) {
  if (p.series.empty()) throw std::invalid_argument("line plot '" + p.title + "' has no series");
  for (const auto& s : p.series)
    if (s.x.size() != s.y.size())
      throw std::invalid_argument("line plot series '" + s.name + "': x and y differ in length");
  if (p.width_px < 200 || p.height_px < 150) throw std::invalid_argument("line plot too small");

  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, p.width_px, p.height_px), cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), cairo_destroy);
  draw_plot(cr.get(), p);
  cairo_surface_flush(surface.get());
  if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("drawing ") + path + ": " + cairo_status_to_string(cairo_status(cr.get())));
  write_atomically_by_name(path, [&](const std::string& tmp) {
    const cairo_status_t st = cairo_surface_write_to_png(surface.get(), tmp.c_str());
    if (st != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error("cannot write " + path + ": " + cairo_status_to_string(st));
  });
}

}  // namespace zg::report
