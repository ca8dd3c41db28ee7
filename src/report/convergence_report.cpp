// `analyze --check`'s report: each figure of the default and the refined run, and its change
// (check.json, check.md).
#include "report/convergence_report.hpp"

#include <fmt/core.h>

namespace zg::report {

nlohmann::json convergence_json(const gear::ConvergenceCheck& c, const gear::GearFigures& base,
                                const gear::GearFigures& refined) {
  nlohmann::json j;
  j["tolerance"] = c.tolerance;
  j["converged"] = c.converged();
  j["definition"] = "the same analysis on a mesh refined once (sizes halved) with twice the curve samples; "
                    "change = (refined - default) / |refined|";
  nlohmann::json figs = nlohmann::json::array();
  for (const auto& f : c.figures)
    figs.push_back({{"figure", f.name}, {"unit", f.unit}, {"default", f.base}, {"refined", f.refined},
                    {"change", f.change}, {"within_tolerance", f.within}});
  j["figures"] = figs;
  j["default_run"] = {{"unknowns", base.unknowns}, {"positions", base.positions}, {"time_s", base.time_s}};
  j["refined_run"] = {{"unknowns", refined.unknowns}, {"positions", refined.positions}, {"time_s", refined.time_s}};
  return j;
}

std::string convergence_markdown(const gear::ConvergenceCheck& c, const gear::GearFigures& base,
                                 const gear::GearFigures& refined) {
  std::string s = fmt::format(
      "# Convergence check\n\nDefault: {} unknowns, {} positions, {:.1f} s. Refined (mesh sizes halved, twice the "
      "samples): {} unknowns, {} positions, {:.1f} s.\n\n| figure | default | refined | change | within {:.1f} % |\n"
      "|---|---|---|---|---|\n",
      base.unknowns, base.positions, base.time_s, refined.unknowns, refined.positions, refined.time_s,
      100 * c.tolerance);
  for (const auto& f : c.figures)
    s += fmt::format("| {} | {:.4g} {} | {:.4g} {} | {:+.3f} % | {} |\n", f.name, f.base, f.unit, f.refined, f.unit,
                     100 * f.change, f.within ? "yes" : "NO");
  s += c.converged() ? "\nConverged: every figure within the tolerance.\n"
                     : "\nNOT converged: the figures marked NO move by more than the tolerance under refinement.\n";
  return s;
}

}  // namespace zg::report
