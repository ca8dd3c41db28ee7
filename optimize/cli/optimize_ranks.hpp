// `mpirun -n N zgear optimize SPEC --out DIR`: the first round's NLopt starts spread over the
// ranks (start j on rank j mod N; they cost alike: each has the same share of the budget), rank
// 0 calibrating first and handing its calibration to the others. Each rank's analyses go to its
// cache file in DIR (one file system for all ranks, as on a cluster's shared home); rank 0 then
// takes them in and runs the whole search, which finds the first round's analyses in its cache
// and goes on alone with the confirmations: the result is the one-rank run's. The spread
// ends with the first round: what a failed confirmation searches next runs on rank 0 only.
#pragma once
#include <functional>
#include <optional>
#include <string>

#include "cli/progress.hpp"
#include "optimizer.hpp"
#include "tolerance.hpp"

namespace zg::cli {

// Rank 0: the whole run; other ranks: nullopt once their starts are done.
std::optional<opt::SizingRun> run_sizing_on_ranks(const opt::SizingSpec& spec, const std::string& out, Progress& progress,
                                                  const std::function<void(const opt::SizingRun&)>& after);

// `mpirun -n N zgear optimize SPEC --spread M`: the spread's analyses (the nominal design, the
// sensitivities, the draws: independent, each one analysis of about the same cost) dealt out
// point i to rank i mod N; rank 0 gathers the results and assembles them as one rank would, so
// the outputs are the one-rank run's. Rank 0: the spread; other ranks: nullopt.
std::optional<opt::ToleranceSpread> tolerance_spread_on_ranks(const opt::SizingSpec& spec, const YAML::Node& design_doc,
                                                              const std::string& design_name, int samples, unsigned seed,
                                                              Progress& progress);

}  // namespace zg::cli
