// Issue 13: a batch killed mid-way (SIGTERM) stops cleanly and the next run finishes it.
// Three designs, one at a time: the batch is killed while the second item runs. Its child dies
// with it (no orphan finishing the item afterwards), nothing is left half-written (no
// temporary files, no done marker for the interrupted item), and a re-run skips the finished
// item, re-runs the interrupted one and the one never started, and writes a complete summary.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace fs = std::filesystem;
using zg::testing::slurp;

namespace {
bool any_temporary_file(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos) return true;
  return false;
}
}  // namespace

TEST(BatchKill, KilledBatchLeavesNoPartialItemAndResumes) {
  zg::testing::TempDir d("zgear_batch_kill");
  for (const char* n : {"a", "b", "c"}) fs::copy_file(std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml", d.path / (std::string(n) + ".yaml"));
  const fs::path out = d.path / "out";
  const std::string a = (d.path / "a.yaml").string(), b = (d.path / "b.yaml").string(), c = (d.path / "c.yaml").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string log = (d.path / "batch1.log").string();
    if (!freopen(log.c_str(), "w", stderr) || !freopen("/dev/null", "w", stdout)) _exit(99);
    execl(ZGEAR_EXE, ZGEAR_EXE, "batch", a.c_str(), b.c_str(), c.c_str(), "--jobs", "1", "--mesh", "coarse", "--no-temperature",
          "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(98);
  }
  const auto t0 = std::chrono::steady_clock::now();
  while (!(fs::exists(out / "a" / "done") && fs::exists(out / "b" / "log.txt")) &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(600))  // a bound: ~5 s here, minutes under the sanitizers
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(fs::exists(out / "a" / "done")) << slurp(d.path / "batch1.log");
  kill(pid, SIGTERM);
  int st = 0;
  waitpid(pid, &st, 0);
  EXPECT_TRUE(WIFSIGNALED(st) && WTERMSIG(st) == SIGTERM);
  // Longer than an item takes (~5 s here): an orphaned child would have finished b by now.
  std::this_thread::sleep_for(std::chrono::seconds(12));
  EXPECT_FALSE(fs::exists(out / "b" / "done"));
  EXPECT_FALSE(fs::exists(out / "b" / "report.json")) << "the interrupted item's child outlived the batch";
  EXPECT_FALSE(fs::exists(out / "c"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(any_temporary_file(out));

  const std::string again = "batch " + a + " " + b + " " + c + " --jobs 1 --mesh coarse --no-temperature --out " + out.string();
  ASSERT_EQ(zg::testing::run_zgear(again, d.path / "batch2.log"), 0) << slurp(d.path / "batch2.log");
  const auto rows = nlohmann::json::parse(slurp(out / "summary.json"))["items"];
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0]["status"], "skipped");
  EXPECT_EQ(rows[1]["status"], "ok");
  EXPECT_EQ(rows[2]["status"], "ok");
  // The three are one design: the resumed items give the uninterrupted item's figures.
  for (int i = 1; i < 3; ++i) EXPECT_EQ(rows[i]["figures"]["stall_force_N"], rows[0]["figures"]["stall_force_N"]);
  EXPECT_FALSE(any_temporary_file(out));
}
