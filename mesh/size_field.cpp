// The mesh size field: fine where the geometry is fine, coarse far away.
#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh/tri_mesh.hpp"

namespace zg::mesh {

namespace {
double domain_extent(const Domain& d) {
  return d.kind == Domain::Kind::Box ? std::max(d.r_max - d.r_min, d.z_max - d.z_min) : 2 * d.radius;
}
}  // namespace

SizeField::SizeField(const MeshSpec& spec)
    : global_(spec.max_size > 0 ? spec.max_size : domain_extent(spec.domain) / 10),
      floor_(spec.min_size),
      grading_(spec.grading) {
  const auto& R = spec.rects;
  auto hr = [&](const Rect& q) { return q.size > 0 ? q.size : spec.size; };
  for (const auto& q : R) {
    boxes_.push_back({q.r0, q.r1, q.z0, q.z1, hr(q)});
    // Corners of material interfaces carry field singularities (the edge of an equivalent
    // current sheet): refine around them.
    const double hc = q.corner_size > 0 ? q.corner_size : spec.corner_factor < 1 ? spec.corner_factor * hr(q) : 0.0;
    if (hc > 0)
      for (double r : {q.r0, q.r1})
        for (double z : {q.z0, q.z1}) boxes_.push_back({r, r, z, z, hc});
  }
  for (const auto& q : spec.size_boxes) boxes_.push_back({q.r0, q.r1, q.z0, q.z1, q.size});
  // Thin gaps between two rectangles facing each other (overlapping in r or in z): the
  // gap box between them asks for `gap_layers` elements across the gap width.
  for (size_t i = 0; i < R.size(); ++i)
    for (size_t j = i + 1; j < R.size(); ++j) {
      const auto& a = R[i];
      const auto& b = R[j];
      const double zo0 = std::max(a.z0, b.z0), zo1 = std::min(a.z1, b.z1);
      const double ro0 = std::max(a.r0, b.r0), ro1 = std::min(a.r1, b.r1);
      if (zo1 > zo0) {  // radial gap
        const double g0 = std::min(a.r1, b.r1), g1 = std::max(a.r0, b.r0);
        if (g1 > g0) {
          const double w = g1 - g0;
          if (w / spec.gap_layers < std::min(hr(a), hr(b)))
            boxes_.push_back({g0, g1, zo0, zo1, w / spec.gap_layers});
        }
      } else if (ro1 > ro0) {  // axial gap
        const double g0 = std::min(a.z1, b.z1), g1 = std::max(a.z0, b.z0);
        if (g1 > g0) {
          const double w = g1 - g0;
          if (w / spec.gap_layers < std::min(hr(a), hr(b)))
            boxes_.push_back({ro0, ro1, g0, g1, w / spec.gap_layers});
        }
      }
    }
  // Finest first: a box can only lower h below its own size, so the query stops at the first
  // box no finer than the h found (the mesher asks for every triangle it refines; the
  // prototype's studies, some 200 boxes, spent ~2 % of an analysis here).
  std::stable_sort(boxes_.begin(), boxes_.end(), [](const Box& a, const Box& b) { return a.h < b.h; });
}

double SizeField::operator()(double r, double z) const {
  double h = global_;
  for (const auto& b : boxes_) {
    if (b.h >= h && grading_ >= 0) break;  // this box and every later one: at least h
    // The distance is at least the larger of its components: a box that cannot lower h
    // even so is passed without the square root.
    const double dr = std::max({b.r0 - r, 0.0, r - b.r1}), dz = std::max({b.z0 - z, 0.0, z - b.z1});
    if (grading_ >= 0 && b.h + grading_ * std::max(dr, dz) >= h) continue;
    h = std::min(h, b.h + grading_ * std::hypot(dr, dz));
  }
  return std::max(h, floor_);
}

}  // namespace zg::mesh
