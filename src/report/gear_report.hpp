// Reports of a gear analysis: report.json (units in every key) and report.md.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "gear/convergence_check.hpp"
#include "gear/gear_analysis.hpp"

namespace zg::report {

nlohmann::json gear_figures_json(const gear::GearDesign& d, const gear::GearFigures& g);
std::string gear_figures_markdown(const gear::GearDesign& d, const gear::GearFigures& g);
// `analyze --check`: each figure of the default and the refined run, and its change.
nlohmann::json convergence_json(const gear::ConvergenceCheck& c, const gear::GearFigures& base,
                                const gear::GearFigures& refined);
std::string convergence_markdown(const gear::ConvergenceCheck& c, const gear::GearFigures& base,
                                 const gear::GearFigures& refined);

}  // namespace zg::report
