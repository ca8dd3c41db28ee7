// The sizing run: for every admissible count combination, a derivative-free constrained NLopt
// search (COBYLA, or AUGLAG around BOBYQA) over the normalised free parameters from several
// seeded Latin-hypercube starts (the base design's own point first), with a cache of evaluated
// points, a global budget of evaluations and wall time, the best feasible design kept, and the
// winner confirmed by a full analysis.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "evaluation.hpp"
#include "sizing_cache.hpp"

namespace zg::opt {

// One NLopt run: from a start point, for one count combination, in one round of the search.
struct StartRecord {
  int round = 0;                     // 0: uncalibrated; k: after the k-th failed confirmation
  int start = 0;                     // 0: the base design's point (round 0) or the last winner
  int combo = 0;
  std::vector<double> x0;            // normalised
  int evaluations = 0;               // new analyses it ran (answers from the cache not counted)
  std::optional<size_t> best;        // its best feasible evaluation (history index)
  std::string stop;                  // why it stopped
};

struct SizingRun {
  std::vector<Evaluation> history;   // every distinct evaluation, in order
  std::vector<double> history_time;  // s since the start, at the end of each evaluation
  std::optional<size_t> best;        // index of the best feasible evaluation
  size_t least_violating = 0;        // index of the evaluation with the smallest max violation
  std::optional<Evaluation> confirmed;       // the last confirmation
  std::vector<Evaluation> confirmations;     // every confirmation, in order
  std::vector<Calibration> calibrations;     // at the base design (when asked), then after each failed confirmation
  std::optional<Evaluation> base_analysis;   // the base design's full analysis (the first calibration)
  std::vector<StartRecord> starts;
  // The verdict: a feasible search winner that (when the spec confirms) passed its confirmation.
  bool feasible() const { return best.has_value() && (!confirmed || confirmed->feasible); }
  int cache_hits = 0, nlopt_calls = 0, starts_run = 0;
  double time_s = 0, time_to_feasible_s = -1, time_to_best_s = -1;
  std::string stop_reason;
  std::vector<std::string> notes;
};

// Reproducible space-filling starts in [0, 1]^dim: one point per stratum in every dimension,
// strata permuted by a fixed-seed generator (std::mt19937_64 is specified bit for bit).
std::vector<std::vector<double>> latin_hypercube(int points, int dim, unsigned seed);

using Progress = std::function<void(const std::string&)>;
// `after_evaluation` (optional) sees the run after every new evaluation (e.g. to keep a
// history file current, so that an interrupted run leaves its evaluations behind).
// Where a run may begin instead (the Pareto front's levels): a start point for the first start
// of combination `combo`, and a calibration measured before (no base calibration then).
struct RunFrom {
  std::optional<std::vector<double>> x0;
  int combo = 0;
  std::optional<Calibration> calibration;
};

// One rank's part of a run spread over MPI ranks (optimize/cli/optimize_ranks.cpp): the first
// round's starts whose place in the fixed start order, modulo `ranks`, is `rank`, and nothing
// after them (no confirmation). Rank 0 calibrates as a whole run would; `share_calibration`
// (collective: every rank calls it once, at the same point) hands rank 0's calibration to the
// others. The slices' analyses land in their caches, from which rank 0's whole run, started
// afterwards, takes them: what it gives is what a one-rank run gives.
struct RankSlice {
  int rank = 0, ranks = 1;
  std::function<Calibration(const Calibration&)> share_calibration;
};

SizingRun run_sizing(const SizingSpec& spec, const Progress& progress = {},
                     const std::function<void(const SizingRun&)>& after_evaluation = {}, const RunFrom& from = {},
                     SizingCache* cache = nullptr, const RankSlice* slice = nullptr);

}  // namespace zg::opt
