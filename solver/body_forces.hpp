// Axial forces on bodies (GetDP would call this a post-operation).
//
// Weighted Maxwell stress tensor (the method FEMM uses): for a body enclosed by vacuum,
//     F = - int_vacuum T . grad(w) dV,    T = (B B - |B|^2 I / 2) / mu0,
// for any w that is 1 on the body and 0 on every other body and on the far boundary. It
// integrates over a volume instead of a line, which averages out the noise of the FE
// field. Our w is the discrete harmonic function with those values (one Laplace solve,
// one factorisation for all bodies: only the boundary values change between bodies).
//
// The same w drives the independent check: move the body's mesh by +-delta * w (the body
// rigidly, the vacuum around it stretched, topology unchanged), re-solve, and difference
// the minimised energy: F = -(Pi(+delta) - Pi(-delta)) / (2 delta) (co-energy change at
// constant sources).
#pragma once
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "solver/magnetostatic_system.hpp"

namespace zg::solver {

class ForceMasks {
 public:
  // body_of_label[label + 1]: body index (>= 0) of that region, or -1 for vacuum.
  ForceMasks(const MagnetostaticSystem& system, const std::vector<int>& body_of_label, int num_bodies);
  int num_bodies() const { return static_cast<int>(w_.size()); }
  // Mask value per mesh vertex of body b.
  const std::vector<double>& mask(int b) const { return w_[b]; }
  // Elements where some mask varies (vacuum next to a body): the only ones forces visit.
  const std::vector<int>& stress_elements() const { return stress_elements_; }
  // Pairs of bodies that touch without vacuum between them (their mutual force is not
  // captured by a vacuum stress integral); empty when the model is fine.
  const std::vector<std::pair<int, int>>& touching_bodies() const { return touching_; }

 private:
  std::vector<std::vector<double>> w_;
  std::vector<int> stress_elements_;
  std::vector<std::pair<int, int>> touching_;
};

// Axial force on every body (N) by the weighted Maxwell stress tensor.
std::vector<double> maxwell_stress_forces(const MagnetostaticSystem& system, const ForceMasks& masks,
                                          const Eigen::VectorXd& x);

}  // namespace zg::solver
