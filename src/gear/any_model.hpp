// Commands that solve a generic model (solve, sweep) also take a gear design: a file whose
// `model:` is `tubular_gear` is expanded (expand_gear) into its regions model first.
#pragma once
#include <string>
#include <vector>

#include "gear/gear_design.hpp"
#include "model/regions_model.hpp"

namespace zg::gear {

// `scope`: "cell" | "device" | "" (the design's own). Regions models load as they are.
// A gear design's warnings (GearDesign::warnings) go to `warnings` when given.
model::RegionsModel load_regions_or_gear(const std::string& path, const std::string& scope = "",
                                         std::vector<std::string>* warnings = nullptr);

}  // namespace zg::gear
