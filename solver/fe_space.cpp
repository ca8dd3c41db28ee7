#include "solver/fe_space.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "solver/reference_element.hpp"

namespace zg::solver {
namespace {

struct Classified {
  std::vector<char> axis, outer, zlo, zhi;
};

Classified classify(const std::vector<mesh::Point>& nodes, const std::vector<char>& on_boundary,
                    const mesh::Domain& d) {
  const size_t n = nodes.size();
  Classified c{std::vector<char>(n, 0), std::vector<char>(n, 0), std::vector<char>(n, 0),
               std::vector<char>(n, 0)};
  const double extent = d.kind == mesh::Domain::Kind::Box
                            ? std::max(d.r_max - d.r_min, d.z_max - d.z_min)
                            : 2 * d.radius;
  const double tol = 1e-9 * extent;
  for (size_t i = 0; i < n; ++i) {
    if (!on_boundary[i]) continue;
    const auto& p = nodes[i];
    if (p.r < tol) {
      c.axis[i] = 1;
      continue;
    }
    if (d.kind == mesh::Domain::Kind::HalfDisk) {
      c.outer[i] = 1;
      continue;
    }
    if (std::abs(p.r - d.r_max) < tol || (d.r_min > tol && std::abs(p.r - d.r_min) < tol))
      c.outer[i] = 1;
    if (std::abs(p.z - d.z_min) < tol) (d.periodic_z ? c.zlo[i] : c.outer[i]) = 1;
    if (std::abs(p.z - d.z_max) < tol) (d.periodic_z ? c.zhi[i] : c.outer[i]) = 1;
  }
  return c;
}

}  // namespace

FeSpace build_fe_space(const mesh::TriMesh& mesh, const mesh::Domain& domain,
                       const BoundarySpec& bc, int order) {
  // Boundary vertices: those on an edge with one triangle.
  const size_t nv = mesh.nodes.size();
  std::unordered_map<long long, int> count;
  count.reserve(mesh.triangles.size() * 2);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const long long a = t[k], b = t[(k + 1) % 3];
      count[std::min(a, b) * static_cast<long long>(nv) + std::max(a, b)]++;
    }
  std::vector<char> on_boundary(nv, 0);
  for (const auto& [key, c] : count)
    if (c == 1) on_boundary[key / nv] = on_boundary[key % nv] = 1;
  const Classified c = classify(mesh.nodes, on_boundary, domain);
  ExplicitConstraints ec;
  ec.fixed.assign(nv, 0);
  ec.outer.assign(c.outer.begin(), c.outer.end());
  ec.master.assign(nv, -1);
  ec.antiperiodic = bc.axial == BoundarySpec::Axial::AntiPeriodic;
  for (size_t i = 0; i < nv; ++i)
    ec.fixed[i] = c.axis[i] || (c.outer[i] && bc.outer == BoundarySpec::Outer::Dirichlet);
  if (domain.kind == mesh::Domain::Kind::Box && domain.periodic_z) {
    std::vector<int> lo, hi;
    for (size_t i = 0; i < nv; ++i) {
      if (c.zlo[i]) lo.push_back(static_cast<int>(i));
      if (c.zhi[i]) hi.push_back(static_cast<int>(i));
    }
    auto by_r = [&](int x, int y) { return mesh.nodes[x].r < mesh.nodes[y].r; };
    std::sort(lo.begin(), lo.end(), by_r);
    std::sort(hi.begin(), hi.end(), by_r);
    const double tol = 1e-7 * (domain.r_max - domain.r_min);
    if (lo.size() != hi.size()) throw std::runtime_error("periodic edges have different node counts");
    for (size_t k = 0; k < lo.size(); ++k) {
      if (std::abs(mesh.nodes[lo[k]].r - mesh.nodes[hi[k]].r) > tol)
        throw std::runtime_error("periodic edges have different node positions");
      ec.master[hi[k]] = lo[k];
    }
  }
  std::vector<std::array<mesh::Point, 3>> corners(mesh.triangles.size());
  for (size_t e = 0; e < mesh.triangles.size(); ++e)
    for (int k = 0; k < 3; ++k) corners[e][k] = mesh.nodes[mesh.triangles[e][k]];
  const std::vector<std::array<int, 3>> wraps(mesh.triangles.size(), {0, 0, 0});
  return build_fe_space(mesh.nodes, mesh.triangles, corners, wraps, ec, order);
}

FeSpace build_fe_space(const std::vector<mesh::Point>& vertices,
                       const std::vector<std::array<int, 3>>& triangles,
                       const std::vector<std::array<mesh::Point, 3>>& corners,
                       const std::vector<std::array<int, 3>>& wraps, const ExplicitConstraints& c,
                       int order) {
  if (order != 1 && order != 2) throw std::invalid_argument("element order must be 1 or 2");
  FeSpace s;
  s.order = order;
  s.nodes = vertices;
  s.num_vertices = static_cast<int>(vertices.size());
  const long long nv = s.num_vertices;
  // A vertex on a periodic end is its master one period up: canonical id and offset.
  auto canon = [&](int v) { return c.master[v] >= 0 ? c.master[v] : v; };
  auto offset = [&](int v) { return c.master[v] >= 0 ? 1 : 0; };
  auto parity_sign = [&](int o) -> signed char { return c.antiperiodic && (o % 2 != 0) ? -1 : 1; };

  // Edges are identified through canonical vertices and their relative offset, so an edge
  // on one periodic end and its image on the other are the same edge (one mid node).
  struct EdgeInfo {
    int mid, count, a, b;
  };
  std::unordered_map<long long, EdgeInfo> edges;
  edges.reserve(triangles.size() * 2);
  s.elements.resize(triangles.size());
  s.local_sign.resize(triangles.size());
  s.corners = corners;
  const int loc[3][2] = {{0, 1}, {1, 2}, {2, 0}};
  for (size_t e = 0; e < triangles.size(); ++e) {
    const auto& t = triangles[e];
    auto& el = s.elements[e];
    el.fill(-1);
    s.local_sign[e].fill(1);
    int o[3];
    for (int k = 0; k < 3; ++k) {
      el[k] = t[k];
      o[k] = offset(t[k]) + wraps[e][k];
      s.local_sign[e][k] = parity_sign(o[k]);
    }
    for (int k = 0; k < 3; ++k) {
      int ia = loc[k][0], ib = loc[k][1];
      long long ca = canon(t[ia]), cb = canon(t[ib]);
      int oa = o[ia], ob = o[ib];
      if (ca > cb || (ca == cb && oa > ob)) std::swap(ca, cb), std::swap(oa, ob), std::swap(ia, ib);
      const long long key = ((ca * nv + cb) * 16) + std::clamp(ob - oa, -7, 8) + 7;
      auto it = edges.find(key);
      if (it == edges.end()) {
        int mid = -1;
        if (order == 2) {
          mid = static_cast<int>(s.nodes.size());
          const auto& pa = corners[e][ia];
          const auto& pb = corners[e][ib];
          s.nodes.push_back({0.5 * (pa.r + pb.r), 0.5 * (pa.z + pb.z)});
        }
        it = edges.emplace(key, EdgeInfo{mid, 0, static_cast<int>(ca), static_cast<int>(cb)}).first;
      }
      it->second.count++;
      if (order == 2) {
        el[3 + k] = it->second.mid;
        s.local_sign[e][3 + k] = parity_sign(oa);  // the mid node lives in the frame of end a
      }
    }
  }
  const size_t n = s.nodes.size();
  std::vector<char> fixed(n, 0);
  s.on_outer.assign(n, 0);
  for (long long i = 0; i < nv; ++i) fixed[i] = c.fixed[i], s.on_outer[i] = c.outer[i];
  std::vector<BoundaryEdge> bedges;
  for (const auto& [key, info] : edges) {
    if (info.count != 1) continue;
    const int a = info.a, b = info.b;
    if (info.mid >= 0) {
      fixed[info.mid] = c.fixed[a] && c.fixed[b];
      s.on_outer[info.mid] = c.outer[a] && c.outer[b];
    }
    if (c.outer[a] && c.outer[b]) bedges.push_back({std::min(a, b), std::max(a, b), info.mid});
  }
  std::sort(bedges.begin(), bedges.end(),
            [](const BoundaryEdge& x, const BoundaryEdge& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  s.outer_edges = bedges;

  s.periodic_image.assign(n, -1);
  s.sign.assign(n, 1.0);
  s.dof.assign(n, -1);
  int next = 0;
  for (size_t i = 0; i < n; ++i) {
    const bool slave = static_cast<long long>(i) < nv && c.master[i] >= 0;
    if (!slave && !fixed[i]) s.dof[i] = next++;
  }
  for (long long i = 0; i < nv; ++i)
    if (c.master[i] >= 0) {
      s.periodic_image[i] = c.master[i];
      s.dof[i] = fixed[i] ? -1 : s.dof[c.master[i]];
      if (c.antiperiodic) s.sign[i] = -1.0;
    }
  s.num_dofs = next;
  return s;
}

void move_fe_nodes(FeSpace& s, const std::vector<mesh::Point>& vertices) {
  for (int i = 0; i < s.num_vertices; ++i) s.nodes[i] = vertices[i];
  for (size_t e = 0; e < s.elements.size(); ++e)
    for (int k = 0; k < 3; ++k) s.corners[e][k] = vertices[s.elements[e][k]];
  if (s.order != 2) return;
  const int loc[3][2] = {{0, 1}, {1, 2}, {2, 0}};
  for (const auto& el : s.elements)
    for (int k = 0; k < 3; ++k) {
      const auto& a = s.nodes[el[loc[k][0]]];
      const auto& b = s.nodes[el[loc[k][1]]];
      s.nodes[el[3 + k]] = {0.5 * (a.r + b.r), 0.5 * (a.z + b.z)};
    }
}

}  // namespace zg::solver
