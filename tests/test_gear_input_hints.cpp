// Issue 14, small traps in a gear design: lengths typed in metres and a structural mass typed in
// grams are named as such. And (issue 10) every shipped design still expands: expansions name
// their regions uniquely, which the regions loader now requires.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <string>

#include "cli_runner.hpp"
#include "common/input_error.hpp"
#include "gear/gear_design.hpp"

namespace fs = std::filesystem;
using zg::testing::run_zgear_split;
using zg::testing::slurp;
using zg::testing::TempDir;

namespace {
const std::string kSrc = ZGEAR_SOURCE_DIR;
const std::string kGear = kSrc + "/designs/gear-n4-compact.yaml";

// The design with every `NAME_mm: VALUE` divided by 1000, as if typed in metres.
std::string in_metres(const std::string& text) {
  const std::regex mm(R"((\w+_mm): ([0-9.]+))");
  std::string out;
  auto it = std::sregex_iterator(text.begin(), text.end(), mm);
  size_t at = 0;
  for (; it != std::sregex_iterator(); ++it) {
    out += text.substr(at, it->position() - at);
    out += (*it)[1].str() + ": " + std::to_string(std::stod((*it)[2]) / 1000);
    at = it->position() + it->length();
  }
  return out + text.substr(at);
}

// Valid, and every length below 1 mm (a watch-sized gear, or metres that happen to fit).
const char* const kTinyGear = R"(model: tubular_gear
common_length_mm: 0.96
periods: 1
stator: {poles: 6, magnet: N48H, r_inner_mm: 0.62, r_outer_mm: 0.75, housing: {material: Ti6Al4V, r_outer_mm: 0.85}}
input: {teeth: 4, tooth: {material: AISI1010, length_mm: 0.14, r_inner_mm: 0.32, r_outer_mm: 0.58}}
fast: {poles: 2, magnet: N48H, r_inner_mm: 0.1, r_outer_mm: 0.3}
)";
}  // namespace

TEST(GearInputHints, LengthsTypedInMetresAreNamed) {
  TempDir d("zgear_hints");
  const fs::path file = d.path / "n4-in-metres.yaml";
  std::ofstream(file) << in_metres(slurp(kGear));
  ASSERT_NE(slurp(file).find("common_length_mm: 0.048"), std::string::npos) << slurp(file);
  const auto r = run_zgear_split("expand " + file.string(), d.path / "a", 60);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("zgear: error: " + file.string() + ": key '"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("lengths are in mm: were they typed in metres?"), std::string::npos) << r.err;
  // The real design has no such hint on its (valid) lengths.
  const auto ok = run_zgear_split("expand " + kGear, d.path / "b", 60);
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_EQ(ok.err.find("metres"), std::string::npos) << ok.err;
}

// Only one stack's radii typed in metres (the rest in mm): the error names that key and the
// likely cause, though not every length of the file is small.
TEST(GearInputHints, OneStackInMetresIsNamed) {
  YAML::Node n = YAML::LoadFile(kGear);
  n["stator"]["r_inner_mm"] = 0.0206, n["stator"]["r_outer_mm"] = 0.025;
  try {
    zg::gear::load_gear_design(n, "one-stack.yaml");
    FAIL() << "accepted";
  } catch (const zg::InputError& e) {
    EXPECT_EQ(e.key(), "stator.r_outer_mm");
    EXPECT_NE(std::string(e.what()).find("lengths are in mm: typed in metres?"), std::string::npos) << e.what();
  }
}

TEST(GearInputHints, ValidDesignWithAllLengthsBelow1mmIsAWarning) {
  const zg::gear::GearDesign d = zg::gear::load_gear_design(YAML::Load(kTinyGear), "tiny.yaml");
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("lengths are in mm: were they typed in metres?"), std::string::npos);
  EXPECT_TRUE(zg::gear::load_gear_design(kGear).warnings.empty());
  TempDir t("zgear_hints");
  std::ofstream(t.path / "tiny.yaml") << kTinyGear;
  const auto r = run_zgear_split("expand " + (t.path / "tiny.yaml").string() + " --out " + (t.path / "x.yaml").string(),
                                 t.path / "a", 60);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("zgear: warning: " + (t.path / "tiny.yaml").string() + ": every length in the file is below 1 mm"),
            std::string::npos) << r.err;
}

TEST(GearInputHints, StructuralMassInGramsIsRefused) {
  TempDir d("zgear_hints");
  std::string text = slurp(kGear);
  const std::string from = "structural_mass_kg: 0.4", to = "structural_mass_kg: 400";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), to);
  const fs::path file = d.path / "grams.yaml";
  std::ofstream(file) << text;
  const auto r = run_zgear_split("expand " + file.string(), d.path / "a", 60);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(file.string() + ": key 'structural_mass_kg': is 400 kg"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("kg expected: grams?"), std::string::npos) << r.err;
  text.replace(text.find(to), to.size(), "structural_mass_kg: 100");  // the limit itself is accepted
  std::ofstream(file) << text;
  EXPECT_EQ(run_zgear_split("expand " + file.string(), d.path / "b", 60).code, 0);
}

// Expansions name every part uniquely (the loader refuses duplicate region names): every shipped
// design, cell and device, still expands and reads back.
TEST(GearInputHints, ShippedDesignsStillExpand) {
  TempDir d("zgear_hints");
  int k = 0;
  for (const auto& e : fs::directory_iterator(kSrc + "/designs")) {
    const std::string f = e.path().string();
    if (e.path().extension() != ".yaml" || slurp(f).find("model: tubular_gear") == std::string::npos) continue;
    for (const char* scope : {"cell", "device"}) {
      const auto r = run_zgear_split("expand " + f + " --scope " + scope, d.path / ("e" + std::to_string(k++)), 60);
      EXPECT_EQ(r.code, 0) << f << " " << scope << "\n" << r.err;
    }
  }
  EXPECT_GE(k, 10);
}
