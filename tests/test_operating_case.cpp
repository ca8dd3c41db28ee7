// The stated operating case (issue 10: the working amplitude from a stated case, not a bare
// default): `operating_case: {input_amplitude_mm | fast_amplitude_mm, source}` in a gear
// design sets the amplitude of k_a effective and f_n effective, and the report says where
// the amplitude came from; a malformed case is refused naming the key.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "common/input_error.hpp"
#include "gear/gear_analysis.hpp"
#include "gear/gear_design.hpp"

using namespace zg;

namespace {
const std::string kFile = std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml";

YAML::Node with_case(const std::string& text) {
  YAML::Node root = YAML::LoadFile(kFile);
  if (!text.empty()) root["operating_case"] = YAML::Load(text);
  return root;
}

bool has_note(const gear::GearFigures& g, const std::string& part) {
  for (const auto& n : g.notes)
    if (n.find(part) != std::string::npos) return true;
  return false;
}
}  // namespace

TEST(OperatingCase, MalformedCasesNameTheKey) {
  const std::pair<const char*, const char*> bad[] = {
      {"{input_amplitude_mm: 0.7}", "operating_case.source"},
      {"{input_amplitude_mm: 0.7, fast_amplitude_mm: 3, source: test}", "exactly one"},
      {"{source: test}", "exactly one"},
      {"{input_amplitude_mm: -1, source: test}", "operating_case.input_amplitude_mm"},
      {"{input_amplitude: 1, source: test}", "input_amplitude"}};
  for (const auto& [text, expected] : bad) {
    try {
      gear::load_gear_design(with_case(text), kFile);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << text << ": " << e.what();
    }
  }
}

TEST(OperatingCase, TheStatedAmplitudeIsTheWorkingAmplitudeAndTheReportSaysSo) {
  gear::AnalysisOptions o;
  o.temperature_sweep = false;
  o.threads = 2;
  gear::GearDesign d = gear::load_gear_design(with_case("{fast_amplitude_mm: 2.5, source: a shaker test at 2.5 mm}"), kFile);
  d.mesh_quality = zg::gear::MeshPreset::Coarse;
  const gear::GearFigures g = gear::analyze_gear(d, o);
  EXPECT_NEAR(g.working_amplitude, 2.5e-3, 1e-15);
  EXPECT_TRUE(has_note(g, "operating case (a shaker test at 2.5 mm)"));
  gear::GearDesign plain = gear::load_gear_design(kFile);
  plain.mesh_quality = zg::gear::MeshPreset::Coarse;
  const gear::GearFigures p = gear::analyze_gear(plain, o);
  EXPECT_NEAR(p.working_amplitude, 4e-3, 1e-15);  // n = 4 x the 1 mm default
  EXPECT_TRUE(has_note(p, "working amplitude 4.00 mm = n x 1 mm of input: a default, the design states no operating_case"));
  // The describing stiffness does depend on the amplitude (n4's cogging): a real change.
  EXPECT_GT(std::abs(g.k_a_effective / p.k_a_effective - 1), 1e-3);
}
