// Feasibility restoration after an NLopt run (internal to optimize/). A derivative-free
// search on a bound ends near it, from either side: COBYLA stopped by xtol may end a few 1e-6
// outside the stall bound with its best feasible point an earlier one ~1 % inside (measured
// on the known-optimum test when the stall force came from the analysis's own steps). The
// restoration takes the start's best feasible point and its best nearly feasible one and
// brackets the bound on the segment between them (regula falsi, Illinois), so that what the
// start reports is feasible by construction and as close to the bound as a few analyses
// bring it, never worse than what NLopt found.
#pragma once
#include <functional>
#include <vector>

#include "search_context.hpp"

namespace zg::opt::search {

// Evaluations an NLopt run leaves for the restoration of its start (kept out of its share).
inline constexpr int kRestorationReserve = 4;

// The bracketing itself, on the segment x(t) = xf + t (xc - xf) between a feasible point
// (g(xf) = gf <= 0) and an infeasible one (gc > 0), g the worst constraint side (normalised,
// <= 0 feasible): regula falsi (Illinois) aiming 1e-5 inside, at most `evaluations` calls of
// g, until the feasible end is within twice that aim of the bound or the bracket narrower than the
// point cache's resolution (1e-5 in every parameter). Whatever g throws ends it (and passes).
struct BoundBracket {
  int evaluations = 0;          // calls of g
  double t = 0, g = 0;          // the feasible end and its g
  std::vector<double> x;        // x(t)
};
BoundBracket bracket_bound(const std::function<double(const std::vector<double>&)>& g, const std::vector<double>& xf,
                           const std::vector<double>& xc, double gf, double gc, int evaluations);

// Runs at most `evaluations` analyses for the start `lane` runs (through ctx.eval: its
// budget, caches and history); returns how many it asked for (0: nothing to restore — no
// feasible point, none nearly feasible and better, or the two already within the point
// cache's resolution). A budget used on the way (StartDone) ends it.
int restore_feasibility(Context& ctx, Lane& lane, int evaluations);

}  // namespace zg::opt::search
