// `analyze --check`'s report: each figure of the default and the refined run, and its change;
// then the cheaper meshes tried against the same refined run (gear::coarser_mesh_trials).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gear/convergence_check.hpp"
#include "gear/gear_analysis.hpp"

namespace zg::report {

// skipped_by: the option that left the trials out (the report says so), empty if none did.
nlohmann::json convergence_json(const gear::ConvergenceCheck& c, const gear::GearFigures& base,
                                const gear::GearFigures& refined, const std::vector<gear::MeshTrialResult>& trials = {},
                                const std::string& skipped_by = "");
std::string convergence_markdown(const gear::ConvergenceCheck& c, const gear::GearFigures& base,
                                 const gear::GearFigures& refined, const std::vector<gear::MeshTrialResult>& trials = {},
                                 const std::string& skipped_by = "");

}  // namespace zg::report
