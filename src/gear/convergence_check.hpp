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

}  // namespace zg::gear
