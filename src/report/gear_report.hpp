// Reports of a gear analysis: report.json (units in every key) and report.md.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "gear/gear_analysis.hpp"

namespace zg::report {

nlohmann::json gear_figures_json(const gear::GearDesign& d, const gear::GearFigures& g);
std::string gear_figures_markdown(const gear::GearDesign& d, const gear::GearFigures& g);

}  // namespace zg::report
