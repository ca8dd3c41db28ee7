// Issue 13: `mpirun -n 2 zgear batch` gives the summary `zgear batch --jobs 1` gives: the same
// items with the same status and the same figures (each item is the same child process, only
// the rank that runs it differs), a broken item failed on whichever rank took it, and a
// re-run under mpirun skips what the first run finished. Skipped when the build has no MPI.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace fs = std::filesystem;
using zg::testing::run_zgear;
using zg::testing::TempDir;

namespace {
const std::string kBase = std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml";

nlohmann::json items_of(const fs::path& summary) {
  std::ifstream in(summary);
  return nlohmann::json::parse(in)["items"];
}
std::string spec(double lo, double hi) {  // stall-only, 2 analyses on the draft mesh
  return "model: gear_spec\nbase: " + kBase + "\nparameters:\n  input.tooth.pitch_fraction: [" + std::to_string(lo) + ", " +
         std::to_string(hi) + "]\ntargets: {min_clearance_mm: 0.5}\nobjective: max_stall_force\n"
         "search: {starts: 1, max_evaluations: 2, input_steps: 8, mesh: draft, confirm: false}\n";
}
}  // namespace

TEST(BatchMpi, TwoRanksGiveTheOneJobSummary) {
#ifndef ZGEAR_MPIEXEC
  GTEST_SKIP() << "built without MPI";
#else
  TempDir d("zgear_batch_mpi");
  std::string files;
  for (int k = 0; k < 3; ++k) {
    const fs::path f = d.path / ("quick-" + std::to_string(k) + ".yaml");
    std::ofstream(f) << spec(0.4 + 0.05 * k, 0.8);
    files += f.string() + " ";
  }
  std::ofstream(d.path / "broken.yaml") << "model: tubular_gear\nstator: [unclosed\n";
  files += (d.path / "broken.yaml").string();
  const std::string args = "batch " + files + " --no-temperature --out ";
  ASSERT_EQ(run_zgear(args + (d.path / "one").string(), d.path / "one.log"), 1);  // the broken item
  // As root (CI) OpenMPI wants both variables; more ranks than cores need --oversubscribe.
  // Under AddressSanitizer (.ci/sanitize) the ranks' leak check is off: OpenMPI's own
  // allocations (its dlopen'd components, unnamed in the stacks, so no suppression can name
  // them) are reported at finalize. The one-process runs of this test keep the check.
  const std::string mpirun = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ASAN_OPTIONS=\"$ASAN_OPTIONS:detect_leaks=0\" timeout 300 " + std::string(ZGEAR_MPIEXEC) +
                             " --oversubscribe -n 2 " + std::string(ZGEAR_EXE) + " " + args + (d.path / "two").string();
  const auto run = [&](const std::string& log) {
    const int st = std::system((mpirun + " > " + (d.path / log).string() + " 2>&1").c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  };
  ASSERT_EQ(run("two.log"), 1) << zg::testing::slurp(d.path / "two.log");
  const auto one = items_of(d.path / "one" / "summary.json"), two = items_of(d.path / "two" / "summary.json");
  ASSERT_EQ(one.size(), 4u);
  ASSERT_EQ(two.size(), 4u);
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i]["item"], two[i]["item"]);
    EXPECT_EQ(one[i]["status"], two[i]["status"]) << one[i]["item"];
    EXPECT_EQ(one[i]["figures"], two[i]["figures"]) << one[i]["item"];  // the same numbers, bit for bit
  }
  EXPECT_EQ(two[3]["status"], "failed");
  EXPECT_GT(two[0]["figures"]["stall_force_N"].get<double>(), 1000);
  ASSERT_EQ(run("two-again.log"), 1);
  const auto again = items_of(d.path / "two" / "summary.json");
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(again[i]["status"], "skipped") << again[i]["item"];
  EXPECT_EQ(again[3]["status"], "failed");
#endif
}
