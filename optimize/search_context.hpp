// The state one sizing run shares between its NLopt runs (internal to optimize/): the
// history, the point cache, the calibration, the budgets — behind one mutex, since the first
// round's runs go side by side (optimizer.cpp, run_starts) — and the per-run Lane.
#pragma once
#include <chrono>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/core.h>

#include "candidate.hpp"
#include "optimizer.hpp"

namespace zg::opt::search {

using Clock = std::chrono::steady_clock;

// Stops one start (its share of the budget is used) or the whole run (global budget).
struct StartDone {};

// One NLopt run's own state. Runs of the first round may go side by side (threads), each
// with its lane; everything they share is in Context, behind its mutex.
struct Lane {
  static constexpr size_t kNone = static_cast<size_t>(-1);
  size_t record = kNone;         // its StartRecord in run.starts (kNone: the base calibration's point)
  int combo = 0, evals = 0, cap = 0;
  SizingSpec* spec = nullptr;    // its copy (own YAML memory: yaml-cpp reads are not thread-safe)
};

struct Context {
  const SizingSpec& spec;
  const Progress& progress;
  const std::function<void(const SizingRun&)>& after;
  SizingRun& run;
  Clock::time_point t0;
  // Which analyses a start may reuse, so that what it is answered (and what counts against its
  // share of the budget) never depends on other starts' timing (lanes, ranks):
  //  - its own points and the base calibration's, by rounded point, free of charge;
  //  - another start's only at exactly the same x (the same analysis, bit for bit), counted
  //    against its share as if it had run it.
  std::map<std::pair<size_t, std::vector<long long>>, size_t> own;  // (record, rounded point) -> history index
  std::map<std::pair<int, std::vector<double>>, size_t> exact;     // (combo, x) -> history index
  bool global_stop = false;
  Calibration calibration;          // applied to every evaluation's constraints
  SizingCache* disk = nullptr;      // an earlier run's analyses, and where this run's go
  std::mutex m;                     // guards all of the above and run, while lanes run side by side
  std::mutex print_m;               // progress lines (also said from inside running analyses)
  // Per history entry: the first start, in start order, that asked for it (record, its n-th
  // point): where a one-lane run has it.
  std::vector<std::pair<size_t, int>> asked_by;
  static std::pair<long long, int> order_of(const std::pair<size_t, int>& by) {
    return {by.first == static_cast<size_t>(-1) ? -1 : static_cast<long long>(by.first), by.second};
  }
  int lanes_running = 0;            // lanes of run_starts still running (their evaluations single-threaded)

  // The calibration an evaluation is assessed with: of those measured at a place
  // (run.calibrations), the nearest to it in the normalised parameters, within its count
  // combination when one was measured there; none placed yet: `calibration` (the quantile
  // factor alone, or one handed over without its place); with the newest calibration's headroom.
  Calibration calibration_for(const Evaluation& e) const;

  bool better(size_t a, const std::optional<size_t>& b) const {
    const Evaluation& e = run.history[a];
    return e.feasible && (!b || e.objective < run.history[*b].objective);
  }
  void note_answer(const Lane& lane, size_t i) {
    if (lane.record == Lane::kNone) return;
    StartRecord& st = run.starts[lane.record];
    if (better(i, st.best)) st.best = i;
  }
  void say(const std::string& line) {
    if (!progress) return;
    std::lock_guard<std::mutex> lk(print_m);
    progress(line);
  }

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0).count(); }

  // Points closer than 1e-5 of every parameter's range are the same point (integer parameters
  // by their rounded value), so NLopt's repeated calls at one x cost one analysis.
  std::vector<long long> key(int combo, const std::vector<double>& x) const {
    std::vector<long long> k{combo};
    const auto v = parameter_values(spec, x);
    for (size_t i = 0; i < v.size(); ++i) {
      const auto& p = spec.parameters[i];
      k.push_back(std::llround((v[i] - p.lo) / (p.hi - p.lo) * 1e5));
    }
    return k;
  }

  std::string best_line() const {
    if (!run.best) return "no feasible design yet";
    const Evaluation& b = run.history[*run.best];
    return fmt::format("best feasible {:.4g} {} (stall {:.0f} N, f_n {:.2f} Hz{}, m_a {:.3f} kg)", b.objective_value,
                       b.objective_unit, b.stall_hot * b.calibration.stall, b.f_n * b.calibration.f_n,
                       b.calibration.none() ? "" : ", calibrated", b.m_a);
  }

  // The history index of the analysis at x (run now, or found in the caches). The analysis
  // itself runs outside the lock, so that lanes overlap. Throws StartDone when a budget is used.
  size_t eval(Lane& lane, const std::vector<double>& x);
};

}  // namespace zg::opt::search
