#include "gear/local_stiffness.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace zg::gear {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

LocalStiffness local_stiffness(const ForceAt& F, double x, double delta) {
  if (!(delta > 0)) throw std::invalid_argument("local_stiffness: delta must be > 0");
  // Ascending, as a sweep: the solver's warm start follows.
  const double f_m2 = F(x - 2 * delta), f_m1 = F(x - delta), f_p1 = F(x + delta), f_p2 = F(x + 2 * delta);
  LocalStiffness s;
  s.solves = 4;
  s.k_central = -(f_p1 - f_m1) / (2 * delta);
  s.k = -(8 * (f_p1 - f_m1) - (f_p2 - f_m2)) / (12 * delta);
  s.uncertainty = std::abs(s.k - s.k_central);
  return s;
}

LocalStiffness local_stiffness_staggered(const ForceAt& F, double x, double S, bool odd_about_x) {
  if (!(S > 0)) throw std::invalid_argument("local_stiffness_staggered: S must be > 0");
  // Ascending, as a sweep.
  const double f_m3_solved = odd_about_x ? 0 : F(x - 1.5 * S);
  const double f_m1 = F(x - 0.5 * S), f_p1 = F(x + 0.5 * S), f_p3 = F(x + 1.5 * S);
  const double f_m3 = odd_about_x ? -f_p3 + f_m1 + f_p1 : f_m3_solved;
  LocalStiffness s;
  s.solves = odd_about_x ? 3 : 4;
  s.k_central = -(f_p1 - f_m1) / S;
  s.k = -(27 * (f_p1 - f_m1) - (f_p3 - f_m3)) / (24 * S);
  s.uncertainty = std::abs(s.k - s.k_central);
  return s;
}

DescribingStiffness describing_stiffness_by_solves(const ForceAt& F, double x0, double X, int m0, double tol,
                                                   int max_doublings, double scale) {
  if (!(X > 0) || m0 < 8 || m0 % 4 != 0)
    throw std::invalid_argument("describing_stiffness_by_solves: X > 0 and m0 a multiple of 4 (>= 8) required");
  // Forces keyed by j at the current M: t_j = 2 pi j / M, j in [-M/4, M/4] (t and pi - t
  // share sin t); j = 0 contributes nothing.
  std::map<int, double> f;
  DescribingStiffness d;
  int M = m0;
  double previous = 0;
  for (int round = 0;; ++round) {
    for (int j = -M / 4; j <= M / 4; ++j) {  // ascending x
      if (j == 0 || f.count(j)) continue;
      f[j] = F(x0 + X * std::sin(2 * kPi * j / M));
      d.solves++;
    }
    // Sum over the full period: the two ends once, the interior twice (t and pi - t).
    auto estimate = [&](int step) {  // step 1: all M points; step 2: the M/2 subset
      double s = 0;
      for (const auto& [j, v] : f) {
        if (j % step) continue;
        const double w = std::abs(j) == M / 4 ? 1.0 : 2.0;
        s += w * v * std::sin(2 * kPi * j / M);
      }
      return -2.0 * step * s / (M * X);
    };
    d.k = estimate(1);
    d.points = M;
    const double coarse = round == 0 ? estimate(2) : previous;
    const double against = std::max(std::abs(d.k), scale);
    d.change = against != 0 ? std::abs(d.k - coarse) / against : std::abs(d.k - coarse);
    d.converged = d.change <= tol;
    if (d.converged || round == max_doublings) return d;
    previous = d.k;
    std::map<int, double> g;  // re-key to 2M
    for (const auto& [j, v] : f) g[2 * j] = v;
    f = std::move(g);
    M *= 2;
  }
}

}  // namespace zg::gear
