// ParaView output (a post-operation): the triangles (quadratic ones for order 2) in the
// plane (x = r, y = z), nodal A, and per-cell B, |B|, H and integer tags.
#pragma once
#include <Eigen/Dense>
#include <ostream>
#include <string>
#include <vector>

#include "solver/magnetostatic_system.hpp"

namespace zg::solver {

struct CellTag {
  std::string name;
  std::vector<int> values;  // per element
};

void write_vtu(std::ostream& out, const MagnetostaticSystem& system, const Eigen::VectorXd& x,
               const std::vector<CellTag>& tags);

// Element-centroid flux density (T), the piece plots and reports share.
void centroid_flux_density(const MagnetostaticSystem& system, const std::vector<double>& A, int e,
                           double& Br, double& Bz);

}  // namespace zg::solver
