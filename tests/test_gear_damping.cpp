// The gear analysis's eddy damping (study/eddy_damping.hpp at the equilibrium): a damping
// matrix (symmetric positive semidefinite, as a sum of Gram matrices must be), laminated
// teeth carry no current while the rest is untouched (the field does not see laminations),
// and the report's c_a is the matrix's fast-fast entry on the device's scale.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "gear/gear_analysis.hpp"
#include "gear/gear_design.hpp"

using namespace zg;

namespace {
gear::GearFigures analyse(bool laminated_teeth) {
  gear::GearDesign d = gear::load_gear_design(std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml");
  d.mesh_quality = zg::gear::MeshPreset::Coarse;
  if (laminated_teeth) d.tooth.laminated = true, d.tooth.name = "AISI1010_laminated";  // a material of its own
  gear::AnalysisOptions o;
  o.temperature_sweep = false;
  o.input_steps = 16;
  o.fast_step = 5e-3;
  o.max_doublings = 0;
  return gear::analyze_gear(d, o);
}
}  // namespace

// One material name, one material: a part that changes a shared material's properties without
// renaming it is refused (it would silently take the first part's).
TEST(GearDamping, ARenamedMaterialIsRequiredForDifferentProperties) {
  gear::GearDesign d = gear::load_gear_design(std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml");
  d.tooth.laminated = true;  // still named AISI1010, like the concentrators
  EXPECT_THROW(gear::expand_gear(d, gear::Scope::Cell), std::invalid_argument);
  d.tooth.name = "AISI1010_laminated";
  EXPECT_NO_THROW(gear::expand_gear(d, gear::Scope::Cell));
}

namespace {
double share(const gear::GearFigures& g, const std::string& body, bool fast) {
  double c = 0;
  for (const auto& s : g.damping_shares)
    if (s.body == body) c += fast ? s.c_fast : s.c_input;
  return c;
}
}  // namespace

TEST(GearDamping, MatrixAndLaminatedTeeth) {
  const gear::GearFigures a = analyse(false), b = analyse(true);
  ASSERT_TRUE(a.damping_done);
  const auto& C = a.damping_matrix;
  std::printf("C = [[%.4f, %.4f], [%.4f, %.4f]] N s/m; input-stage share of c_a %.4f, laminated %.4g\n", C[0][0],
              C[0][1], C[1][0], C[1][1], share(a, "input", true), share(b, "input", true));
  EXPECT_NEAR(C[0][1], C[1][0], 1e-12 * C[0][0]);
  EXPECT_GT(C[0][0], 0);
  EXPECT_GT(C[1][1], 0);
  EXPECT_GE(C[0][0] * C[1][1] - C[0][1] * C[1][0], 0);
  EXPECT_EQ(a.c_a, C[1][1]);
  EXPECT_GT(share(a, "input", true), 0);
  EXPECT_EQ(share(b, "input", true), 0);
  // The same field, positions and differences: the stator's and the fast stage's shares
  // are the same numbers, and c_a drops by the teeth's share.
  EXPECT_EQ(share(a, "stator", true), share(b, "stator", true));
  EXPECT_EQ(share(a, "fast", true), share(b, "fast", true));
  EXPECT_NEAR(b.c_a, a.c_a - share(a, "input", true), 1e-9 * a.c_a);
}

// The damping matrix along the input curve (AnalysisOptions::damping_along_input): the cell
// repeats every tooth pitch, so the matrix one pitch on is the first again; and gear-n4's cell
// is mirror-symmetric about the input's equilibrium (at 0) with the fast stage at 0, where both
// velocities flip with z, so C(x_eq + a) = C(x_eq - a) = C(x_eq + pitch - a) for every entry.
// Both only to the band's position jitter: measured on this coarse mesh 5.7e-4 (pitch; 1.2e-3
// with analyze's default sampling) and 7e-4 (mirror) of C(input) + C(fast). Each matrix
// positive semidefinite.
TEST(GearDamping, AlongTheInputCurveThePitchAndTheMirrorRepeatIt) {
  gear::GearDesign d = gear::load_gear_design(std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml");
  d.mesh_quality = zg::gear::MeshPreset::Coarse;
  gear::AnalysisOptions o;
  o.temperature_sweep = false, o.input_steps = 16, o.fast_step = 5e-3, o.max_doublings = 0;
  o.damping_along_input = 4;
  const gear::GearFigures g = gear::analyze_gear(d, o);
  ASSERT_EQ(g.damping_along_input.size(), 5u);
  ASSERT_LT(std::abs(g.input_equilibrium), 1e-6);
  const auto& c = g.damping_along_input;
  const double scale = c[0][0] + c[0][3];
  std::printf("pitch check %.1e; C(input) %.3f %.3f %.3f %.3f %.3f N s/m\n", g.damping_along_input_check, c[0][0], c[1][0],
              c[2][0], c[3][0], c[4][0]);
  EXPECT_LT(g.damping_along_input_check, 3e-3);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(c[1][i], c[3][i], 3e-3 * scale) << i;
  for (const auto& m : c) {
    EXPECT_NEAR(m[1], m[2], 1e-12 * scale);  // symmetric (a sum of Gram matrices) to rounding
    EXPECT_GE(m[0], 0);
    EXPECT_GE(m[3], 0);
    EXPECT_GE(m[0] * m[3] - m[1] * m[1], -1e-9 * scale * scale);
  }
}
