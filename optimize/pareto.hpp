// The mass-vs-stall-force (or mass-vs-effective-mass) trade-off of a spec (the epsilon-
// constraint method): the search is re-run with the stall-force minimum (or the effective mass
// n^2 m_a's minimum: what the host sees, the Z-TVA's point) set to each of a list of levels,
// every other constraint kept (a fixed m_a is dropped on the effective-mass front: it would pin
// n^2 m_a), each level warm-started from the previous level's best and given an equal share of the
// budget. The cell's figures carry the calibration measured once at the base design (the full
// device when the spec confirms on it); the levels' winners are not confirmed one by one.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "optimizer.hpp"

namespace zg::opt {

enum class ParetoAxis { StallForce, EffectiveMass };

struct ParetoLevel {
  double level = 0;              // the constraint at this level: N (stall force) or kg (n^2 m_a)
  std::optional<Evaluation> best;  // the lightest analysed design meeting the level (none found: nullopt)
  int evaluations = 0;
  std::string stop;
};

struct ParetoFront {
  ParetoAxis axis = ParetoAxis::StallForce;
  std::vector<ParetoLevel> levels;
  Calibration calibration;       // applied to every level
  double time_s = 0;
  int evaluations = 0;
};

// Levels from `from` to `to` (N, or kg on the effective-mass axis) in `points` steps,
// `evaluations` analyses per level.
ParetoFront pareto_front(const SizingSpec& spec, double from, double to, int points, int evaluations,
                         const Progress& progress = {}, ParetoAxis axis = ParetoAxis::StallForce);

// The spec of one level: `level` as the axis's minimum (the effective mass: at least `level`,
// any amount more), one start, `evaluations` analyses, no confirmations.
SizingSpec pareto_level_spec(const SizingSpec& spec, ParetoAxis axis, double level, int evaluations);

// DIR/pareto.csv (units in the names), pareto.png (total mass against the axis, the built
// prototype marked), pareto.md; written atomically.
void write_pareto_outputs(const SizingSpec& spec, const ParetoFront& f, const std::string& dir);

}  // namespace zg::opt
