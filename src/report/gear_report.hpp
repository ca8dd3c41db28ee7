// Reports of a gear analysis: report.json (units in every key) and report.md.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "gear/gear_analysis.hpp"

namespace zg::report {

nlohmann::json gear_figures_json(const gear::GearDesign& d, const gear::GearFigures& g);
std::string gear_figures_markdown(const gear::GearDesign& d, const gear::GearFigures& g);
// The figures `zgear export` needs, read back from a report.json that gear_figures_json wrote
// (`file` names it in errors): the kinematic ratio, k_a local and effective, the working
// amplitude, the masses, k_in and the stall force (the device's when it was solved), the
// stall slope (when computed) and the eddy damping (when computed). Throws zg::InputError
// naming the key that is missing or not a number.
gear::GearFigures figures_for_export(const nlohmann::json& report, const std::string& file);

}  // namespace zg::report
