// `zgear validate`: the damping it predicts is the reconstruction's as built, its titanium
// tube, shaft, housing and spacers in the field model by default (issue 12: the measured
// 0.18 is the whole device's); `--no-damping-structure` drops them. report.json says which
// (damping.structure_in_field), and the structure's parts are in damping.by_region exactly
// when it is in. (The shares themselves are checked in tests/test_gear_sleeve.cpp: c_a grows
// by exactly the titanium parts' shares and the forces stay.)
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "cli_runner.hpp"

namespace fs = std::filesystem;
using zg::testing::run_zgear;
using zg::testing::slurp;
using zg::testing::TempDir;

namespace {
const std::string kGear = std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml";

struct Damping {
  bool structure = false;
  double c_a = 0;
  std::set<std::string> materials;
};

Damping validate(const TempDir& d, const std::string& name, const std::string& extra) {
  const fs::path out = d.path / name;
  const int code = run_zgear("--quiet validate " + kGear + " --mesh coarse --no-temperature --scope cell" + extra +
                                 " --out " + out.string(),
                             d.path / (name + ".log"));
  EXPECT_EQ(code, 0) << slurp(d.path / (name + ".log"));
  const auto j = nlohmann::json::parse(slurp(out / "report.json")).at("damping");
  Damping r;
  r.structure = j.at("structure_in_field").get<bool>();
  r.c_a = j.at("c_a_N_s_per_m").get<double>();
  for (const auto& p : j.at("by_region")) r.materials.insert(p.at("material").get<std::string>());
  return r;
}
}  // namespace

TEST(ValidateCli, PredictsTheDampingWithTheTitaniumStructureUnlessDropped) {
  TempDir d("zgear_validate_cli");
  const Damping with = validate(d, "with", "");
  const Damping without = validate(d, "without", " --no-damping-structure");
  EXPECT_TRUE(with.structure);
  EXPECT_FALSE(without.structure);
  EXPECT_TRUE(with.materials.count("Ti6Al4V"));
  EXPECT_FALSE(without.materials.count("Ti6Al4V"));
  EXPECT_GT(with.c_a, without.c_a);  // titanium conducts: its currents only add
}
