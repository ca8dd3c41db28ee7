// `zgear sweep`: a periodic model with air gaps around the moving body slides through the
// band; an open model is re-meshed per position, and sweep.json says which and why.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_runner.hpp"

namespace fs = std::filesystem;

namespace {
int run(const std::string& args, const fs::path& log) { return zg::testing::run_zgear(args, log); }
nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}
int csv_rows(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) ++n;
  return n - 1;
}
}  // namespace

TEST(SweepCli, SlidingBandAndRemeshFallbackAreReported) {
  const fs::path dir = fs::temp_directory_path() / ("zgear_sweep_cli_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string src = ZGEAR_SOURCE_DIR;
  ASSERT_EQ(run("sweep " + src + "/designs/examples/sliding-teeth-cell.yaml --move teeth --from 0 --to 1 --steps 4 --mesh-size 1 --out " +
                    (dir / "band").string(),
                dir.string() + "-1.log"),
            0);
  const auto band = read_json(dir / "band" / "sweep.json");
  EXPECT_EQ(band["method"], "sliding band");
  EXPECT_EQ(csv_rows(dir / "band" / "sweep.csv"), 5);
  EXPECT_TRUE(fs::exists(dir / "band" / "sweep.png"));
  ASSERT_EQ(run("sweep " + src + "/designs/examples/two-rings.yaml --move B --from 0 --to 2 --steps 2 --out " +
                    (dir / "remesh").string(),
                dir.string() + "-2.log"),
            0);
  const auto rem = read_json(dir / "remesh" / "sweep.json");
  EXPECT_EQ(rem["method"], "re-meshed at every position");
  EXPECT_NE(rem["fallback_reason"].get<std::string>().find("not periodic"), std::string::npos);
  EXPECT_EQ(csv_rows(dir / "remesh" / "sweep.csv"), 3);
  // An unknown body is refused, naming the option, with no output.
  EXPECT_EQ(run("sweep " + src + "/designs/examples/two-rings.yaml --move nosuch --from 0 --to 1 --out " +
                    (dir / "bad").string(),
                dir.string() + "-3.log"),
            2);
  EXPECT_FALSE(fs::exists(dir / "bad"));
}

// A gear design is swept through its expanded periodic cell. At zero shift the design is
// antisymmetric about z = 0 (gear_design.hpp), so every axial force vanishes there up to
// the discretisation error (the mesh is not mirror-symmetric; measured 2e-4 of the input
// force 2 mm on), asserted below 1e-3 of it; and the input force grows once the input moves.
TEST(SweepCli, GearDesignIsSweptThroughItsCell) {
  const fs::path dir = fs::temp_directory_path() / ("zgear_sweep_gear_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string src = ZGEAR_SOURCE_DIR;
  ASSERT_EQ(run("sweep " + src + "/designs/gear-n4-compact.yaml --move input --from 0 --to 2 --steps 2 --out " +
                    dir.string(),
                dir.string() + ".log"),
            0);
  EXPECT_EQ(read_json(dir / "sweep.json")["method"], "sliding band");
  std::ifstream in(dir / "sweep.csv");
  std::string header, row0, row2;
  std::getline(in, header), std::getline(in, row0), std::getline(in, row2), std::getline(in, row2);
  EXPECT_EQ(header, "shift_mm,F_stator_N,F_input_N,F_fast_N");
  double v[4], w[4];
  ASSERT_EQ(std::sscanf(row0.c_str(), "%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3]), 4);
  ASSERT_EQ(std::sscanf(row2.c_str(), "%lf,%lf,%lf,%lf", &w[0], &w[1], &w[2], &w[3]), 4);
  for (int k = 1; k < 4; ++k) EXPECT_LT(std::abs(v[k]), 1e-3 * std::abs(w[2])) << header << "\n" << row0;
  EXPECT_GT(std::abs(w[2]), 10.0);
}
