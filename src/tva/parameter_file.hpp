// A user's parameter file (YAML or JSON, chosen by extension) seen as a flat map of dotted keys
// ("envelope.length_mm") to scalar values. Host and absorber readers share it, so both formats
// give the same errors: each names the file and the key (zg::InputError).
#pragma once
#include <map>
#include <optional>
#include <set>
#include <string>

namespace zg::tva {

class ParameterFile {
 public:
  // Reads `path`: .yaml/.yml with yaml-cpp, .json with nlohmann-json; anything else is an error.
  static ParameterFile load(const std::string& path);
  // Parses text already in memory; `file` is only used in messages.
  static ParameterFile from_yaml_text(const std::string& text, const std::string& file);
  static ParameterFile from_json_text(const std::string& text, const std::string& file);

  const std::string& file() const { return file_; }
  bool has(const std::string& key) const { return values_.count(key) != 0; }

  // A finite number; throws InputError if missing, not a number, NaN or infinite.
  double number(const std::string& key) const;
  std::optional<double> optional_number(const std::string& key) const;
  std::string text(const std::string& key, const std::string& fallback) const;

  // Every key must be one of `known` (typos such as "m_a_kgs" would otherwise be ignored silently),
  // except keys starting with `ignored_prefix` (if not empty), e.g. informative derived figures.
  void reject_unknown_keys(const std::set<std::string>& known,
                           const std::string& ignored_prefix = "") const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

  struct Value {
    std::string text;
    bool quoted_string = false;  // a JSON string: not accepted where a number is expected
  };
  // Used by the format parsers to fill the map.
  void set(const std::string& key, Value value) { values_[key] = std::move(value); }

 private:
  explicit ParameterFile(std::string file) : file_(std::move(file)) {}
  std::string file_;
  std::map<std::string, Value> values_;
};

// Helpers for readers: require a number in a range, with a message that states the range.
double require_positive(const ParameterFile& f, const std::string& key);
std::optional<double> optional_positive(const ParameterFile& f, const std::string& key);
std::optional<double> optional_non_negative(const ParameterFile& f, const std::string& key);

// Lower-case extension of `path` including the dot (".yaml"), or "" if none.
std::string extension_of(const std::string& path);

}  // namespace zg::tva
