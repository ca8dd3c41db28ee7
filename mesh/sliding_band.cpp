#include "mesh/sliding_band.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace zg::mesh {

StripMesh mesh_strip(const MeshSpec& spec) {
  const Domain& d = spec.domain;
  if (d.kind != Domain::Kind::Box || !d.periodic_z) throw std::invalid_argument("a strip is a periodic box");
  StripMesh s;
  s.mesh = generate_mesh(spec);
  s.r_lo = d.r_min, s.r_hi = d.r_max, s.z0 = d.z_min, s.period = d.z_max - d.z_min;
  const double tol = 1e-9 * std::max(s.period, d.r_max - d.r_min);
  const auto& P = s.mesh.nodes;
  std::vector<int> lo, hi;
  for (int i = 0; i < static_cast<int>(P.size()); ++i) {
    if (std::abs(P[i].r - s.r_lo) < tol) s.bottom.push_back(i);
    if (std::abs(P[i].r - s.r_hi) < tol) s.top.push_back(i);
    if (std::abs(P[i].z - d.z_min) < tol) lo.push_back(i);
    if (std::abs(P[i].z - d.z_max) < tol) hi.push_back(i);
  }
  auto by_z = [&](int a, int b) { return P[a].z < P[b].z; };
  auto by_r = [&](int a, int b) { return P[a].r < P[b].r; };
  std::sort(s.bottom.begin(), s.bottom.end(), by_z);
  std::sort(s.top.begin(), s.top.end(), by_z);
  std::sort(lo.begin(), lo.end(), by_r);
  std::sort(hi.begin(), hi.end(), by_r);
  if (lo.size() != hi.size()) throw std::runtime_error("strip: periodic edges do not match");
  s.master.assign(P.size(), -1);
  for (size_t k = 0; k < lo.size(); ++k) s.master[hi[k]] = lo[k];
  return s;
}

namespace {

// Signed area (x = r, y = z); positive for counter-clockwise.
double orient(const Point& a, const Point& b, const Point& c) {
  return (b.r - a.r) * (c.z - a.z) - (c.r - a.r) * (b.z - a.z);
}

struct LineNode {
  int vertex;  // global vertex index
  double z;    // shifted position of the vertex itself
};

// The nodes of a line over one period, without the z0 + period copy (it is the image of
// the first): positions ascending from the shifted z0.
std::vector<LineNode> line_nodes(const StripMesh& s, const std::vector<int>& line, int base, double shift) {
  std::vector<LineNode> out;
  for (int v : line)
    if (s.master[v] < 0) out.push_back({base + v, s.mesh.nodes[v].z + shift});
  return out;
}

// Zips line a (lower radius ra) and line b (radius rb): p + q triangles.
void zip(const std::vector<LineNode>& a, const std::vector<LineNode>& b, double ra, double rb, double L,
         int label, SlidingMesh& m) {
  const int p = static_cast<int>(a.size()), q = static_cast<int>(b.size());
  if (p == 0 || q == 0) throw std::runtime_error("sliding band: an empty line");
  // Node J of line b, unwrapped: b[J mod q] moved by floor(J / q) periods.
  auto bj = [&](long J, int& idx, int& wrap) {
    wrap = static_cast<int>(std::floor(static_cast<double>(J) / q));
    idx = static_cast<int>(J - static_cast<long>(wrap) * q);
  };
  auto ypos = [&](long J) {
    int i, w;
    bj(J, i, w);
    return b[i].z + w * L;
  };
  auto xpos = [&](int I) { return I < p ? a[I].z : a[0].z + L; };
  // Start at the b node at or just below a[0].
  long J0 = static_cast<long>(std::floor((a[0].z - b[0].z) / L)) * q;
  while (ypos(J0 + 1) <= a[0].z) ++J0;
  while (ypos(J0) > a[0].z) --J0;
  std::string& topo = m.topology;
  int J0i, J0w;
  bj(J0, J0i, J0w);
  topo += "|" + std::to_string(J0i) + ":";
  int I = 0;
  long J = J0;
  while (I < p || J < J0 + q) {
    const bool advance_a = J == J0 + q || (I < p && xpos(I + 1) <= ypos(J + 1));
    int bi, bw;
    bj(J, bi, bw);
    const int ai = I < p ? I : 0, aw = I < p ? 0 : 1;
    std::array<int, 3> tri;
    std::array<Point, 3> c;
    std::array<int, 3> w;
    tri[0] = a[ai].vertex, c[0] = {ra, xpos(I)}, w[0] = aw;
    tri[1] = b[bi].vertex, c[1] = {rb, ypos(J)}, w[1] = bw;
    if (advance_a) {
      ++I;
      const int an = I < p ? I : 0, anw = I < p ? 0 : 1;
      tri[2] = a[an].vertex, c[2] = {ra, xpos(I)}, w[2] = anw;
    } else {
      ++J;
      int bn, bnw;
      bj(J, bn, bnw);
      tri[2] = b[bn].vertex, c[2] = {rb, ypos(J)}, w[2] = bnw;
    }
    topo += advance_a ? 'a' : 'b';
    if (orient(c[0], c[1], c[2]) < 0) std::swap(tri[1], tri[2]), std::swap(c[1], c[2]), std::swap(w[1], w[2]);
    m.triangles.push_back(tri);
    m.corners.push_back(c);
    m.wraps.push_back(w);
    m.labels.push_back(label);
  }
}

}  // namespace

SlidingMesh join_strips(const std::vector<StripMesh>& strips, const std::vector<double>& shifts,
                        int band_label) {
  if (strips.size() != shifts.size()) throw std::invalid_argument("one shift per strip");
  SlidingMesh m;
  for (size_t k = 0; k < strips.size(); ++k) {
    const StripMesh& s = strips[k];
    if (k > 0 && !(s.r_lo > strips[k - 1].r_hi)) throw std::invalid_argument("strips must leave a band between them");
    const int base = static_cast<int>(m.vertices.size());
    m.first_vertex.push_back(base);
    for (const auto& p : s.mesh.nodes) m.vertices.push_back({p.r, p.z + shifts[k]});
    for (int v : s.master) m.master.push_back(v >= 0 ? base + v : -1);
    for (size_t t = 0; t < s.mesh.triangles.size(); ++t) {
      std::array<int, 3> tri;
      std::array<Point, 3> c;
      for (int j = 0; j < 3; ++j) {
        tri[j] = base + s.mesh.triangles[t][j];
        c[j] = m.vertices[tri[j]];
      }
      m.triangles.push_back(tri);
      m.corners.push_back(c);
      m.wraps.push_back({0, 0, 0});
      m.labels.push_back(s.mesh.labels[t]);
    }
  }
  m.strip_triangles = static_cast<int>(m.triangles.size());
  for (size_t k = 0; k + 1 < strips.size(); ++k) {
    const auto a = line_nodes(strips[k], strips[k].top, m.first_vertex[k], shifts[k]);
    const auto b = line_nodes(strips[k + 1], strips[k + 1].bottom, m.first_vertex[k + 1], shifts[k + 1]);
    zip(a, b, strips[k].r_hi, strips[k + 1].r_lo, strips[k].period, band_label, m);
  }
  return m;
}

double band_lattice(const std::vector<StripMesh>& strips, int moving) {
  if (moving < 0 || moving >= static_cast<int>(strips.size())) throw std::invalid_argument("band_lattice: no such strip");
  const double L = strips[moving].period, z0 = strips.front().z0, tol = 1e-9 * L;
  // Each line facing a band next to the moving strip must be uniform from z0 (its nodes
  // z0 + k L / n); the lattice is then the coarsest line's spacing, if the others divide it.
  std::vector<long> counts;
  const auto uniform = [&](const StripMesh& s, const std::vector<int>& line) {
    const long n = static_cast<long>(line.size()) - 1;
    if (n < 1) return false;
    for (size_t k = 0; k < line.size(); ++k)
      if (std::abs(s.mesh.nodes[line[k]].z - z0 - L * static_cast<double>(k) / static_cast<double>(n)) > tol) return false;
    counts.push_back(n);
    return true;
  };
  const StripMesh& m = strips[moving];
  const int last = static_cast<int>(strips.size()) - 1;
  if (moving > 0 && !(uniform(m, m.bottom) && uniform(strips[moving - 1], strips[moving - 1].top))) return 0;
  if (moving < last && !(uniform(m, m.top) && uniform(strips[moving + 1], strips[moving + 1].bottom))) return 0;
  if (counts.empty()) return 0;
  const long n = *std::min_element(counts.begin(), counts.end());
  for (long c : counts)
    if (c % n != 0) return 0;
  return L / static_cast<double>(n);
}

}  // namespace zg::mesh
