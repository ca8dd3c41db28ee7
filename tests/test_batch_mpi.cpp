// Issue 13: `mpirun -n 2 zgear batch` gives the summary `zgear batch --jobs 1` gives: the same
// items with the same status and the same figures (each item is the same child process, only
// the rank that runs it differs), a broken item failed on whichever rank took it, and a
// re-run under mpirun skips what the first run finished; an item whose process is killed
// (as the OOM killer would) costs only that item, which the summary names, and the next run
// re-runs it alone. Skipped when the build has no MPI.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_runner.hpp"

namespace fs = std::filesystem;
using zg::testing::run_zgear;
using zg::testing::TempDir;
#ifdef ZGEAR_MPIEXEC
using zg::testing::mpirun_zgear;
#endif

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
// The process running `zgear analyze <file>` (a batch item's child), 0 if none.
pid_t item_process(const fs::path& file) {
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string pid = e.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(e.path() / "cmdline");
    std::string arg;
    std::vector<std::string> argv;
    while (std::getline(in, arg, '\0')) argv.push_back(arg);
    if (argv.size() > 2 && argv[1] == "analyze" && argv[2] == file.string()) return static_cast<pid_t>(std::stol(pid));
  }
  return 0;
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
  const auto run = [&](const std::string& log) { return mpirun_zgear(2, args + (d.path / "two").string(), d.path / log); };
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

TEST(BatchMpi, AKilledItemCostsOnlyItself) {
#ifndef ZGEAR_MPIEXEC
  GTEST_SKIP() << "built without MPI";
#else
  TempDir d("zgear_batch_mpi_kill");
  std::string files;
  for (const char* n : {"first", "victim", "last"}) {
    fs::copy_file(std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml", d.path / (std::string(n) + ".yaml"));
    files += (d.path / (std::string(n) + ".yaml")).string() + " ";
  }
  const fs::path out = d.path / "out", victim = d.path / "victim.yaml";
  const std::string args = "batch " + files + "--mesh coarse --no-temperature --out " + out.string();
  int code = -1;
  std::thread job([&] { code = mpirun_zgear(2, args, d.path / "kill.log"); });
  // SIGKILL the victim's process once it runs (no handler, no clean-up: what the OOM killer does).
  pid_t pid = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (!(pid = item_process(victim)) && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(600))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (pid) kill(pid, SIGKILL);
  job.join();
  ASSERT_NE(pid, 0) << "the victim's process was never seen: " << zg::testing::slurp(d.path / "kill.log");
  EXPECT_EQ(code, 1) << zg::testing::slurp(d.path / "kill.log");  // one item failed, the job finished
  const auto rows = items_of(out / "summary.json");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0]["status"], "ok");
  EXPECT_EQ(rows[1]["status"], "failed");
  EXPECT_EQ(rows[1]["exit_code"], 128 + SIGKILL);
  EXPECT_EQ(rows[1]["error"].get<std::string>().rfind("killed by signal 9", 0), 0u) << rows[1]["error"];
  EXPECT_EQ(rows[2]["status"], "ok");
  EXPECT_FALSE(fs::exists(out / "victim" / "done"));
  // The next run re-runs the victim alone and gives it the others' figures (the same design).
  ASSERT_EQ(mpirun_zgear(2, args, d.path / "again.log"), 0) << zg::testing::slurp(d.path / "again.log");
  const auto again = items_of(out / "summary.json");
  EXPECT_EQ(again[0]["status"], "skipped");
  EXPECT_EQ(again[1]["status"], "ok");
  EXPECT_EQ(again[2]["status"], "skipped");
  EXPECT_EQ(again[1]["figures"]["stall_force_N"], rows[0]["figures"]["stall_force_N"]);
#endif
}
