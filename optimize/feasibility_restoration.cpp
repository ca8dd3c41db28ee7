#include "feasibility_restoration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace zg::opt::search {
namespace {

// A point at most this far (normalised, the worst constraint side) outside the bounds, and
// better than the best feasible one, is worth restoring towards.
constexpr double kNearlyFeasible = 1e-2;
// The restoration aims this far inside the bound (as NLopt's constraints do: optimizer.cpp).
constexpr double kAimInside = 1e-5;
// Points closer than this (normalised, any parameter) are one point to the caches.
constexpr double kResolution = 1e-5;

// The worst constraint side, signed: <= 0 feasible, its value the normalised violation.
double worst_side(const Evaluation& e) {
  if (!e.ok) return 1;
  double g = -std::numeric_limits<double>::infinity();
  for (const Constraint& c : e.constraints) g = std::max(g, -c.slack());
  return g;
}

}  // namespace

int restore_feasibility(Context& ctx, Lane& lane, int evaluations) {
  if (lane.record == Lane::kNone || evaluations <= 0) return 0;
  std::vector<double> xf, xc;
  double gf = 0, gc = 0;
  {
    std::lock_guard<std::mutex> lk(ctx.m);
    const std::vector<Evaluation>& h = ctx.run.history;
    const std::optional<size_t> f = ctx.run.starts[lane.record].best;
    if (!f) return 0;
    std::optional<size_t> c;  // the start's best nearly feasible point, better than f
    for (const auto& [key, i] : ctx.own) {
      if (key.first != lane.record) continue;
      const Evaluation& e = h[i];
      if (e.ok && !e.feasible && e.max_violation <= kNearlyFeasible && e.objective < h[*f].objective &&
          (!c || e.objective < h[*c].objective))
        c = i;
    }
    if (!c) return 0;
    xf = h[*f].x, xc = h[*c].x, gf = worst_side(h[*f]), gc = worst_side(h[*c]);
  }
  int asked = 0;
  try {
    bracket_bound(
        [&](const std::vector<double>& x) {
          const size_t i = ctx.eval(lane, x);
          ++asked;
          std::lock_guard<std::mutex> lk(ctx.m);
          return worst_side(ctx.run.history[i]);
        },
        xf, xc, gf, gc, evaluations);
  } catch (const StartDone&) {
  }
  return asked;
}

BoundBracket bracket_bound(const std::function<double(const std::vector<double>&)>& g, const std::vector<double>& xf,
                           const std::vector<double>& xc, double gf, double gc, int evaluations) {
  double span = 0;
  for (size_t j = 0; j < xf.size(); ++j) span = std::max(span, std::abs(xc[j] - xf[j]));
  const auto at = [&](double t) {
    std::vector<double> x(xf.size());
    for (size_t j = 0; j < x.size(); ++j) x[j] = std::clamp(xf[j] + t * (xc[j] - xf[j]), 0.0, 1.0);
    return x;
  };
  BoundBracket r;
  r.t = 0, r.g = gf, r.x = xf;
  // Feasible at tl, not at th; gl, gh the secant's values (Illinois halves the one kept twice).
  double tl = 0, th = 1, gl = gf, gh = gc;
  int kept = 0;  // +1: the feasible end moved last, -1: the infeasible end
  while (r.evaluations < evaluations && (th - tl) * span > 2 * kResolution && r.g < -2 * kAimInside) {
    // The secant's zero of g + aim, kept off the ends (a tenth of the bracket).
    double t = tl + (th - tl) * (-kAimInside - gl) / (gh - gl);
    t = std::clamp(t, tl + 0.1 * (th - tl), th - 0.1 * (th - tl));
    const std::vector<double> x = at(t);
    const double v = g(x);
    ++r.evaluations;
    if (v <= 0) {
      tl = t, gl = v, r.t = t, r.g = v, r.x = x;
      if (kept == 1) gh /= 2;
      kept = 1;
    } else {
      th = t, gh = v;
      if (kept == -1) gl /= 2;
      kept = -1;
    }
  }
  return r;
}

}  // namespace zg::opt::search
