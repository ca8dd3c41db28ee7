// `zgear solve MODEL --damping BODY`: the eddy damping of a body of a periodic regions model in
// result.json, the same number the study computes (tests/test_eddy_damping.cpp checks that one
// against relative motion and the closed form), the total the sum of the regions' shares; a
// model without a sliding band or an unknown body refused (exit 2) before any output.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "damping_fixtures.hpp"
#include "model/regions_model.hpp"
#include "study/eddy_damping.hpp"

namespace fs = std::filesystem;
using namespace zg;
using zg::testing::run_zgear;
using zg::testing::slurp;

namespace {
const std::string kCell = zg::testing::two_rings_and_copper_tube();
}  // namespace

TEST(SolveDampingCli, ReportsTheStudysDampingPerRegion) {
  const fs::path dir = fs::temp_directory_path() / ("zgear_solve_damping_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path model = dir / "cell.yaml";
  std::ofstream(model) << kCell;
  ASSERT_EQ(run_zgear("solve " + model.string() + " --out " + (dir / "out").string() +
                          " --damping tube --damping-step 0.05 --damping-frequency 18 --no-force-check",
                      dir / "log"),
            0)
      << slurp(dir / "log");
  const auto j = nlohmann::json::parse(slurp(dir / "out" / "result.json"));
  const auto& d = j.at("damping").at("tube");
  double sum = 0;
  for (const auto& r : d.at("by_region")) sum += r.at("c_N_s_per_m").get<double>();
  const double c = d.at("c_N_s_per_m").get<double>();
  EXPECT_NEAR(sum, c, 1e-12 * c);
  // The study's own number on the same model and step.
  study::StudyOptions o;
  o.force_check = false;
  study::SlidingStudy st(model::load_regions_model(model.string()), o, "tube");
  st.setup();
  const double expected = study::eddy_damping(st, {{"tube", 0.0}}, {"tube"}, 0.05e-3).C(0, 0);
  EXPECT_NEAR(c, expected, 1e-9 * expected);
  EXPECT_TRUE(j.contains("bodies"));  // the solve's own results are still there
  fs::remove_all(dir);
}

TEST(SolveDampingCli, RefusesAnUnknownBodyAndAnOpenModelBeforeWork) {
  const fs::path dir = fs::temp_directory_path() / ("zgear_solve_damping_bad_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path cell = dir / "cell.yaml", open = dir / "open.yaml";
  std::ofstream(cell) << kCell;
  std::string text = kCell;
  text.replace(text.find("boundary:"), std::string::npos, "boundary: {type: open, radius: 150}\nmesh: {size: 2, min_size: 0.2}\n");
  std::ofstream(open) << text;
  EXPECT_EQ(run_zgear("solve " + cell.string() + " --out " + (dir / "a").string() + " --damping shaft", dir / "log1"), 2);
  EXPECT_NE(slurp(dir / "log1").find("--damping"), std::string::npos) << slurp(dir / "log1");
  EXPECT_EQ(run_zgear("solve " + open.string() + " --out " + (dir / "b").string() + " --damping tube", dir / "log2"), 2);
  EXPECT_NE(slurp(dir / "log2").find("sliding band"), std::string::npos) << slurp(dir / "log2");
  EXPECT_FALSE(fs::exists(dir / "a" / "result.json"));
  EXPECT_FALSE(fs::exists(dir / "b" / "result.json"));
  fs::remove_all(dir);
}
