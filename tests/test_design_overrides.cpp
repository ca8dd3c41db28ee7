// What-if overrides (`--set KEY=VALUE`, issue 14): a design loaded with an override is the
// design of the same file edited by hand — compared field by field and through its expanded
// cell — and an override that names no key, no single value, or an invalid value is an
// error naming the file and the key, before any work.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "cli_runner.hpp"
#include "common/input_error.hpp"
#include "gear/design_overrides.hpp"

using zg::testing::slurp;
using zg::testing::TempDir;

namespace {
const std::string kGear = std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml";
}

TEST(DesignOverrides, EqualTheFileEditedByHand) {
  // The hand edit: the teeth 7 -> 6 mm long and the common length 48 -> 47 mm.
  std::string text = slurp(kGear);
  const std::string tooth = "tooth: {material: AISI1010, length_mm: 7,", cl = "common_length_mm: 48 ";
  ASSERT_NE(text.find(tooth), std::string::npos);
  ASSERT_NE(text.find(cl), std::string::npos);
  text.replace(text.find(tooth), tooth.size(), "tooth: {material: AISI1010, length_mm: 6,");
  text.replace(text.find(cl), cl.size(), "common_length_mm: 47 ");
  TempDir dir("zgear_overrides");
  const std::string edited = (dir.path / "gear-n4-compact.yaml").string();
  std::ofstream(edited) << text;
  const auto by_hand = zg::gear::load_gear_design(edited);
  const auto by_set =
      zg::gear::load_gear_design_with(kGear, {"input.tooth.length_mm=6", "common_length_mm=47"});
  EXPECT_DOUBLE_EQ(by_set.tooth_length, 6e-3);
  EXPECT_DOUBLE_EQ(by_set.L, 47e-3);
  EXPECT_DOUBLE_EQ(by_set.tooth_length, by_hand.tooth_length);
  EXPECT_DOUBLE_EQ(by_set.L, by_hand.L);
  const auto a = zg::gear::expand_gear(by_set, zg::gear::Scope::Cell);
  const auto b = zg::gear::expand_gear(by_hand, zg::gear::Scope::Cell);
  ASSERT_EQ(a.regions.size(), b.regions.size());
  for (size_t i = 0; i < a.regions.size(); ++i) {
    EXPECT_EQ(a.regions[i].name, b.regions[i].name);
    EXPECT_DOUBLE_EQ(a.regions[i].z0, b.regions[i].z0) << a.regions[i].name;
    EXPECT_DOUBLE_EQ(a.regions[i].z1, b.regions[i].z1) << a.regions[i].name;
    EXPECT_DOUBLE_EQ(a.regions[i].r1, b.regions[i].r1) << a.regions[i].name;
  }
  EXPECT_NE(by_set.description.find("[what-if: input.tooth.length_mm=6, common_length_mm=47]"), std::string::npos);
}

TEST(DesignOverrides, BadOverridesNameTheFileAndKey) {
  const auto message = [](const std::vector<std::string>& o) {
    try {
      zg::gear::load_gear_design_with(kGear, o);
    } catch (const zg::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({"input.tooth.lenght_mm=6"}).find("input.tooth.lenght_mm"), std::string::npos);
  EXPECT_NE(message({"input.tooth.lenght_mm=6"}).find("no such key"), std::string::npos);
  EXPECT_NE(message({"input.tooth=6"}).find("not a single value"), std::string::npos);
  EXPECT_NE(message({"common_length_mm"}).find("expected KEY=VALUE"), std::string::npos);
  EXPECT_NE(message({"input.tooth.length_mm=-3"}).find("must be > 0"), std::string::npos);
  for (const auto& o : {"input.tooth.lenght_mm=6", "input.tooth=6", "common_length_mm", "input.tooth.length_mm=-3"})
    EXPECT_NE(message({o}).find("gear-n4-compact.yaml"), std::string::npos) << o;
}

// `--set` on the commands that take a model file (expand, solve, sweep): expand with an
// override writes the regions model the hand-edited file expands to; solve and sweep refuse an
// override on a regions model (it has no gear keys) before any work, exit 2.
TEST(DesignOverrides, ExpandSolveAndSweepTakeThem) {
  TempDir dir("zgear_overrides_cli");
  std::string text = slurp(kGear);
  const std::string cl = "common_length_mm: 48 ";
  ASSERT_NE(text.find(cl), std::string::npos);
  text.replace(text.find(cl), cl.size(), "common_length_mm: 47 ");
  const auto edited = dir.path / "edited.yaml";
  std::ofstream(edited) << text;
  const auto a = dir.path / "a.yaml", b = dir.path / "b.yaml";
  ASSERT_EQ(zg::testing::run_zgear("expand " + kGear + " --set common_length_mm=47 --out " + a.string(), dir.path / "a.log"), 0)
      << slurp(dir.path / "a.log");
  ASSERT_EQ(zg::testing::run_zgear("expand " + edited.string() + " --out " + b.string(), dir.path / "b.log"), 0);
  // Past the header (file name, description: the override's says so), the same text.
  const auto body = [](std::string s) {
    const size_t k = s.find("\nmaterials:");
    return k == std::string::npos ? s : s.substr(k);
  };
  EXPECT_EQ(body(slurp(a)), body(slurp(b)));
  EXPECT_NE(slurp(a).find("[what-if: common_length_mm=47]"), std::string::npos);
  const std::string rings = std::string(ZGEAR_SOURCE_DIR) + "/designs/examples/two-rings.yaml";
  for (const std::string& cmd : {"solve " + rings, "sweep " + rings + " --move A --from 0 --to 1 --steps 2"}) {
    const auto log = dir.path / "refused.log";
    EXPECT_EQ(zg::testing::run_zgear(cmd + " --set a=1 --out " + (dir.path / "out").string(), log), 2) << cmd;
    EXPECT_NE(slurp(log).find("what-ifs apply to gear designs"), std::string::npos) << slurp(log);
    EXPECT_FALSE(std::filesystem::exists(dir.path / "out" / "result.json"));
  }
}
