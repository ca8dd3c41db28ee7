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
#include <vector>

#include "cli_runner.hpp"
#include "damping_fixtures.hpp"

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
  const zg::testing::TempDir scratch("zgear_sweep_cli");  // removed with the test\'s files, logs beside them
  const fs::path dir = scratch.path / "out";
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
  const zg::testing::TempDir scratch("zgear_sweep_gear");  // removed with the test\'s files, logs beside them
  const fs::path dir = scratch.path / "out";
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

// `sweep --damping`: the moving body's eddy damping at every position. Two magnet rings of
// opposite polarity (period 20 mm) and a copper tube moving outside them. Checked by the
// model's own symmetries, which the computation does not use:
// - a tube spanning the whole period is the same at every shift: c constant (measured
//   3e-6 relative over 0..10 mm; asserted 2e-5) and equal to `solve --damping` at 0 (1e-6);
//   the held magnets conduct but the non-magnetic tube does not change their field: their
//   share vanishes (measured 3e-11 N s/m against 18 N s/m; asserted below 1e-8 of c);
// - a 6 mm tube: shifted by half the period it sees the other ring's field, reversed (c(10) =
//   c(0), measured 3e-7), and c is even about the mid-shift 5 mm, where the tube sits
//   symmetric between the rings (c(2.5) = c(7.5), measured 3e-6); asserted 2e-5; and it
//   varies (c(5) is 4.7x c(0)), so the checks are not of a constant.
// A body that cannot slide (an open model) is refused with exit 2 and no output.
TEST(SweepCli, DampingAtEveryPositionHasTheModelsSymmetries) {
  zg::testing::TempDir d("zgear_sweep_damping");
  const auto write_model = [&](const std::string& name, const std::string& tube) {
    std::ofstream(d.path / name) << zg::testing::two_rings_and_copper_tube(tube);
    return (d.path / name).string();
  };
  // Columns: shift_mm, c_body_tube, then per region.
  const auto damping_column = [](const fs::path& csv) {
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line.rfind("shift_mm,c_body_tube_N_s_per_m,", 0), 0u) << line;
    std::vector<double> c;
    while (std::getline(in, line)) c.push_back(std::stod(line.substr(line.find(',') + 1)));
    return c;
  };
  const std::string whole = write_model("whole.yaml", "0, 20"), part = write_model("part.yaml", "2, 8");
  const std::string opts = " --move tube --from 0 --to 10 --steps 4 --damping --damping-step 0.05 --damping-frequency 18";
  ASSERT_EQ(run("sweep " + whole + opts + " --out " + (d.path / "whole").string(), d.path / "whole.log"), 0);
  const std::vector<double> cw = damping_column(d.path / "whole" / "sweep_damping.csv");
  ASSERT_EQ(cw.size(), 5u);
  for (double c : cw) EXPECT_NEAR(c, cw[0], 2e-5 * cw[0]);
  const auto j = read_json(d.path / "whole" / "sweep.json").at("damping");
  EXPECT_EQ(j.at("body"), "tube");
  ASSERT_EQ(j.at("positions").size(), 5u);
  for (const auto& p : j.at("positions"))
    for (const auto& r : p.at("by_region")) {
      if (r.at("body") == "magnets") {
        EXPECT_LT(std::abs(r.at("c_N_s_per_m").get<double>()), 1e-8 * cw[0]);
      }
      EXPECT_TRUE(r.contains("skin_depth_mm"));
    }
  ASSERT_EQ(run("solve " + whole + " --damping tube --damping-step 0.05 --no-force-check --out " + (d.path / "solve").string(),
                d.path / "solve.log"),
            0);
  const double c_solve = read_json(d.path / "solve" / "result.json").at("damping").at("tube").at("c_N_s_per_m").get<double>();
  EXPECT_NEAR(cw[0], c_solve, 1e-6 * c_solve);

  ASSERT_EQ(run("sweep " + part + opts + " --out " + (d.path / "part").string(), d.path / "part.log"), 0);
  const std::vector<double> cp = damping_column(d.path / "part" / "sweep_damping.csv");
  ASSERT_EQ(cp.size(), 5u);
  EXPECT_NEAR(cp[4], cp[0], 2e-5 * cp[2]);
  EXPECT_NEAR(cp[3], cp[1], 2e-5 * cp[2]);
  EXPECT_GT(cp[2], 3 * cp[0]);

  const std::string src = ZGEAR_SOURCE_DIR;
  EXPECT_EQ(run("sweep " + src + "/designs/examples/two-rings.yaml --move B --from 0 --to 1 --steps 2 --damping --out " +
                    (d.path / "open").string(),
                d.path / "open.log"),
            2);
  EXPECT_FALSE(fs::exists(d.path / "open"));
  EXPECT_NE(zg::testing::slurp(d.path / "open.log").find("--damping"), std::string::npos);
}
