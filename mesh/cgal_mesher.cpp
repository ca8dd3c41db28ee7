// The one translation unit that instantiates CGAL's 2-D mesher (slow to compile: keep it
// alone). Constrained Delaunay triangulation of every rectangle edge and the domain
// boundary, then Delaunay refinement against an angle bound and our size field.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_criteria_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "mesh/tri_mesh.hpp"

namespace zg::mesh {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using P2 = K::Point_2;  // x = r, y = z

// Refinement criteria: the usual quality measure (squared sine of the smallest angle) and
// a size bound that varies in space: a triangle is too big when its longest edge exceeds
// the size field at its centroid.
class SizedCriteria : public CGAL::Delaunay_mesh_criteria_2<CDT> {
 public:
  using Base = CGAL::Delaunay_mesh_criteria_2<CDT>;
  SizedCriteria(double sine2_bound, const SizeField* field) : Base(sine2_bound), field_(field) {}

  // first: squared sine of the smallest angle; second: (longest edge / local size)^2.
  struct Quality : public std::pair<double, double> {
    Quality() = default;
    Quality(double s, double z) : std::pair<double, double>(s, z) {}
    double sine() const { return first; }
    double size() const { return second; }
    // Too-big triangles are refined first, biggest first; then the worst shaped.
    bool operator<(const Quality& q) const {
      if (size() > 1) return q.size() > 1 ? size() > q.size() : true;
      if (q.size() > 1) return false;
      return sine() < q.sine();
    }
  };

  class Is_bad {
   public:
    Is_bad(double B, const SizeField* f) : B_(B), field_(f) {}
    CGAL::Mesh_2::Face_badness operator()(const Quality& q) const {
      if (q.size() > 1) return CGAL::Mesh_2::IMPERATIVELY_BAD;
      return q.sine() < B_ ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }
    CGAL::Mesh_2::Face_badness operator()(const CDT::Face_handle& fh, Quality& q) const {
      const P2& a = fh->vertex(0)->point();
      const P2& b = fh->vertex(1)->point();
      const P2& c = fh->vertex(2)->point();
      double l[3] = {CGAL::squared_distance(b, c), CGAL::squared_distance(c, a),
                     CGAL::squared_distance(a, b)};
      std::sort(l, l + 3);
      const double cr = (a.x() + b.x() + c.x()) / 3, cz = (a.y() + b.y() + c.y()) / 3;
      const double h = (*field_)(cr, cz);
      q.second = l[2] / (h * h);
      if (q.size() > 1) {
        q.first = 1;
        return CGAL::Mesh_2::IMPERATIVELY_BAD;
      }
      const double area2 = 2 * CGAL::area(a, b, c);
      q.first = area2 * area2 / (l[2] * l[1]);
      return q.sine() < B_ ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }

   private:
    double B_;
    const SizeField* field_;
  };
  Is_bad is_bad_object() const { return Is_bad(this->bound(), field_); }

 private:
  const SizeField* field_;
};

void check_spec(const MeshSpec& s) {
  const auto& d = s.domain;
  if (!(s.size > 0) || !(s.min_size > 0)) throw std::invalid_argument("mesh sizes must be > 0");
  if (s.min_angle_deg <= 0 || s.min_angle_deg > 28.5)
    throw std::invalid_argument("minimum angle must be in (0, 28.5] degrees");
  const double tol = 1e-12;
  for (size_t i = 0; i < s.rects.size(); ++i) {
    const auto& q = s.rects[i];
    if (!(q.r1 > q.r0) || !(q.z1 > q.z0) || q.r0 < 0)
      throw std::invalid_argument("rectangle " + std::to_string(i) + " is empty or has r < 0");
    bool inside;
    if (d.kind == Domain::Kind::Box) {
      inside = q.r0 >= d.r_min - tol && q.r1 <= d.r_max + tol && q.z0 >= d.z_min - tol &&
               q.z1 <= d.z_max + tol;
    } else {
      // the polygonal arc lies inside the circle: test the far corners against the chord radius
      const double rin = d.radius * std::cos(M_PI / d.boundary_segments);
      inside = std::hypot(q.r1, std::max(std::abs(q.z0 - d.z_centre), std::abs(q.z1 - d.z_centre))) <
               rin;
    }
    if (!inside) throw std::invalid_argument("rectangle " + std::to_string(i) + " lies outside the domain");
    for (size_t j = 0; j < i; ++j) {
      const auto& p = s.rects[j];
      const double ov_r = std::min(p.r1, q.r1) - std::max(p.r0, q.r0);
      const double ov_z = std::min(p.z1, q.z1) - std::max(p.z0, q.z0);
      if (ov_r > tol && ov_z > tol)
        throw std::invalid_argument("rectangles " + std::to_string(j) + " and " +
                                    std::to_string(i) + " overlap");
    }
  }
}

void insert_rect(CDT& cdt, double r0, double r1, double z0, double z1) {
  const P2 a(r0, z0), b(r1, z0), c(r1, z1), e(r0, z1);
  cdt.insert_constraint(a, b);
  cdt.insert_constraint(b, c);
  cdt.insert_constraint(c, e);
  cdt.insert_constraint(e, a);
}

// The other coordinate of the vertices on the line z = at (along_z false: their r, sorted) or
// r = at (along_z true: their z, sorted).
std::vector<double> vertices_on_line(const CDT& cdt, bool along_z, double at, double tol) {
  std::vector<double> out;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    const double r = v->point().x(), z = v->point().y();
    if (std::abs((along_z ? r : z) - at) < tol) out.push_back(along_z ? z : r);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Points of `from` with no counterpart in `to` (within tol).
std::vector<double> missing(const std::vector<double>& from, const std::vector<double>& to,
                            double tol) {
  std::vector<double> out;
  for (double r : from) {
    auto it = std::lower_bound(to.begin(), to.end(), r - tol);
    if (it == to.end() || std::abs(*it - r) > tol) out.push_back(r);
  }
  return out;
}

}  // namespace

TriMesh generate_mesh(const MeshSpec& spec) {
  check_spec(spec);
  const auto& d = spec.domain;
  CDT cdt;
  double extent;
  if (d.kind == Domain::Kind::Box) {
    insert_rect(cdt, d.r_min, d.r_max, d.z_min, d.z_max);
    extent = std::max(d.r_max - d.r_min, d.z_max - d.z_min);
  } else {
    const int n = d.boundary_segments;
    std::vector<P2> arc;
    for (int k = 0; k <= n; ++k) {
      const double t = -M_PI / 2 + M_PI * k / n;
      arc.emplace_back(k == 0 || k == n ? 0.0 : d.radius * std::cos(t), d.z_centre + d.radius * std::sin(t));
    }
    for (int k = 0; k < n; ++k) cdt.insert_constraint(arc[k], arc[k + 1]);
    cdt.insert_constraint(arc[n], arc[0]);
    extent = 2 * d.radius;
  }
  for (const auto& q : spec.rects) insert_rect(cdt, q.r0, q.r1, q.z0, q.z1);

  const SizeField field(spec);
  const double s = std::sin(spec.min_angle_deg * M_PI / 180);
  const SizedCriteria criteria(s * s, &field);
  CGAL::refine_Delaunay_mesh_2(cdt, criteria);

  if (d.kind == Domain::Kind::Box && (d.periodic_z || d.uniform_bottom || d.uniform_top)) {
    // CGAL splits encroached boundary segments on each edge independently; insert on each
    // periodic edge the points the other edge has, and on a uniform line every point of the
    // finest bisection it has anywhere; refine again, until nothing is missing.
    const double tol = 1e-9 * extent, length = d.z_max - d.z_min;
    const auto uniform = [&](double r) {
      const auto zs = vertices_on_line(cdt, true, r, tol);
      double finest = length;
      for (size_t i = 1; i < zs.size(); ++i) finest = std::min(finest, zs[i] - zs[i - 1]);
      const int m = static_cast<int>(std::ceil(std::log2(length / finest) - 1e-6));
      if (m > 20) throw std::runtime_error("a uniform line would need more than 2^20 segments");
      const long n = 1L << m;
      std::vector<double> want;
      for (long k = 0; k <= n; ++k) want.push_back(d.z_min + length * static_cast<double>(k) / static_cast<double>(n));
      return missing(want, zs, tol);
    };
    for (int round = 0;; ++round) {
      bool added = false;
      for (const auto& [on, r] : {std::pair{d.uniform_bottom, d.r_min}, std::pair{d.uniform_top, d.r_max}}) {
        if (!on) continue;
        for (double z : uniform(r)) cdt.insert(P2(r, z)), added = true;
      }
      if (d.periodic_z) {
        const auto lo = vertices_on_line(cdt, false, d.z_min, tol), hi = vertices_on_line(cdt, false, d.z_max, tol);
        for (double r : missing(hi, lo, tol)) cdt.insert(P2(r, d.z_min)), added = true;
        for (double r : missing(lo, hi, tol)) cdt.insert(P2(r, d.z_max)), added = true;
      }
      if (!added) break;
      if (round == 20) throw std::runtime_error("periodic edges or uniform lines could not be matched");
      CGAL::refine_Delaunay_mesh_2(cdt, criteria);
    }
  }

  TriMesh m;
  std::map<CDT::Vertex_handle, int> index;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    index[v] = static_cast<int>(m.nodes.size());
    m.nodes.push_back({v->point().x(), v->point().y()});
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    std::array<int, 3> t{index[f->vertex(0)], index[f->vertex(1)], index[f->vertex(2)]};
    const double cr = (m.nodes[t[0]].r + m.nodes[t[1]].r + m.nodes[t[2]].r) / 3;
    const double cz = (m.nodes[t[0]].z + m.nodes[t[1]].z + m.nodes[t[2]].z) / 3;
    int label = -1;
    for (const auto& q : spec.rects)
      if (cr > q.r0 && cr < q.r1 && cz > q.z0 && cz < q.z1) {
        label = q.label;
        break;
      }
    m.triangles.push_back(t);
    m.labels.push_back(label);
  }
  return m;
}

}  // namespace zg::mesh
