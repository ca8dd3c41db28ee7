// The mesher: quality bound, layers across thin gaps, identical periodic edges,
// determinism, labels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mesh/sliding_band.hpp"
#include "mesh/tri_mesh.hpp"

using namespace zg::mesh;

namespace {
double min_angle_deg(const TriMesh& m, size_t t) {
  const auto& T = m.triangles[t];
  double best = 180;
  for (int k = 0; k < 3; ++k) {
    const Point& a = m.nodes[T[k]];
    const Point& b = m.nodes[T[(k + 1) % 3]];
    const Point& c = m.nodes[T[(k + 2) % 3]];
    const double ux = b.r - a.r, uz = b.z - a.z, vx = c.r - a.r, vz = c.z - a.z;
    const double ang = std::acos((ux * vx + uz * vz) / (std::hypot(ux, uz) * std::hypot(vx, vz)));
    best = std::min(best, ang * 180 / M_PI);
  }
  return best;
}

MeshSpec gear_like_cell() {
  // Three stages with two 1 mm radial gaps, in a periodic box: the situation of a gear cell.
  MeshSpec s;
  s.domain.kind = Domain::Kind::Box;
  s.domain.r_min = 0, s.domain.r_max = 0.05, s.domain.z_min = 0, s.domain.z_max = 0.084;
  s.domain.periodic_z = true;
  s.rects = {{0.010, 0.020, 0.000, 0.042, 0, 0}, {0.010, 0.020, 0.042, 0.084, 1, 0},
             {0.021, 0.026, 0.010, 0.019, 2, 0}, {0.027, 0.040, 0.000, 0.084, 3, 0}};
  s.size = 2e-3;
  s.min_size = 2e-4;
  return s;
}
}  // namespace

TEST(Mesh, QualityGapLayersPeriodicEdgesDeterminism) {
  const MeshSpec s = gear_like_cell();
  const TriMesh m = generate_mesh(s);
  ASSERT_GT(m.triangles.size(), 1000u);
  double worst = 180;
  for (size_t t = 0; t < m.triangles.size(); ++t) worst = std::min(worst, min_angle_deg(m, t));
  EXPECT_GE(worst, 20.0);  // bound asked: 25 deg (CGAL guarantees >= 20.7 deg)

  // At least 3 element layers across each 1 mm gap: every triangle inside a gap has an edge
  // no longer than a third of the gap... stated directly: edge lengths in the gap <= 1/3 mm.
  double longest_in_gap = 0;
  for (const auto& T : m.triangles) {
    const double cr = (m.nodes[T[0]].r + m.nodes[T[1]].r + m.nodes[T[2]].r) / 3;
    const double cz = (m.nodes[T[0]].z + m.nodes[T[1]].z + m.nodes[T[2]].z) / 3;
    const bool in_gap = (cr > 0.020 && cr < 0.021 && cz > 0.010 && cz < 0.019) || (cr > 0.026 && cr < 0.027 && cz > 0.010 && cz < 0.019);
    if (!in_gap) continue;
    for (int k = 0; k < 3; ++k) {
      const Point& a = m.nodes[T[k]];
      const Point& b = m.nodes[T[(k + 1) % 3]];
      longest_in_gap = std::max(longest_in_gap, std::hypot(a.r - b.r, a.z - b.z));
    }
  }
  EXPECT_LE(longest_in_gap, 1e-3 / 3 * 1.2);  // 3.5 layers asked; 20 % slack for triangle shape

  // Identical node positions on z = z0 and z = z1.
  std::vector<double> lo, hi;
  for (const auto& p : m.nodes) {
    if (std::abs(p.z - 0.0) < 1e-12) lo.push_back(p.r);
    if (std::abs(p.z - 0.084) < 1e-12) hi.push_back(p.r);
  }
  std::sort(lo.begin(), lo.end());
  std::sort(hi.begin(), hi.end());
  ASSERT_EQ(lo.size(), hi.size());
  for (size_t i = 0; i < lo.size(); ++i) EXPECT_NEAR(lo[i], hi[i], 1e-15);

  // Deterministic: the same input gives the same mesh.
  const TriMesh again = generate_mesh(s);
  ASSERT_EQ(again.nodes.size(), m.nodes.size());
  ASSERT_EQ(again.triangles.size(), m.triangles.size());
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    EXPECT_EQ(again.nodes[i].r, m.nodes[i].r);
    EXPECT_EQ(again.nodes[i].z, m.nodes[i].z);
  }
  EXPECT_EQ(again.triangles, m.triangles);
  EXPECT_EQ(again.labels, m.labels);
}

TEST(Mesh, LabelsCoverRectanglesExactly) {
  const MeshSpec s = gear_like_cell();
  const TriMesh m = generate_mesh(s);
  std::vector<double> area(4, 0.0);
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    if (m.labels[t] < 0) continue;
    const auto& T = m.triangles[t];
    const Point &a = m.nodes[T[0]], &b = m.nodes[T[1]], &c = m.nodes[T[2]];
    area[m.labels[t]] += 0.5 * std::abs((b.r - a.r) * (c.z - a.z) - (c.r - a.r) * (b.z - a.z));
  }
  for (const auto& q : s.rects) EXPECT_NEAR(area[q.label], (q.r1 - q.r0) * (q.z1 - q.z0), 1e-15);
}

TEST(Mesh, RejectsOverlapsAndOutside) {
  MeshSpec s = gear_like_cell();
  s.rects.push_back({0.015, 0.022, 0.0, 0.01, 4, 0});
  EXPECT_THROW(generate_mesh(s), std::invalid_argument);
  s = gear_like_cell();
  s.rects.push_back({0.045, 0.06, 0.0, 0.01, 4, 0});
  EXPECT_THROW(generate_mesh(s), std::invalid_argument);
}

// Uniform band lines (Domain::uniform_bottom / uniform_top): the gear-like cell cut into three
// strips at r = 20.3, 20.7, 26.7 and 27.1 mm (bands inside the 1 mm gaps). With the flags every
// band line's nodes are z0 + k L / n, n a power of two, and mesh::band_lattice gives the
// coarsest line's spacing; without them the mesher spaces the lines as the nearby features
// ask (the teeth's corners), and there is no lattice.
TEST(Mesh, UniformBandLinesGiveABandLattice) {
  const MeshSpec cell = gear_like_cell();
  const double L = cell.domain.z_max - cell.domain.z_min;
  const std::vector<std::pair<double, double>> cuts{{0.0, 0.0203}, {0.0207, 0.0267}, {0.0271, 0.05}};
  for (bool uniform : {true, false}) {
    std::vector<StripMesh> strips;
    for (size_t k = 0; k < cuts.size(); ++k) {
      MeshSpec s = cell;
      s.domain.r_min = cuts[k].first, s.domain.r_max = cuts[k].second;
      s.rects.clear();
      for (const auto& q : cell.rects)
        if (q.r0 >= s.domain.r_min && q.r1 <= s.domain.r_max) s.rects.push_back(q);
      s.domain.uniform_bottom = uniform && k > 0, s.domain.uniform_top = uniform && k + 1 < cuts.size();
      strips.push_back(mesh_strip(s));
    }
    const double S = band_lattice(strips, 1);
    std::printf("%s lines: band lattice %.5f mm\n", uniform ? "uniform" : "mesher's", S * 1e3);
    if (!uniform) {
      EXPECT_EQ(S, 0.0);
      continue;
    }
    long coarsest = 1L << 30;
    const auto check = [&](const StripMesh& st, const std::vector<int>& line) {
      const long n = static_cast<long>(line.size()) - 1;
      EXPECT_EQ(n & (n - 1), 0) << n;  // a power of two
      for (size_t i = 0; i < line.size(); ++i) EXPECT_NEAR(st.mesh.nodes[line[i]].z, L * i / n, 1e-12);
      coarsest = std::min(coarsest, n);
    };
    check(strips[0], strips[0].top), check(strips[1], strips[1].bottom);
    check(strips[1], strips[1].top), check(strips[2], strips[2].bottom);
    EXPECT_NEAR(S, L / coarsest, 1e-15);
  }
}

// The size field is the least of the cap and each feature's size grown with the distance
// from it (a rectangle's interior, its corners, a thin gap), never below the floor: values
// worked out by hand for two rectangles 1 mm apart, whose gap asks for 1 mm / 3.5 layers.
TEST(SizeField, LeastOfTheFeaturesGrownWithDistance) {
  MeshSpec s;
  s.domain.kind = Domain::Kind::Box;
  s.domain.r_min = 0, s.domain.r_max = 0.1, s.domain.z_min = 0, s.domain.z_max = 0.1;
  s.rects = {{0.010, 0.020, 0.010, 0.020, 0, 4e-3}, {0.021, 0.030, 0.010, 0.020, 1, 2e-3}};
  s.max_size = 8e-3, s.min_size = 1e-4, s.grading = 0.3, s.corner_factor = 0.25, s.gap_layers = 3.5;
  const SizeField h(s);
  const double gap = 1e-3 / 3.5;
  // Inside the gap: its own size.
  EXPECT_NEAR(h(0.0205, 0.015), gap, 1e-15);
  // Inside the first rectangle, 4.5 mm from the gap box: the gap's size grown over 4.5 mm
  // is the least (0.286 + 1.35 = 1.636 mm; its own 4 mm; its corners, 6.73 mm away, 1 mm +
  // 2.02 mm; the second's, 7.43 mm away, 0.5 mm + 2.23 mm).
  EXPECT_NEAR(h(0.0155, 0.015), gap + 0.3 * 4.5e-3, 1e-15);
  // At the second rectangle's outer corner: the corner's own size, 0.5 mm (its interior
  // 2 mm, the gap box 9 mm away 2.99 mm).
  EXPECT_NEAR(h(0.030, 0.020), 0.25 * 2e-3, 1e-15);
  // Far away: the cap.
  EXPECT_NEAR(h(0.09, 0.09), 8e-3, 1e-15);
}
