// Issue 13: `mpirun -n 2 zgear optimize` gives the run `zgear optimize` gives on one rank. The
// first round's starts are spread over the ranks; rank 0 then runs the whole search from the
// caches they filled. Every start's path depends only on its start point and the analyses
// (deterministic), so the history (every point, in start order), every start's record and
// the winner (best.yaml, byte for byte) must agree; only times may differ. The ranks' cache
// files are taken into DIR/cache.jsonl and removed. Skipped when the build has no MPI.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.hpp"

namespace fs = std::filesystem;
using zg::testing::run_zgear;
using zg::testing::slurp;
using zg::testing::TempDir;

namespace {
// history.csv without its time column (the 2nd).
std::string history_without_times(const fs::path& f) {
  std::istringstream in(slurp(f));
  std::string out;
  for (std::string line; std::getline(in, line);) {
    const size_t a = line.find(','), b = line.find(',', a + 1);
    out += line.substr(0, a) + line.substr(b) + "\n";
  }
  return out;
}
// A report.json block without its measured times and without from_cache (rank 0 took the other
// rank's analyses from its cache: that is the point).
nlohmann::json without_times(nlohmann::json j) {
  if (j.is_object()) {
    for (const char* k : {"time_s", "analysis_time_s", "from_cache"}) j.erase(k);
    for (auto& [k, v] : j.items()) v = without_times(v);
  } else if (j.is_array()) {
    for (auto& v : j) v = without_times(v);
  }
  return j;
}
// A sizing spec on the compact n = 4 gear, then `rest` (its parameters, targets, search...).
std::string n4_spec(const std::string& rest) {
  return "model: gear_spec\nbase: " + std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml\n" + rest;
}
#ifdef ZGEAR_MPIEXEC
// DIR/spec.yaml holding `spec`, then `zgear optimize DIR/spec.yaml OPTIONS --out DIR/one` on one
// process and under `mpirun -n 2` into DIR/two; both must succeed.
void run_on_one_and_two_ranks(const fs::path& dir, const std::string& spec, const std::string& options) {
  std::ofstream(dir / "spec.yaml") << spec;
  const std::string args = "optimize " + (dir / "spec.yaml").string() + " " + options + " --out ";
  ASSERT_EQ(run_zgear(args + (dir / "one").string(), dir / "one.log"), 0) << slurp(dir / "one.log");
  ASSERT_EQ(zg::testing::mpirun_zgear(2, args + (dir / "two").string(), dir / "two.log"), 0) << slurp(dir / "two.log");
}
#endif
}  // namespace

TEST(OptimizeMpi, TwoRanksGiveTheOneRankRun) {
#ifndef ZGEAR_MPIEXEC
  GTEST_SKIP() << "built without MPI";
#else
  TempDir d("zgear_optimize_mpi");
  // Three starts (the base point and two Latin-hypercube points) of four analyses each, on the
  // coarse mesh, the stall force only: a few seconds of analyses.
  run_on_one_and_two_ranks(d.path,
                           n4_spec("parameters:\n  input.tooth.pitch_fraction: [0.4, 0.8]\n"
                                   "targets: {min_clearance_mm: 0.5}\nobjective: max_stall_force\n"
                                   "search: {starts: 3, max_evaluations: 12, input_steps: 8, mesh: coarse, confirm: false, "
                                   "parallel_starts: 1}\n"),
                           "");
  if (::testing::Test::HasFatalFailure()) return;

  EXPECT_EQ(slurp(d.path / "one" / "best.yaml"), slurp(d.path / "two" / "best.yaml"));
  EXPECT_EQ(history_without_times(d.path / "one" / "history.csv"), history_without_times(d.path / "two" / "history.csv"));
  const auto report = [&](const char* run) {
    std::ifstream in(d.path / run / "report.json");
    return nlohmann::json::parse(in);
  };
  const nlohmann::json one = report("one"), two = report("two");
  EXPECT_EQ(one["evaluations"], two["evaluations"]);
  EXPECT_GE(one["evaluations"].get<int>(), 9);  // three starts' analyses (a point may be shared)
  EXPECT_EQ(without_times(one["best"]), without_times(two["best"]));
  EXPECT_EQ(without_times(one["starts_detail"]), without_times(two["starts_detail"]));
  // The other rank's analyses reached rank 0's cache and its file is gone.
  EXPECT_FALSE(fs::exists(d.path / "two" / "cache.rank-1.jsonl"));
  EXPECT_NE(slurp(d.path / "two.log").find("ranks"), std::string::npos);
  std::printf("one rank %.1f s, two ranks %.1f s (first round and replay)\n", one["time_s"].get<double>(),
              two["time_s"].get<double>());
#endif
}

// `--spread` under mpirun: the spread's points dealt over the ranks, rank 0 assembling them:
// the one-rank outputs (tolerance.csv byte for byte, tolerance.json but its time).
TEST(OptimizeMpi, SpreadOnTwoRanksIsTheOneRankSpread) {
#ifndef ZGEAR_MPIEXEC
  GTEST_SKIP() << "built without MPI";
#else
  TempDir d("zgear_spread_mpi");
  // Two tolerances (a remanence, a dimension that re-meshes) and three draws: six analyses on
  // the coarse mesh, the stall force only.
  run_on_one_and_two_ranks(d.path,
                           n4_spec("parameters: {input.tooth.pitch_fraction: [0.4, 0.7]}\n"
                                   "targets: {min_clearance_mm: 0.5}\n"
                                   "tolerances: {stator.magnet.Br_percent: 0.5, input.tooth.length_mm: 0.05}\n"
                                   "search: {input_steps: 8, mesh: coarse, confirm: false}\n"),
                           "--spread 3");
  if (::testing::Test::HasFatalFailure()) return;
  EXPECT_EQ(slurp(d.path / "one" / "tolerance.csv"), slurp(d.path / "two" / "tolerance.csv"));
  const auto json_of = [&](const char* run) {
    std::ifstream in(d.path / run / "tolerance.json");
    return without_times(nlohmann::json::parse(in));
  };
  const nlohmann::json one = json_of("one"), two = json_of("two");
  EXPECT_EQ(one, two);
  EXPECT_EQ(one["samples"], 3);
  EXPECT_NE(slurp(d.path / "two.log").find("on 2 ranks"), std::string::npos) << slurp(d.path / "two.log");
#endif
}
