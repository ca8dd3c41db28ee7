// Issue 11: NLopt runs side by side (search.parallel_starts) give the run a one-lane search
// gives. Each run's path depends only on its start and on the analyses (deterministic), and a
// start is answered from another start's analyses only at exactly its point, counted against
// its own share (search_context.hpp), so the history (in start order), every start's record
// and the winner must be the same bit for bit, whatever the threads' timing. The spec's four
// starts meet at a bound of the tooth fraction (two ask for 0.8 exactly): before that rule, the
// start that came second there in one lane and first in two had a different share left, and
// the two runs' winners differed (2360.14 N vs 2360.20 N).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "optimizer.hpp"

namespace fs = std::filesystem;
using namespace zg;

TEST(SizingParallel, TwoLanesGiveTheOneLaneRunBitForBit) {
  const fs::path dir = fs::temp_directory_path() / ("zgear_sizing_parallel_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string base = std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml";
  auto spec_with = [&](int lanes) {
    const fs::path p = dir / ("spec" + std::to_string(lanes) + ".yaml");
    std::ofstream s(p);
    s << "model: gear_spec\nbase: " << base << "\n"
      << "parameters:\n  input.tooth.pitch_fraction: [0.4, 0.8]\n"
      << "targets: {min_clearance_mm: 0.5}\nobjective: max_stall_force\n"
      << "search: {starts: 4, max_evaluations: 24, input_steps: 8, mesh: coarse, confirm: false, "
      << "parallel_starts: " << lanes << "}\n";
    s.close();
    return opt::load_sizing_spec(p.string());
  };
  const opt::SizingRun one = opt::run_sizing(spec_with(1)), two = opt::run_sizing(spec_with(2));
  ASSERT_EQ(one.history.size(), two.history.size());
  ASSERT_GE(one.history.size(), 20u);  // four starts of six analyses (a point may be shared)
  EXPECT_GT(one.cache_hits, 0);
  for (size_t i = 0; i < one.history.size(); ++i) {
    const opt::Evaluation &a = one.history[i], &b = two.history[i];
    EXPECT_EQ(a.x, b.x) << "evaluation " << i;
    EXPECT_EQ(a.ok, b.ok) << "evaluation " << i << ": " << a.reason << " / " << b.reason;
    EXPECT_EQ(a.stall_hot, b.stall_hot) << "evaluation " << i;
    EXPECT_EQ(a.f_n, b.f_n) << "evaluation " << i;
  }
  ASSERT_EQ(one.starts.size(), two.starts.size());
  for (size_t k = 0; k < one.starts.size(); ++k) {
    EXPECT_EQ(one.starts[k].evaluations, two.starts[k].evaluations) << "start " << k;
    EXPECT_EQ(one.starts[k].best, two.starts[k].best) << "start " << k;
    EXPECT_EQ(one.starts[k].stop, two.starts[k].stop) << "start " << k;
  }
  EXPECT_EQ(one.best, two.best);
  std::cout << one.history.size() << " analyses: one lane " << one.time_s << " s, two lanes " << two.time_s << " s\n";
  fs::remove_all(dir);
}
