// The outputs of `zgear analyze --sensitivity`: sensitivity.json, sensitivity.csv (units in
// every column name) and a markdown table of elasticities: the figure's change in % per +1 %
// of the dimension, the form an engineer compares across dimensions of different units.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gear/sensitivity.hpp"

namespace zg::report {

// `base`: the figures of the main analysis (the elasticities' denominators).
nlohmann::json sensitivity_json(const std::vector<gear::SensitivityRow>& rows, const gear::SensitivityFigures& base,
                                double relative_step);
std::string sensitivity_csv(const std::vector<gear::SensitivityRow>& rows, const gear::SensitivityFigures& base);
std::string sensitivity_markdown(const std::vector<gear::SensitivityRow>& rows, const gear::SensitivityFigures& base,
                                 double relative_step, const std::string& mesh);

}  // namespace zg::report
