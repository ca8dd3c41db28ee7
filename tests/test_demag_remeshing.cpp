// A sizing search meshes every candidate anew, so a demagnetisation margin it can steer by
// must move with the design, not with the mesh. Two designs of gear-n4-compact that differ by
// a few um (common length +20 um, teeth +3 um, fast concentrators +5 um: on the next meshes
// the margin's physical trend is ~0.1 kA/m per such step, bench/bench_demag_noise.cpp) are
// meshed on `coarse`, the search's mesh, and solved at four input positions of a tooth pitch.
// The least 0.5 % working point over the magnets and positions (solver::magnet_working_points,
// sampled at quadrature points) moves by 2.5 kA/m between the two meshes; the same quantile of
// element means (first element past the fraction, as zgear read it before) by 89 kA/m, the
// meshes' corners differing. Asserted: under 5 kA/m, and the element means' jump over 40
// (so that the pair is the hard case it was chosen as, not two equal meshes).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "gear/design_overrides.hpp"
#include "gear/gear_analysis.hpp"
#include "gear/gear_design.hpp"
#include "solver/magnet_working_points.hpp"
#include "study/sliding_study.hpp"

using namespace zg;

namespace {

struct Margins {
  double points = 1e300, element_means = 1e300;  // A/m, least over magnets and positions
  int unknowns = 0;
};

Margins margins_of(const std::vector<std::string>& set) {
  gear::GearDesign d = gear::load_gear_design_with(std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml", set);
  d.mesh_quality = "coarse";
  const model::RegionsModel cell = gear::expand_gear(d, gear::Scope::Cell);
  std::map<int, double> knee;
  for (size_t l = 0; l < cell.regions.size(); ++l) {
    const model::Material& m = cell.material_of(cell.regions[l]);
    if (m.type == model::Material::Type::Magnet && m.Hcj > 0) knee[static_cast<int>(l)] = -m.knee();
  }
  study::StudyOptions so;
  so.force_check = false;
  so.newton = gear::gear_newton_options();
  study::SlidingStudy st(cell, so, "input");
  Margins out;
  st.set_visitor([&](const solver::MagnetostaticSystem& sys, const Eigen::VectorXd& x, int) {
    for (const auto& w : solver::magnet_working_points(sys, x, 0.005))
      if (knee.count(w.label)) out.points = std::min(out.points, w.field - knee[w.label]);
    // The element means' quantile: the first element, in ascending order, past 0.5 % of the volume.
    const std::vector<double> h = solver::magnet_field_along_magnetisation(sys, x);
    std::map<int, std::vector<std::pair<double, double>>> by_label;
    const auto& c = sys.space().corners;
    for (size_t e = 0; e < h.size(); ++e) {
      if (!std::isfinite(h[e]) || !knee.count(sys.labels()[e])) continue;
      const auto& p = c[e];
      const double area = 0.5 * std::abs((p[1].r - p[0].r) * (p[2].z - p[0].z) - (p[2].r - p[0].r) * (p[1].z - p[0].z));
      by_label[sys.labels()[e]].push_back({h[e], area * (p[0].r + p[1].r + p[2].r)});
    }
    for (auto& [label, v] : by_label) {
      std::sort(v.begin(), v.end());
      double total = 0, acc = 0;
      for (const auto& s : v) total += s.second;
      for (const auto& s : v)
        if ((acc += s.second) >= 0.005 * total) {
          out.element_means = std::min(out.element_means, s.first - knee[label]);
          break;
        }
    }
  });
  st.setup();
  for (int k = 0; k < 4; ++k) st.solve_at(d.tooth_pitch() * k / 4);
  out.unknowns = st.unknowns();
  return out;
}

}  // namespace

TEST(DemagRemeshing, TheMarginMovesWithTheDesignNotWithItsMesh) {
  const Margins a = margins_of({});
  const Margins b = margins_of({"common_length_mm=48.02", "input.tooth.length_mm=7.003", "fast.concentrator.length_mm=1.005"});
  std::printf("least 0.5 %% margin: quadrature points %.2f -> %.2f kA/m, element means %.2f -> %.2f kA/m (%d / %d unknowns)\n",
              a.points * 1e-3, b.points * 1e-3, a.element_means * 1e-3, b.element_means * 1e-3, a.unknowns, b.unknowns);
  ASSERT_NE(a.unknowns, b.unknowns);  // re-meshed
  EXPECT_GT(std::abs(b.element_means - a.element_means), 40e3);
  EXPECT_LT(std::abs(b.points - a.points), 5e3);
}
