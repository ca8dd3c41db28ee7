#include "solver/triangle_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace zg::solver {
namespace {

std::array<double, 3> barycentric(const std::array<mesh::Point, 3>& t, const mesh::Point& p) {
  const double d = (t[1].r - t[0].r) * (t[2].z - t[0].z) - (t[2].r - t[0].r) * (t[1].z - t[0].z);
  const double l1 = ((p.r - t[0].r) * (t[2].z - t[0].z) - (t[2].r - t[0].r) * (p.z - t[0].z)) / d;
  const double l2 = ((t[1].r - t[0].r) * (p.z - t[0].z) - (p.r - t[0].r) * (t[1].z - t[0].z)) / d;
  return {1 - l1 - l2, l1, l2};
}

}  // namespace

TriangleLocator::TriangleLocator(std::vector<std::array<mesh::Point, 3>> triangles) : tri_(std::move(triangles)) {
  if (tri_.empty()) return;
  double r1 = -std::numeric_limits<double>::infinity(), z1 = r1;
  r0_ = z0_ = std::numeric_limits<double>::infinity();
  double area = 0;
  for (const auto& t : tri_) {
    for (const auto& p : t) r0_ = std::min(r0_, p.r), z0_ = std::min(z0_, p.z), r1 = std::max(r1, p.r), z1 = std::max(z1, p.z);
    area += 0.5 * std::abs((t[1].r - t[0].r) * (t[2].z - t[0].z) - (t[2].r - t[0].r) * (t[1].z - t[0].z));
  }
  // About two triangles per bucket on average (more where the mesh is fine).
  cell_ = std::max(std::sqrt(2 * area / static_cast<double>(tri_.size())), 1e-12);
  nr_ = std::max(1, static_cast<int>(std::ceil((r1 - r0_) / cell_)));
  nz_ = std::max(1, static_cast<int>(std::ceil((z1 - z0_) / cell_)));
  if (static_cast<double>(nr_) * nz_ > 4.0 * tri_.size() + 16) {  // a long, thin set: coarser buckets
    cell_ *= std::sqrt(static_cast<double>(nr_) * nz_ / (4.0 * tri_.size() + 16));
    nr_ = std::max(1, static_cast<int>(std::ceil((r1 - r0_) / cell_)));
    nz_ = std::max(1, static_cast<int>(std::ceil((z1 - z0_) / cell_)));
  }
  std::vector<int> count(static_cast<size_t>(nr_) * nz_ + 1, 0);
  const auto span = [&](const std::array<mesh::Point, 3>& t, int& a0, int& a1, int& b0, int& b1) {
    double lo_r = t[0].r, hi_r = t[0].r, lo_z = t[0].z, hi_z = t[0].z;
    for (const auto& p : t) lo_r = std::min(lo_r, p.r), hi_r = std::max(hi_r, p.r), lo_z = std::min(lo_z, p.z), hi_z = std::max(hi_z, p.z);
    bucket(lo_r, lo_z, a0, b0);
    bucket(hi_r, hi_z, a1, b1);
  };
  for (const auto& t : tri_) {
    int a0, a1, b0, b1;
    span(t, a0, a1, b0, b1);
    for (int i = a0; i <= a1; ++i)
      for (int j = b0; j <= b1; ++j) ++count[static_cast<size_t>(j) * nr_ + i + 1];
  }
  for (size_t b = 1; b < count.size(); ++b) count[b] += count[b - 1];
  start_ = count;
  items_.resize(static_cast<size_t>(count.back()));
  for (int e = 0; e < static_cast<int>(tri_.size()); ++e) {
    int a0, a1, b0, b1;
    span(tri_[e], a0, a1, b0, b1);
    for (int i = a0; i <= a1; ++i)
      for (int j = b0; j <= b1; ++j) items_[count[static_cast<size_t>(j) * nr_ + i]++] = e;
  }
}

int TriangleLocator::bucket(double r, double z, int& ir, int& iz) const {
  ir = std::clamp(static_cast<int>(std::floor((r - r0_) / cell_)), 0, nr_ - 1);
  iz = std::clamp(static_cast<int>(std::floor((z - z0_) / cell_)), 0, nz_ - 1);
  return iz * nr_ + ir;
}

int TriangleLocator::locate(const mesh::Point& p, std::array<double, 3>& lambda) const {
  if (tri_.empty()) return -1;
  int ir, iz;
  const int b = bucket(p.r, p.z, ir, iz);
  constexpr double kInside = -1e-12;
  for (int k = start_[b]; k < start_[b + 1]; ++k) {
    const auto l = barycentric(tri_[items_[k]], p);
    if (l[0] >= kInside && l[1] >= kInside && l[2] >= kInside) {
      lambda = l;
      return items_[k];
    }
  }
  // Outside every triangle of its bucket: the one it is least outside of, here or around.
  int best = -1;
  double best_min = -std::numeric_limits<double>::infinity();
  for (int j = std::max(0, iz - 1); j <= std::min(nz_ - 1, iz + 1); ++j)
    for (int i = std::max(0, ir - 1); i <= std::min(nr_ - 1, ir + 1); ++i) {
      const int c = j * nr_ + i;
      for (int k = start_[c]; k < start_[c + 1]; ++k) {
        const auto l = barycentric(tri_[items_[k]], p);
        const double m = std::min({l[0], l[1], l[2]});
        if (m > best_min) best_min = m, best = items_[k], lambda = l;
      }
    }
  if (best < 0) return -1;
  double s = 0;
  for (double& l : lambda) l = std::max(l, 0.0), s += l;
  for (double& l : lambda) l /= s;
  return best;
}

}  // namespace zg::solver
