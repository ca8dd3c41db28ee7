// The mass-vs-stall-force trade-off of a spec (the epsilon-constraint method): the search is
// re-run with the stall-force minimum set to each of a list of levels, every other constraint
// kept, each level warm-started from the previous level's best and given an equal share of the
// budget. The cell's figures carry the calibration measured once at the base design (the full
// device when the spec confirms on it); the levels' winners are not confirmed one by one.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "optimizer.hpp"

namespace zg::opt {

struct ParetoLevel {
  double stall_min = 0;          // N, the constraint at this level
  std::optional<Evaluation> best;  // the lightest analysed design meeting the level (none found: nullopt)
  int evaluations = 0;
  std::string stop;
};

struct ParetoFront {
  std::vector<ParetoLevel> levels;
  Calibration calibration;       // applied to every level
  double time_s = 0;
  int evaluations = 0;
};

// Levels from `from` to `to` (N) in `points` steps, `evaluations` analyses per level.
ParetoFront pareto_front(const SizingSpec& spec, double from, double to, int points, int evaluations,
                         const Progress& progress = {});

// DIR/pareto.csv (units in the names), pareto.png (total mass against the stall force, the
// built prototype marked), pareto.md; written atomically.
void write_pareto_outputs(const SizingSpec& spec, const ParetoFront& f, const std::string& dir);

}  // namespace zg::opt
