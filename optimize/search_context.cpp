#include "search_context.hpp"

#include <fmt/core.h>

namespace zg::opt::search {

Calibration Context::calibration_for(const Evaluation& e) const {
  const Calibration* best = nullptr;
  double best_d = 0;
  bool best_same = false;
  for (const Calibration& c : run.calibrations) {
    if (c.x.size() != e.x.size() || c.x.empty()) continue;
    const bool same = c.combo == e.combo;
    double d = 0;
    for (size_t i = 0; i < c.x.size(); ++i) d += (c.x[i] - e.x[i]) * (c.x[i] - e.x[i]);
    if (!best || (same && !best_same) || (same == best_same && d < best_d)) best = &c, best_d = d, best_same = same;
  }
  Calibration c = best ? *best : calibration;
  // The headroom is the run's (the spread of all its calibrations so far), not a place's.
  if (!run.calibrations.empty())
    c.demag_headroom = run.calibrations.back().demag_headroom, c.stall_headroom = run.calibrations.back().stall_headroom;
  return c;
}

size_t Context::eval(Lane& lane, const std::vector<double>& x) {
  std::unique_lock<std::mutex> lk(m);
  ++run.nlopt_calls;
  const auto k = key(lane.combo, x);
  for (const size_t by : {lane.record, Lane::kNone})
    if (auto it = own.find({by, k}); it != own.end()) {
      ++run.cache_hits;
      note_answer(lane, it->second);
      return it->second;
    }
  // A run's own share first: which run meets the global budget depends on the lanes' timing.
  if (lane.evals >= lane.cap) {
    if (lane.record != Lane::kNone) run.starts[lane.record].stop = "its share of the evaluation budget used";
    throw StartDone{};
  }
  const int done = static_cast<int>(run.history.size());
  if (done >= spec.search.max_evaluations) {
    global_stop = true, run.stop_reason = "evaluation budget used";
    throw StartDone{};
  }
  if (elapsed() >= spec.search.max_time_s) {
    global_stop = true, run.stop_reason = "wall-time budget used";
    throw StartDone{};
  }
  if (global_stop) throw StartDone{};
  ++lane.evals;
  if (lane.record != Lane::kNone) ++run.starts[lane.record].evaluations;
  const std::pair<size_t, int> asker{lane.record, lane.evals};
  // Another start's analysis of exactly this point: this start's now too, and the history
  // keeps the first asker in start order (where a one-lane run has it).
  const auto take_exact = [&](size_t i) {
    own[{lane.record, k}] = i;
    if (order_of(asker) < order_of(asked_by[i])) asked_by[i] = asker;
    note_answer(lane, i);
    return i;
  };
  if (auto it = exact.find({lane.combo, x}); it != exact.end()) {
    ++run.cache_hits;
    return take_exact(it->second);
  }
  const CountCombination& c = spec.combinations[lane.combo];
  const std::string head =
      lane.record == Lane::kNone ? "base design" : fmt::format("start {} eval {}", lane.record + 1, lane.evals);
  auto say_eval = [&, head, best = best_line()](const std::string& what) {
    say(fmt::format("{} ({}/{} in all) {:.0f} s, counts {}/{}/{}: {} | {}", head, done + 1, spec.search.max_evaluations,
                    elapsed(), c.teeth, c.stator_poles, c.fast_poles, what, best));
  };
  std::optional<Evaluation> cached = disk ? disk->find(lane.combo, x) : std::nullopt;
  // Two cores: one thread per analysis while another lane runs, both once it is alone (the
  // figures do not depend on the threads).
  lane.spec->search.analysis_threads = lanes_running > 1 ? 1 : 2;
  lk.unlock();
  say_eval("start");
  Evaluation e = cached ? std::move(*cached) : evaluate_candidate(*lane.spec, lane.combo, x, EvalMode::Search, say_eval);
  lk.lock();
  if (auto it = exact.find({lane.combo, x}); it != exact.end()) return take_exact(it->second);  // another lane, meanwhile
  if (disk && !e.from_cache) disk->add(e);
  if (const Calibration& c = calibration_for(e); !c.none()) assess(spec, c, e);
  run.history.push_back(std::move(e));
  run.history_time.push_back(elapsed());
  asked_by.push_back(asker);
  const size_t i = run.history.size() - 1;
  own[{lane.record, k}] = i;
  exact[{lane.combo, x}] = i;
  if (better(i, run.best)) {
    run.best = i;
    run.time_to_best_s = elapsed();
    if (run.time_to_feasible_s < 0) run.time_to_feasible_s = elapsed();
  }
  note_answer(lane, i);
  if (after) after(run);
  return i;
}

}  // namespace zg::opt::search
