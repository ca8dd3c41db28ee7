// Issue 9: the fast stage's direct solves on a preset of their own (fast_mesh_quality). The
// input stage's studies (its curve, stall, k_in, the static test) are built from the cell at
// mesh_quality and the fast stage's (its curve, stable point, stencils, k_a effective, fast
// stall, temperatures) from the cell at fast_mesh_quality, and neither reads the other's
// results; so an analysis with draft and coarse gives the input figures of the all-draft
// analysis and the fast stage's figures of the all-coarse one, bit for bit (each study solves
// the same positions in the same order: the step graph fixes it whatever the threads). The
// figures of both stages together (the eddy damping, the displacement ratio) are neither's
// and are not compared. gear-n4-compact, two temperatures.
#include <gtest/gtest.h>

#include <cstdio>
#include <optional>
#include <string>

#include "common/input_error.hpp"
#include "gear/gear_analysis.hpp"
#include "gear/gear_design.hpp"

using namespace zg;

namespace {
gear::GearFigures analysed(gear::MeshPreset input, std::optional<gear::MeshPreset> fast) {
  gear::GearDesign d = gear::load_gear_design(std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml");
  d.mesh_quality = input;
  d.fast_mesh_quality = fast;
  gear::AnalysisOptions o;
  o.input_steps = 16;
  o.max_doublings = 0;
  o.temperature_points = 2;
  o.damping = false;
  o.displacement_ratio = false;
  return gear::analyze_gear(d, o);
}
}  // namespace

TEST(FastMeshQuality, EachStageGetsTheFiguresOfItsOwnPreset) {
  const gear::GearFigures both = analysed(gear::MeshPreset::Draft, gear::MeshPreset::Coarse);
  const gear::GearFigures draft = analysed(gear::MeshPreset::Draft, std::nullopt);
  const gear::GearFigures coarse = analysed(gear::MeshPreset::Coarse, std::nullopt);
  std::printf("stall %.6f / %.6f / %.6f N, k_in %.6f / %.6f N/mm, k_a %.6f / %.6f / %.6f N/mm, k_a eff %.6f / %.6f "
              "N/mm, fast stall %.4f / %.4f N\n",
              both.stall_force, draft.stall_force, coarse.stall_force, both.k_input * 1e-3, draft.k_input * 1e-3,
              both.k_a * 1e-3, coarse.k_a * 1e-3, draft.k_a * 1e-3, both.k_a_effective * 1e-3,
              coarse.k_a_effective * 1e-3, both.fast_stall_force, coarse.fast_stall_force);
  // The input stage's figures: the all-draft analysis's.
  EXPECT_EQ(both.stall_force, draft.stall_force);
  EXPECT_EQ(both.stall_shift, draft.stall_shift);
  EXPECT_EQ(both.k_input, draft.k_input);
  EXPECT_EQ(both.input_equilibrium, draft.input_equilibrium);
  ASSERT_EQ(both.stall_vs_T.size(), 2u);
  EXPECT_EQ(both.stall_vs_T, draft.stall_vs_T);
  // The fast stage's: the all-coarse analysis's.
  EXPECT_EQ(both.fast_equilibrium, coarse.fast_equilibrium);
  EXPECT_EQ(both.k_a, coarse.k_a);
  EXPECT_EQ(both.k_a_effective, coarse.k_a_effective);
  EXPECT_EQ(both.k_a_gearing, coarse.k_a_gearing);
  EXPECT_EQ(both.fast_stall_force, coarse.fast_stall_force);
  // And the two presets do differ where each stage is solved (the test is not vacuous).
  EXPECT_NE(draft.k_a, coarse.k_a);
  EXPECT_NE(draft.stall_force, coarse.stall_force);
}

// The key in YAML, an unknown preset refused naming the key, and an override of the preset
// (--mesh, a sizing search's mesh) setting both stages.
TEST(FastMeshQuality, ReadFromTheDesignAndSetByAnOverride) {
  YAML::Node y = YAML::LoadFile(std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml");
  y["fast_mesh_quality"] = "coarse";
  gear::GearDesign d = gear::load_gear_design(y, "n4.yaml");
  ASSERT_TRUE(d.fast_mesh_quality.has_value());
  EXPECT_EQ(gear::fast_stage_mesh(d), gear::MeshPreset::Coarse);
  EXPECT_EQ(d.mesh_quality, gear::MeshPreset::Draft);
  gear::set_mesh_preset(d, gear::MeshPreset::Normal);
  EXPECT_EQ(d.mesh_quality, gear::MeshPreset::Normal);
  EXPECT_EQ(gear::fast_stage_mesh(d), gear::MeshPreset::Normal);
  y["fast_mesh_quality"] = "medium";
  try {
    gear::load_gear_design(y, "n4.yaml");
    ADD_FAILURE() << "accepted fast_mesh_quality: medium";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("fast_mesh_quality"), std::string::npos) << what;
    EXPECT_NE(what.find("medium"), std::string::npos) << what;
  }
}
