#include "gear/any_model.hpp"

#include "common/input_error.hpp"
#include "gear/design_overrides.hpp"
#include "model/yaml_access.hpp"

namespace zg::gear {

model::RegionsModel load_regions_or_gear(const std::string& path, const std::string& scope,
                                         std::vector<std::string>* warnings, const std::vector<std::string>& overrides) {
  const model::YamlAccess y(path);
  const YAML::Node root = y.load();
  if (root.IsMap() && root["model"] && root["model"].IsScalar() && root["model"].Scalar() == "tubular_gear") {
    const GearDesign d = load_gear_design_with(path, overrides);
    if (warnings) warnings->insert(warnings->end(), d.warnings.begin(), d.warnings.end());
    return expand_gear(d, scope.empty() ? d.scope : parse_scope(scope));
  }
  if (!overrides.empty())
    throw InputError(path, "--set", "what-ifs apply to gear designs (model: tubular_gear); edit a regions model's file instead");
  return model::load_regions_model(path);
}

}  // namespace zg::gear
