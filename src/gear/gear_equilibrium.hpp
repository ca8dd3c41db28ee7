// Where the fast stage comes to rest: its stable equilibria with the input held, found on
// solves (the paper's Fig. 12 measurement: hold the input, let the fast stage settle).
#pragma once
#include <functional>

#include "gear/gear_design.hpp"
#include "study/sliding_study.hpp"

namespace zg::gear {

// The stable zero a stage released at x0 settles into under the force F (N): it steps along
// F by F/k (k > 0, N/m; then by the secant slope of its last two solves while that is
// positive), at most max_step, until F changes sign, then regula falsi (Illinois) in the
// bracket, to |F| < ftol, a bracket narrower than xtol, or a secant or regula falsi step
// below xtol (that step's estimate returned, not solved).
double stable_root(const std::function<double(double)>& F, double x0, double k, double max_step, double ftol,
                   double xtol, bool& ok);

struct FastEquilibria {
  bool ok = false;
  double x_minus = 0, x_plus = 0;  // m, with the input at -a and +a
  double ratio = 0;                // (x_plus - x_minus) / 2a
  int positions = 0;               // solves spent
};
// On a study of the cell whose bodies include "input" and "fast" (force index i_fast, cell
// forces): the fast stage released at x_ref + n s for s = -a, +a. k_cell: its stiffness
// (N/m, cell) for the first steps; max_step: a quarter of its shortest cogging period.
// odd: the cell is mirror-symmetric (odd forces: F(-s, -x) = -F(s, x)); with x_ref on its
// mirror plane (0, within xtol) x*(-a) = -x*(+a) and only +a is solved; elsewhere both are.
FastEquilibria fast_equilibria(study::SlidingStudy& st, int i_fast, double n, double x_ref, double a, double k_cell,
                               double max_step, double ftol, double xtol, bool odd = false);

// The displacement ratio of a design on its periodic cell, from the nominal fast position
// (stable when the fast-stage cogging is weaker than the gearing; ok = false otherwise).
FastEquilibria displacement_ratio(const GearDesign& d, double a);

}  // namespace zg::gear
