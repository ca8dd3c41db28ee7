// Periodic force-shift curves and what the gear analysis reads from them.
//
// A stage's force over one period of its motion is a smooth periodic function, so a uniform
// sample of N positions determines its trigonometric interpolant exactly up to harmonic
// N/2 - 1. Peaks (stall), zero crossings (equilibria), slopes (stiffnesses), harmonic
// amplitudes (the gearing term and the cogging beyond it) and describing-function
// stiffnesses are all read from that interpolant — spectrally accurate, where linear
// interpolation or finite differences of the samples would be first or second order.
#pragma once
#include <functional>
#include <vector>

namespace zg::gear {

struct ForceCurve {
  std::vector<double> shift;  // m, uniform over one period starting at shift[0]
  std::vector<double> force;  // N per device (cell force x common lengths in the device)
};

// The trigonometric interpolant of a curve sampled uniformly over `period`.
class TrigInterpolant {
 public:
  TrigInterpolant(const ForceCurve& c, double period);
  double value(double x) const;
  double slope(double x) const;                 // dF/dx (N/m)
  double harmonic_amplitude(int k) const;       // |c_k| of F = mean + sum c_k cos(k w x + phi_k)
  int max_harmonic() const { return static_cast<int>(a_.size()) - 1; }
  double period() const { return period_; }
  // Peak-to-peak / 2 of the curve with the mean and harmonic `keep` removed (on a fine grid).
  double ripple_without(int keep) const;
  // Where the first harmonic alone, c_1 cos(w x + phi_1), falls through zero (its stable
  // point), and its slope there, -w |c_1|: the gearing's own rest position, whatever the ripple.
  double fundamental_stable_point() const;

 private:
  double x0_, period_, mean_ = 0;
  std::vector<double> a_, b_;  // cosine / sine coefficients, index = harmonic (0 unused)
};

struct Equilibrium {
  double x;      // m
  double slope;  // dF/dx there (N/m), negative when stable
};
// Stable equilibria (F = 0, dF/dx < 0) over one period, located on the interpolant.
std::vector<Equilibrium> stable_points(const TrigInterpolant& f);
// The one nearest x_ref, measured periodically. Requires a non-empty list.
Equilibrium nearest(const std::vector<Equilibrium>& eq, double x_ref, double period);

// Largest |F| over one period on the interpolant; its position in x_at.
double peak_abs(const TrigInterpolant& f, double& x_at);

// The static test's largest |dF/dx| over x_eq -+ H, read at H/100 apart from `slope`.
// `offset` (N/m) is a correction measured at x_eq only (the slope's error there, from direct
// solves): it is added where the largest slope is x_eq's own (within one reading of it, as on
// a mirror-symmetric cell), and not elsewhere, where nothing measured it (x_eq's own reading
// is corrected either way).
struct LargestSlope {
  double slope = 0;  // N/m, |dF/dx|
  double x = 0;      // m, where
  bool corrected = false;
};
LargestSlope largest_slope(const std::function<double(double)>& slope, double x_eq, double H, double offset);

// First-harmonic (describing-function) stiffness around xe at amplitude X:
// k = -(1/(pi X)) int_0^{2 pi} F(xe + X sin t) sin t dt.
double describing_stiffness(const TrigInterpolant& f, double xe, double X);
double describing_stiffness(const ForceCurve& c, double period, double xe, double X);

}  // namespace zg::gear
