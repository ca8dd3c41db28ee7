#include "optimizer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <atomic>
#include <map>
#include <mutex>
#include <numeric>
#include <random>
#include <thread>

#include <fmt/core.h>
#include <nlopt.hpp>

#include "candidate.hpp"
#include "feasibility_restoration.hpp"
#include "search_context.hpp"
#include "tolerance.hpp"

namespace zg::opt {
namespace {
using search::Clock;
using search::Context;
using search::Lane;
using search::kRestorationReserve;
using search::restore_feasibility;
using search::StartDone;

// NLopt sees every bound 1e-5 (normalised) tighter than the spec's and may end within 1e-6
// of it: a converged point then passes the strict check (violation exactly 0) that decides
// feasibility. With NLopt's former 1e-4 alone, COBYLA ended on the stall bound 1.2e-5 short
// of it (the known-optimum test) and the best feasible point was an earlier one 4 % inside.
constexpr double kAimInside = 1e-5;
constexpr double kConfirmReserve = 0.15;  // of the evaluation budget, for the rounds after a failed confirmation
constexpr double kConstraintTolerance = 1e-6;

struct Call {
  Context* ctx;
  Lane* lane;
};

double objective_cb(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only
  auto* c = static_cast<Call*>(data);
  try {
    const size_t i = c->ctx->eval(*c->lane, std::vector<double>(x, x + n));
    std::lock_guard<std::mutex> lk(c->ctx->m);
    return c->ctx->run.history[i].objective;
  } catch (const StartDone&) {
    throw nlopt::forced_stop();
  }
}

// Two sides per constraint, g <= 0: (lo - v)/scale and (v - hi)/scale; an infinite side is -1
// (never active); a failed evaluation violates every side by 1.
void constraints_cb(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  (void)grad;
  auto* call = static_cast<Call*>(data);
  try {
    const size_t i = call->ctx->eval(*call->lane, std::vector<double>(x, x + n));
    std::lock_guard<std::mutex> lk(call->ctx->m);
    const Evaluation& e = call->ctx->run.history[i];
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

// One NLopt run from x0 for combination `combo` with at most `cap` new evaluations, recorded
// in run.starts[record] (added by the caller, before any lane runs).
void run_start(Context& ctx, size_t record, int cap, SizingSpec& lane_spec) {
  const SizingSpec& spec = ctx.spec;
  SizingRun& run = ctx.run;
  const int dim = static_cast<int>(spec.parameters.size());
  std::vector<double> x0;
  Lane lane;
  {
    std::lock_guard<std::mutex> lk(ctx.m);
    x0 = run.starts[record].x0;
    // NLopt's share keeps a few evaluations back for the restoration after it (when the share
    // still leaves NLopt the dim + 2 points its first model needs).
    const int nlopt_cap = cap - kRestorationReserve >= dim + 2 ? cap - kRestorationReserve : cap;
    lane.record = record, lane.combo = run.starts[record].combo, lane.cap = nlopt_cap, lane.spec = &lane_spec;
    ++run.starts_run;
  }
  Call call{&ctx, &lane};
  nlopt::algorithm alg = nlopt::AUGLAG;
  switch (spec.search.algorithm) {
    case SearchAlgorithm::Cobyla: alg = nlopt::LN_COBYLA; break;
    case SearchAlgorithm::Isres: alg = nlopt::GN_ISRES; break;
    case SearchAlgorithm::Direct: alg = nlopt::GN_ORIG_DIRECT_L; break;
    case SearchAlgorithm::AuglagBobyqa: alg = nlopt::AUGLAG; break;
  }
  nlopt::opt o(alg, dim);
  if (alg == nlopt::GN_ISRES) nlopt::srand(spec.search.seed);  // NLopt's generator is global: one lane (run_sizing)
  if (alg == nlopt::AUGLAG) {
    nlopt::opt local(nlopt::LN_BOBYQA, dim);
    local.set_xtol_rel(spec.search.xtol_rel);
    local.set_ftol_rel(spec.search.ftol_rel);
    o.set_local_optimizer(local);
  }
  o.set_lower_bounds(std::vector<double>(dim, 0.0));
  o.set_upper_bounds(std::vector<double>(dim, 1.0));
  o.set_min_objective(objective_cb, &call);
  const unsigned m = 2 * static_cast<unsigned>(constraint_count(spec));
  o.add_inequality_mconstraint(constraints_cb, &call, std::vector<double>(m, kConstraintTolerance));
  o.set_xtol_rel(spec.search.xtol_rel);
  o.set_ftol_rel(spec.search.ftol_rel);
  o.set_initial_step(std::vector<double>(dim, spec.search.initial_step));
  double f = 0;
  std::string stop, note;
  try {
    const nlopt::result r = o.optimize(x0, f);
    stop = r == nlopt::XTOL_REACHED   ? "converged (xtol_rel)"
           : r == nlopt::FTOL_REACHED ? "converged (ftol_rel)"
                                      : "NLopt finished (result " + std::to_string(static_cast<int>(r)) + ")";
  } catch (const nlopt::forced_stop&) {
  } catch (const std::exception& ex) {
    stop = std::string("NLopt stopped: ") + ex.what();
    note = fmt::format("start {} of counts {}/{}: NLopt stopped: {}", record + 1, spec.combinations[lane.combo].teeth,
                       spec.combinations[lane.combo].stator_poles, ex.what());
  }
  {
    std::lock_guard<std::mutex> lk(ctx.m);
    StartRecord& st = run.starts[record];
    if (!stop.empty()) st.stop = stop;
    else if (st.stop.empty()) st.stop = run.stop_reason.empty() ? "stopped" : run.stop_reason;
    if (!note.empty()) run.notes.push_back(note);
  }
  // The start's end made feasible by construction (feasibility_restoration.hpp), with what is
  // left of its share.
  lane.cap = cap;
  if (const int k = restore_feasibility(ctx, lane, std::min(lane.cap - lane.evals, 2 * kRestorationReserve)); k > 0) {
    std::lock_guard<std::mutex> lk(ctx.m);
    run.starts[record].stop += fmt::format("; then {} evaluation{} bracketing the bound between its best feasible and "
                                           "best nearly feasible points (feasibility restoration)",
                                           k, k == 1 ? "" : "s");
  }
}

// The history in the order a one-lane run would have it: by the start that asked for each
// analysis (the base calibration's first), then by its order within that start.
void put_in_start_order(Context& ctx) {
  SizingRun& run = ctx.run;
  const size_t n = run.history.size();
  auto rank = [&](size_t i) { return Context::order_of(ctx.asked_by[i]); };
  std::vector<size_t> order(n);  // order[new] = old
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return rank(a) < rank(b); });
  std::vector<size_t> where(n);  // where[old] = new
  for (size_t k = 0; k < n; ++k) where[order[k]] = k;
  std::vector<Evaluation> h;
  std::vector<double> t;
  std::vector<std::pair<size_t, int>> by;
  for (size_t k : order) h.push_back(std::move(run.history[k])), t.push_back(run.history_time[k]), by.push_back(ctx.asked_by[k]);
  run.history = std::move(h), run.history_time = std::move(t), ctx.asked_by = std::move(by);
  for (auto& [key, i] : ctx.own) i = where[i];
  for (auto& [key, i] : ctx.exact) i = where[i];
  for (StartRecord& st : run.starts)
    if (st.best) st.best = where[*st.best];
  run.best.reset();  // the first of equals in the new order, as a one-lane run picks
  for (size_t i = 0; i < n; ++i)
    if (ctx.better(i, run.best)) run.best = i;
}

// The first round's NLopt runs on `lanes` threads, each taking the next start in order. Each
// run's path depends only on its own start and on the analyses (deterministic), so the result
// does not depend on the lanes; the history is put back in start order afterwards (a point two
// runs reach is analysed once, by whichever got there first).
void run_starts(Context& ctx, const std::vector<size_t>& records, int cap, int lanes) {
  lanes = std::max(1, std::min<int>(lanes, static_cast<int>(records.size())));
  std::vector<SizingSpec> specs(lanes, ctx.spec);
  for (SizingSpec& s : specs) s.base = YAML::Clone(ctx.spec.base);
  ctx.lanes_running = lanes;
  std::atomic<size_t> next{0};
  auto work = [&](int l) {
    for (size_t j; (j = next++) < records.size();) {
      {
        std::lock_guard<std::mutex> lk(ctx.m);
        if (ctx.global_stop) break;
      }
      run_start(ctx, records[j], cap, specs[l]);
    }
    std::lock_guard<std::mutex> lk(ctx.m);
    --ctx.lanes_running;
  };
  std::vector<std::thread> threads;
  for (int l = 1; l < lanes; ++l) threads.emplace_back(work, l);
  work(0);
  for (std::thread& t : threads) t.join();
  if (lanes > 1) put_in_start_order(ctx);
}

// Re-assesses every evaluation under the calibrations measured so far (each under the one
// measured nearest to it, Context::calibration_for) and picks the best again; `cal`, the
// newest, is what a calibration without a place falls back to.
void recalibrate(Context& ctx, const Calibration& cal) {
  ctx.calibration = cal;
  SizingRun& run = ctx.run;
  run.best.reset();
  for (size_t i = 0; i < run.history.size(); ++i) {
    if (run.history[i].ok) assess(ctx.spec, ctx.calibration_for(run.history[i]), run.history[i]);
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

// A demagnetisation margin constrained on a search mesh other than the confirmation's: the
// margin (the worst 0.5 % of a magnet, at its corners) moves by tens of kA/m between meshes,
// so the search is calibrated at the base even on the cell's scope.
bool demag_margin_meshes_differ(const SizingSpec& spec) {
  if (!spec.demag_min_margin) return false;
  // The confirmation's mesh as evaluate_document picks it: the spec's, else the base design's.
  return spec.search.confirm_mesh.value_or(spec.base_design.mesh_quality) != spec.search.mesh;
}

// The base design analysed both ways (its search evaluation, then the full analysis): the
// ratios of the full analysis's stall force and f_n to the search's calibrate the search. An
// earlier run's calibration (the cache) is taken as it is.
void calibrate_at_base(Context& ctx) {
  const SizingSpec& spec = ctx.spec;
  SizingRun& run = ctx.run;
  const std::vector<double> xb = base_point(spec, spec.combinations[0]);
  SizingSpec lane_spec = spec;
  Lane lane;
  lane.cap = 1, lane.spec = &lane_spec;
  const Evaluation& w = run.history[ctx.eval(lane, xb)];
  if (ctx.disk && ctx.disk->base_calibration()) {
    run.calibrations.push_back(*ctx.disk->base_calibration());
    run.calibrations.back().stall_quantile = ctx.calibration.stall_quantile;
    run.calibrations.back().x = xb, run.calibrations.back().combo = 0;  // measured at the base
    recalibrate(ctx, run.calibrations.back());
    return;
  }
  if (ctx.progress) ctx.progress("calibrating the search at the base design (full analysis)");
  Evaluation cf = evaluate_candidate(spec, 0, xb, EvalMode::Calibrate, [&](const std::string& m) {
    if (ctx.progress) ctx.progress("calibration: " + m);
  });
  if (!cf.ok || !w.ok) {
    run.notes.push_back("the base design's calibration failed (" + (cf.ok ? w.reason : cf.reason) + "): the search is uncalibrated");
    return;
  }
  Calibration q;
  q.stall_quantile = ctx.calibration.stall_quantile;
  const Calibration cal = measured_calibration(
      spec, w, cf, q,
      fmt::format("the base design: {} ({} mesh) vs the search's cell ({} mesh)", cf.figures.scope,
                  spec.search.confirm_mesh ? gear::to_string(*spec.search.confirm_mesh) : "its own",
                  gear::to_string(spec.search.mesh)));
  run.calibrations.push_back(cal);
  run.base_analysis = std::move(cf);
  recalibrate(ctx, cal);
  if (ctx.disk) ctx.disk->add_base_calibration(cal);
}

}  // namespace

SizingRun run_sizing(const SizingSpec& spec, const Progress& progress, const std::function<void(const SizingRun&)>& after,
                     const RunFrom& from, SizingCache* cache, const RankSlice* slice) {
  SizingRun run;
  Context ctx{spec, progress, after, run, Clock::now(), {}, {}, false, {}, cache, {}, {}, {}};
  if (cache && !cache->note().empty()) run.notes.push_back(cache->note());
  const int dim = static_cast<int>(spec.parameters.size());
  if (spec.combinations.empty()) {
    run.stop_reason = "no count combination";
    run.notes.push_back("no count combination realises the target ratio: " + spec.combinations_note);
    return run;
  }
  // A global algorithm (ISRES, DIRECT) covers the box itself: one run per combination (given
  // the base point, which DIRECT ignores).
  const bool global = is_global(spec.search.algorithm);
  std::vector<std::vector<double>> starts{{}};  // [0]: the base point, per combination
  if (!global)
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
  const bool worker = slice && slice->rank > 0;  // takes rank 0's calibration
  if (spec.stall_quantile > 0 && !from.calibration && !worker) quantile_factor(ctx);
  if (from.calibration) {
    run.calibrations.push_back(*from.calibration);
    recalibrate(ctx, *from.calibration);
  } else if (spec.search.confirm && spec.search.calibrate_at_base && !worker &&
             (spec.search.confirm_scope == gear::Scope::Device || spec.f_n_device || demag_margin_meshes_differ(spec))) {
    calibrate_at_base(ctx);
  }
  if (slice) {
    const Calibration shared = slice->share_calibration(ctx.calibration);
    if (worker && !shared.none()) {
      run.calibrations.push_back(shared);
      recalibrate(ctx, shared);
    }
  }
  std::vector<size_t> records;  // round 0: every start of every combination, in a fixed order
  for (size_t si = 0; si < starts.size(); ++si)
    for (size_t c = 0; c < spec.combinations.size(); ++c) {
      const bool base = si == 0;
      std::vector<double> x0 = !base ? starts[si]
                               : from.x0 && from.combo == static_cast<int>(c) ? *from.x0
                                                                              : base_point(spec, spec.combinations[c]);
      run.starts.push_back({0, static_cast<int>(si), static_cast<int>(c), x0, 0, std::nullopt, ""});
      records.push_back(run.starts.size() - 1);
    }
  if (slice) {  // this rank's starts only, then the caches carry them to rank 0's whole run
    std::vector<size_t> mine;
    for (size_t j = 0; j < records.size(); ++j)
      if (static_cast<int>(j % static_cast<size_t>(slice->ranks)) == slice->rank) mine.push_back(records[j]);
    run_starts(ctx, mine, share, spec.search.algorithm == SearchAlgorithm::Isres ? 1 : spec.search.parallel_starts);
    run.stop_reason = fmt::format("rank {} of {}: its {} start(s) of the first round", slice->rank, slice->ranks, mine.size());
    run.time_s = ctx.elapsed();
    return run;
  }
  run_starts(ctx, records, share, spec.search.algorithm == SearchAlgorithm::Isres ? 1 : spec.search.parallel_starts);
  // Confirmation rounds: a winner that fails its confirmation calibrates the search's figures
  // (stall force, f_n and the demagnetisation margin, which the confirmation computes
  // differently) and the search goes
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
    // The quantile factor carries over.
    const Calibration cal = with_headroom(
        run.calibrations,
        measured_calibration(spec, w, cf, ctx.calibration,
                             fmt::format("confirmation {} ({}, {} mesh) vs the search's figures at the same design",
                                         run.confirmations.size(), cf.figures.scope,
                                         spec.search.confirm_mesh ? gear::to_string(*spec.search.confirm_mesh) : "base")));
    run.calibrations.push_back(cal);
    const std::vector<double> x0 = w.x;
    const int combo = w.combo;
    recalibrate(ctx, cal);
    ctx.global_stop = false;
    run.starts.push_back({round, 0, combo, x0, 0, std::nullopt, ""});
    SizingSpec lane_spec = spec;
    run_start(ctx, run.starts.size() - 1, left, lane_spec);
    if (!run.best) break;
    bool seen = false;
    for (const Evaluation& c : run.confirmations) seen = seen || (c.x == run.history[*run.best].x && c.combo == run.history[*run.best].combo);
    if (seen) {
      run.notes.push_back("the calibrated search returned a design already confirmed infeasible: what fails is not "
                          "covered by the calibration (stall force, f_n, demagnetisation margin)");
      break;
    }
  }
  if (run.stop_reason.empty()) run.stop_reason = "every start converged (tolerances) or used its share of the budget";
  for (size_t i = 0; i < run.history.size(); ++i) {
    const auto& a = run.history[i];
    const auto& b = run.history[run.least_violating];
    if ((a.ok && !b.ok) || (a.ok == b.ok && a.max_violation < b.max_violation)) run.least_violating = i;
  }
  if (run.confirmed && run.confirmed->ok && spec.search.confirm_scope == gear::Scope::Device && !run.confirmed->figures.device_done)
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
