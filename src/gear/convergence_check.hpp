// Is an analysis converged? The same analysis on a mesh refined once (every size halved)
// with twice the curve samples, figure by figure: `zgear analyze --check`.
#pragma once
#include <string>
#include <vector>

#include "gear/gear_analysis.hpp"

namespace zg::gear {

struct FigureChange {
  std::string name, unit;  // unit of the printed values
  double base = 0, refined = 0;  // in `unit`
  double change = 0;             // (refined - base) / |refined|
  bool within = true;            // |change| <= tolerance
};

struct ConvergenceCheck {
  double tolerance = 2e-3;
  std::vector<FigureChange> figures;
  bool converged() const;
};

// The options of the refined run: mesh refined once more, sample numbers doubled.
AnalysisOptions refined_options(const AnalysisOptions& base);

// Figure-by-figure comparison of two analyses of the same design (a figure that either
// run did not compute is left out).
ConvergenceCheck compare_figures(const GearFigures& base, const GearFigures& refined, double tolerance = 2e-3);

// The cheaper meshes `--check` tries against the same refined run, so that a user learns
// whether a coarser preset would do: the design with one stage's preset one step coarser,
// where that stage is not on coarse already — the fast stage's direct solves
// (fast_mesh_quality), or the input's (mesh_quality, the fast stage kept on its preset).
struct MeshTrial {
  std::string stage;  // "fast stage" or "input stage": the one made coarser
  GearDesign design;  // the design on the trial's presets
  std::string presets() const;  // e.g. "mesh_quality: draft, fast_mesh_quality: coarse"
};
std::vector<MeshTrial> coarser_mesh_trials(const GearDesign& d);

// A trial analysed: its figures against the refined run's, or why it failed.
struct MeshTrialResult {
  MeshTrial trial;
  ConvergenceCheck check;
  int unknowns = 0, positions = 0;
  double time_s = 0;
  std::string error;  // non-empty: the trial's analysis failed (its mesh, its solve), with this message
  bool passed() const { return error.empty() && check.converged(); }
};

}  // namespace zg::gear
