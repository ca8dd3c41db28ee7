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
  if (order != 1 && order != 2) throw std::invalid_argument("element order must be 1 or 2");
  FeSpace s;
  s.order = order;
  s.nodes = mesh.nodes;
  s.num_vertices = static_cast<int>(mesh.nodes.size());
  const long long nv = s.num_vertices;

  // Edges: count their triangles (boundary edges have one) and create mid nodes.
  std::unordered_map<long long, std::pair<int, int>> edges;  // key -> (mid node, count)
  edges.reserve(mesh.triangles.size() * 2);
  s.elements.resize(mesh.triangles.size());
  const int loc[3][2] = {{0, 1}, {1, 2}, {2, 0}};
  for (size_t e = 0; e < mesh.triangles.size(); ++e) {
    const auto& t = mesh.triangles[e];
    auto& el = s.elements[e];
    el.fill(-1);
    for (int k = 0; k < 3; ++k) el[k] = t[k];
    for (int k = 0; k < 3; ++k) {
      const int a = t[loc[k][0]], b = t[loc[k][1]];
      const long long key = std::min(a, b) * nv + std::max(a, b);
      auto it = edges.find(key);
      if (it == edges.end()) {
        int mid = -1;
        if (order == 2) {
          mid = static_cast<int>(s.nodes.size());
          s.nodes.push_back({0.5 * (mesh.nodes[a].r + mesh.nodes[b].r),
                             0.5 * (mesh.nodes[a].z + mesh.nodes[b].z)});
        }
        it = edges.emplace(key, std::make_pair(mid, 0)).first;
      }
      it->second.second++;
      if (order == 2) el[3 + k] = it->second.first;
    }
  }
  const size_t n = s.nodes.size();
  std::vector<char> on_boundary(n, 0);
  std::vector<BoundaryEdge> bedges;
  for (const auto& [key, v] : edges)
    if (v.second == 1) {
      const int a = static_cast<int>(key / nv), b = static_cast<int>(key % nv);
      on_boundary[a] = on_boundary[b] = 1;
      if (v.first >= 0) on_boundary[v.first] = 1;
      bedges.push_back({a, b, v.first});
    }
  std::sort(bedges.begin(), bedges.end(),
            [](const BoundaryEdge& x, const BoundaryEdge& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  const Classified c = classify(s.nodes, on_boundary, domain);
  s.on_outer.assign(c.outer.begin(), c.outer.end());
  for (const auto& be : bedges)
    if (c.outer[be.a] && c.outer[be.b] && !(c.axis[be.a] && c.axis[be.b])) s.outer_edges.push_back(be);

  // Constraints. A = 0 on the axis always; on the outer boundary for Dirichlet.
  std::vector<int> master(n, -1);
  s.periodic_image.assign(n, -1);
  s.sign.assign(n, 1.0);
  if (domain.kind == mesh::Domain::Kind::Box && domain.periodic_z) {
    std::vector<int> lo, hi;
    for (size_t i = 0; i < n; ++i) {
      if (c.zlo[i]) lo.push_back(static_cast<int>(i));
      if (c.zhi[i]) hi.push_back(static_cast<int>(i));
    }
    auto by_r = [&](int x, int y) { return s.nodes[x].r < s.nodes[y].r; };
    std::sort(lo.begin(), lo.end(), by_r);
    std::sort(hi.begin(), hi.end(), by_r);
    const double tol = 1e-7 * (domain.r_max - domain.r_min);
    if (lo.size() != hi.size()) throw std::runtime_error("periodic edges have different node counts");
    for (size_t k = 0; k < lo.size(); ++k) {
      if (std::abs(s.nodes[lo[k]].r - s.nodes[hi[k]].r) > tol)
        throw std::runtime_error("periodic edges have different node positions");
      master[hi[k]] = lo[k];
      s.periodic_image[hi[k]] = lo[k];
      if (bc.axial == BoundarySpec::Axial::AntiPeriodic) s.sign[hi[k]] = -1.0;
    }
  }
  s.dof.assign(n, -2);
  int next = 0;
  for (size_t i = 0; i < n; ++i) {
    const bool fixed = c.axis[i] || (c.outer[i] && bc.outer == BoundarySpec::Outer::Dirichlet);
    if (fixed) s.dof[i] = -1;
  }
  for (size_t i = 0; i < n; ++i) {
    if (s.dof[i] != -2 || master[i] >= 0) continue;
    s.dof[i] = next++;
  }
  for (size_t i = 0; i < n; ++i)
    if (master[i] >= 0) s.dof[i] = s.dof[master[i]] >= 0 && s.dof[i] != -1 ? s.dof[master[i]] : -1;
  s.num_dofs = next;
  return s;
}

void move_fe_nodes(FeSpace& s, const std::vector<mesh::Point>& vertices) {
  for (int i = 0; i < s.num_vertices; ++i) s.nodes[i] = vertices[i];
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
