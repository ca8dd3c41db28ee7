// The sliding study's pattern shortcut (solver/sparsity_pattern.hpp): the strips' pattern
// built at one position and the band's entries merged into it at another must be the
// pattern and scatter map built from scratch there, entry for entry, on P1 and P2 and on
// a periodic and an anti-periodic cell; a leading pattern of other unknowns is refused
// (built from scratch, still equal).
#include <gtest/gtest.h>

#include "mesh/sliding_band.hpp"
#include "solver/fe_space.hpp"
#include "solver/sparsity_pattern.hpp"

using namespace zg;

namespace {

// Two stages and a gap, cut into two strips with a band inside the gap.
std::vector<mesh::StripMesh> two_strips() {
  mesh::MeshSpec cell;
  cell.domain.kind = mesh::Domain::Kind::Box;
  cell.domain.r_min = 0, cell.domain.r_max = 0.04, cell.domain.z_min = 0, cell.domain.z_max = 0.03;
  cell.domain.periodic_z = true;
  cell.rects = {{0.010, 0.020, 0.000, 0.015, 0, 0}, {0.021, 0.026, 0.004, 0.011, 1, 0}};
  cell.size = 2e-3;
  cell.min_size = 2e-4;
  std::vector<mesh::StripMesh> strips;
  for (const auto& [r0, r1] : {std::pair{0.0, 0.0203}, std::pair{0.0207, 0.04}}) {
    mesh::MeshSpec s = cell;
    s.domain.r_min = r0, s.domain.r_max = r1;
    s.rects.clear();
    for (const auto& q : cell.rects)
      if (q.r0 >= r0 && q.r1 <= r1) s.rects.push_back(q);
    strips.push_back(mesh::mesh_strip(s));
  }
  return strips;
}

solver::FeSpace space_at(const std::vector<mesh::StripMesh>& strips, double shift, int order, bool antiperiodic,
                         int& strip_triangles) {
  const mesh::SlidingMesh sm = mesh::join_strips(strips, {0.0, shift}, -1);
  strip_triangles = sm.strip_triangles;
  solver::ExplicitConstraints c;
  const int nv = static_cast<int>(sm.vertices.size());
  c.fixed.assign(nv, 0), c.outer.assign(nv, 0);
  for (int i = 0; i < nv; ++i) c.fixed[i] = sm.vertices[i].r < 1e-12 || sm.vertices[i].r > 0.04 - 1e-12;
  c.master = sm.master;
  c.antiperiodic = antiperiodic;
  return solver::build_fe_space(sm.vertices, sm.triangles, sm.corners, sm.wraps, c, order);
}

void expect_same(const solver::ElementPattern& a, const solver::ElementPattern& b) {
  ASSERT_EQ(a.pattern.rows(), b.pattern.rows());
  ASSERT_EQ(a.pattern.nonZeros(), b.pattern.nonZeros());
  const int n = static_cast<int>(a.pattern.cols());
  for (int c = 0; c <= n; ++c) ASSERT_EQ(a.pattern.outerIndexPtr()[c], b.pattern.outerIndexPtr()[c]) << c;
  for (Eigen::Index k = 0; k < a.pattern.nonZeros(); ++k)
    ASSERT_EQ(a.pattern.innerIndexPtr()[k], b.pattern.innerIndexPtr()[k]) << k;
  EXPECT_EQ(a.scatter, b.scatter);
}

}  // namespace

TEST(SparsityPattern, StripsPatternWithTheBandMergedInIsThePatternBuiltAfresh) {
  const auto strips = two_strips();
  for (int order : {1, 2})
    for (bool antiperiodic : {false, true}) {
      int k1 = 0, k2 = 0;
      const solver::FeSpace first = space_at(strips, 0.0, order, antiperiodic, k1);
      const solver::LeadingPattern lead = solver::leading_pattern(first, k1);
      for (double shift : {0.37e-3, 4.1e-3, 17.9e-3}) {
        const solver::FeSpace later = space_at(strips, shift, order, antiperiodic, k2);
        ASSERT_EQ(k1, k2);
        ASSERT_EQ(lead.signature, solver::leading_signature(later, k2));  // the merge is taken
        const solver::ElementPattern fresh = solver::element_pattern(later);
        const solver::ElementPattern merged = solver::element_pattern(later, lead);
        // The band's entries are new: the shortcut had to merge, not copy.
        EXPECT_GT(fresh.pattern.nonZeros(), lead.part.pattern.nonZeros());
        expect_same(fresh, merged);
      }
    }
}

TEST(SparsityPattern, ALeadingPatternOfOtherUnknownsIsNotUsed) {
  const auto strips = two_strips();
  int k1 = 0, k2 = 0;
  const solver::FeSpace p1 = space_at(strips, 0.0, 1, false, k1);
  const solver::FeSpace p2 = space_at(strips, 1e-3, 2, false, k2);
  const solver::LeadingPattern lead = solver::leading_pattern(p1, k1);
  EXPECT_NE(lead.signature, solver::leading_signature(p2, k2));
  expect_same(solver::element_pattern(p2), solver::element_pattern(p2, lead));
}
