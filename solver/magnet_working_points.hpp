// Where each permanent magnet works on its recoil line: the field component along its own
// magnetisation, H . M_hat (A/m). It is negative where the magnet is opposed; the magnet
// demagnetises irreversibly where it falls below the knee (about -Hcj). The worst point is
// a local one (an edge next to an opposing pole), so the post-operation works per element;
// it takes the element's mean (quadrature-weighted), not a point value, because at a sharp
// corner of a magnet the point field is singular and would grow without bound under mesh
// refinement while the demagnetised volume it stands for shrinks to nothing.
#pragma once
#include <Eigen/Dense>
#include <map>
#include <vector>

#include "solver/magnetostatic_system.hpp"

namespace zg::solver {

// Per element: the mean of H . M_hat over the element (A/m); +infinity for elements that are
// not magnets.
std::vector<double> magnet_field_along_magnetisation(const MagnetostaticSystem& sys, const Eigen::VectorXd& x);

// Per region label with magnets: the working point that all but `fraction` of the region's
// volume stays above (the volume-weighted quantile of the element means). A knee crossed
// only in a vanishing corner volume does not lose the magnet; a quantile converges under
// refinement where the minimum over elements would not.
// With a knee for the label (H . M_hat below which the magnet loses magnetisation for good,
// A/m, negative), also the share of the ring's volume whose element means lie below it: how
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
