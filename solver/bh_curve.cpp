#include "solver/bh_curve.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/constants.hpp"

namespace zg::solver {

BHCurve::BHCurve(std::vector<double> Bt, std::vector<double> Ht) : B_(std::move(Bt)), H_(std::move(Ht)) {
  if (B_.size() != H_.size()) throw std::invalid_argument("B and H columns differ in length");
  if (B_.empty() || B_[0] != 0.0 || H_[0] != 0.0) {
    B_.insert(B_.begin(), 0.0);
    H_.insert(H_.begin(), 0.0);
  }
  if (B_.size() < 3) throw std::invalid_argument("a B-H table needs at least two points besides (0, 0)");
  for (size_t i = 1; i < B_.size(); ++i) {
    if (!(B_[i] > B_[i - 1]) || !(H_[i] > H_[i - 1]))
      throw std::invalid_argument("B-H table not strictly increasing at row " + std::to_string(i) +
                                  " (B = " + std::to_string(B_[i]) + " T, H = " + std::to_string(H_[i]) +
                                  " A/m)");
  }
  // Fritsch-Carlson slopes dH/dB; the last slope is 1/mu0 so the extension joins C1.
  const size_t n = B_.size();
  std::vector<double> d(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) d[i] = (H_[i + 1] - H_[i]) / (B_[i + 1] - B_[i]);
  slope_.assign(n, 0.0);
  slope_[0] = d[0];
  for (size_t i = 1; i + 1 < n; ++i) {
    if (d[i - 1] * d[i] <= 0) {
      slope_[i] = 0;
    } else {  // weighted harmonic mean keeps the interpolant monotone
      const double h0 = B_[i] - B_[i - 1], h1 = B_[i + 1] - B_[i];
      const double w1 = 2 * h1 + h0, w2 = h1 + 2 * h0;
      slope_[i] = (w1 + w2) / (w1 / d[i - 1] + w2 / d[i]);
    }
  }
  slope_[n - 1] = std::max(1.0 / kMu0, d[n - 2]);
  // Monotonicity limiter on the end segment (the imposed slope may be steep).
  const double a = slope_[n - 2] / d[n - 2], b = slope_[n - 1] / d[n - 2];
  if (a * a + b * b > 9) {
    const double t = 3 / std::sqrt(a * a + b * b);
    slope_[n - 2] = t * a * d[n - 2];
    slope_[n - 1] = t * b * d[n - 2];
  }
  bucket_scale_ = kBuckets / B_.back();
  // One segment back: a b whose bucket is k may lie an ulp below k / bucket_scale_.
  for (int k = 0; k < kBuckets; ++k) bucket_first_[k] = std::max(0, search_segment(k / bucket_scale_) - 1);
  // Energy at the nodes: Simpson is exact on each cubic segment.
  energy_at_.assign(n, 0.0);
  for (size_t i = 0; i + 1 < n; ++i) {
    const double m = 0.5 * (B_[i] + B_[i + 1]);
    energy_at_[i + 1] = energy_at_[i] + (B_[i + 1] - B_[i]) / 6 * (H_[i] + 4 * H(m) + H_[i + 1]);
  }
}

int BHCurve::search_segment(double b) const {
  auto it = std::upper_bound(B_.begin(), B_.end(), b);
  return std::clamp(static_cast<int>(it - B_.begin()) - 1, 0, static_cast<int>(B_.size()) - 2);
}

// The segment holding b: from the bucket's first segment, forward to the last table point at
// or below b (the binary search's answer, without its unpredictable branches: every
// nonlinear quadrature point of every assembly asks).
int BHCurve::segment(double b) const {
  const double u = b * bucket_scale_;
  if (!(u >= 0 && u < kBuckets)) return search_segment(b);
  int i = bucket_first_[static_cast<int>(u)];
  const int last = static_cast<int>(B_.size()) - 2;
  while (i < last && B_[i + 1] <= b) ++i;
  return i;
}

double BHCurve::H(double b) const {
  double h, d;
  H_and_slope(b, h, d);
  return h;
}

double BHCurve::dHdB(double b) const {
  double h, d;
  H_and_slope(b, h, d);
  return d;
}

void BHCurve::H_and_slope(double b, double& h_out, double& dhdb) const {
  if (b >= B_.back()) {
    h_out = H_.back() + (b - B_.back()) / kMu0;
    dhdb = 1.0 / kMu0;
    return;
  }
  const int i = segment(b);
  const double h = B_[i + 1] - B_[i], t = (b - B_[i]) / h;
  const double h00 = (1 + 2 * t) * (1 - t) * (1 - t), h10 = t * (1 - t) * (1 - t);
  const double h01 = t * t * (3 - 2 * t), h11 = t * t * (t - 1);
  h_out = h00 * H_[i] + h10 * h * slope_[i] + h01 * H_[i + 1] + h11 * h * slope_[i + 1];
  const double d00 = 6 * t * (t - 1) / h, d10 = (1 - t) * (1 - 3 * t), d11 = t * (3 * t - 2);
  dhdb = d00 * (H_[i] - H_[i + 1]) + d10 * slope_[i] + d11 * slope_[i + 1];
}

double BHCurve::energy(double b) const {
  if (b >= B_.back()) {
    const double db = b - B_.back();
    return energy_at_.back() + H_.back() * db + 0.5 * db * db / kMu0;
  }
  const int i = segment(b);
  const double m = 0.5 * (B_[i] + b);
  return energy_at_[i] + (b - B_[i]) / 6 * (H(B_[i]) + 4 * H(m) + H(b));
}

void BHCurve::reluctivity(double b2, double& nu, double& dnu_db2) const {
  const double b = std::sqrt(b2);
  if (b < 1e-9 * B_[1]) {  // linear limit at the origin
    nu = slope_[0];
    dnu_db2 = 0;
    return;
  }
  double h, dh;
  H_and_slope(b, h, dh);
  nu = h / b;
  dnu_db2 = (dh - nu) / (2 * b2);
}

}  // namespace zg::solver
