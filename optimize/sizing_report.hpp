// Outputs of a sizing run, all written atomically: DIR/best.yaml (only when a feasible design
// was found), DIR/report.json and report.md (targets vs achieved, active constraints, mass vs
// the 9.3 kg prototype, evaluations, time; or, when nothing is feasible, the least-violating
// point and its violations), DIR/history.csv and DIR/history.png.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "optimizer.hpp"

namespace zg::opt {

constexpr double kPrototypeTotalMass = 9.3;  // kg, the built Z-TVA (paper, Table 2)

nlohmann::json sizing_report_json(const SizingSpec& s, const SizingRun& r);
std::string sizing_report_markdown(const SizingSpec& s, const SizingRun& r);
void write_history_csv(const SizingSpec& s, const SizingRun& r, const std::string& path);
void write_sizing_outputs(const SizingSpec& s, const SizingRun& r, const std::string& dir);

}  // namespace zg::opt
