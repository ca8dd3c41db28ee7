// Weighted L2 inner products of scalar fields over labelled elements:
//   G_l(j, k) = w_l * integral over the elements of label l of f_j f_k 2 pi r dr dz,
// the fields given as unknown vectors of one FE space (A = 0 where a node has no unknown).
// What a motional eddy-current loss needs (w = conductivity, f = dA/dx of each motion;
// study/eddy_damping.hpp), and a mass matrix in general. Symmetric positive semidefinite
// by construction.
#pragma once
#include <Eigen/Dense>
#include <map>
#include <vector>

#include "solver/magnetostatic_system.hpp"

namespace zg::solver {

// Labels with a weight (absent or 0: skipped); elements [0, elements) only (all if < 0).
// The fields' vectors may be shorter than the unknowns: missing entries count as zero.
std::map<int, Eigen::MatrixXd> weighted_gram(const MagnetostaticSystem& sys, const std::vector<Eigen::VectorXd>& fields,
                                             const std::map<int, double>& weight_of_label, int elements = -1);

}  // namespace zg::solver
