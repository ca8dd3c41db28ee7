// Issue 13: a short, fixed-seed campaign of the mutation fuzzer (tests/fuzz/) over every input
// reader: 3000 mutated inputs, each refused with an exception or accepted, never a crash or a
// hang (either would end this test binary, the input left in the campaign's directory). The
// long campaign is .ci/fuzz. Also that the campaign reaches every reader and that most mutated
// inputs are refused (the mutations are not no-ops).
#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include <filesystem>

#include "fuzz/fuzz_targets.hpp"

TEST(FuzzReaders, ThreeThousandMutatedInputsAreRefusedOrRead) {
  zg::testing::TempDir d("zgear_fuzz");
  const zg::fuzz::Campaign c = zg::fuzz::run_campaign(ZGEAR_SOURCE_DIR, d.path, 20261215, 3000, 0);
  std::cout << c.summary() << "\n";
  EXPECT_EQ(c.rounds, 3000);
  for (const char* r : {"regions", "gear", "spec", "host", "absorber", "bh"}) EXPECT_GT(c.read_per_reader.count(r), 0u) << r;
  long refused = 0;
  for (const auto& [r, n] : c.refused_per_reader) refused += n;
  EXPECT_GT(refused, c.rounds / 3);
}

// The fuzzer's findings, kept as regressions (tests/fuzz/corpus/): every YAML reader refuses
// each file with an error naming it — before this check an alias cycle sent the absorber
// reader into an endless walk and the host reader into a stack overflow.
TEST(FuzzReaders, CorpusFindingsAreRefusedByEveryYamlReader) {
  const std::filesystem::path corpus = std::filesystem::path(ZGEAR_SOURCE_DIR) / "tests" / "fuzz" / "corpus";
  int files = 0;
  for (const auto& f : std::filesystem::directory_iterator(corpus)) {
    ++files;
    for (const char* r : {"regions", "gear", "spec", "host", "absorber"}) {
      const std::string why = zg::fuzz::refusal(r, f.path().string());
      EXPECT_NE(why.find(f.path().filename().string()), std::string::npos) << r << " on " << f.path() << ": " << why;
    }
  }
  EXPECT_GE(files, 3);
}
