// Writes a regions model as the `model: regions` YAML that load_regions_model reads back
// (lengths in mm, A/mm^2, degrees). Generic: any expansion (gear or other) can use it.
#pragma once
#include <map>
#include <ostream>
#include <string>

#include "model/regions_model.hpp"

namespace zg::gear {

// `bh_source` gives, per B-H material name, the YAML that names its table ("table: aisi1010"
// or "file: /abs/path.csv"): a RegionsModel holds only the loaded curve. `header` is written
// as comment lines first; `description` (may be empty) as the description key.
void write_regions_yaml(std::ostream& out, const model::RegionsModel& m,
                        const std::map<std::string, std::string>& bh_source, const std::string& header,
                        const std::string& description);

// The expansion of a gear: the B-H sources come from the design's materials.
struct GearDesign;
void write_expanded_gear(std::ostream& out, const GearDesign& d, const model::RegionsModel& m,
                         const std::string& header);

}  // namespace zg::gear
