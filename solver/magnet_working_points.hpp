// Where each permanent magnet works on its recoil line: the field component along its own
// magnetisation, H . M_hat (A/m). It is negative where the magnet is opposed; the magnet
// demagnetises irreversibly where it falls below the knee (about -Hcj). The worst point is
// a local one (an edge next to an opposing pole) and at a sharp corner the point field is
// singular: its minimum would grow without bound under refinement while the demagnetised
// volume it stands for shrinks to nothing. So the figures are volume statistics, which
// converge: the working point all but a small share of the volume stays above, and the share
// past the knee.
#pragma once
#include <Eigen/Dense>
#include <map>
#include <vector>

#include "solver/magnetostatic_system.hpp"

namespace zg::solver {

// Per element: the mean of H . M_hat over the element (A/m); +infinity for elements that are
// not magnets. (A map to look at: the figures below sample the quadrature points.)
std::vector<double> magnet_field_along_magnetisation(const MagnetostaticSystem& sys, const Eigen::VectorXd& x);

// Per region label with magnets: the working point that all but `fraction` of the region's
// volume stays above (the volume-weighted quantile of H . M_hat over the elements' quadrature
// points, each point its weight's share of its element; interpolated between the points'
// cumulative-volume midpoints). A knee crossed only in a vanishing corner volume does not lose
// the magnet; a quantile converges under refinement where the minimum would not. Sampled at
// quadrature points rather than element means, and interpolated rather than read off the
// first sample past the fraction, it moves continuously with the mesh: a sizing search
// re-meshes every candidate, and on the prototype's coarse cell, re-meshed by moves of a few
// um, element means read a 0.5 % quantile with a 2.6 kA/m standard deviation (two meshing
// states 6 kA/m apart), these points 0.14 kA/m (bench/bench_demag_noise.cpp); at the fast
// stage's positions 2.7 and 1.6 kA/m: the coarse mesh's corner there still jumps.
// With a knee for the label (H . M_hat below which the magnet loses magnetisation for good,
// A/m, negative), also the share of the ring's volume past it (over the same points): how
// much of the magnet a knee crossing costs, not only whether one happens.
struct MagnetWorkingPoint {
  int label = -1;
  double field = 0;   // H . M_hat (A/m) at the quantile
  double volume = 0;  // m^3, the ring's
  double share_past_knee = 0;  // of the volume, 0..1 (0 where no knee was given)
};
std::vector<MagnetWorkingPoint> magnet_working_points(const MagnetostaticSystem& sys, const Eigen::VectorXd& x,
                                                      double fraction,
                                                      const std::map<int, double>& knee_by_label = {});

}  // namespace zg::solver
