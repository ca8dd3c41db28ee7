// What-if overrides of a gear design: `--set KEY=VALUE` changes one scalar of the design's
// YAML before it is read, KEY a dotted path as in sizing specs (common_length_mm,
// input.tooth.pitch_fraction, stator.r_outer_mm, ...). Only keys the file already has can be
// set (a typo is an error naming the file and the key, not a silently ignored value); the
// design's own checks then judge the value. The design's description gains "[what-if: ...]",
// so every report says what was changed.
#pragma once
#include <string>
#include <vector>

#include "gear/gear_design.hpp"

namespace zg::gear {

// Loads the design at `path` with every "KEY=VALUE" of `overrides` applied, in order.
GearDesign load_gear_design_with(const std::string& path, const std::vector<std::string>& overrides);
// The number at KEY in the design's YAML after the overrides (InputError if absent or not a
// number, its message starting with `context`, e.g. the option that asked).
double design_number(const std::string& path, const std::vector<std::string>& overrides, const std::string& key,
                     const std::string& context);

}  // namespace zg::gear
