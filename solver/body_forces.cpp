#include "solver/body_forces.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <set>

#include "solver/constants.hpp"
#include "solver/reference_element.hpp"

namespace zg::solver {

ForceMasks::ForceMasks(const MagnetostaticSystem& sys, const std::vector<int>& body_of_label,
                       int num_bodies) {
  const FeSpace& s = sys.space();
  const int nv = s.num_vertices;
  const auto& labels = sys.labels();
  // Which body owns each vertex (-1: only vacuum around it).
  std::vector<int> owner(nv, -1);
  std::set<std::pair<int, int>> touching;
  for (size_t e = 0; e < s.elements.size(); ++e) {
    const int b = body_of_label[labels[e] + 1];
    if (b < 0) continue;
    for (int k = 0; k < 3; ++k) {
      int& o = owner[s.elements[e][k]];
      if (o >= 0 && o != b) touching.insert({std::min(o, b), std::max(o, b)});
      if (o < 0) o = b;
    }
  }
  // A vertex and its periodic image are one point: they share an owner (a body touching a
  // period end owns its image on the other end too).
  for (int i = 0; i < nv; ++i) {
    const int m = s.periodic_image[i];
    if (m < 0) continue;
    if (owner[i] >= 0 && owner[m] >= 0 && owner[i] != owner[m])
      touching.insert({std::min(owner[i], owner[m]), std::max(owner[i], owner[m])});
    if (owner[m] < 0) owner[m] = owner[i];
    if (owner[i] < 0) owner[i] = owner[m];
  }
  touching_.assign(touching.begin(), touching.end());
  // Unknowns of the mask problem: vertices in vacuum only, off the outer boundary; a
  // vertex on z_max shares the unknown of its z_min image (masks are periodic even for an
  // anti-periodic field, since the stress is quadratic in B).
  std::vector<int> idx(nv, -1);
  int n = 0;
  for (int i = 0; i < nv; ++i)
    if (owner[i] < 0 && !s.on_outer[i] && s.periodic_image[i] < 0) idx[i] = n++;
  for (int i = 0; i < nv; ++i)
    if (s.periodic_image[i] >= 0 && owner[i] < 0 && !s.on_outer[i]) idx[i] = idx[s.periodic_image[i]];
  // Planar P1 Laplacian (any smooth w will do; the r weight is not needed).
  std::vector<Eigen::Triplet<double>> trip;
  std::vector<std::array<double, 9>> local(s.elements.size());
  for (size_t e = 0; e < s.elements.size(); ++e) {
    const auto& el = s.elements[e];
    double gr[3], gz[3];
    const auto& p0 = s.corners[e][0];
    const auto& p1 = s.corners[e][1];
    const auto& p2 = s.corners[e][2];
    const double det = (p1.r - p0.r) * (p2.z - p0.z) - (p2.r - p0.r) * (p1.z - p0.z);
    gr[0] = (p1.z - p2.z) / det, gz[0] = (p2.r - p1.r) / det;
    gr[1] = (p2.z - p0.z) / det, gz[1] = (p0.r - p2.r) / det;
    gr[2] = (p0.z - p1.z) / det, gz[2] = (p1.r - p0.r) / det;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        local[e][i * 3 + j] = 0.5 * std::abs(det) * (gr[i] * gr[j] + gz[i] * gz[j]);
        const int a = idx[el[i]], b = idx[el[j]];
        if (a >= 0 && b >= 0) trip.emplace_back(a, b, local[e][i * 3 + j]);
      }
  }
  Eigen::SparseMatrix<double> L(std::max(n, 1), std::max(n, 1));
  L.setFromTriplets(trip.begin(), trip.end());
  if (n == 0) L.insert(0, 0) = 1;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(L);
  w_.assign(num_bodies, std::vector<double>(nv, 0.0));
  for (int b = 0; b < num_bodies; ++b) {
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(std::max(n, 1));
    for (size_t e = 0; e < s.elements.size(); ++e) {
      const auto& el = s.elements[e];
      for (int i = 0; i < 3; ++i) {
        const int a = idx[el[i]];
        if (a < 0) continue;
        for (int j = 0; j < 3; ++j)
          if (idx[el[j]] < 0 && owner[el[j]] == b) rhs[a] -= local[e][i * 3 + j];
      }
    }
    const Eigen::VectorXd sol = ldlt.solve(rhs);
    for (int i = 0; i < nv; ++i) w_[b][i] = idx[i] >= 0 ? sol[idx[i]] : (owner[i] == b ? 1.0 : 0.0);
  }
  for (size_t e = 0; e < s.elements.size(); ++e) {
    if (body_of_label[labels[e] + 1] >= 0) continue;
    const auto& el = s.elements[e];
    for (int b = 0; b < num_bodies; ++b) {
      const auto& w = w_[b];
      if (w[el[0]] != w[el[1]] || w[el[1]] != w[el[2]]) {
        stress_elements_.push_back(static_cast<int>(e));
        break;
      }
    }
  }
}

std::vector<double> maxwell_stress_forces(const MagnetostaticSystem& sys, const ForceMasks& masks,
                                          const Eigen::VectorXd& x) {
  const FeSpace& s = sys.space();
  const std::vector<double> A = sys.field_values(x);
  const auto& rule = triangle_rule();
  std::vector<double> F(masks.num_bodies(), 0.0);
  for (int e : masks.stress_elements()) {
    const auto& el = s.elements[e];
    const auto& p0 = s.corners[e][0];
    const auto& p1 = s.corners[e][1];
    const auto& p2 = s.corners[e][2];
    const double det = (p1.r - p0.r) * (p2.z - p0.z) - (p2.r - p0.r) * (p1.z - p0.z);
    const double gr[3] = {(p1.z - p2.z) / det, (p2.z - p0.z) / det, (p0.z - p1.z) / det};
    const double gz[3] = {(p2.r - p1.r) / det, (p0.r - p2.r) / det, (p1.r - p0.r) / det};
    double Tzr_int = 0, Tzz_int = 0;  // not separable per body: integrate T once per element
    double tzr = 0, tzz = 0;
    for (const auto& q : rule) {
      double Br, Bz, r, z;
      sys.flux_density(e, A, q.xi, q.eta, Br, Bz, r, z);
      const double w = 2 * kPi * r * std::abs(det) * q.weight;
      tzr += w * Bz * Br * kNu0;
      tzz += w * 0.5 * (Bz * Bz - Br * Br) * kNu0;
    }
    Tzr_int = tzr, Tzz_int = tzz;
    for (int b = 0; b < masks.num_bodies(); ++b) {
      const auto& m = masks.mask(b);
      const double wr = m[el[0]] * gr[0] + m[el[1]] * gr[1] + m[el[2]] * gr[2];
      const double wz = m[el[0]] * gz[0] + m[el[1]] * gz[1] + m[el[2]] * gz[2];
      F[b] -= Tzr_int * wr + Tzz_int * wz;
    }
  }
  return F;
}

}  // namespace zg::solver
