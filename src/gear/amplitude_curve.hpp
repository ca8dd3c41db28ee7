// The fast stage's stiffness against its amplitude (issue 10: amplitude-aware tuning): the
// describing-function stiffness k_eff(X) of a force F(x) known on a fine grid about the
// stable point x0, for many amplitudes X at once. F is interpolated by cubic Hermite pieces
// (slopes by central differences) and the describing integral taken by the trapezoid rule in
// t on the interpolant, so the amplitudes cost no solves beyond the grid's.
#pragma once
#include <vector>

namespace zg::gear {

struct AmplitudeCurve {
  std::vector<double> amplitude;    // m
  std::vector<double> k_effective;  // N/m
};

// x: ascending grid positions (m), F their forces (N); x0 the stable point. With odd = true
// the grid may cover x >= x0 only and F(x0 - u) = -F(x0 + u) supplies the rest (a mirror-
// symmetric cell). Every amplitude must keep x0 +- X on the grid (std::invalid_argument).
AmplitudeCurve amplitude_curve(const std::vector<double>& x, const std::vector<double>& F, double x0,
                               const std::vector<double>& amplitudes, bool odd);

}  // namespace zg::gear
