// Issue 11: a candidate's shaft, tube and housing follow its stacks (spec `lengths: derived`):
// at the base point they are the base design's own, and when the common length grows by dL
// over 3 periods the magnet stacks grow by 3 dL (periods x L, closed by one concentrator) and
// the teeth stack by (3 x 7 - 1 + f) dL / 7 (closed forms), and so do the shaft, the housing
// (the shaft's travel governs it) and the tube. `lengths: fixed` keeps them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "candidate.hpp"
#include "sizing_spec.hpp"

namespace fs = std::filesystem;
using namespace zg;

namespace {
opt::SizingSpec spec_with(const fs::path& dir, const std::string& lengths) {
  const std::string base = std::string(ZGEAR_SOURCE_DIR) + "/designs/ztva-prototype.yaml";
  const fs::path p = dir / ("spec_" + lengths + ".yaml");
  std::ofstream(p) << "model: gear_spec\nbase: " << base << "\nlengths: " << lengths
                   << "\nparameters:\n  common_length_mm: [90, 110]\n  input.tooth.pitch_fraction: [0.5, 0.7]\n";
  return opt::load_sizing_spec(p.string());
}
}  // namespace

TEST(SizingCandidate, DerivedLengthsFollowTheStacks) {
  const fs::path dir = fs::temp_directory_path() / ("zgear_candidate_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const opt::SizingSpec s = spec_with(dir, "derived");
  const gear::GearDesign& b = s.base_design;
  ASSERT_EQ(b.periods, 3);
  const double f0 = b.tooth_length / b.tooth_pitch();
  const auto design = [&](double L_mm) {
    return opt::parse_candidate(s, opt::candidate_document(s, s.combinations[0], {L_mm, f0}));
  };
  const gear::GearDesign at_base = design(b.L * 1e3);
  EXPECT_NEAR(at_base.shaft_length, b.shaft_length, 1e-9);
  EXPECT_NEAR(at_base.tube_length, b.tube_length, 1e-9);
  EXPECT_NEAR(at_base.housing_length, b.housing_length, 1e-9);
  const double dL = 10e-3;
  const gear::GearDesign longer = design((b.L + dL) * 1e3);
  EXPECT_NEAR(longer.fast_stack_length() - b.fast_stack_length(), 3 * dL, 1e-9);
  EXPECT_NEAR(longer.shaft_length - b.shaft_length, 3 * dL, 1e-9);
  // The teeth stack: 3 x 7 teeth, (21 - 1) pitches of L / 7 plus one tooth (f0 of a pitch).
  EXPECT_NEAR(longer.tube_length - b.tube_length, (20 + f0) * dL / 7, 1e-9);
  EXPECT_NEAR(longer.housing_length - b.housing_length, 3 * dL, 1e-9);  // the shaft's travel governs it

  const opt::SizingSpec fixed = spec_with(dir, "fixed");
  const gear::GearDesign same =
      opt::parse_candidate(fixed, opt::candidate_document(fixed, fixed.combinations[0], {(b.L - dL) * 1e3, f0}));
  EXPECT_NEAR(same.housing_length, b.housing_length, 1e-9);
  EXPECT_NEAR(same.shaft_length, b.shaft_length, 1e-9);
  fs::remove_all(dir);
}

// The spec's closed choices (search.algorithm, mesh, confirm_mesh, confirm_scope) as enums: the
// shipped spec's names come back as the choices they name; the defaults where a spec is silent.
TEST(SizingSpec, SearchChoicesAreEnumsParsedByName) {
  const std::vector<std::string> names{"cobyla", "auglag_bobyqa", "isres", "direct"};
  ASSERT_EQ(opt::search_algorithms(), names);
  for (const auto& n : names) EXPECT_EQ(opt::to_string(opt::parse_search_algorithm(n)), n);
  EXPECT_THROW(opt::parse_search_algorithm("COBYLA"), std::invalid_argument);
  EXPECT_TRUE(opt::is_global(opt::SearchAlgorithm::Isres) && opt::is_global(opt::SearchAlgorithm::Direct));
  EXPECT_FALSE(opt::is_global(opt::SearchAlgorithm::Cobyla) || opt::is_global(opt::SearchAlgorithm::AuglagBobyqa));
  const fs::path dir = fs::temp_directory_path() / ("zgear_spec_choices_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const opt::SizingSpec silent = spec_with(dir, "derived");
  EXPECT_EQ(silent.search.algorithm, opt::SearchAlgorithm::Cobyla);
  EXPECT_EQ(silent.search.mesh, gear::MeshPreset::Draft);
  EXPECT_FALSE(silent.search.confirm_mesh.has_value());
  EXPECT_EQ(silent.search.confirm_scope, gear::Scope::Device);
  const fs::path p = dir / "spec_choices.yaml";
  std::ofstream(p) << "model: gear_spec\nbase: " << ZGEAR_SOURCE_DIR << "/designs/ztva-prototype.yaml\n"
                   << "parameters:\n  common_length_mm: [90, 110]\n"
                   << "search: {algorithm: direct, mesh: coarse, confirm_mesh: normal, confirm_scope: cell}\n";
  const opt::SizingSpec s = opt::load_sizing_spec(p.string());
  EXPECT_EQ(s.search.algorithm, opt::SearchAlgorithm::Direct);
  EXPECT_EQ(s.search.mesh, gear::MeshPreset::Coarse);
  EXPECT_EQ(s.search.confirm_mesh, gear::MeshPreset::Normal);
  EXPECT_EQ(s.search.confirm_scope, gear::Scope::Cell);
  fs::remove_all(dir);
}
