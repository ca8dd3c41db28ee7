#include "solver/field_gram.hpp"

#include <cmath>

#include "solver/constants.hpp"
#include "solver/reference_element.hpp"

namespace zg::solver {

std::map<int, Eigen::MatrixXd> weighted_gram(const MagnetostaticSystem& sys, const std::vector<Eigen::VectorXd>& fields,
                                             const std::map<int, double>& weight_of_label, int elements) {
  const FeSpace& s = sys.space();
  const int nf = static_cast<int>(fields.size());
  const int npe = nodes_per_triangle(s.order);
  const int ne = elements < 0 ? static_cast<int>(s.elements.size()) : std::min<int>(elements, s.elements.size());
  std::map<int, Eigen::MatrixXd> out;
  const auto& rule = triangle_rule();
  double N[6], dx[6], de[6];
  Eigen::VectorXd v(nf);
  Eigen::MatrixXd local(npe, nf);
  for (int e = 0; e < ne; ++e) {
    const int label = sys.labels()[e];
    const auto w = weight_of_label.find(label);
    if (w == weight_of_label.end() || !(w->second > 0)) continue;
    const auto& el = s.elements[e];
    const auto& sg = s.local_sign[e];
    for (int i = 0; i < npe; ++i) {
      const int d = s.dof[el[i]];
      for (int j = 0; j < nf; ++j) local(i, j) = d >= 0 && d < fields[j].size() ? sg[i] * fields[j][d] : 0.0;
    }
    const auto& c = s.corners[e];
    const double det = std::abs((c[1].r - c[0].r) * (c[2].z - c[0].z) - (c[2].r - c[0].r) * (c[1].z - c[0].z));
    Eigen::MatrixXd& G = out.try_emplace(label, Eigen::MatrixXd::Zero(nf, nf)).first->second;
    for (const auto& q : rule) {
      shape_functions(s.order, q.xi, q.eta, N, dx, de);
      const double r = c[0].r + (c[1].r - c[0].r) * q.xi + (c[2].r - c[0].r) * q.eta;
      v.setZero();
      for (int i = 0; i < npe; ++i) v += N[i] * local.row(i).transpose();
      G += (w->second * 2 * kPi * r * det * q.weight) * (v * v.transpose());
    }
  }
  return out;
}

}  // namespace zg::solver
