// `zgear export`: a gear design's analysis becomes a Z-TVA parameter file that `zgear tva`
// reads; bad requests fail before any work, with no output.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "tva/ztva_parameters.hpp"

#include "cli_runner.hpp"

namespace fs = std::filesystem;

namespace {
int run(const std::string& args, const fs::path& log) { return zg::testing::run_zgear(args, log); }
using zg::testing::slurp;
}  // namespace

TEST(ExportCli, GearToAbsorberFileReadByTva) {
  const zg::testing::TempDir scratch("zgear_export_test");  // removed with the test\'s files, logs beside them
  const fs::path dir = scratch.path / "out";
  const std::string design = std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml";
  const fs::path out = dir / "n4.yaml";
  ASSERT_EQ(run("export " + design + " --out " + out.string() +
                    " --zeta 0.1 --input-steps 16 --fast-step 1.2 --no-temperature",
                dir.string() + ".log"),
            0)
      << slurp(dir.string() + ".log");
  const auto p = zg::tva::read_ztva_parameters(out.string());
  EXPECT_DOUBLE_EQ(p.n, 4.0);  // kinematic ratio of 4 teeth and 3 stator pole pairs: 4 / (4 - 3)
  EXPECT_GT(p.k_a, 0);
  EXPECT_NEAR(p.zeta, 0.1, 1e-12);
  // f_n is consistent with the exported k_a and m_a.
  ASSERT_TRUE(p.f_n.has_value());
  EXPECT_NEAR(*p.f_n, std::sqrt(p.k_a / p.m_a) / (2 * M_PI), 1e-6 * *p.f_n);
  const std::string host = std::string(ZGEAR_SOURCE_DIR) + "/designs/host-cror-engine.yaml";
  EXPECT_EQ(run("tva --host " + host + " --absorber " + out.string() + " --out " + (dir / "tva").string(),
                dir.string() + ".log2"),
            0)
      << slurp(dir.string() + ".log2");
  EXPECT_TRUE(fs::exists(dir / "tva" / "tva.json"));
}

// Both dampings at once are refused (without either, export takes the computed eddy c_a).
TEST(ExportCli, RefusesTwoDampingsAndBadExtensionWithoutOutput) {
  const zg::testing::TempDir scratch("zgear_export_bad");  // removed with the test\'s files, logs beside them
  const fs::path dir = scratch.path / "out";
  fs::create_directories(dir);
  const std::string design = std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml";
  EXPECT_EQ(run("export " + design + " --out " + (dir / "a.yaml").string() + " --zeta 0.1 --c-a 20", (dir / "log1").string()), 2);
  EXPECT_NE(slurp(dir / "log1").find("--zeta"), std::string::npos);
  EXPECT_EQ(run("export " + design + " --out " + (dir / "a.txt").string() + " --zeta 0.1", (dir / "log2").string()), 2);
  EXPECT_FALSE(fs::exists(dir / "a.yaml"));
  EXPECT_FALSE(fs::exists(dir / "a.txt"));
}

// export --report: the figures read back from analyze's report.json give the same absorber
// file as a new analysis (to the JSON's 17 digits), and a report of other options or of an
// edited design is refused by its analysis_key, with no output.
TEST(ExportCli, ReusesTheReportOfTheSameAnalysisOnly) {
  const zg::testing::TempDir scratch("zgear_export_report");  // removed with the test\'s files, logs beside them
  const fs::path dir = scratch.path / "out";
  fs::create_directories(dir);
  const std::string design = std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml";
  const std::string opts = " --mesh coarse --input-steps 16 --fast-step 1.2 --no-temperature";
  ASSERT_EQ(run("analyze " + design + " --out " + (dir / "an").string() + opts, dir / "log0"), 0) << slurp(dir / "log0");
  const std::string report = (dir / "an" / "report.json").string();
  ASSERT_EQ(run("export " + design + " --out " + (dir / "new.yaml").string() + opts, dir / "log1"), 0) << slurp(dir / "log1");
  ASSERT_EQ(run("export " + design + " --out " + (dir / "reused.yaml").string() + opts + " --report " + report, dir / "log2"), 0)
      << slurp(dir / "log2");
  EXPECT_EQ(slurp(dir / "log2").find("input curve"), std::string::npos) << "--report must not analyse again";
  const auto p = zg::tva::read_ztva_parameters((dir / "new.yaml").string());
  const auto q = zg::tva::read_ztva_parameters((dir / "reused.yaml").string());
  auto same = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); };
  EXPECT_TRUE(same(p.n, q.n));
  EXPECT_TRUE(same(p.k_a, q.k_a)) << p.k_a << " " << q.k_a;
  EXPECT_TRUE(same(p.m_a, q.m_a));
  EXPECT_TRUE(same(p.zeta, q.zeta)) << p.zeta << " " << q.zeta;
  ASSERT_TRUE(p.stall_force && q.stall_force && p.k_in && q.k_in);
  EXPECT_TRUE(same(*p.stall_force, *q.stall_force));
  EXPECT_TRUE(same(*p.k_in, *q.k_in));
  // Other options, or the same options on an edited copy of the design: refused.
  EXPECT_EQ(run("export " + design + " --out " + (dir / "x.yaml").string() + " --mesh coarse --input-steps 16 --fast-step 2 "
                "--no-temperature --report " + report, dir / "log3"), 2);
  EXPECT_NE(slurp(dir / "log3").find("analysis_key"), std::string::npos) << slurp(dir / "log3");
  const fs::path copy = dir / "edited.yaml";
  fs::copy_file(design, copy);
  { std::ofstream(copy, std::ios::app) << "\n# edited\n"; }
  EXPECT_EQ(run("export " + copy.string() + " --out " + (dir / "y.yaml").string() + opts + " --report " + report, dir / "log4"), 2);
  EXPECT_FALSE(fs::exists(dir / "x.yaml"));
  EXPECT_FALSE(fs::exists(dir / "y.yaml"));
  fs::remove_all(dir);
}
