// Checked access to YAML input: every failure names the file and the full key path.
#pragma once
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "common/input_error.hpp"

namespace zg::model {

class YamlAccess {
 public:
  explicit YamlAccess(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  // Loads a file; missing files and syntax errors become InputError.
  YAML::Node load() const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(file_, key, what);
  }
  void require_map(const YAML::Node& n, const std::string& key) const;
  // Every key of map `n` must be a plain scalar and appear once.
  void unique_keys(const YAML::Node& n, const std::string& key) const;
  // Every key of map `n` must be in `allowed` (and unique_keys holds).
  void allow_keys(const YAML::Node& n, const std::string& key, std::initializer_list<const char*> allowed) const;
  double number(const YAML::Node& n, const std::string& key) const;
  double number_or(const YAML::Node& parent, const char* child, const std::string& path, double fallback) const;
  double positive(const YAML::Node& n, const std::string& key) const;
  std::string text(const YAML::Node& n, const std::string& key) const;
  bool boolean(const YAML::Node& n, const std::string& key) const;  // true / false
  // A two-element list [a, b] with a < b.
  std::pair<double, double> interval(const YAML::Node& n, const std::string& key) const;

 private:
  std::string file_;
};

// Refuses, with an InputError naming `file`, a document that no reader can walk: an alias to a
// node that contains it (a cycle: `&a` on a map, `*a` inside it) or aliases that expand it past
// `max_nodes` (a "billion laughs" document). Every YAML reader calls it right after parsing,
// before any recursive walk; found by the fuzzer (tests/fuzz/).
void check_walkable(const YAML::Node& root, const std::string& file, long max_nodes = 200000);

}  // namespace zg::model
