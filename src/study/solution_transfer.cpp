// A solution carried from one sliding study to another of the same strips meshed otherwise:
// the Newton start of a study's first position from a study that has already solved near it
// (a gear analysis's fast curve on the coarse mesh starting the direct solves on the cell's
// mesh, which would otherwise start from A = 0).
//
// Each strip is a fixed mesh in its own frame; the shared unknowns (vertices and the strips'
// own mid nodes) keep their numbers at every position. So a shared-unknown vector is a field
// on the strips in their own frames, and its value at a strip's own-frame point is the
// field at that material point at whatever shifts it was solved: no band, no shift needed.
#include <algorithm>
#include <stdexcept>

#include "solver/triangle_locator.hpp"
#include "study/sliding_study.hpp"

namespace zg::study {

struct SlidingStudy::TransferIndex {
  solver::FeSpace space;                      // the strips at zero shifts
  int common = 0;
  std::vector<int> strip_of_element;          // the strips' elements come first
  std::vector<std::vector<int>> elements;     // per strip: its elements
  std::vector<solver::TriangleLocator> locators;  // per strip, over its elements' corners
  std::vector<Place> places;                  // per shared unknown
};

const SlidingStudy::TransferIndex& SlidingStudy::transfer_index() const {
  std::lock_guard<std::mutex> lock(transfer_mutex_);
  if (transfer_) return *transfer_;
  if (strips_.empty()) throw std::logic_error("SlidingStudy: a transfer before setup");
  auto ix = std::make_shared<TransferIndex>();
  const mesh::SlidingMesh sm = mesh::join_strips(strips_, std::vector<double>(strips_.size(), 0.0), -1);
  ix->space = fe_space_of(sm);
  ix->common = common_unknowns(ix->space, sm.strip_triangles);
  const solver::FeSpace& fe = ix->space;
  const int ns = static_cast<int>(strips_.size());
  ix->elements.resize(ns);
  ix->strip_of_element.assign(sm.strip_triangles, 0);
  for (int e = 0; e < sm.strip_triangles; ++e) {
    const int v = sm.triangles[e][0];
    const int k = static_cast<int>(std::upper_bound(sm.first_vertex.begin(), sm.first_vertex.end(), v) - sm.first_vertex.begin()) - 1;
    ix->strip_of_element[e] = k;
    ix->elements[k].push_back(e);
  }
  for (int k = 0; k < ns; ++k) {
    std::vector<std::array<mesh::Point, 3>> tris;
    tris.reserve(ix->elements[k].size());
    for (int e : ix->elements[k]) tris.push_back(fe.corners[e]);
    ix->locators.emplace_back(std::move(tris));
  }
  // Each shared unknown's place: a node that carries it, at the element's own corners, with
  // the sign it carries it with (-1 on an anti-periodic image); one with +1 where there is.
  static constexpr int kEnds[3][2] = {{0, 1}, {1, 2}, {2, 0}};
  const int nodes = fe.order == 2 ? 6 : 3;
  ix->places.assign(ix->common, Place{-1, {}, 0});
  for (int e = 0; e < sm.strip_triangles; ++e)
    for (int j = 0; j < nodes; ++j) {
      const int d = fe.dof[fe.elements[e][j]];
      if (d < 0 || d >= ix->common || ix->places[d].sign > 0) continue;
      const signed char sg = fe.local_sign[e][j];
      if (ix->places[d].strip >= 0 && sg < 0) continue;
      const auto& c = fe.corners[e];
      const mesh::Point p = j < 3 ? c[j]
                                  : mesh::Point{0.5 * (c[kEnds[j - 3][0]].r + c[kEnds[j - 3][1]].r),
                                                0.5 * (c[kEnds[j - 3][0]].z + c[kEnds[j - 3][1]].z)};
      ix->places[d] = {ix->strip_of_element[e], p, static_cast<double>(sg)};
    }
  for (const Place& p : ix->places)
    if (p.strip < 0) throw std::logic_error("SlidingStudy: a shared unknown outside every strip");
  transfer_ = std::move(ix);
  return *transfer_;
}

const std::vector<SlidingStudy::Place>& SlidingStudy::common_places() const { return transfer_index().places; }

Eigen::VectorXd SlidingStudy::field_at(const Eigen::VectorXd& common, const std::vector<Place>& places) const {
  const TransferIndex& ix = transfer_index();
  if (common.size() < ix.common) throw std::invalid_argument("SlidingStudy::field_at: not this study's shared unknowns");
  const solver::FeSpace& fe = ix.space;
  Eigen::VectorXd out = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(places.size()));
  for (size_t i = 0; i < places.size(); ++i) {
    const Place& p = places[i];
    if (p.strip < 0 || p.strip >= static_cast<int>(ix.locators.size())) continue;
    std::array<double, 3> l;
    const int t = ix.locators[p.strip].locate(p.at, l);
    if (t < 0) continue;
    const int e = ix.elements[p.strip][t];
    // Lagrange shape functions on the barycentric coordinates: vertices, then the mid nodes
    // of edges (0,1), (1,2), (2,0).
    double N[6];
    int n = 3;
    if (fe.order == 2) {
      for (int k = 0; k < 3; ++k) N[k] = l[k] * (2 * l[k] - 1);
      N[3] = 4 * l[0] * l[1], N[4] = 4 * l[1] * l[2], N[5] = 4 * l[2] * l[0];
      n = 6;
    } else {
      for (int k = 0; k < 3; ++k) N[k] = l[k];
    }
    double v = 0;
    for (int k = 0; k < n; ++k) {
      const int d = fe.dof[fe.elements[e][k]];
      if (d >= 0) v += N[k] * fe.local_sign[e][k] * common[d];
    }
    out[static_cast<Eigen::Index>(i)] = p.sign * v;
  }
  return out;
}

}  // namespace zg::study
