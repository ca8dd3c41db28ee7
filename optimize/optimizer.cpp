#include "optimizer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <random>

#include <fmt/core.h>
#include <nlopt.hpp>

#include "candidate.hpp"

namespace zg::opt {
namespace {
using Clock = std::chrono::steady_clock;

// Stops one start (its share of the budget is used) or the whole run (global budget).
struct StartDone {};

struct Context {
  const SizingSpec& spec;
  const Progress& progress;
  const std::function<void(const SizingRun&)>& after;
  SizingRun& run;
  Clock::time_point t0;
  std::map<std::vector<long long>, size_t> cache;  // rounded point -> history index
  int combo = 0, start_evals = 0, start_cap = 0;
  bool global_stop = false;

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0).count(); }

  // Points closer than 1e-5 of every parameter's range are the same point (integer parameters
  // by their rounded value), so NLopt's repeated calls at one x cost one analysis.
  std::vector<long long> key(const std::vector<double>& x) const {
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
    return fmt::format("best feasible {:.4g} {} (stall {:.0f} N, f_n {:.2f} Hz, m_a {:.3f} kg)", b.objective_value,
                       b.objective_unit, b.stall_hot, b.f_n, b.m_a);
  }

  const Evaluation& eval(const std::vector<double>& x) {
    ++run.nlopt_calls;
    const auto k = key(x);
    if (auto it = cache.find(k); it != cache.end()) {
      ++run.cache_hits;
      return run.history[it->second];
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
    if (start_evals >= start_cap) throw StartDone{};
    ++start_evals;
    const CountCombination& c = spec.combinations[combo];
    auto say = [&](const std::string& what) {
      if (progress)
        progress(fmt::format("eval {}/{} {:.0f} s, counts {}/{}/{}: {} | {}", done + 1, spec.search.max_evaluations, elapsed(),
                             c.teeth, c.stator_poles, c.fast_poles, what, best_line()));
    };
    say("start");
    Evaluation e = evaluate_candidate(spec, combo, x, EvalMode::Search, say);
    run.history.push_back(std::move(e));
    run.history_time.push_back(elapsed());
    const size_t i = run.history.size() - 1;
    cache[k] = i;
    const Evaluation& h = run.history[i];
    if (h.feasible && (!run.best || h.objective < run.history[*run.best].objective)) {
      run.best = i;
      run.time_to_best_s = elapsed();
      if (run.time_to_feasible_s < 0) run.time_to_feasible_s = elapsed();
    }
    if (after) after(run);
    return h;
  }
};

double objective_cb(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only
  auto* ctx = static_cast<Context*>(data);
  try {
    return ctx->eval(std::vector<double>(x, x + n)).objective;
  } catch (const StartDone&) {
    throw nlopt::forced_stop();
  }
}

// Two sides per constraint, g <= 0: (lo - v)/scale and (v - hi)/scale; an infinite side is -1
// (never active); a failed evaluation violates every side by 1.
void constraints_cb(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  (void)grad;
  auto* ctx = static_cast<Context*>(data);
  try {
    const Evaluation& e = ctx->eval(std::vector<double>(x, x + n));
    for (unsigned j = 0; j < m; ++j) {
      const Constraint& c = e.constraints[j / 2];
      const double bound = j % 2 == 0 ? c.lo : c.hi;
      if (!c.known) result[j] = 1;
      else if (!std::isfinite(bound)) result[j] = -1;
      else result[j] = j % 2 == 0 ? (c.lo - c.value) / c.scale : (c.value - c.hi) / c.scale;
    }
  } catch (const StartDone&) {
    throw nlopt::forced_stop();
  }
}

// The base design's point. When the combination changes the number of periods and the common
// length is free, the start keeps the base's active length (periods x L): to first order the
// stall force and the stack masses then stay the base's, and only the pitch-dependent figures
// (k_a, cogging) move.
std::vector<double> base_point(const SizingSpec& s, const CountCombination& c) {
  std::vector<double> v;
  for (const FreeParameter& p : s.parameters) {
    if (p.pitch_fraction) v.push_back(s.base_design.tooth_length / s.base_design.tooth_pitch());
    else v.push_back(node_at(s.base, p.key).as<double>());
    if (p.key == "common_length_mm" && c.periods > 0) v.back() *= static_cast<double>(s.base_design.periods) / c.periods;
  }
  return normalised(s, v);
}

}  // namespace

std::vector<std::vector<double>> latin_hypercube(int points, int dim, unsigned seed) {
  std::mt19937_64 gen(seed);
  const auto uniform = [&] { return static_cast<double>(gen() >> 11) * 0x1.0p-53; };
  std::vector<std::vector<double>> p(points, std::vector<double>(dim));
  for (int j = 0; j < dim; ++j) {
    std::vector<int> perm(points);
    for (int i = 0; i < points; ++i) perm[i] = i;
    for (int i = points - 1; i > 0; --i) std::swap(perm[i], perm[gen() % (i + 1)]);  // Fisher-Yates
    for (int i = 0; i < points; ++i) p[i][j] = (perm[i] + uniform()) / points;
  }
  return p;
}

SizingRun run_sizing(const SizingSpec& spec, const Progress& progress, const std::function<void(const SizingRun&)>& after) {
  SizingRun run;
  Context ctx{spec, progress, after, run, Clock::now(), {}};
  const int dim = static_cast<int>(spec.parameters.size());
  if (spec.combinations.empty()) {
    run.stop_reason = "no count combination";
    run.notes.push_back("no count combination realises the target ratio: " + spec.combinations_note);
    return run;
  }
  std::vector<std::vector<double>> starts{{}};  // [0]: the base point, per combination
  for (auto& p : latin_hypercube(std::max(0, spec.search.starts - 1), dim, spec.search.seed)) starts.push_back(p);
  const int total_starts = static_cast<int>(starts.size() * spec.combinations.size());
  int started = 0;
  for (size_t si = 0; si < starts.size() && !ctx.global_stop; ++si) {
    for (size_t c = 0; c < spec.combinations.size() && !ctx.global_stop; ++c, ++started) {
      // Every remaining start gets an equal share of what is left of the budget (at least the
      // dim + 2 points COBYLA needs to build its first linear model).
      const int left = spec.search.max_evaluations - static_cast<int>(run.history.size());
      ctx.combo = static_cast<int>(c), ctx.start_evals = 0;
      ctx.start_cap = std::max(dim + 2, left / std::max(1, total_starts - started));
      const nlopt::algorithm alg = spec.search.algorithm == "cobyla" ? nlopt::LN_COBYLA : nlopt::AUGLAG;
      nlopt::opt o(alg, dim);
      if (alg == nlopt::AUGLAG) {
        nlopt::opt local(nlopt::LN_BOBYQA, dim);
        local.set_xtol_rel(spec.search.xtol_rel);
        local.set_ftol_rel(spec.search.ftol_rel);
        o.set_local_optimizer(local);
      }
      o.set_lower_bounds(std::vector<double>(dim, 0.0));
      o.set_upper_bounds(std::vector<double>(dim, 1.0));
      o.set_min_objective(objective_cb, &ctx);
      const unsigned m = 2 * static_cast<unsigned>(constraint_count(spec));
      o.add_inequality_mconstraint(constraints_cb, &ctx, std::vector<double>(m, 1e-4));
      o.set_xtol_rel(spec.search.xtol_rel);
      o.set_ftol_rel(spec.search.ftol_rel);
      o.set_initial_step(std::vector<double>(dim, spec.search.initial_step));
      std::vector<double> x = si == 0 ? base_point(spec, spec.combinations[c]) : starts[si];
      double f = 0;
      ++run.starts_run;
      try {
        o.optimize(x, f);
      } catch (const nlopt::forced_stop&) {
      } catch (const std::exception& ex) {
        run.notes.push_back(fmt::format("start {} of counts {}/{}: NLopt stopped: {}", si + 1, spec.combinations[c].teeth,
                                        spec.combinations[c].stator_poles, ex.what()));
      }
    }
  }
  if (run.stop_reason.empty()) run.stop_reason = "every start converged (tolerances) or used its share of the budget";
  for (size_t i = 0; i < run.history.size(); ++i) {
    const auto& a = run.history[i];
    const auto& b = run.history[run.least_violating];
    if ((a.ok && !b.ok) || (a.ok == b.ok && a.max_violation < b.max_violation)) run.least_violating = i;
  }
  if (run.best && spec.search.confirm) {
    if (progress) progress("confirming the winner (full analysis)");
    const Evaluation& b = run.history[*run.best];
    run.confirmed = evaluate_candidate(spec, b.combo, b.x, EvalMode::Confirm, [&](const std::string& s) {
      if (progress) progress("confirm: " + s);
    });
    if (run.confirmed->ok && spec.search.confirm_scope == "device" && !run.confirmed->figures.device_done)
      run.notes.push_back("confirmation asked for the device scope but analyze_gear gave the cell's figures only");
    if (run.confirmed->ok && run.confirmed->figures.device_done)
      run.notes.push_back("confirmation: the stall force is the full device's (open boundary, real stack ends); every "
                          "other figure is the periodic cell's (analyze_gear computes only the stall force on the device)");
  }
  run.time_s = ctx.elapsed();
  return run;
}

}  // namespace zg::opt
