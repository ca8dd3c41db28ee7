#include "solver/magnet_working_points.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <limits>
#include <optional>

#include "solver/reference_element.hpp"

namespace zg::solver {

namespace {

// Calls visit(element, H . M_hat A/m, volume m^3) at every quadrature point of the magnets'
// elements: each point stands for its weight's share of its element's ring volume (the rule's
// own partition of the element).
template <class Visit>
void for_each_magnet_point(const MagnetostaticSystem& sys, const Eigen::VectorXd& x, Visit visit) {
  const std::vector<double> A = sys.field_values(x);
  const auto& corners = sys.space().corners;
  constexpr double two_pi = 2 * 3.14159265358979323846;
  for (size_t e = 0; e < sys.labels().size(); ++e) {
    const int el = static_cast<int>(e);
    const MaterialLaw& law = sys.physics_of_element(el).law;
    if (law.kind != MaterialLaw::Kind::Magnet) continue;
    const double br = std::hypot(law.br_r, law.br_z);
    if (br <= 0) continue;
    const auto& c = corners[e];
    const double area = 0.5 * std::abs((c[1].r - c[0].r) * (c[2].z - c[0].z) - (c[2].r - c[0].r) * (c[1].z - c[0].z));
    for (const QuadPoint& q : triangle_rule()) {
      double Br, Bz, r, z;
      sys.flux_density(el, A, q.xi, q.eta, Br, Bz, r, z);
      const MaterialPoint p = evaluate(law, Br, Bz);
      visit(el, (p.Hr * law.br_r + p.Hz * law.br_z) / br, two_pi * r * 2 * q.weight * area);
    }
  }
}

// The value below which `fraction` of the volume lies, from the first m samples sorted by value
// (the lowest m of them): each sample's value placed at the middle of its interval of
// cumulative volume, linear between, so that the quantile moves continuously as the mesh (and
// with it the samples) changes. Empty when the first m do not reach it.
std::optional<double> volume_quantile(const std::vector<std::pair<double, double>>& v, size_t m, double fraction,
                                      double total) {
  const double t = fraction * total;
  double acc = 0, prev_mid = 0, prev = v.front().first;
  for (size_t i = 0; i < m; ++i) {
    const double mid = acc + 0.5 * v[i].second;
    if (mid >= t) return i == 0 ? v[0].first : prev + (v[i].first - prev) * (t - prev_mid) / (mid - prev_mid);
    acc += v[i].second, prev_mid = mid, prev = v[i].first;
  }
  if (m == v.size()) return v.back().first;
  return std::nullopt;
}

}  // namespace

std::vector<double> magnet_field_along_magnetisation(const MagnetostaticSystem& sys, const Eigen::VectorXd& x) {
  const size_t ne = sys.labels().size();
  std::vector<double> sum(ne, 0), volume(ne, 0), out(ne, std::numeric_limits<double>::infinity());
  for_each_magnet_point(sys, x, [&](int e, double h, double v) { sum[e] += h * v, volume[e] += v; });
  for (size_t e = 0; e < ne; ++e)
    if (volume[e] > 0) out[e] = sum[e] / volume[e];
  return out;
}

std::vector<MagnetWorkingPoint> magnet_working_points(const MagnetostaticSystem& sys, const Eigen::VectorXd& x,
                                                      double fraction, const std::map<int, double>& knee_by_label) {
  std::vector<MagnetWorkingPoint> out;
  std::map<int, std::vector<std::pair<double, double>>> by_label;  // (H . M_hat, volume)
  for_each_magnet_point(sys, x, [&](int e, double h, double v) { by_label[sys.labels()[e]].push_back({h, v}); });
  for (auto& [label, v] : by_label) {
    double total = 0;
    for (const auto& p : v) total += p.second;
    // Only the lowest samples matter: sort the lowest m alone (partitioned off, m widened until
    // the quantile lies among them), not the whole ring — this runs at every position, and a
    // full sort of 12 points per element cost 6 ms a position on the prototype.
    MagnetWorkingPoint w{label, 0, total, 0};
    for (size_t m = std::min(v.size(), std::max<size_t>(64, static_cast<size_t>(4 * fraction * v.size())));;
         m = std::min(v.size(), 2 * m)) {
      std::nth_element(v.begin(), v.begin() + (m - 1), v.end());
      std::sort(v.begin(), v.begin() + m);
      if (const auto q = volume_quantile(v, m, fraction, total)) {
        w.field = *q;
        break;
      }
    }
    const auto knee = knee_by_label.find(label);
    if (knee != knee_by_label.end() && total > 0) {
      double below = 0;
      for (const auto& p : v)
        if (p.first < knee->second) below += p.second;
      w.share_past_knee = below / total;
    }
    out.push_back(w);
  }
  return out;
}

}  // namespace zg::solver
