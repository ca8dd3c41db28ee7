// A small XY line-plot writer on cairo: several named series, title, axis labels (put the
// units in them), linear or logarithmic axes, optional vertical marker lines, a legend and tick
// labels. The PNG goes through write_atomically_by_name, so a plot is whole or absent.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace zg::report {

enum class AxisScale { linear, log };

struct PlotSeries {
  std::string name;  // legend text
  std::vector<double> x, y;
  bool dashed = false;
};

struct MarkerLine {
  double x = 0;
  std::string label;  // written next to the line, at the top
};

struct LinePlot {
  std::string title;
  std::string x_label;  // e.g. "frequency [Hz]"
  std::string y_label;  // e.g. "|X k / F| [-]"
  AxisScale x_scale = AxisScale::linear;
  AxisScale y_scale = AxisScale::linear;
  std::optional<std::pair<double, double>> x_range;  // default: the data's extent
  std::optional<std::pair<double, double>> y_range;
  std::vector<PlotSeries> series;
  std::vector<MarkerLine> markers;
  bool legend_bottom_left = false;  // else top right (marker labels are written at the top)
  int width_px = 960;
  int height_px = 640;
};

// Throws std::invalid_argument for an empty plot or mismatched x/y lengths, std::runtime_error
// if the file cannot be written. Points that are not finite (or not positive on a log axis) are
// skipped and break the line there.
void write_line_plot_png(const LinePlot& plot, const std::string& path);

// Tick positions chosen for an axis range (exposed for tests): 1-2-5 steps on a linear axis,
// decades (with 2 and 5 when fewer than three decades are shown) on a log axis.
std::vector<double> axis_ticks(double lo, double hi, AxisScale scale);

}  // namespace zg::report
