// Stiffness figures of one stage from direct solves of its force at chosen positions, rather
// than from an interpolated force curve: a curve would have to resolve the shortest cogging
// ripple over a whole period (the prototype's fast stage: harmonics 42 and 56 of its 98 mm
// pitch, ~4 samples per 1.75 mm), while these figures only need the force near the stable
// point (local) or on the working stroke (describing function).
#pragma once
#include <functional>

namespace zg::gear {

using ForceAt = std::function<double(double)>;  // force on the stage at its shift x (N)

struct LocalStiffness {
  double k = 0;                // -dF/dx, five-point stencil (fourth order in delta)
  double k_central = 0;        // the central difference over +-delta (second order)
  double uncertainty = 0;      // |k - k_central|: the truncation of the central difference
  int solves = 0;
};
// -dF/dx at x from F at x -+ delta and x -+ 2 delta.
LocalStiffness local_stiffness(const ForceAt& F, double x, double delta);
// -dF/dx at x from F at x -+ S/2 and x -+ 3S/2 (fourth order in S: the error is
// 3/640 S^4 F^(5), (3/640) (k S)^4 of a harmonic of wavenumber k); k_central from x -+ S/2.
// Its four points lie S apart: on a sliding band of lattice S (mesh::band_lattice) they carry
// the same band error, which their differences cancel. `odd_about_x` (a mirror plane at x):
// F(x - 3S/2) is not asked for but taken as -F(x + 3S/2) + F(x - S/2) + F(x + S/2), the outer
// point's odd part plus the inner pair's even part (3 solves).
LocalStiffness local_stiffness_staggered(const ForceAt& F, double x, double S, bool odd_about_x = false);

struct DescribingStiffness {
  double k = 0;          // N/m: the describing-function stiffness at amplitude X
  double change = 0;     // |k_M - k_{M/2}| / |k_M| (or / scale): the quadrature's measured convergence
  int points = 0;        // M, trapezoid points in t over the period
  int solves = 0;        // distinct positions solved (M/2)
  bool converged = false;
};
// k_eff(X) = -(1 / (pi X)) * integral over a period of F(x0 + X sin t) sin t dt, the force's
// first Fourier coefficient along x0 + X sin t (the equivalent linear spring of a harmonic
// motion of amplitude X), by the trapezoid rule on M points in t: spectrally accurate for
// this periodic integrand once M exceeds twice the ripple's phase excursion 2 pi X / lambda.
// M starts at m0 (a multiple of 4) and doubles, reusing every solved position, while the
// estimate moves by more than tol from its M/2 subset, at most max_doublings times. Points
// with equal sin t share one solve, and t = 0, pi (sin t = 0) need none: M/2 solves. Each
// round's positions are solved in ascending order (a sweep). `scale` > 0: the change is
// measured against max(|k|, scale) instead of |k| (a small correction to a larger figure,
// whose tolerance is the figure's).
DescribingStiffness describing_stiffness_by_solves(const ForceAt& F, double x0, double X, int m0, double tol,
                                                   int max_doublings, double scale = 0);

}  // namespace zg::gear
