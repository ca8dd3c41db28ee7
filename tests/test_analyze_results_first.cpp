// Issue 10, "results first": `zgear analyze` writes report.json, report.md and the curves before
// the pictures; a picture that fails (a plot, the stall field's extra re-meshed solve) is a note
// on stderr and at the end of report.md, and the run still succeeds. Here both fail because
// their targets are taken: DIR/stall_field is a file, DIR/curves.png a non-empty directory.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"

namespace fs = std::filesystem;
using zg::testing::run_zgear_split;
using zg::testing::slurp;
using zg::testing::TempDir;

TEST(AnalyzeResultsFirst, FailedPicturesAreNotesAndTheResultsStay) {
  TempDir d("zgear_analyze_first");
  const fs::path out = d.path / "out";
  fs::create_directories(out / "curves.png");
  std::ofstream(out / "curves.png" / "keep") << "x\n";
  std::ofstream(out / "stall_field") << "a file where the field directory would go\n";
  const std::string design = std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml";
  const auto r = run_zgear_split("analyze " + design + " --out " + out.string() +
                                     " --mesh draft --input-steps 16 --fast-step 3 --no-temperature",
                                 d.path / "run", 600);
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_GT(j.at("stall_force_N").get<double>(), 10.0);
  EXPECT_TRUE(fs::exists(out / "input_curve.csv"));
  EXPECT_TRUE(fs::exists(out / "fast_curve.csv"));
  EXPECT_TRUE(fs::exists(out / "fast_solves.csv"));
  const std::string md = slurp(out / "report.md");
  EXPECT_NE(md.find("- note: curves.png not written"), std::string::npos) << md;
  EXPECT_NE(md.find("- note: stall_field/ not written"), std::string::npos) << md;
  EXPECT_NE(r.err.find("zgear analyze: note: curves.png not written"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("zgear analyze: note: stall_field/ not written"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("- note: stall_field/ not written"), std::string::npos) << r.out;
  // The taken places are left as they were, and no temporary file is left behind.
  EXPECT_TRUE(fs::is_regular_file(out / "stall_field"));
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}
