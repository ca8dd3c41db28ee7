// A sizing search meshes every candidate anew, so a demagnetisation margin it can steer by
// must move with the design, not with the mesh. Two designs of gear-n4-compact that differ by
// a few um (common length +20 um, teeth +3 um, fast concentrators +5 um: on the next meshes
// the margin's physical trend is ~0.1 kA/m per such step, bench/bench_demag_noise.cpp) are
// meshed on `coarse`, the search's mesh, and solved at four input positions of a tooth pitch.
// The least 0.5 % working point over the magnets and positions (solver::magnet_working_points,
// sampled at quadrature points) is compared. History of this pair: with element means (as
// zgear read it first) it jumped by 89 kA/m; at quadrature points by 2.5 kA/m; since the
// magnets' corners are meshed for the 0.5 % share (gear_expand.cpp) by 0.01 kA/m (the
// prototype's coarse margins over ten such re-meshings: std 0.3 kA/m). Asserted: under 1.5 kA/m.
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
  double points = 1e300;  // A/m, least over magnets and positions
  int unknowns = 0;
};

Margins margins_of(const std::vector<std::string>& set, const std::string& mesh = "coarse") {
  gear::GearDesign d = gear::load_gear_design_with(std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml", set);
  d.mesh_quality = gear::parse_mesh_preset(mesh);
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
    for (const auto& w : solver::magnet_working_points(sys, x, model::Material::kDemagVolumeFraction))
      if (knee.count(w.label)) out.points = std::min(out.points, w.field - knee[w.label]);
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
  std::printf("least 0.5 %% margin: %.2f -> %.2f kA/m (%d / %d unknowns)\n", a.points * 1e-3, b.points * 1e-3, a.unknowns,
              b.unknowns);
  ASSERT_NE(a.unknowns, b.unknowns);  // re-meshed
  EXPECT_LT(std::abs(b.points - a.points), 1.5e3);
}

// The margin converges under refinement: the magnets' corners are meshed for the 0.5 % share
// the margin is read from whatever the preset (gear_expand.cpp, magnet_corner_size), so the
// coarse mesh (the search's) reads the normal mesh's margin (a confirmation's). Measured here:
// coarse 15.71, normal 13.91 kA/m (9019 / 25055 unknowns); before that rule -8.85 and 13.96
// (8163 / 21660 unknowns): the coarse mesh read it 22.8 kA/m low, the prototype's 36 kA/m.
TEST(DemagRemeshing, TheCoarseMeshReadsTheNormalMeshsMargin) {
  const Margins coarse = margins_of({});
  const Margins normal = margins_of({}, "normal");
  std::printf("least 0.5 %% margin: coarse %.2f kA/m (%d unknowns), normal %.2f kA/m (%d unknowns)\n", coarse.points * 1e-3,
              coarse.unknowns, normal.points * 1e-3, normal.unknowns);
  ASSERT_GT(normal.unknowns, 2 * coarse.unknowns);
  EXPECT_NEAR(coarse.points, normal.points, 3e3);
}
