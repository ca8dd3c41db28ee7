// Manufacturing tolerances of one design: how far its stall force, k_a effective and f_n spread
// when dimensions and the magnets' remanence vary within the spec's `tolerances:` (each a
// half-width, uniform). Two estimates on the search's engine: first-order, from one-sided
// sensitivities (one analysis per tolerance, the standard deviation of a uniform spread being
// the half-width / sqrt 3), and a seeded Monte-Carlo of every tolerance at once; their
// agreement says whether the first order suffices.
#pragma once
#include <string>
#include <vector>

#include "optimizer.hpp"

namespace zg::opt {

struct ToleranceFigure {
  std::string name, unit;
  double nominal = 0;
  std::vector<double> effect;    // per tolerance: the change at +half-width (first order)
  double linear_std = 0;         // sqrt(sum (effect^2 / 3))
  std::vector<double> samples;   // Monte-Carlo values
  double mean = 0, std = 0, p05 = 0, p95 = 0, min = 0, max = 0;
};

struct ToleranceSpread {
  std::string design;            // what was assessed
  std::vector<ToleranceItem> items;
  std::vector<ToleranceFigure> figures;  // stall force, k_a effective, f_n
  std::vector<std::vector<double>> draws;  // per sample, per item: the offset in half-widths (-1..1)
  unsigned seed = 0;
  int failed = 0;                // analyses that failed (left out)
  double time_s = 0;
};

// The spread's analyses, each independent of the others: the nominal design, each tolerance
// alone at +1 half-width, then the Monte-Carlo draws (offsets in half-widths, -1..1).
// `design_doc` is assessed (its counts must realise one of the spec's combinations, or it is
// the base); `samples` draws from `seed`.
struct TolerancePlan {
  SizingSpec spec;                         // as seen from the assessed design
  std::string design;
  unsigned seed = 0;
  bool fast = false;                       // the fast stage's figures too (the spec reads them)
  std::vector<std::vector<double>> points;  // nominal, 1 + k sensitivities, then the draws
};
TolerancePlan plan_tolerance_spread(const SizingSpec& spec, const YAML::Node& design_doc, const std::string& design_name,
                                    int samples, unsigned seed);
std::string tolerance_point_label(const TolerancePlan& plan, size_t i);  // for progress lines

struct TolerancePoint {
  bool ok = false;
  std::string reason;            // why the analysis failed
  std::vector<double> figures;   // stall force (N) [, k_a effective (N/mm), f_n (Hz)]
};
TolerancePoint analyse_tolerance_point(const TolerancePlan& plan, size_t i);

// The figures from every point's result (in plan order). Throws when the nominal design's or a
// sensitivity's analysis failed; failed Monte-Carlo draws are counted and left out.
ToleranceSpread assemble_tolerance_spread(const TolerancePlan& plan, const std::vector<TolerancePoint>& points, double time_s);

// Plan, analyse every point in order, assemble (stops at the first failed nominal or
// sensitivity analysis).
ToleranceSpread tolerance_spread(const SizingSpec& spec, const YAML::Node& design_doc, const std::string& design_name,
                                 int samples, unsigned seed, const Progress& progress = {});

// DIR/tolerance.json, tolerance.csv (the draws and figures), tolerance.md; written atomically.
void write_tolerance_outputs(const ToleranceSpread& t, const std::string& dir);

}  // namespace zg::opt
