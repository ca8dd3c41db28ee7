#include "gear/amplitude_curve.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace zg::gear {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kPoints = 512;  // trapezoid points in t over a period (ripple phase excursions << 256)

// Cubic Hermite interpolation on a non-uniform grid, slopes by (one-sided at the ends)
// finite differences.
class Hermite {
 public:
  Hermite(std::vector<double> x, std::vector<double> f) : x_(std::move(x)), f_(std::move(f)), d_(x_.size()) {
    const size_t n = x_.size();
    for (size_t i = 0; i < n; ++i) {
      const size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
      d_[i] = (f_[b] - f_[a]) / (x_[b] - x_[a]);
    }
  }
  double operator()(double x) const {
    const size_t i = std::clamp<size_t>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin(), 1, x_.size() - 1) - 1;
    const double h = x_[i + 1] - x_[i], t = (x - x_[i]) / h;
    const double h00 = (1 + 2 * t) * (1 - t) * (1 - t), h10 = t * (1 - t) * (1 - t);
    const double h01 = t * t * (3 - 2 * t), h11 = t * t * (t - 1);
    return h00 * f_[i] + h10 * h * d_[i] + h01 * f_[i + 1] + h11 * h * d_[i + 1];
  }
  double lo() const { return x_.front(); }
  double hi() const { return x_.back(); }

 private:
  std::vector<double> x_, f_, d_;
};

}  // namespace

AmplitudeCurve amplitude_curve(const std::vector<double>& x, const std::vector<double>& F, double x0,
                               const std::vector<double>& amplitudes, bool odd) {
  if (x.size() != F.size() || x.size() < 4) throw std::invalid_argument("amplitude_curve: at least 4 grid points");
  if (!std::is_sorted(x.begin(), x.end())) throw std::invalid_argument("amplitude_curve: grid not ascending");
  std::vector<double> gx, gf;
  if (odd) {  // the mirror image below x0, then the grid itself (x0 once)
    for (size_t i = x.size(); i-- > 0;)
      if (x[i] > x0) gx.push_back(2 * x0 - x[i]), gf.push_back(-F[i]);
    for (size_t i = 0; i < x.size(); ++i)
      if (x[i] >= x0) gx.push_back(x[i]), gf.push_back(x[i] == x0 ? 0.0 : F[i]);
  } else {
    gx = x, gf = F;
  }
  const Hermite f(gx, gf);
  AmplitudeCurve c;
  for (double X : amplitudes) {
    if (!(X > 0) || x0 - X < f.lo() - 1e-12 || x0 + X > f.hi() + 1e-12)
      throw std::invalid_argument("amplitude_curve: the amplitude leaves the solved grid");
    double s = 0;
    for (int j = 0; j < kPoints; ++j) {
      const double t = 2 * kPi * j / kPoints;
      s += f(x0 + X * std::sin(t)) * std::sin(t);
    }
    c.amplitude.push_back(X);
    c.k_effective.push_back(-2.0 * s / (kPoints * X));
  }
  return c;
}

}  // namespace zg::gear
