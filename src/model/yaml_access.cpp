#include "model/yaml_access.hpp"

#include <algorithm>
#include <cmath>
#include <ios>
#include <filesystem>
#include <sstream>

namespace zg::model {

namespace {

struct Walk {
  const std::string& file;
  long max_nodes, seen = 0;
  std::vector<YAML::Node> path;

  void visit(const YAML::Node& n) {
    if (++seen > max_nodes)
      throw InputError(file, "", "the document expands to more than " + std::to_string(max_nodes) +
                                     " nodes through YAML aliases (*name): write the values out");
    if (!n.IsMap() && !n.IsSequence()) return;
    for (const YAML::Node& a : path)
      if (a.is(n))
        throw InputError(file, "", "a YAML alias (*name) refers to the node at line " + std::to_string(n.Mark().line + 1) +
                                       " from inside it: a cycle no reader can follow");
    path.push_back(n);
    if (n.IsMap()) {
      for (const auto& kv : n) visit(kv.first), visit(kv.second);
    } else {
      for (const auto& v : n) visit(v);
    }
    path.pop_back();
  }
};

}  // namespace

void check_walkable(const YAML::Node& root, const std::string& file, long max_nodes) {
  Walk w{file, max_nodes, 0, {}};
  w.visit(root);
}

YAML::Node YamlAccess::load() const {
  if (!std::filesystem::exists(file_)) throw InputError(file_, "", "file not found");
  if (std::filesystem::is_directory(file_)) throw InputError(file_, "", "is a directory, not a YAML file");
  try {
    YAML::Node n = YAML::LoadFile(file_);
    check_walkable(n, file_);
    if (!n.IsMap()) throw InputError(file_, "", "expected a YAML map at the top level");
    return n;
  } catch (const YAML::ParserException& e) {
    std::ostringstream m;
    m << "YAML syntax error at line " << e.mark.line + 1 << ", column " << e.mark.column + 1 << ": " << e.msg;
    throw InputError(file_, "", m.str());
  } catch (const YAML::BadFile&) {
    throw InputError(file_, "", "cannot read file");
  } catch (const std::ios_base::failure& e) {
    throw InputError(file_, "", std::string("cannot read file: ") + e.what());
  }
}

void YamlAccess::unique_keys(const YAML::Node& n, const std::string& key) const {
  std::vector<std::string> seen;
  for (const auto& kv : n) {
    if (!kv.first.IsScalar())
      fail(key, "keys must be plain names (line " + std::to_string(kv.first.Mark().line + 1) + ")");
    const std::string& k = kv.first.Scalar();
    if (std::find(seen.begin(), seen.end(), k) != seen.end())
      fail(key.empty() ? k : key + "." + k, "duplicate key");
    seen.push_back(k);
  }
}

void YamlAccess::require_map(const YAML::Node& n, const std::string& key) const {
  if (!n || !n.IsMap()) fail(key, n ? "expected a map" : "missing");
}

void YamlAccess::allow_keys(const YAML::Node& n, const std::string& key,
                            std::initializer_list<const char*> allowed) const {
  unique_keys(n, key);
  for (const auto& kv : n) {
    const std::string k = kv.first.Scalar();
    bool ok = false;
    for (const char* a : allowed) ok = ok || k == a;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      fail(key.empty() ? k : key + "." + k, "unknown key (expected one of: " + list + ")");
    }
  }
}

double YamlAccess::number(const YAML::Node& n, const std::string& key) const {
  if (!n) fail(key, "missing");
  if (!n.IsScalar()) fail(key, "expected a number");
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) fail(key, "expected a finite number");
    return v;
  } catch (const YAML::Exception&) {
    fail(key, "expected a number, got '" + n.Scalar() + "'");
  }
}

bool YamlAccess::boolean(const YAML::Node& n, const std::string& key) const {
  if (!n) fail(key, "missing");
  if (n.IsScalar()) {
    const std::string v = n.Scalar();
    if (v == "true") return true;
    if (v == "false") return false;
    fail(key, "expected true or false, got '" + v + "'");
  }
  fail(key, "expected true or false");
}

double YamlAccess::number_or(const YAML::Node& parent, const char* child, const std::string& path,
                             double fallback) const {
  const YAML::Node n = parent[child];
  return n ? number(n, path) : fallback;
}

double YamlAccess::positive(const YAML::Node& n, const std::string& key) const {
  const double v = number(n, key);
  if (!(v > 0)) fail(key, "must be > 0 (got " + n.Scalar() + ")");
  return v;
}

std::string YamlAccess::text(const YAML::Node& n, const std::string& key) const {
  if (!n) fail(key, "missing");
  if (!n.IsScalar()) fail(key, "expected a string");
  return n.Scalar();
}

std::pair<double, double> YamlAccess::interval(const YAML::Node& n, const std::string& key) const {
  if (!n) fail(key, "missing");
  if (!n.IsSequence() || n.size() != 2) fail(key, "expected [from, to]");
  const double a = number(n[0], key + "[0]"), b = number(n[1], key + "[1]");
  if (!(b > a)) fail(key, "expected from < to");
  return {a, b};
}

}  // namespace zg::model
