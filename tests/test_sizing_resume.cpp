// Issue 11 / 13: an interrupted sizing run resumes from its cache (DIR/cache.jsonl) and ends
// exactly where an uninterrupted run ends. Run A goes through; run B is killed (SIGTERM) once
// its cache holds two analysed points, then run again: its history must equal A's, point by
// point and figure by figure, and the killed run's points must come from the cache. A cache
// of a spec edited where it matters is not used; comments, lanes and budgets do not matter.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace fs = std::filesystem;
using zg::testing::slurp;

namespace {
int lines(const fs::path& p) {
  std::ifstream in(p);
  int n = 0;
  for (std::string l; std::getline(in, l);) n += !l.empty();
  return n;
}

// history.csv without its time column (the second).
std::vector<std::string> history_rows(const fs::path& p) {
  std::vector<std::string> rows;
  std::ifstream in(p);
  for (std::string l; std::getline(in, l);) {
    const size_t a = l.find(','), b = l.find(',', a + 1);
    rows.push_back(l.substr(0, a) + l.substr(b));
  }
  return rows;
}
}  // namespace

TEST(SizingResume, KilledRunResumesFromItsCacheToTheSameResult) {
  zg::testing::TempDir d("zgear_resume");
  const std::string base = std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml";
  const fs::path spec = d.path / "spec.yaml";
  const auto write_spec = [&](const std::string& clearance, const std::string& search_extra) {
    std::ofstream(spec) << "model: gear_spec\nbase: " << base << "\n"
                        << "parameters:\n  input.tooth.pitch_fraction: [0.3, 0.6]\n  fast.shaft.length_mm: [200, 230]\n"
                        << "targets: {min_clearance_mm: " << clearance << ", stall_force_N: {min: 1500}}\n"
                        << "search: {starts: 1, max_evaluations: 8, input_steps: 8, mesh: coarse, confirm: false"
                        << search_extra << "}\n";
  };
  write_spec("0.5", "");
  const std::string args = "optimize " + spec.string() + " --out ";
  ASSERT_EQ(zg::testing::run_zgear(args + (d.path / "a").string(), d.path / "a.log"), 0) << slurp(d.path / "a.log");

  const fs::path b = d.path / "b";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string log = (d.path / "b1.log").string();
    if (!freopen(log.c_str(), "w", stderr) || !freopen("/dev/null", "w", stdout)) _exit(99);
    execl(ZGEAR_EXE, ZGEAR_EXE, "optimize", spec.c_str(), "--out", b.c_str(), static_cast<char*>(nullptr));
    _exit(98);
  }
  const auto t0 = std::chrono::steady_clock::now();
  while (lines(b / "cache.jsonl") < 3 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGTERM);
  int st = 0;
  waitpid(pid, &st, 0);
  const int cached = lines(b / "cache.jsonl") - 1;
  ASSERT_GE(cached, 2) << slurp(d.path / "b1.log");
  ASSERT_LT(cached, 8) << "the run ended before it was killed";
  EXPECT_FALSE(fs::exists(b / "report.json"));  // killed before its results: none written

  ASSERT_EQ(zg::testing::run_zgear(args + b.string(), d.path / "b2.log"), 0) << slurp(d.path / "b2.log");
  EXPECT_EQ(history_rows(b / "history.csv"), history_rows(d.path / "a" / "history.csv"));
  const auto report = nlohmann::json::parse(slurp(b / "report.json"));
  std::string notes = report["notes"].dump();
  EXPECT_NE(notes.find("resumed from"), std::string::npos) << notes;
  EXPECT_EQ(report["best"]["from_cache"].is_boolean(), true);

  // Comments, layout and the settings that only choose which points are analysed (lanes,
  // budgets) leave the cache valid; an edit that changes what a point's analysis means does not.
  write_spec("0.5", ", parallel_starts: 1, max_time_s: 5000");
  std::ofstream(spec, std::ios::app) << "# edited\n";
  ASSERT_EQ(zg::testing::run_zgear(args + b.string(), d.path / "b3.log"), 0) << slurp(d.path / "b3.log");
  notes = nlohmann::json::parse(slurp(b / "report.json"))["notes"].dump();
  EXPECT_NE(notes.find("resumed from"), std::string::npos) << notes;
  EXPECT_EQ(history_rows(b / "history.csv"), history_rows(d.path / "a" / "history.csv"));
  write_spec("0.4", "");
  ASSERT_EQ(zg::testing::run_zgear(args + b.string(), d.path / "b4.log"), 0) << slurp(d.path / "b4.log");
  notes = nlohmann::json::parse(slurp(b / "report.json"))["notes"].dump();
  EXPECT_NE(notes.find("started afresh"), std::string::npos) << notes;
}
