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
}  // namespace

TEST(OptimizeMpi, TwoRanksGiveTheOneRankRun) {
#ifndef ZGEAR_MPIEXEC
  GTEST_SKIP() << "built without MPI";
#else
  TempDir d("zgear_optimize_mpi");
  const fs::path spec = d.path / "spec.yaml";
  // Three starts (the base point and two Latin-hypercube points) of four analyses each, on the
  // coarse mesh, the stall force only: a few seconds of analyses.
  std::ofstream(spec) << "model: gear_spec\nbase: " << ZGEAR_SOURCE_DIR << "/designs/gear-n4-compact.yaml\n"
                      << "parameters:\n  input.tooth.pitch_fraction: [0.4, 0.8]\n"
                      << "targets: {min_clearance_mm: 0.5}\nobjective: max_stall_force\n"
                      << "search: {starts: 3, max_evaluations: 12, input_steps: 8, mesh: coarse, confirm: false, "
                         "parallel_starts: 1}\n";
  const std::string args = "optimize " + spec.string() + " --out ";
  ASSERT_EQ(run_zgear(args + (d.path / "one").string(), d.path / "one.log"), 0) << slurp(d.path / "one.log");
  // As root (CI) OpenMPI wants both variables; more ranks than cores need --oversubscribe.
  // Under AddressSanitizer (.ci/sanitize) the ranks' leak check is off: OpenMPI's own
  // allocations (its dlopen'd components, unnamed in the stacks, so no suppression can name
  // them) are reported at finalize. The one-process runs of this test keep the check.
  const std::string mpirun = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ASAN_OPTIONS=\"$ASAN_OPTIONS:detect_leaks=0\" timeout 600 " +
                             std::string(ZGEAR_MPIEXEC) + " --oversubscribe -n 2 " + std::string(ZGEAR_EXE) + " " + args +
                             (d.path / "two").string() + " > " + (d.path / "two.log").string() + " 2>&1";
  const int st = std::system(mpirun.c_str());
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << slurp(d.path / "two.log");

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
  const fs::path spec = d.path / "spec.yaml";
  // Two tolerances (a remanence, a dimension that re-meshes) and three draws: six analyses on
  // the coarse mesh, the stall force only.
  std::ofstream(spec) << "model: gear_spec\nbase: " << ZGEAR_SOURCE_DIR << "/designs/gear-n4-compact.yaml\n"
                      << "parameters: {input.tooth.pitch_fraction: [0.4, 0.7]}\n"
                      << "targets: {min_clearance_mm: 0.5}\n"
                      << "tolerances: {stator.magnet.Br_percent: 0.5, input.tooth.length_mm: 0.05}\n"
                      << "search: {input_steps: 8, mesh: coarse, confirm: false}\n";
  const std::string args = "optimize " + spec.string() + " --spread 3 --out ";
  ASSERT_EQ(run_zgear(args + (d.path / "one").string(), d.path / "one.log"), 0) << slurp(d.path / "one.log");
  const std::string mpirun = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ASAN_OPTIONS=\"$ASAN_OPTIONS:detect_leaks=0\" timeout 600 " +
                             std::string(ZGEAR_MPIEXEC) + " --oversubscribe -n 2 " + std::string(ZGEAR_EXE) + " " + args +
                             (d.path / "two").string() + " > " + (d.path / "two.log").string() + " 2>&1";
  const int st = std::system(mpirun.c_str());
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << slurp(d.path / "two.log");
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
