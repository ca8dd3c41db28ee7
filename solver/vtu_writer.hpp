// ParaView output (a post-operation): the triangles (quadratic ones for order 2) in the
// plane (x = r, y = z, in mm), on shared nodes, with nodal A and the flux 2 pi r A, per-cell
// B, |B|, H, integer tags with their names, and real-valued cell fields.
#pragma once
#include <Eigen/Dense>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "solver/magnetostatic_system.hpp"

namespace zg::solver {

// An integer per element (e.g. its region), and what each value means: written as field
// data arrays named "<name>_<value>_<label>" holding the value, so that ParaView's
// Information panel shows the legend.
struct CellTag {
  std::string name;
  std::vector<int> values;                          // per element
  std::vector<std::pair<int, std::string>> legend;  // (value, what it is), optional
};

// A real per element, its unit in its name (e.g. "demag_margin_kA_per_m").
struct CellField {
  std::string name;
  std::vector<double> values;  // per element
};

// Points are the FE nodes, shared between elements; an element that wraps across a periodic
// end (or a sliding band) is drawn at the coordinates it integrates over, on points of its
// own. Returns the number of points written.
size_t write_vtu(std::ostream& out, const MagnetostaticSystem& system, const Eigen::VectorXd& x,
                 const std::vector<CellTag>& tags, const std::vector<CellField>& fields = {});

// Element-centroid flux density (T), the piece plots and reports share.
void centroid_flux_density(const MagnetostaticSystem& system, const std::vector<double>& A, int e,
                           double& Br, double& Bz);

}  // namespace zg::solver
