// Motional eddy-current damping at low magnetic Reynolds number.
//
// At a vibration absorber's frequencies the currents that motion induces barely change the
// field, so a conductor sees the magnetostatic solution A_phi(r, z; x) for the stage shifts
// x, and the damping is their Joule loss. A conductor riding on a stage carries
//   J_phi = -sigma sum_j v_j D_j A,   D_j A = dA/dx_j in the conductor's own frame
// (for the conductor's own stage that is dA/dx_j + dA/dz: v x B). In a sliding study every
// strip's nodes move with their strip, so the central difference of the solution at a node
// between shifts x_j - h and x_j + h IS D_j A there, whichever body the node belongs to.
// The loss is v^T C v with
//   C_jl = sum_conductors sigma integral D_j A D_l A 2 pi r dr dz   (N s/m),
// symmetric positive semidefinite: the damping matrix of the stages against the rest.
// Valid while every conductor is thin against its skin depth at the frequencies of
// interest (skin_depth); laminated materials carry no azimuthal current and are skipped.
#pragma once
#include <Eigen/Dense>
#include <map>
#include <string>
#include <vector>

#include "study/sliding_study.hpp"

namespace zg::study {

struct ConductorDamping {
  std::string region, body, material;
  double conductivity = 0;  // S/m
  double mu_r = 1;          // for the skin depth: linear mu_r, a table's largest B / (mu0 H)
  double thickness = 0;     // m: the region's smaller side (radial or axial)
  Eigen::MatrixXd C;        // N s/m over the stages: this region's share
};

struct EddyDamping {
  std::vector<std::string> stages;  // the moving bodies, in C's order
  double step = 0;                  // m: half the central differences' span
  Eigen::MatrixXd C;                // N s/m of the study's model (a periodic cell's, for a cell)
  std::vector<ConductorDamping> conductors;  // every conducting, non-laminated region
};

// Four solves per stage (at `at` -/+ step along it) and one at `at`; the study is left at `at`.
// Throws std::invalid_argument for a stage that is not a body of the model.
EddyDamping eddy_damping(SlidingStudy& st, const std::map<std::string, double>& at,
                         const std::vector<std::string>& stages, double step);

// sqrt(2 / (omega mu0 mu_r sigma)) at frequency f (Hz); infinite for sigma = 0 or f = 0.
double skin_depth(double conductivity, double mu_r, double frequency_Hz);

}  // namespace zg::study
