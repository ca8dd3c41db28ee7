// Maxima of a response curve |H(x)| on an interval: a fine uniform scan finds every local
// maximum that is wider than the scan step, then golden-section search refines each one inside
// its bracket. A coarse grid alone would under-read sharp, lightly damped peaks and make the
// minimax tuning chase grid points.
#pragma once
#include <functional>
#include <vector>

namespace zg::tva {

struct Peak {
  double x = 0;      // abscissa of the maximum
  double value = 0;  // function value there
  bool at_boundary = false;  // the maximum is an end of the interval (the curve still rises)
};

struct PeakScan {
  double lo = 0;
  double hi = 1;
  int points = 4001;          // scan samples (>= 3)
  double x_tolerance = 1e-10; // golden-section bracket width, relative to |x|
};

// All local maxima on [lo, hi] (ends included when the curve rises toward them), by increasing x.
std::vector<Peak> find_peaks(const std::function<double(double)>& f, const PeakScan& scan);

// The highest of find_peaks.
Peak highest_peak(const std::function<double(double)>& f, const PeakScan& scan);

}  // namespace zg::tva
