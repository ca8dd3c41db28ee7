// The gear analysis's eddy damping (study/eddy_damping.hpp at the equilibrium): a damping
// matrix (symmetric positive semidefinite, as a sum of Gram matrices must be), laminated
// teeth carry no current while the rest is untouched (the field does not see laminations),
// and the report's c_a is the matrix's fast-fast entry on the device's scale.
#include <gtest/gtest.h>

#include <string>

#include "gear/gear_analysis.hpp"
#include "gear/gear_design.hpp"

using namespace zg;

namespace {
gear::GearFigures analyse(bool laminated_teeth) {
  gear::GearDesign d = gear::load_gear_design(std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml");
  d.mesh_quality = "coarse";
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
