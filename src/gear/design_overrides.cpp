#include "gear/design_overrides.hpp"

#include <sstream>

#include "common/input_error.hpp"
#include "model/yaml_access.hpp"

namespace zg::gear {

namespace {

// The node at dotted `key` (walked from root); InputError naming what is missing.
YAML::Node walk(YAML::Node root, const std::string& path, const std::string& key, const std::string& why,
               const std::string& missing) {
  YAML::Node n = root;
  std::stringstream ss(key);
  std::string walked;
  for (std::string part; std::getline(ss, part, '.');) {
    walked += (walked.empty() ? "" : ".") + part;
    if (part.empty() || !n.IsMap() || !n[part])
      throw InputError(path, walked, why + ": " + missing);
    YAML::Node next = n[part];
    n.reset(next);  // yaml-cpp nodes are handles: re-point rather than assign
  }
  if (!n.IsScalar()) throw InputError(path, key, why + ": not a single value (a section or a list)");
  return n;
}

// The design's YAML with the overrides applied; `applied` lists them.
YAML::Node design_yaml_with(const std::string& path, const std::vector<std::string>& overrides, std::string& applied) {
  const model::YamlAccess y(path);
  YAML::Node root = YAML::Clone(y.load());
  for (const std::string& kv : overrides) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == kv.size())
      throw InputError(path, "--set", "expected KEY=VALUE (e.g. common_length_mm=100), got '" + kv + "'");
    YAML::Node n = walk(root, path, kv.substr(0, eq), "--set " + kv,
                        "the design has no such key (--set changes keys it has)");
    n = kv.substr(eq + 1);
    applied += (applied.empty() ? "" : ", ") + kv;
  }
  return root;
}

}  // namespace

GearDesign load_gear_design_with(const std::string& path, const std::vector<std::string>& overrides) {
  if (overrides.empty()) return load_gear_design(path);
  std::string applied;
  const YAML::Node root = design_yaml_with(path, overrides, applied);
  GearDesign d = load_gear_design(root, path);
  d.description += (d.description.empty() ? "" : " ") + std::string("[what-if: ") + applied + "]";
  return d;
}

double design_number(const std::string& path, const std::vector<std::string>& overrides, const std::string& key,
                     const std::string& context) {
  std::string applied;
  const YAML::Node n =
      walk(design_yaml_with(path, overrides, applied), path, key, context, "the design has no such key");
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(path, key, context + ": expected a number, got '" + n.as<std::string>() + "'");
  }
}

}  // namespace zg::gear
