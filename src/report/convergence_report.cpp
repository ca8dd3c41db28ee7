// `analyze --check`'s report: each figure of the default and the refined run, and its change
// (check.json, check.md).
#include "report/convergence_report.hpp"

#include <fmt/core.h>

#include <cmath>

namespace zg::report {

namespace {
// The figure whose change is the largest in magnitude.
const gear::FigureChange* largest_change(const gear::ConvergenceCheck& c) {
  const gear::FigureChange* worst = nullptr;
  for (const auto& f : c.figures)
    if (!worst || std::abs(f.change) > std::abs(worst->change)) worst = &f;
  return worst;
}
// Why no cheaper mesh was tried, or empty if they were (or would have been) tried.
std::string trials_not_tried(const gear::ConvergenceCheck& c, const std::string& skipped_by) {
  if (!c.converged()) return "the default itself has not converged";
  if (!skipped_by.empty()) return "left out by " + skipped_by;
  return "";
}
}  // namespace

nlohmann::json convergence_json(const gear::ConvergenceCheck& c, const gear::GearFigures& base,
                                const gear::GearFigures& refined, const std::vector<gear::MeshTrialResult>& trials,
                                const std::string& skipped_by) {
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
  nlohmann::json tj = nlohmann::json::array();
  for (const auto& t : trials) {
    nlohmann::json changes = nlohmann::json::object();
    for (const auto& f : t.check.figures) changes[f.name] = f.change;
    const gear::FigureChange* worst = largest_change(t.check);
    tj.push_back({{"coarser", t.trial.stage},
                  {"mesh_quality", gear::to_string(t.trial.design.mesh_quality)},
                  {"fast_mesh_quality", gear::to_string(gear::fast_stage_mesh(t.trial.design))},
                  {"converged", t.passed()},
                  {"error", t.error},
                  {"largest_change", worst ? worst->change : 0.0},
                  {"largest_change_figure", worst ? worst->name : ""},
                  {"changes", changes},
                  {"unknowns", t.unknowns},
                  {"positions", t.positions},
                  {"time_s", t.time_s}});
  }
  j["coarser_meshes"] = tj;
  if (const std::string why = trials_not_tried(c, skipped_by); !why.empty()) j["coarser_meshes_not_tried"] = why;
  return j;
}

std::string convergence_markdown(const gear::ConvergenceCheck& c, const gear::GearFigures& base,
                                 const gear::GearFigures& refined, const std::vector<gear::MeshTrialResult>& trials,
                                 const std::string& skipped_by) {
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
  if (const std::string why = trials_not_tried(c, skipped_by); !why.empty())
    s += "\nCheaper meshes not tried: " + why + ".\n";
  if (trials.empty()) return s;
  s += fmt::format(
      "\n## Cheaper meshes\n\nThe design with one stage's preset one step coarser, against the same refined run "
      "(the default's time: {:.1f} s).\n\n| coarser | presets | unknowns | time | largest change | within {:.1f} % |\n"
      "|---|---|---|---|---|---|\n",
      base.time_s, 100 * c.tolerance);
  for (const auto& t : trials) {
    if (!t.error.empty()) {
      s += fmt::format("| {} | {} | - | - | the analysis failed: {} | NO |\n", t.trial.stage, t.trial.presets(), t.error);
      continue;
    }
    const gear::FigureChange* worst = largest_change(t.check);
    s += fmt::format("| {} | {} | {} | {:.1f} s | {} | {} |\n", t.trial.stage, t.trial.presets(), t.unknowns, t.time_s,
                     worst ? fmt::format("{:+.3f} % ({})", 100 * worst->change, worst->name) : "-",
                     t.passed() ? "yes" : "NO");
  }
  for (const auto& t : trials)
    if (t.passed())
      s += fmt::format("\nWith {} every figure stays within the tolerance of the refined run: the {} could be meshed "
                       "so ({:.1f} s against {:.1f} s).\n",
                       t.trial.presets(), t.trial.stage, t.time_s, base.time_s);
  return s;
}

}  // namespace zg::report
