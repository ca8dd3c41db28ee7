// The reusable cairo line-plot writer: tick choice, a PNG that appears whole, and refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "report/line_plot.hpp"

using namespace zg::report;
namespace fs = std::filesystem;

TEST(TvaLinePlot, TicksLinearAndLog) {
  const std::vector<double> lin = axis_ticks(0, 1, AxisScale::linear);
  ASSERT_EQ(lin.size(), 6u);  // 0, 0.2, ..., 1
  EXPECT_NEAR(lin[1], 0.2, 1e-12);
  EXPECT_NEAR(lin.back(), 1.0, 1e-12);
  EXPECT_EQ(axis_ticks(0.1, 1000, AxisScale::log), (std::vector<double>{0.1, 1, 10, 100, 1000}));
  const auto fine = axis_ticks(0.5, 30, AxisScale::log);  // < 3 decades: 1-2-5 steps
  EXPECT_EQ(fine.front(), 0.5);
  EXPECT_EQ(fine.back(), 20);
}

TEST(TvaLinePlot, WritesAPngAndRefusesBadPlots) {
  std::string t = (fs::temp_directory_path() / "zgear_plot_XXXXXX").string();
  const fs::path dir = ::mkdtemp(t.data());
  LinePlot p;
  p.title = "test";
  p.x_label = "x [s]";
  p.y_label = "y [m]";
  p.y_scale = AxisScale::log;
  PlotSeries a{"a", {}, {}, false}, b{"b (dashed)", {}, {}, true};
  for (int i = 0; i <= 100; ++i) {
    a.x.push_back(i * 0.1);
    a.y.push_back(std::exp(i * 0.05));
    b.x.push_back(i * 0.1);
    b.y.push_back(i == 50 ? -1.0 : 2.0);  // a non-positive value on a log axis is skipped
  }
  p.series = {a, b};
  p.markers = {{5.0, "marker"}};
  const fs::path png = dir / "plot.png";
  write_line_plot_png(p, png.string());
  std::ifstream in(png, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");

  LinePlot empty;
  EXPECT_THROW(write_line_plot_png(empty, (dir / "e.png").string()), std::invalid_argument);
  LinePlot bad = p;
  bad.series[0].y.pop_back();
  EXPECT_THROW(write_line_plot_png(bad, (dir / "b.png").string()), std::invalid_argument);
  EXPECT_THROW(write_line_plot_png(p, (dir / "no_such_dir" / "p.png").string()), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "e.png"));
  EXPECT_FALSE(fs::exists(dir / "b.png"));
  fs::remove_all(dir);
}
