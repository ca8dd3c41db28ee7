// Issue 5, tests 3 and 4 through the command line: infeasible specs end with a report of the
// unmet constraints (no crash, no best.yaml); a bad spec is refused naming file and key with no
// output; a batch with a broken file finishes the others (an infeasible sizing run counts as
// finished), a re-run after an interrupted item (its done marker deleted) redoes that item
// only, and an edited input or a changed option re-runs the items it concerns.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"
#include "gear/gear_design.hpp"

namespace fs = std::filesystem;
using zg::testing::run_zgear;
using zg::testing::slurp;

namespace {
const std::string kBase = std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml";

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }
nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}
// A quick spec: stall-only evaluations on the draft mesh, 8 input positions, `evals` analyses.
std::string quick_spec(const std::string& targets, int evals, const std::string& params = "input.tooth.pitch_fraction: [0.4, 0.8]") {
  return "model: gear_spec\nbase: " + kBase + "\nparameters:\n  " + params + "\ntargets: {" + targets +
         "}\nobjective: max_stall_force\nsearch: {starts: 1, max_evaluations: " + std::to_string(evals) +
         ", input_steps: 8, mesh: draft, confirm: false}\n";
}
}  // namespace

TEST(OptimizeCli, RatioNoCountCombinationGivesIsReported) {
  const zg::testing::TempDir scratch("zgear_opt_ratio");
  const fs::path& d = scratch.path;
  write(d / "spec.yaml", quick_spec("ratio: {value: 13, tolerance: 0.1}", 4) + "counts: {teeth: [3, 6], stator_poles: [4, 10]}\n");
  EXPECT_EQ(run_zgear("optimize " + (d / "spec.yaml").string() + " --out " + (d / "out").string(), d / "log.txt"), 1);
  const auto j = read_json(d / "out" / "report.json");
  EXPECT_EQ(j["status"], "infeasible");
  EXPECT_EQ(j["evaluations"], 0);
  EXPECT_TRUE(j["count_combinations"].empty());
  EXPECT_NE(slurp(d / "out" / "report.md").find("unmet constraint **gear ratio**"), std::string::npos);
  EXPECT_FALSE(fs::exists(d / "out" / "best.yaml"));
}

TEST(OptimizeCli, EnvelopeTooSmallForStallForceIsReported) {
  const zg::testing::TempDir scratch("zgear_opt_envelope");
  const fs::path& d = scratch.path;
  // 20 kN from a 54 mm gear that gives ~2.8 kN; the stator may grow only if the OD grows.
  write(d / "spec.yaml",
        quick_spec("stall_force_N: {min: 20000}, envelope: {outer_diameter_mm: 54}, min_clearance_mm: 0.5", 4,
                   "stator.r_outer_mm: {bounds: [23, 27], also: [stator.housing.r_outer_mm]}"));
  EXPECT_EQ(run_zgear("optimize " + (d / "spec.yaml").string() + " --out " + (d / "out").string(), d / "log.txt"), 1);
  const auto j = read_json(d / "out" / "report.json");
  EXPECT_EQ(j["status"], "infeasible");
  EXPECT_FALSE(fs::exists(d / "out" / "best.yaml"));
  ASSERT_TRUE(j.contains("least_violating"));
  bool stall_unmet = false;
  for (const auto& c : j["least_violating"]["constraints"])
    if (c["name"].get<std::string>().rfind("stall force", 0) == 0) stall_unmet = !c["met"].get<bool>();
  EXPECT_TRUE(stall_unmet);
  EXPECT_NE(slurp(d / "out" / "report.md").find("Unmet: stall force"), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "out" / "history.csv"));
  EXPECT_NE(slurp(d / "out" / "history.csv").find("stall_force_hot_N"), std::string::npos);
}

TEST(OptimizeCli, BadSpecNamesFileAndKeyWritesNothing) {
  const zg::testing::TempDir scratch("zgear_opt_bad");
  const fs::path& d = scratch.path;
  write(d / "spec.yaml", quick_spec("", 2, "stator.no_such_mm: [1, 2]"));
  EXPECT_EQ(run_zgear("optimize " + (d / "spec.yaml").string() + " --out " + (d / "out").string(), d / "log.txt"), 2);
  const std::string log = slurp(d / "log.txt");
  EXPECT_NE(log.find("spec.yaml: key 'parameters.stator.no_such_mm'"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(d / "out"));
  // Bounds typed in metres for a length in mm: refused before any analysis, the cause named.
  write(d / "spec.yaml", quick_spec("", 2, "common_length_mm: [0.04, 0.06]"));
  EXPECT_EQ(run_zgear("optimize " + (d / "spec.yaml").string() + " --out " + (d / "out").string(), d / "log2.txt"), 2);
  const std::string log2 = slurp(d / "log2.txt");
  EXPECT_NE(log2.find("key 'parameters.common_length_mm': bounds [0.04, 0.06] lie orders of magnitude"), std::string::npos) << log2;
  EXPECT_NE(log2.find("a unit mistake?"), std::string::npos) << log2;
  EXPECT_FALSE(fs::exists(d / "out"));
  // `choices:` of a key the base design does not have, of no values, of a value twice.
  const std::vector<std::pair<std::string, std::string>> bad_choices = {
      {"choices:\n  stator.sleeve.material: [copper]\n", "key 'choices.stator.sleeve.material': 'stator.sleeve.material' is not a value of the base design"},
      {"choices:\n  stator.magnet: []\n", "key 'choices.stator.magnet': expected a list of values"},
      {"choices:\n  stator.magnet: [N48H, N48H]\n", "key 'choices.stator.magnet': 'N48H' is listed twice"}};
  for (size_t i = 0; i < bad_choices.size(); ++i) {
    write(d / "spec.yaml", quick_spec("", 2) + bad_choices[i].first);
    const fs::path log_i = d / ("log-choices-" + std::to_string(i) + ".txt");
    EXPECT_EQ(run_zgear("optimize " + (d / "spec.yaml").string() + " --out " + (d / "out").string(), log_i), 2);
    EXPECT_NE(slurp(log_i).find(bad_choices[i].second), std::string::npos) << slurp(log_i);
    EXPECT_FALSE(fs::exists(d / "out"));
  }
}

TEST(OptimizeCli, BatchFinishesDespiteBrokenFileAndResumes) {
  const zg::testing::TempDir scratch("zgear_batch");
  const fs::path& d = scratch.path;
  write(d / "quick-a.yaml", quick_spec("min_clearance_mm: 0.5", 2));
  write(d / "quick-b.yaml", quick_spec("min_clearance_mm: 0.5", 2, "input.tooth.pitch_fraction: [0.5, 0.7]"));
  write(d / "broken.yaml", "model: tubular_gear\nstator: [unclosed\n");
  // A sizing run with no design to find (no count combination gives n = 13): a finished item.
  write(d / "no-ratio.yaml", quick_spec("ratio: {value: 13, tolerance: 0.1}", 4) + "counts: {teeth: [3, 6], stator_poles: [4, 10]}\n");
  const std::string files = (d / "quick-a.yaml").string() + " " + (d / "broken.yaml").string() + " " + kBase + " " +
                            (d / "quick-b.yaml").string() + " " + (d / "no-ratio.yaml").string();
  const std::string cmd = "batch " + files + " --jobs 2 --mesh draft --no-temperature --out " + (d / "out").string();
  EXPECT_EQ(run_zgear(cmd, d / "log1.txt"), 1);  // one item failed
  auto rows = read_json(d / "out" / "summary.json")["items"];
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0]["status"], "ok");
  EXPECT_EQ(rows[0]["kind"], "optimize");
  EXPECT_EQ(rows[1]["status"], "failed");
  EXPECT_NE(rows[1]["error"].get<std::string>().find("YAML syntax error"), std::string::npos) << rows[1]["error"];
  EXPECT_EQ(rows[2]["status"], "ok");
  EXPECT_EQ(rows[2]["kind"], "analyze");
  EXPECT_GT(rows[2]["figures"]["stall_force_N"].get<double>(), 1000);
  EXPECT_EQ(rows[3]["status"], "ok");
  EXPECT_EQ(rows[4]["status"], "infeasible");  // exit 1 of optimize, but a result
  EXPECT_TRUE(fs::exists(d / "out" / "no-ratio" / "done"));
  EXPECT_TRUE(fs::exists(d / "out" / "summary.csv"));
  EXPECT_TRUE(fs::exists(d / "out" / "gear-n4-compact" / "report.json"));
  // An interrupted item: no done marker (as if the batch had been killed while it ran).
  fs::remove(d / "out" / "quick-b" / "done");
  const auto analysed_at = fs::last_write_time(d / "out" / "gear-n4-compact" / "report.json");
  const auto sized_at = fs::last_write_time(d / "out" / "quick-a" / "report.json");
  EXPECT_EQ(run_zgear(cmd, d / "log2.txt"), 1);
  rows = read_json(d / "out" / "summary.json")["items"];
  EXPECT_EQ(rows[0]["status"], "skipped");
  EXPECT_EQ(rows[1]["status"], "failed");
  EXPECT_EQ(rows[2]["status"], "skipped");
  EXPECT_EQ(rows[3]["status"], "ok");  // redone
  EXPECT_EQ(rows[4]["status"], "skipped");
  EXPECT_EQ(rows[4]["result"], "infeasible");
  EXPECT_TRUE(fs::exists(d / "out" / "quick-b" / "done"));
  EXPECT_EQ(fs::last_write_time(d / "out" / "gear-n4-compact" / "report.json"), analysed_at);  // not redone
  EXPECT_EQ(fs::last_write_time(d / "out" / "quick-a" / "report.json"), sized_at);
  // An edited input re-runs (here a spec's budget), the unchanged ones stay skipped; so does a
  // changed option passed to every analysis (--mesh).
  write(d / "quick-a.yaml", quick_spec("min_clearance_mm: 0.5", 3));
  EXPECT_EQ(run_zgear(cmd, d / "log3.txt"), 1);
  rows = read_json(d / "out" / "summary.json")["items"];
  EXPECT_EQ(rows[0]["status"], "ok");
  EXPECT_NE(rows[0]["note"].get<std::string>().find("inputs changed"), std::string::npos) << rows[0]["note"];
  EXPECT_EQ(read_json(d / "out" / "quick-a" / "report.json")["evaluations"], 3);
  EXPECT_EQ(rows[2]["status"], "skipped");
  EXPECT_EQ(rows[3]["status"], "skipped");
  const std::string coarse = "batch " + kBase + " --mesh coarse --no-temperature --out " + (d / "out").string();
  EXPECT_EQ(run_zgear(coarse, d / "log4.txt"), 0);
  rows = read_json(d / "out" / "summary.json")["items"];
  EXPECT_EQ(rows[0]["status"], "ok");
  EXPECT_NE(fs::last_write_time(d / "out" / "gear-n4-compact" / "report.json"), analysed_at);
}

TEST(OptimizeCli, BestYamlIsAnalyseReadyWithRelativeFiles) {
  // A base design next to its own B-H table (a relative file: key); best.yaml goes elsewhere
  // and must still find the table.
  const zg::testing::TempDir scratch("zgear_opt_relative");
  const fs::path& d = scratch.path;
  fs::create_directories(d / "designs");
  fs::copy_file(std::string(ZGEAR_SOURCE_DIR) + "/data/bh/aisi1010.csv", d / "designs" / "steel.csv");
  std::string base = slurp(kBase);
  base.replace(base.find("stator:"), 7, "materials:\n  mysteel: {type: bh_table, file: steel.csv, density_kg_per_m3: 7870}\nstator:");
  base.replace(base.find("tooth: {material: AISI1010"), 26, "tooth: {material: mysteel");
  write(d / "designs" / "base.yaml", base);
  std::string spec = quick_spec("min_clearance_mm: 0.5", 1);
  spec.replace(spec.find(kBase), kBase.size(), "designs/base.yaml");
  write(d / "spec.yaml", spec);
  ASSERT_EQ(run_zgear("optimize " + (d / "spec.yaml").string() + " --out " + (d / "out" / "deep").string(), d / "log.txt"), 0)
      << slurp(d / "log.txt");
  const zg::gear::GearDesign g = zg::gear::load_gear_design((d / "out" / "deep" / "best.yaml").string());
  EXPECT_EQ(fs::path(g.tooth.bh_file), fs::absolute(d / "designs" / "steel.csv").lexically_normal());
  EXPECT_EQ(g.teeth, 4);
}

// targets.demagnetisation_past_knee_percent: the constraint is the largest share of one
// magnet's volume past its knee. gear-n4-compact at its 20 C passes 0.9 Hcj on a few % of a
// magnet (tests/test_demag_by_temperature.cpp): {max: 0.01} is unmet, {max: 100} met, with the
// same value; a bound beyond 0 .. 100 is refused naming the key.
TEST(OptimizeCli, DemagnetisedShareIsAConstraint) {
  const zg::testing::TempDir scratch("zgear_opt_demag_share");
  const fs::path& d = scratch.path;
  std::vector<double> values;
  for (const char* max : {"0.01", "100"}) {
    write(d / "spec.yaml", quick_spec(std::string("min_clearance_mm: 0.5, demagnetisation_past_knee_percent: {max: ") + max + "}", 1));
    const int st = run_zgear("optimize " + (d / "spec.yaml").string() + " --out " + (d / max).string(), d / "log.txt");
    const auto j = read_json(d / max / "report.json");
    const auto& e = j.contains("best") ? j["best"] : j["least_violating"];
    for (const auto& c : e["constraints"])
      if (c["name"].get<std::string>().rfind("demagnetisation: largest share", 0) == 0) {
        values.push_back(c["value"].get<double>());
        EXPECT_EQ(c["unit"], "%");
        EXPECT_EQ(c["met"].get<bool>(), std::string(max) == "100") << max;
      }
    EXPECT_EQ(st, std::string(max) == "100" ? 0 : 1) << slurp(d / "log.txt");
  }
  ASSERT_EQ(values.size(), 2u);
  EXPECT_EQ(values[0], values[1]);
  EXPECT_GT(values[0], 0.01);
  EXPECT_LT(values[0], 100);
  write(d / "spec.yaml", quick_spec("demagnetisation_past_knee_percent: {max: 150}", 1));
  EXPECT_EQ(run_zgear("optimize " + (d / "spec.yaml").string() + " --out " + (d / "bad").string(), d / "log3.txt"), 2);
  EXPECT_NE(slurp(d / "log3.txt").find("targets.demagnetisation_past_knee_percent.max"), std::string::npos);
  fs::remove_all(d);
}
