// A field map a person can look at: |B| as a colour map, flux lines (contours of
// 2 pi r A), region outlines, a colour bar and axes in mm. Written atomically as PNG.
#pragma once
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "solver/magnetostatic_system.hpp"

namespace zg::report {

struct FieldMapView {
  double r0, r1, z0, z1;  // window (m)
  std::string title;
  int flux_lines = 30;
  double b_max = 0;       // colour scale top (T); 0: from the data (capped at 2.5 T)
};

struct Outline {
  double r0, r1, z0, z1;
};

void write_field_map_png(const std::string& path, const solver::MagnetostaticSystem& system,
                         const Eigen::VectorXd& x, const FieldMapView& view,
                         const std::vector<Outline>& outlines);

}  // namespace zg::report
