#include "gear/design_overrides.hpp"

#include <sstream>

#include "common/input_error.hpp"
#include "model/yaml_access.hpp"

namespace zg::gear {

GearDesign load_gear_design_with(const std::string& path, const std::vector<std::string>& overrides) {
  if (overrides.empty()) return load_gear_design(path);
  const model::YamlAccess y(path);
  YAML::Node root = YAML::Clone(y.load());
  std::string applied;
  for (const std::string& kv : overrides) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == kv.size())
      throw InputError(path, "--set", "expected KEY=VALUE (e.g. common_length_mm=100), got '" + kv + "'");
    const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
    // Walk the path; yaml-cpp nodes are handles, so re-point rather than assign.
    YAML::Node n = root;
    std::stringstream ss(key);
    std::string walked;
    for (std::string part; std::getline(ss, part, '.');) {
      walked += (walked.empty() ? "" : ".") + part;
      if (part.empty() || !n.IsMap() || !n[part])
        throw InputError(path, walked, "--set " + kv + ": the design has no such key (--set changes keys it has)");
      YAML::Node next = n[part];
      n.reset(next);
    }
    if (!n.IsScalar())
      throw InputError(path, key, "--set " + kv + ": not a single value (a section or a list)");
    n = value;
    applied += (applied.empty() ? "" : ", ") + kv;
  }
  GearDesign d = load_gear_design(root, path);
  d.description += (d.description.empty() ? "" : " ") + std::string("[what-if: ") + applied + "]";
  return d;
}

}  // namespace zg::gear
