#include "solver/magnet_working_points.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <limits>

#include "solver/reference_element.hpp"

namespace zg::solver {

std::vector<double> magnet_field_along_magnetisation(const MagnetostaticSystem& sys, const Eigen::VectorXd& x) {
  const int ne = static_cast<int>(sys.labels().size());
  std::vector<double> out(ne, std::numeric_limits<double>::infinity());
  const std::vector<double> A = sys.field_values(x);
  for (int e = 0; e < ne; ++e) {
    const MaterialLaw& law = sys.physics_of_element(e).law;
    if (law.kind != MaterialLaw::Kind::Magnet) continue;
    const double br = std::hypot(law.br_r, law.br_z);
    if (br <= 0) continue;
    double sum = 0, wsum = 0;
    for (const QuadPoint& q : triangle_rule()) {
      double Br, Bz, r, z;
      sys.flux_density(e, A, q.xi, q.eta, Br, Bz, r, z);
      const MaterialPoint p = evaluate(law, Br, Bz);
      sum += q.weight * r * (p.Hr * law.br_r + p.Hz * law.br_z) / br;  // the ring's volume weight r
      wsum += q.weight * r;
    }
    out[e] = sum / wsum;
  }
  return out;
}

std::vector<MagnetWorkingPoint> magnet_working_points(const MagnetostaticSystem& sys, const Eigen::VectorXd& x,
                                                      double fraction, const std::map<int, double>& knee_by_label) {
  const std::vector<double> h = magnet_field_along_magnetisation(sys, x);
  std::map<int, std::vector<std::pair<double, double>>> by_label;  // (field, volume)
  const auto& corners = sys.space().corners;
  for (size_t e = 0; e < h.size(); ++e) {
    if (!std::isfinite(h[e])) continue;
    const auto& c = corners[e];
    const double area = 0.5 * std::abs((c[1].r - c[0].r) * (c[2].z - c[0].z) - (c[2].r - c[0].r) * (c[1].z - c[0].z));
    const double volume = 2 * 3.14159265358979323846 * area * (c[0].r + c[1].r + c[2].r) / 3;
    by_label[sys.labels()[e]].push_back({h[e], volume});
  }
  std::vector<MagnetWorkingPoint> out;
  for (auto& [label, v] : by_label) {
    std::sort(v.begin(), v.end());
    double total = 0;
    for (const auto& p : v) total += p.second;
    double acc = 0;
    MagnetWorkingPoint w{label, v.back().first, total, 0};
    for (const auto& p : v) {
      acc += p.second;
      if (acc >= fraction * total) {
        w.field = p.first;
        break;
      }
    }
    const auto knee = knee_by_label.find(label);
    if (knee != knee_by_label.end() && total > 0) {
      double below = 0;
      for (const auto& p : v) {
        if (!(p.first < knee->second)) break;
        below += p.second;
      }
      w.share_past_knee = below / total;
    }
    out.push_back(w);
  }
  return out;
}

}  // namespace zg::solver
