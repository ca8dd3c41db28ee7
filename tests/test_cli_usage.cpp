// Issue 14, the command line: usage errors exit 2 (as README documents), a mistyped command
// names the nearest one, --help and --version exit 0.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli/command_suggestion.hpp"
#include "cli_runner.hpp"

namespace fs = std::filesystem;
using zg::testing::run_zgear_split;
using zg::testing::TempDir;

namespace {
const std::string kSrc = ZGEAR_SOURCE_DIR;
const std::string kTwoRings = kSrc + "/designs/examples/two-rings.yaml";
}  // namespace

TEST(CliUsage, ParseErrorsExitWith2AndSayWhy) {
  TempDir d("zgear_cli_usage");
  const std::string out = (d.path / "out").string();
  struct Case {
    std::string args, words;
  };
  const std::vector<Case> cases = {
      {"solve " + kTwoRings + " --out " + out + " --bogus", "--bogus"},       // unknown option
      {"solve --out " + out, "model"},                                        // missing required argument
      {"solve " + kTwoRings, "--out"},                                        // missing required option
      {"solve " + kTwoRings + " --out " + out + " --order 7", "--order"},     // value out of range
      {"solve " + kTwoRings + " --out " + out + " --refine abc", "--refine"}, // not a number
      {"sweep " + kTwoRings + " --move B --from x --to 1 --out " + out, "--from"},
      {"", "subcommand"},                                                     // no command at all
      {"analyze " + kSrc + "/designs/gear-n4-compact.yaml --out " + out + " --no-check-trials", "--check"},  // needs --check
  };
  int k = 0;
  for (const Case& c : cases) {
    const auto r = run_zgear_split(c.args, d.path / ("log" + std::to_string(k++)), 60);
    EXPECT_EQ(r.code, 2) << "'" << c.args << "'\n" << r.err << r.out;
    EXPECT_NE((r.err + r.out).find(c.words), std::string::npos) << "'" << c.args << "' should mention " << c.words
                                                                 << "\n" << r.err << r.out;
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliUsage, MistypedCommandSuggestsTheNearest) {
  TempDir d("zgear_cli_usage");
  auto r = run_zgear_split("analyse designs/x.yaml --out y", d.path / "a", 60);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("zgear: error: unknown command 'analyse'; did you mean 'analyze'?"), std::string::npos) << r.err;
  r = run_zgear_split("--quiet sovle x", d.path / "b", 60);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("unknown command 'sovle'; did you mean 'solve'?"), std::string::npos) << r.err;
  // Nothing near: the commands are listed instead of a far-fetched guess.
  r = run_zgear_split("frobnicate", d.path / "c", 60);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err.find("did you mean"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("unknown command 'frobnicate'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("analyze"), std::string::npos) << r.err;
}

TEST(CliUsage, HelpAndVersionExitZero) {
  TempDir d("zgear_cli_usage");
  for (const std::string args : {"--help", "analyze --help", "batch --help", "--version"}) {
    const auto r = run_zgear_split(args, d.path / "h", 60);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
    EXPECT_FALSE((r.out + r.err).empty()) << args;
  }
  const auto r = run_zgear_split("--help", d.path / "h", 60);
  EXPECT_NE(r.out.find("--quiet"), std::string::npos) << r.out;
}

TEST(CommandSuggestion, NearestByEditDistance) {
  using zg::cli::edit_distance;
  using zg::cli::nearest_name;
  EXPECT_EQ(edit_distance("analyse", "analyze"), 1u);
  EXPECT_EQ(edit_distance("", "tva"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  const std::vector<std::string> names = {"solve", "tva", "expand", "sweep", "analyze", "validate", "export", "optimize", "batch"};
  EXPECT_EQ(nearest_name("analyse", names), "analyze");
  EXPECT_EQ(nearest_name("optimise", names), "optimize");
  EXPECT_EQ(nearest_name("swep", names), "sweep");
  EXPECT_EQ(nearest_name("exprot", names), "export");
  EXPECT_EQ(nearest_name("frobnicate", names), "");
}
