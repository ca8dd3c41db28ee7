#include "gear/force_curve.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace zg::gear {
namespace {
constexpr double kPi = 3.14159265358979323846;

double periodic_distance(double a, double b, double period) {
  double d = std::fmod(std::abs(a - b), period);
  return std::min(d, period - d);
}
}  // namespace

TrigInterpolant::TrigInterpolant(const ForceCurve& c, double period) : x0_(c.shift.at(0)), period_(period) {
  const int n = static_cast<int>(c.force.size());
  if (n < 3 || period <= 0) throw std::invalid_argument("a periodic curve needs at least 3 samples");
  // DFT; for even n the Nyquist cosine is halved so the interpolant is real and passes
  // through every sample, and its sine (zero at the samples) is dropped.
  const int kmax = n / 2;
  a_.assign(kmax + 1, 0.0), b_.assign(kmax + 1, 0.0);
  for (int i = 0; i < n; ++i) mean_ += c.force[i] / n;
  for (int k = 1; k <= kmax; ++k) {
    for (int i = 0; i < n; ++i) {
      const double th = 2 * kPi * k * i / n;
      a_[k] += 2 * c.force[i] * std::cos(th) / n;
      b_[k] += 2 * c.force[i] * std::sin(th) / n;
    }
  }
  if (n % 2 == 0) a_[kmax] *= 0.5, b_[kmax] = 0;
}

double TrigInterpolant::value(double x) const {
  const double w = 2 * kPi / period_, t = w * (x - x0_);
  double s = mean_;
  for (size_t k = 1; k < a_.size(); ++k) s += a_[k] * std::cos(k * t) + b_[k] * std::sin(k * t);
  return s;
}

double TrigInterpolant::slope(double x) const {
  const double w = 2 * kPi / period_, t = w * (x - x0_);
  double s = 0;
  for (size_t k = 1; k < a_.size(); ++k) s += k * w * (-a_[k] * std::sin(k * t) + b_[k] * std::cos(k * t));
  return s;
}

double TrigInterpolant::harmonic_amplitude(int k) const {
  if (k < 1 || k > max_harmonic()) return 0;
  return std::hypot(a_[k], b_[k]);
}

double TrigInterpolant::ripple_without(int keep) const {
  const int m = 16 * static_cast<int>(a_.size()) + 64;
  const double w = 2 * kPi / period_;
  double lo = 1e300, hi = -1e300;
  for (int i = 0; i < m; ++i) {
    const double t = 2 * kPi * i / m;
    double r = value(x0_ + t / w) - mean_;
    if (keep >= 1 && keep <= max_harmonic()) r -= a_[keep] * std::cos(keep * t) + b_[keep] * std::sin(keep * t);
    lo = std::min(lo, r), hi = std::max(hi, r);
  }
  return 0.5 * (hi - lo);
}

double TrigInterpolant::fundamental_stable_point() const {
  // a cos t + b sin t = R cos(t - phi): a zero with a negative slope at t = phi + pi / 2.
  if (a_.size() < 2) return x0_;
  const double w = 2 * kPi / period_, t = std::atan2(b_[1], a_[1]) + 0.5 * kPi;
  const double x = t / w;
  return x0_ + x - period_ * std::floor(x / period_);
}

std::vector<Equilibrium> stable_points(const TrigInterpolant& f) {
  // Scan a grid fine against the highest harmonic for sign changes + -> -, then bisect.
  const int m = 8 * (f.max_harmonic() + 1) + 32;
  const double h = f.period() / m;
  std::vector<Equilibrium> out;
  // The grid's values once, the period's end taken as its start: a zero exactly on a grid
  // point (a mirror-symmetric curve's F(0) = 0) is then seen by exactly one interval, which
  // separately rounded values at 0 and at the period could both miss.
  std::vector<double> g(m + 1);
  for (int i = 0; i < m; ++i) g[i] = f.value(i * h);
  g[m] = g[0];
  for (int i = 0; i < m; ++i) {
    double a = i * h, b = (i + 1) * h;
    const double fa = g[i], fb = g[i + 1];
    if (!(fa > 0 && fb <= 0)) continue;
    for (int it = 0; it < 60 && b - a > 1e-12 * f.period(); ++it) {
      const double c = 0.5 * (a + b), fc = f.value(c);
      (fc > 0 ? a : b) = c;
    }
    const double x = 0.5 * (a + b);
    out.push_back({x, f.slope(x)});
  }
  return out;
}

Equilibrium nearest(const std::vector<Equilibrium>& eq, double x_ref, double period) {
  return *std::min_element(eq.begin(), eq.end(), [&](const Equilibrium& a, const Equilibrium& b) {
    return periodic_distance(a.x, x_ref, period) < periodic_distance(b.x, x_ref, period);
  });
}

double peak_abs(const TrigInterpolant& f, double& x_at) {
  const int m = 8 * (f.max_harmonic() + 1) + 32;
  const double h = f.period() / m;
  int best = 0;
  double fbest = -1;
  for (int i = 0; i < m; ++i)
    if (std::abs(f.value(i * h)) > fbest) fbest = std::abs(f.value(i * h)), best = i;
  // Golden-section refinement of |F| on the bracket around the grid's best point.
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double a = (best - 1) * h, b = (best + 1) * h;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = std::abs(f.value(c)), fd = std::abs(f.value(d));
  for (int k = 0; k < 80 && b - a > 1e-13 * f.period(); ++k) {
    if (fc > fd) b = d, d = c, fd = fc, c = b - g * (b - a), fc = std::abs(f.value(c));
    else a = c, c = d, fc = fd, d = a + g * (b - a), fd = std::abs(f.value(d));
  }
  x_at = 0.5 * (a + b);
  x_at -= std::floor(x_at / f.period()) * f.period();
  return std::abs(f.value(x_at));
}

LargestSlope largest_slope(const std::function<double(double)>& slope, double x_eq, double H, double offset) {
  constexpr int kReadings = 100;
  LargestSlope r;
  int at = 0;
  for (int k = -kReadings; k <= kReadings; ++k)
    if (const double s = std::abs(slope(x_eq + H * k / kReadings)); s > r.slope) r.slope = s, at = k;
  r.x = x_eq + H * at / kReadings;
  if (offset == 0) return r;
  if (std::abs(at) > 1) {  // elsewhere; x_eq's own reading, corrected, still counts
    if (const double s = std::abs(slope(x_eq) + offset); s > r.slope) r.slope = s, r.x = x_eq, r.corrected = true;
    return r;
  }
  r.corrected = true, r.slope = 0;
  for (int k = -kReadings; k <= kReadings; ++k)
    if (const double s = std::abs(slope(x_eq + H * k / kReadings) + offset); s > r.slope) r.slope = s, r.x = x_eq + H * k / kReadings;
  return r;
}

double describing_stiffness(const TrigInterpolant& f, double xe, double X) {
  const int m = 256;
  double s = 0;
  for (int k = 0; k < m; ++k) {
    const double t = 2 * kPi * (k + 0.5) / m;
    s += f.value(xe + X * std::sin(t)) * std::sin(t);
  }
  return -(2 * kPi / m) * s / (kPi * X);
}

double describing_stiffness(const ForceCurve& c, double period, double xe, double X) {
  return describing_stiffness(TrigInterpolant(c, period), xe, X);
}

}  // namespace zg::gear
