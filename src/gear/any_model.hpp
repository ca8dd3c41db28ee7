// Commands that solve a generic model (solve, sweep) also take a gear design: a file whose
// `model:` is `tubular_gear` is expanded (expand_gear) into its regions model first.
#pragma once
#include <string>
#include <vector>

#include "gear/gear_design.hpp"
#include "model/regions_model.hpp"

namespace zg::gear {

// `scope`: "cell" | "device" | "" (the design's own). Regions models load as they are.
// A gear design's warnings (GearDesign::warnings) go to `warnings` when given. `overrides`:
// what-ifs ("KEY=VALUE", gear/design_overrides.hpp) on a gear design; a regions model takes
// none (an InputError says so).
model::RegionsModel load_regions_or_gear(const std::string& path, const std::string& scope = "",
                                         std::vector<std::string>* warnings = nullptr,
                                         const std::vector<std::string>& overrides = {});

}  // namespace zg::gear
