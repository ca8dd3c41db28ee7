// Issue 14: progress shows in logs. On a terminal the one-line display is redrawn in place and
// erased; elsewhere it is timestamped lines, rate-limited, with the last status kept; --quiet
// silences it. (cli/progress.hpp)
#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli/progress.hpp"
#include "cli_runner.hpp"

using zg::cli::Progress;
using zg::testing::run_zgear_split;
using zg::testing::TempDir;

namespace {
std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}
const std::regex kStamped(R"(^\[\d\d:\d\d:\d\d\] zgear (\w+): (.+)$)");
}  // namespace

TEST(Progress, LogLinesAreTimestampedEachStatusWhenNotRateLimited) {
  std::ostringstream o;
  {
    Progress p("zgear demo", false, o, false, 0.0);
    p("meshing...");
    p("solving...");
    p.note("item a ok");
  }
  const auto v = lines(o.str());
  ASSERT_EQ(v.size(), 3u) << o.str();
  std::smatch m;
  ASSERT_TRUE(std::regex_match(v[0], m, kStamped)) << v[0];
  EXPECT_EQ(m[2], "meshing...");
  ASSERT_TRUE(std::regex_match(v[2], m, kStamped)) << v[2];
  EXPECT_EQ(m[2], "item a ok");
  EXPECT_EQ(o.str().find('\r'), std::string::npos);
}

TEST(Progress, RateLimitKeepsTheFirstAndTheLast) {
  std::ostringstream o;
  {
    Progress p("zgear demo", false, o, false, 3600.0);
    for (int k = 1; k <= 50; ++k) p("position " + std::to_string(k) + "/50");
  }
  const auto v = lines(o.str());
  ASSERT_EQ(v.size(), 2u) << o.str();
  EXPECT_NE(v[0].find("position 1/50"), std::string::npos);
  EXPECT_NE(v[1].find("position 50/50"), std::string::npos);
}

TEST(Progress, TerminalLineIsRedrawnAndErased) {
  std::ostringstream o;
  {
    Progress p("zgear demo", false, o, true);
    p("a");
    p("b");
  }
  EXPECT_EQ(o.str(), "\r\033[Kzgear demo: a\r\033[Kzgear demo: b\r\033[K");
}

TEST(Progress, QuietSaysNothing) {
  std::ostringstream o;
  {
    Progress p("zgear demo", true, o, false, 0.0);
    p("a");
    p.note("b");
  }
  EXPECT_TRUE(o.str().empty());
}

// A real command with stderr to a file: timestamped lines (the first status and the last, the
// solve being far shorter than the 2 s interval), no terminal control codes; --quiet, before or
// after the command, leaves stderr empty.
TEST(ProgressCli, SolveWritesTimestampedLinesToALog) {
  TempDir d("zgear_progress");
  const std::string model = std::string(ZGEAR_SOURCE_DIR) + "/designs/examples/two-rings.yaml";
  const std::string out = (d.path / "out").string();
  auto r = run_zgear_split("solve " + model + " --out " + out + " --mesh-size 4 --no-force-check", d.path / "a", 120);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto v = lines(r.err);
  ASSERT_GE(v.size(), 2u) << r.err;
  for (const auto& l : v) {
    std::smatch m;
    EXPECT_TRUE(std::regex_match(l, m, kStamped)) << "not a timestamped progress line: '" << l << "'";
    EXPECT_EQ(m[1], "solve");
  }
  EXPECT_NE(v.front().find("meshing"), std::string::npos) << r.err;
  EXPECT_NE(v.back().find("forces"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
  EXPECT_EQ(r.err.find('\033'), std::string::npos);
  r = run_zgear_split("--quiet solve " + model + " --out " + out + " --mesh-size 4 --no-force-check", d.path / "b", 120);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  r = run_zgear_split("solve " + model + " --out " + out + " --mesh-size 4 --no-force-check --quiet", d.path / "c", 120);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
}
