// The eddy damping of one moving body as `zgear solve --damping` and `zgear sweep --damping`
// report it: c in N s/m, each conducting region's share (with its skin depth when a frequency
// is given), the difference step and the definition.
#pragma once
#include <nlohmann/json.hpp>

#include "study/eddy_damping.hpp"

namespace zg::report {

// `ed` of one stage (C is 1x1); frequency_Hz > 0 adds each region's skin depth and whether
// it is thinner than that (the low-frequency estimate's validity).
nlohmann::json body_damping_json(const study::EddyDamping& ed, double frequency_Hz);

}  // namespace zg::report
