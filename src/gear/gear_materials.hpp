// Materials of a gear design file: a shipped one by name (the library: NdFeB grades from
// data/magnets.csv, AISI1010, Ti6Al4V, copper, aluminium, air), one defined under the file's
// `materials:`, or one defined in place where a part asks for its material. Every problem is
// an InputError naming the file and the key (through the file's YamlAccess).
#pragma once
#include <filesystem>
#include <map>
#include <string>

#include <yaml-cpp/yaml.h>

#include "gear/gear_design.hpp"
#include "model/yaml_access.hpp"

namespace zg::gear {

class GearMaterialReader {
 public:
  // `base`: the design file's directory (B-H table files are relative to it).
  GearMaterialReader(const model::YamlAccess& y, std::filesystem::path base) : y_(y), base_(std::move(base)) {}
  // A material defined under `materials:` (key "materials.NAME"), for later references by name.
  void define(const std::string& name, const YAML::Node& n, const std::string& key) { named_[name] = definition(n, key, name); }
  // A reference by name (the file's `materials:` first, then the library) or a definition in place.
  GearMaterial material(const YAML::Node& n, const std::string& key) const;
  GearMaterial library(const std::string& name, const std::string& key) const;

 private:
  GearMaterial definition(const YAML::Node& n, const std::string& key, const std::string& name) const;
  const model::YamlAccess& y_;
  std::filesystem::path base_;
  std::map<std::string, GearMaterial> named_;
};

}  // namespace zg::gear
