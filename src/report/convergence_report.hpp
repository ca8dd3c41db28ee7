// `analyze --check`'s report: each figure of the default and the refined run, and its change.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "gear/convergence_check.hpp"
#include "gear/gear_analysis.hpp"

namespace zg::report {

nlohmann::json convergence_json(const gear::ConvergenceCheck& c, const gear::GearFigures& base,
                                const gear::GearFigures& refined);
std::string convergence_markdown(const gear::ConvergenceCheck& c, const gear::GearFigures& base,
                                 const gear::GearFigures& refined);

}  // namespace zg::report
