#include "optimizer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <random>

#include <fmt/core.h>
#include <nlopt.hpp>

#include "candidate.hpp"
#include "tolerance.hpp"

namespace zg::opt {
namespace {
using Clock = std::chrono::steady_clock;

// Stops one start (its share of the budget is used) or the whole run (global budget).
struct StartDone {};

// NLopt sees every bound 1e-5 (normalised) tighter than the spec's and may end within 1e-6
// of it: a converged point then passes the strict check (violation exactly 0) that decides
// feasibility. With NLopt's former 1e-4 alone, COBYLA ended on the stall bound 1.2e-5 short
// of it (the known-optimum test) and the best feasible point was an earlier one 4 % inside.
constexpr double kAimInside = 1e-5;
constexpr double kConfirmReserve = 0.15;  // of the evaluation budget, for the rounds after a failed confirmation
constexpr double kConstraintTolerance = 1e-6;

struct Context {
  const SizingSpec& spec;
  const Progress& progress;
  const std::function<void(const SizingRun&)>& after;
  SizingRun& run;
  Clock::time_point t0;
  std::map<std::vector<long long>, size_t> cache;  // rounded point -> history index
  int combo = 0, start_evals = 0, start_cap = 0;
  bool global_stop = false;
  Calibration calibration;          // applied to every evaluation's constraints
  SizingCache* disk = nullptr;      // an earlier run's analyses, and where this run's go
  StartRecord* start = nullptr;     // the NLopt run asking

  bool better(size_t a, const std::optional<size_t>& b) const {
    const Evaluation& e = run.history[a];
    return e.feasible && (!b || e.objective < run.history[*b].objective);
  }
  void note_answer(size_t i) {
    if (start && better(i, start->best)) start->best = i;
  }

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
    return fmt::format("best feasible {:.4g} {} (stall {:.0f} N, f_n {:.2f} Hz{}, m_a {:.3f} kg)", b.objective_value,
                       b.objective_unit, b.stall_hot * b.calibration.stall, b.f_n * b.calibration.f_n,
                       b.calibration.none() ? "" : ", calibrated", b.m_a);
  }

  const Evaluation& eval(const std::vector<double>& x) {
    ++run.nlopt_calls;
    const auto k = key(x);
    if (auto it = cache.find(k); it != cache.end()) {
      ++run.cache_hits;
      note_answer(it->second);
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
    if (start_evals >= start_cap) {
      if (start) start->stop = "its share of the evaluation budget used";
      throw StartDone{};
    }
    ++start_evals;
    if (start) ++start->evaluations;
    const CountCombination& c = spec.combinations[combo];
    auto say = [&](const std::string& what) {
      if (progress)
        progress(fmt::format("eval {}/{} {:.0f} s, counts {}/{}/{}: {} | {}", done + 1, spec.search.max_evaluations, elapsed(),
                             c.teeth, c.stator_poles, c.fast_poles, what, best_line()));
    };
    say("start");
    std::optional<Evaluation> cached = disk ? disk->find(combo, x) : std::nullopt;
    Evaluation e = cached ? std::move(*cached) : evaluate_candidate(spec, combo, x, EvalMode::Search, say);
    if (disk && !e.from_cache) disk->add(e);
    if (!calibration.none()) assess(spec, calibration, e);
    run.history.push_back(std::move(e));
    run.history_time.push_back(elapsed());
    const size_t i = run.history.size() - 1;
    cache[k] = i;
    const Evaluation& h = run.history[i];
    if (better(i, run.best)) {
      run.best = i;
      run.time_to_best_s = elapsed();
      if (run.time_to_feasible_s < 0) run.time_to_feasible_s = elapsed();
    }
    note_answer(i);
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
      else result[j] = (j % 2 == 0 ? (c.lo - c.value) / c.scale : (c.value - c.hi) / c.scale) + kAimInside;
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

namespace {

// One NLopt run from x0 for combination `combo` with at most `cap` new evaluations.
void run_start(Context& ctx, int round, int start, int combo, std::vector<double> x0, int cap) {
  const SizingSpec& spec = ctx.spec;
  SizingRun& run = ctx.run;
  const int dim = static_cast<int>(spec.parameters.size());
  run.starts.push_back({round, start, combo, x0, 0, std::nullopt, ""});
  ctx.start = &run.starts.back();
  ctx.combo = combo, ctx.start_evals = 0, ctx.start_cap = cap;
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
  o.add_inequality_mconstraint(constraints_cb, &ctx, std::vector<double>(m, kConstraintTolerance));
  o.set_xtol_rel(spec.search.xtol_rel);
  o.set_ftol_rel(spec.search.ftol_rel);
  o.set_initial_step(std::vector<double>(dim, spec.search.initial_step));
  double f = 0;
  ++run.starts_run;
  try {
    const nlopt::result r = o.optimize(x0, f);
    ctx.start->stop = r == nlopt::XTOL_REACHED   ? "converged (xtol_rel)"
                      : r == nlopt::FTOL_REACHED ? "converged (ftol_rel)"
                                                 : "NLopt finished (result " + std::to_string(static_cast<int>(r)) + ")";
  } catch (const nlopt::forced_stop&) {
    if (ctx.start->stop.empty()) ctx.start->stop = run.stop_reason.empty() ? "stopped" : run.stop_reason;
  } catch (const std::exception& ex) {
    ctx.start->stop = std::string("NLopt stopped: ") + ex.what();
    run.notes.push_back(fmt::format("start {} of counts {}/{}: NLopt stopped: {}", start + 1, spec.combinations[combo].teeth,
                                    spec.combinations[combo].stator_poles, ex.what()));
  }
  ctx.start = nullptr;
}

// Re-assesses every evaluation under a new calibration and picks the best again.
void recalibrate(Context& ctx, const Calibration& cal) {
  ctx.calibration = cal;
  SizingRun& run = ctx.run;
  run.best.reset();
  for (size_t i = 0; i < run.history.size(); ++i) {
    if (run.history[i].ok) assess(ctx.spec, cal, run.history[i]);
    if (ctx.better(i, run.best)) run.best = i;
  }
}

void confirm(Context& ctx) {
  SizingRun& run = ctx.run;
  const Evaluation& b = run.history[*run.best];
  if (ctx.progress) ctx.progress(fmt::format("confirming the winner (full analysis, {} of at most {})",
                                             run.confirmations.size() + 1, ctx.spec.search.confirm_rounds));
  Evaluation c = evaluate_candidate(ctx.spec, b.combo, b.x, EvalMode::Confirm, [&](const std::string& s) {
    if (ctx.progress) ctx.progress("confirm: " + s);
  });
  if (ctx.calibration.stall_quantile != 1 && c.ok) {  // the confirmation's force at the same quantile
    Calibration q;
    q.stall_quantile = ctx.calibration.stall_quantile;
    assess(ctx.spec, q, c);
  }
  run.confirmations.push_back(c);
  run.confirmed = std::move(c);
}

// The standard normal's q-quantile (bisection on the normal distribution function).
double normal_quantile(double q) {
  double lo = -10, hi = 10;
  for (int i = 0; i < 100; ++i) {
    const double m = 0.5 * (lo + hi);
    (0.5 * std::erfc(-m / std::sqrt(2.0)) < q ? lo : hi) = m;
  }
  return 0.5 * (lo + hi);
}

// Feasibility at a quantile: the stall force's first-order spread under the spec's tolerances
// at the base design (one search-engine analysis per tolerance), held as a fraction of the
// force for every candidate.
void quantile_factor(Context& ctx) {
  const SizingSpec& spec = ctx.spec;
  if (ctx.progress) ctx.progress("the stall force's tolerance spread at the base design");
  const ToleranceSpread t = tolerance_spread(spec, spec.base, spec.base_file, 0, 1, ctx.progress);
  const ToleranceFigure& F = t.figures.at(0);
  const double sigma = F.nominal > 0 ? F.linear_std / F.nominal : 0, z = normal_quantile(spec.stall_quantile);
  ctx.calibration.stall_quantile = 1 - z * sigma;
  ctx.run.notes.push_back(fmt::format(
      "stall force required of {:.0f} % of the units built: the nominal force x {:.4f} (1 - {:.3f} x {:.3f} %, the "
      "first-order spread of the spec's {} tolerances at the base design, held as a fraction for every candidate)",
      100 * spec.stall_quantile, ctx.calibration.stall_quantile, z, 100 * sigma, t.items.size()));
}

// The base design analysed both ways (its search evaluation, then the full analysis): the
// ratios of the full analysis's stall force and f_n to the search's calibrate the search. An
// earlier run's calibration (the cache) is taken as it is.
void calibrate_at_base(Context& ctx) {
  const SizingSpec& spec = ctx.spec;
  SizingRun& run = ctx.run;
  const std::vector<double> xb = base_point(spec, spec.combinations[0]);
  ctx.combo = 0, ctx.start_cap = 1, ctx.start_evals = 0;
  const Evaluation& w = ctx.eval(xb);
  if (ctx.disk && ctx.disk->base_calibration()) {
    run.calibrations.push_back(*ctx.disk->base_calibration());
    run.calibrations.back().stall_quantile = ctx.calibration.stall_quantile;
    recalibrate(ctx, run.calibrations.back());
    return;
  }
  if (ctx.progress) ctx.progress("calibrating the search at the base design (full analysis)");
  Evaluation cf = evaluate_candidate(spec, 0, xb, EvalMode::Confirm, [&](const std::string& m) {
    if (ctx.progress) ctx.progress("calibration: " + m);
  });
  if (!cf.ok || !w.ok) {
    run.notes.push_back("the base design's calibration failed (" + (cf.ok ? w.reason : cf.reason) + "): the search is uncalibrated");
    return;
  }
  Calibration cal;
  cal.stall_quantile = ctx.calibration.stall_quantile;
  if (w.stall_hot > 0 && cf.stall_hot > 0) cal.stall = cf.stall_hot / w.stall_hot;
  if (w.f_n > 0 && cf.f_n > 0) cal.f_n = cf.f_n / w.f_n;
  cal.basis = fmt::format("the base design: {} ({} mesh) vs the search's cell ({} mesh)", cf.figures.scope,
                          spec.search.confirm_mesh.empty() ? "its own" : spec.search.confirm_mesh, spec.search.mesh);
  run.calibrations.push_back(cal);
  run.base_analysis = std::move(cf);
  recalibrate(ctx, cal);
  if (ctx.disk) ctx.disk->add_base_calibration(cal);
}

}  // namespace

SizingRun run_sizing(const SizingSpec& spec, const Progress& progress, const std::function<void(const SizingRun&)>& after,
                     const RunFrom& from, SizingCache* cache) {
  SizingRun run;
  Context ctx{spec, progress, after, run, Clock::now(), {}, 0, 0, 0, false, {}, cache, nullptr};
  if (cache && !cache->note().empty()) run.notes.push_back(cache->note());
  // ctx.start points at the running start's record; records are added only between starts.
  const int dim = static_cast<int>(spec.parameters.size());
  if (spec.combinations.empty()) {
    run.stop_reason = "no count combination";
    run.notes.push_back("no count combination realises the target ratio: " + spec.combinations_note);
    return run;
  }
  std::vector<std::vector<double>> starts{{}};  // [0]: the base point, per combination
  for (auto& p : latin_hypercube(std::max(0, spec.search.starts - 1), dim, spec.search.seed)) starts.push_back(p);
  const int total_starts = static_cast<int>(starts.size() * spec.combinations.size());
  // Round 0: every start gets an equal share of the budget, fixed before the first (at least
  // the dim + 2 points COBYLA needs to build its first linear model), so that what a start
  // does does not depend on how much the starts before it used.
  // A share of the budget is kept for the searches after failed confirmations (measured on
  // the prototype: the base's calibration was 0.11 % off at the winner, whose confirmation
  // failed with nothing left to search on).
  const bool rounds = spec.search.confirm && spec.search.confirm_rounds > 1 && !from.calibration;
  const int pool = static_cast<int>(spec.search.max_evaluations * (rounds ? 1 - kConfirmReserve : 1.0));
  const int share = std::max(dim + 2, pool / std::max(1, total_starts));
  // The confirmation computes the stall force (and f_n when the spec says) on the full device,
  // the search on the periodic cell: the base design, analysed both ways before the search,
  // calibrates the search's figures (the stacks' ends move the prototype's stall force by ~5 %,
  // so an uncalibrated search would aim at the wrong force). Re-checked by every confirmation.
  if (spec.stall_quantile > 0 && !from.calibration) quantile_factor(ctx);
  if (from.calibration) {
    run.calibrations.push_back(*from.calibration);
    recalibrate(ctx, *from.calibration);
  } else if (spec.search.confirm && spec.search.calibrate_at_base &&
             (spec.search.confirm_scope == "device" || spec.f_n_device)) {
    calibrate_at_base(ctx);
  }
  for (size_t si = 0; si < starts.size() && !ctx.global_stop; ++si)
    for (size_t c = 0; c < spec.combinations.size() && !ctx.global_stop; ++c)
      run_start(ctx, 0, static_cast<int>(si), static_cast<int>(c),
                si == 0 ? (from.x0 && from.combo == static_cast<int>(c) ? *from.x0 : base_point(spec, spec.combinations[c]))
                        : starts[si],
                share);
  // Confirmation rounds: a winner that fails its confirmation calibrates the search's figures
  // (stall force and f_n, the two the confirmation computes differently) and the search goes
  // on from it with what is left of the budget.
  for (int round = 1; run.best && spec.search.confirm && round <= spec.search.confirm_rounds; ++round) {
    confirm(ctx);
    const Evaluation& cf = *run.confirmed;
    if (cf.feasible || !cf.ok || round >= spec.search.confirm_rounds) break;
    const int left = spec.search.max_evaluations - static_cast<int>(run.history.size());
    if (left <= 0 || ctx.elapsed() >= spec.search.max_time_s) {
      run.notes.push_back("the winner failed its confirmation and no budget is left to search on with a calibration");
      break;
    }
    const Evaluation& w = run.history[*run.best];
    Calibration cal = ctx.calibration;  // the quantile factor carries over
    if (w.stall_hot > 0 && cf.stall_hot > 0) cal.stall = cf.stall_hot / w.stall_hot;
    if (w.f_n > 0 && cf.f_n > 0) cal.f_n = cf.f_n / w.f_n;
    cal.basis = fmt::format("confirmation {} ({}, {} mesh) vs the search's figures at the same design",
                            run.confirmations.size(), cf.figures.scope, spec.search.confirm_mesh.empty() ? "base" : spec.search.confirm_mesh);
    run.calibrations.push_back(cal);
    const std::vector<double> x0 = w.x;
    const int combo = w.combo;
    recalibrate(ctx, cal);
    ctx.global_stop = false;
    run_start(ctx, round, 0, combo, x0, left);
    if (!run.best) break;
    bool seen = false;
    for (const Evaluation& c : run.confirmations) seen = seen || (c.x == run.history[*run.best].x && c.combo == run.history[*run.best].combo);
    if (seen) {
      run.notes.push_back("the calibrated search returned a design already confirmed infeasible: what fails is not "
                          "covered by the calibration (stall force and f_n)");
      break;
    }
  }
  if (run.stop_reason.empty()) run.stop_reason = "every start converged (tolerances) or used its share of the budget";
  for (size_t i = 0; i < run.history.size(); ++i) {
    const auto& a = run.history[i];
    const auto& b = run.history[run.least_violating];
    if ((a.ok && !b.ok) || (a.ok == b.ok && a.max_violation < b.max_violation)) run.least_violating = i;
  }
  if (run.confirmed && run.confirmed->ok && spec.search.confirm_scope == "device" && !run.confirmed->figures.device_done)
    run.notes.push_back("confirmation asked for the device scope but analyze_gear gave the cell's figures only");
  if (run.confirmed && run.confirmed->ok && run.confirmed->figures.device_done)
    run.notes.push_back(std::string("confirmation: the stall force is the full device's (the paper's static test, the "
                                    "input sliding in a periodic box); ") +
                        (spec.f_n_device ? "f_n is the device's (k_a effective with the stacks' ends)"
                                         : "f_n is the periodic cell's (targets.natural_frequency_Hz.scope: cell)"));
  run.time_s = ctx.elapsed();
  return run;
}

}  // namespace zg::opt
