#include "tva/parameter_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/input_error.hpp"
#include "model/yaml_access.hpp"

namespace zg::tva {
namespace {

std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the file for reading");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void flatten_yaml(const YAML::Node& node, const std::string& prefix, ParameterFile& out) {
  for (const auto& kv : node) {
    const std::string key = prefix + kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    switch (v.Type()) {
      case YAML::NodeType::Map: flatten_yaml(v, key + ".", out); break;
      case YAML::NodeType::Scalar: out.set(key, {v.Scalar(), false}); break;
      case YAML::NodeType::Sequence: out.fail(key, "expected a single value, got a list");
      default: out.fail(key, "has no value");
    }
  }
}

void flatten_json(const nlohmann::json& node, const std::string& prefix, ParameterFile& out) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = prefix + it.key();
    const auto& v = it.value();
    if (v.is_object()) {
      flatten_json(v, key + ".", out);
    } else if (v.is_array()) {
      out.fail(key, "expected a single value, got a list");
    } else if (v.is_null()) {
      out.fail(key, "has no value");
    } else if (v.is_string()) {
      out.set(key, {v.get<std::string>(), true});
    } else if (v.is_boolean()) {
      out.set(key, {v.get<bool>() ? "true" : "false", true});
    } else {
      // dump() prints the shortest text that reads back to the same double.
      out.set(key, {v.dump(), false});
    }
  }
}

// Host and Z-TVA files have no `model:` key; zgear's model files do. Given one (most often a gear
// design where the absorber file is expected), say what it is and what to run, rather than
// stumble over its first key that a parameter file cannot hold.
void refuse_model_file(const std::string& model, const std::string& file) {
  if (model == "tubular_gear")
    throw InputError(file, "model",
                     "this is a gear design (model: tubular_gear), not a Z-TVA parameter file; run `zgear export " +
                         file + " --out ztva.yaml --zeta Z` first and give ztva.yaml to `zgear tva --absorber`");
  if (model == "gear_spec")
    throw InputError(file, "model",
                     "this is a sizing spec (model: gear_spec), not a Z-TVA parameter file; run `zgear optimize " + file +
                         " --out DIR`, then `zgear export DIR/best.yaml --out ztva.yaml --zeta Z`");
  throw InputError(file, "model",
                   "this is a zgear model file (model: " + model +
                       "), not a parameter file of `zgear tva` (host and Z-TVA files have no model key)");
}

}  // namespace

std::string extension_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

ParameterFile ParameterFile::load(const std::string& path) {
  const std::string ext = extension_of(path);
  if (ext != ".yaml" && ext != ".yml" && ext != ".json")
    throw InputError(path, "", "unknown file type '" + ext + "': use .yaml, .yml or .json");
  const std::string text = read_whole_file(path);
  return ext == ".json" ? from_json_text(text, path) : from_yaml_text(text, path);
}

ParameterFile ParameterFile::from_yaml_text(const std::string& text, const std::string& file) {
  ParameterFile out(file);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file, "", "YAML syntax error at line " + std::to_string(e.mark.line + 1) +
                                   ": " + e.msg);
  }
  model::check_walkable(root, file);
  if (!root.IsMap()) throw InputError(file, "", "expected a mapping of 'key: value' lines");
  if (root["model"] && root["model"].IsScalar()) refuse_model_file(root["model"].Scalar(), file);
  try {
    flatten_yaml(root, "", out);
  } catch (const YAML::Exception& e) {
    throw InputError(file, "", std::string("cannot read the YAML structure: ") + e.what());
  }
  return out;
}

ParameterFile ParameterFile::from_json_text(const std::string& text, const std::string& file) {
  ParameterFile out(file);
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(file, "", std::string("JSON syntax error: ") + e.what());
  }
  if (!root.is_object()) throw InputError(file, "", "expected a JSON object of keys");
  if (root.contains("model") && root["model"].is_string()) refuse_model_file(root["model"].get<std::string>(), file);
  flatten_json(root, "", out);
  return out;
}

void ParameterFile::fail(const std::string& key, const std::string& what) const {
  throw InputError(file_, key, what);
}

std::optional<double> ParameterFile::optional_number(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) return std::nullopt;
  const Value& v = it->second;
  if (v.quoted_string) fail(key, "expected a number, got the text \"" + v.text + "\"");
  const char* begin = v.text.c_str();
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(begin, &end);
  while (end && *end && std::isspace(static_cast<unsigned char>(*end))) ++end;
  if (end == begin || *end != '\0') fail(key, "expected a number, got '" + v.text + "'");
  if (errno == ERANGE || !std::isfinite(x)) fail(key, "must be a finite number, got '" + v.text + "'");
  return x;
}

double ParameterFile::number(const std::string& key) const {
  const auto x = optional_number(key);
  if (!x) fail(key, "is missing (required)");
  return *x;
}

std::string ParameterFile::text(const std::string& key, const std::string& fallback) const {
  const auto it = values_.find(key);
  return it == values_.end() ? fallback : it->second.text;
}

void ParameterFile::reject_unknown_keys(const std::set<std::string>& known,
                                        const std::string& ignored_prefix) const {
  for (const auto& kv : values_) {
    if (known.count(kv.first)) continue;
    if (!ignored_prefix.empty() && kv.first.rfind(ignored_prefix, 0) == 0) continue;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    fail(kv.first, "unknown key (a typo?); known keys: " + list);
  }
}

double require_positive(const ParameterFile& f, const std::string& key) {
  const double x = f.number(key);
  if (!(x > 0)) f.fail(key, "must be positive, got " + f.text(key, ""));
  return x;
}

std::optional<double> optional_positive(const ParameterFile& f, const std::string& key) {
  if (!f.has(key)) return std::nullopt;
  return require_positive(f, key);
}

std::optional<double> optional_non_negative(const ParameterFile& f, const std::string& key) {
  const auto x = f.optional_number(key);
  if (x && *x < 0) f.fail(key, "must not be negative, got " + f.text(key, ""));
  return x;
}

}  // namespace zg::tva
