#include "tva/peak_search.hpp"

#include <cmath>
#include <stdexcept>

namespace zg::tva {
namespace {

// Golden-section search for a maximum inside [a, b] (f unimodal there: the scan bracketed it).
Peak refine_maximum(const std::function<double(double)>& f, double a, double b, double tol) {
  const double r = (std::sqrt(5.0) - 1) / 2;
  double c = b - r * (b - a), d = a + r * (b - a);
  double fc = f(c), fd = f(d);
  while (b - a > tol * std::max(1.0, std::abs(a) + std::abs(b))) {
    if (fc >= fd) {
      b = d; d = c; fd = fc;
      c = b - r * (b - a); fc = f(c);
    } else {
      a = c; c = d; fc = fd;
      d = a + r * (b - a); fd = f(d);
    }
  }
  const double x = (a + b) / 2;
  return Peak{x, f(x), false};
}

}  // namespace

std::vector<Peak> find_peaks(const std::function<double(double)>& f, const PeakScan& s) {
  if (s.points < 3 || !(s.hi > s.lo)) throw std::invalid_argument("find_peaks: bad scan interval");
  const int n = s.points;
  std::vector<double> x(n), y(n);
  for (int i = 0; i < n; ++i) {
    x[i] = s.lo + (s.hi - s.lo) * i / (n - 1);
    y[i] = f(x[i]);
  }
  std::vector<Peak> peaks;
  if (y[0] > y[1]) peaks.push_back(Peak{x[0], y[0], true});
  for (int i = 1; i + 1 < n; ++i) {
    // ">=" on the left only: a flat top yields one peak, not two.
    if (y[i] >= y[i - 1] && y[i] > y[i + 1]) {
      Peak p = refine_maximum(f, x[i - 1], x[i + 1], s.x_tolerance);
      if (p.value < y[i]) p = Peak{x[i], y[i], false};  // never worse than the sample
      peaks.push_back(p);
    }
  }
  if (y[n - 1] > y[n - 2]) peaks.push_back(Peak{x[n - 1], y[n - 1], true});
  return peaks;
}

Peak highest_peak(const std::function<double(double)>& f, const PeakScan& s) {
  const auto peaks = find_peaks(f, s);
  if (peaks.empty()) {
    // A constant curve: every point is a maximum.
    return Peak{s.lo, f(s.lo), true};
  }
  Peak best = peaks.front();
  for (const auto& p : peaks)
    if (p.value > best.value) best = p;
  return best;
}

}  // namespace zg::tva
