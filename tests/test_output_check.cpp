// Issue 14: every command that writes into --out checks the place before it computes anything;
// a bad one is refused with "zgear: error: --out PATH: what is wrong", exit 2, nothing written.
// The analyses take a minute or more: the short timeouts below show that nothing was computed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "cli/output_check.hpp"
#include "cli_runner.hpp"
#include "common/input_error.hpp"

namespace fs = std::filesystem;
using zg::testing::run_zgear_split;
using zg::testing::TempDir;

namespace {
const std::string kSrc = ZGEAR_SOURCE_DIR;
const std::string kGear = kSrc + "/designs/gear-n4-compact.yaml";
const std::string kTwoRings = kSrc + "/designs/examples/two-rings.yaml";

std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> s;
  for (const auto& e : fs::recursive_directory_iterator(dir)) s.insert(fs::relative(e.path(), dir).string());
  return s;
}

// Runs `args` (with OUT replaced by `out`) in a fresh directory holding `a-file`, and checks the
// refusal: exit 2 within a few seconds, the message, and no new file or directory.
void expect_refused(const std::string& args_with_out, const std::string& out_rel, const std::string& words) {
  TempDir d("zgear_out_check");
  std::ofstream(d.path / "a-file") << "not a directory\n";
  fs::create_directories(d.path / "logs");
  const std::string out = (d.path / out_rel).string();
  std::string args = args_with_out;
  args.replace(args.find("OUT"), 3, out);
  const auto before = entries(d.path);
  const auto r = run_zgear_split(args, d.path / "logs" / "run", 20);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.err << r.out;
  EXPECT_NE(r.err.find("zgear: error: --out " + out + ": " + words), std::string::npos) << args << "\n" << r.err;
  EXPECT_EQ(r.err.find(".tmp"), std::string::npos) << "a temporary name leaked: " << r.err;
  auto after = entries(d.path);
  after.erase("logs/run.out"), after.erase("logs/run.err");
  EXPECT_EQ(after, before) << args << ": files were written";
}
}  // namespace

TEST(OutputCheck, OutIsAFileRefusedBeforeAnyWork) {
  const std::string host = kSrc + "/designs/host-cror-engine.yaml";
  const std::string absorber = kSrc + "/designs/ztva-prototype-absorber.yaml";
  for (const std::string& args :
       {"solve " + kTwoRings + " --out OUT", "sweep " + kTwoRings + " --move B --from 0 --to 1 --out OUT",
        "analyze " + kGear + " --out OUT", "validate " + kGear + " --out OUT",
        "optimize " + kSrc + "/designs/ztva-prototype-spec.yaml --out OUT", "batch " + kGear + " --out OUT",
        "tva --host " + host + " --absorber " + absorber + " --out OUT"})
    expect_refused(args, "a-file", "is a file, not a directory");
}

TEST(OutputCheck, DirectoryUnderAFileCannotBeCreated) {
  expect_refused("analyze " + kGear + " --out OUT", "a-file/sub", "cannot create the directory: ");
  expect_refused("solve " + kTwoRings + " --out OUT", "a-file/sub/deeper", "cannot create the directory: ");
}

TEST(OutputCheck, FileOutputsNeedTheirDirectory) {
  // expand does not create directories: a missing one is named, not its temporary file.
  expect_refused("expand " + kGear + " --out OUT", "missing/x.yaml", "the directory ");
  expect_refused("expand " + kGear + " --out OUT", "a-file/x.yaml", "its directory ");
  expect_refused("export " + kGear + " --zeta 0.1 --out OUT", "a-file/x.yaml", "its directory ");
  TempDir d("zgear_out_check");
  fs::create_directories(d.path / "x.yaml");
  const auto r = run_zgear_split("expand " + kGear + " --out " + (d.path / "x.yaml").string(), d.path / "run", 20);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("is a directory, not a file"), std::string::npos) << r.err;
}

TEST(OutputCheck, GoodPlacesPassAndNothingIsCreated) {
  TempDir d("zgear_out_check");
  EXPECT_NO_THROW(zg::cli::check_output_directory(d.path.string()));
  EXPECT_NO_THROW(zg::cli::check_output_directory((d.path / "new" / "deeper").string()));
  EXPECT_NO_THROW(zg::cli::check_output_file((d.path / "x.yaml").string(), false));
  EXPECT_NO_THROW(zg::cli::check_output_file((d.path / "new" / "x.yaml").string(), true));
  EXPECT_THROW(zg::cli::check_output_file((d.path / "new" / "x.yaml").string(), false), zg::InputError);
  EXPECT_FALSE(fs::exists(d.path / "new"));
  // And a real run into a directory that does not exist yet creates it.
  const fs::path out = d.path / "made" / "here";
  const auto r = run_zgear_split("tva --host " + kSrc + "/designs/host-cror-engine.yaml --absorber " + kSrc +
                                     "/designs/ztva-prototype-absorber.yaml --out " + out.string(),
                                 d.path / "run", 120);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "tva.json"));
}

TEST(OutputCheck, UnwritableDirectoryIsRefused) {
  if (::geteuid() == 0) GTEST_SKIP() << "root may write anywhere: permissions cannot be tested";
  TempDir d("zgear_out_check");
  fs::create_directories(d.path / "locked");
  fs::permissions(d.path / "locked", fs::perms::owner_read | fs::perms::owner_exec);
  const std::string out = (d.path / "locked").string();
  const auto r = run_zgear_split("solve " + kTwoRings + " --out " + out, d.path / "run", 20);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--out " + out + ": the directory is not writable"), std::string::npos) << r.err;
  const auto r2 = run_zgear_split("solve " + kTwoRings + " --out " + out + "/sub", d.path / "run2", 20);
  EXPECT_EQ(r2.code, 2) << r2.err;
  EXPECT_NE(r2.err.find("is not writable"), std::string::npos) << r2.err;
  fs::permissions(d.path / "locked", fs::perms::owner_all);
}
