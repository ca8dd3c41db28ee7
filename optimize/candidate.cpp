#include "candidate.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/core.h>

namespace zg::opt {
namespace {

std::vector<std::string> split(const std::string& dotted) {
  std::vector<std::string> parts;
  std::stringstream ss(dotted);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  return parts;
}

// yaml-cpp nodes are handles: `n = m` would overwrite n's content, reset() re-points the handle.
YAML::Node child(YAML::Node n, const std::string& dotted) {
  for (const std::string& p : split(dotted)) {
    if (!n.IsMap() || !n[p]) return YAML::Node(YAML::NodeType::Undefined);
    YAML::Node next = n[p];
    n.reset(next);
  }
  return n;
}

void set_number(YAML::Node& root, const std::string& dotted, double v, bool integer) {
  YAML::Node n = child(root, dotted);
  if (integer)
    n = static_cast<int>(std::lround(v));
  else  // 10 significant digits: exact enough, and best.yaml shows 8.2 rather than 8.1999999999999993
    n = fmt::format("{:.10g}", v);
}

double number(const YAML::Node& root, const std::string& dotted) { return child(root, dotted).as<double>(); }

}  // namespace

YAML::Node node_at(const YAML::Node& root, const std::string& dotted) { return child(root, dotted); }

void normalise_common_length(YAML::Node& root, const gear::GearDesign& d) {
  root["common_length_mm"] = fmt::format("{:.10g}", d.L * 1e3);
  for (const char* stage : {"input", "stator", "fast"}) {
    YAML::Node n = root[stage];
    if (n.IsMap()) n.remove(std::string(stage) == "input" ? "tooth_pitch_mm" : "pole_pitch_mm");
  }
}

std::vector<double> parameter_values(const SizingSpec& s, const std::vector<double>& x) {
  std::vector<double> v(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    const FreeParameter& p = s.parameters[i];
    v[i] = p.lo + std::clamp(x[i], 0.0, 1.0) * (p.hi - p.lo);
    if (p.integer) v[i] = std::round(v[i]);
  }
  return v;
}

std::vector<double> normalised(const SizingSpec& s, const std::vector<double>& values) {
  std::vector<double> x(values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    const FreeParameter& p = s.parameters[i];
    x[i] = std::clamp((values[i] - p.lo) / (p.hi - p.lo), 0.0, 1.0);
  }
  return x;
}

YAML::Node candidate_document(const SizingSpec& s, const CountCombination& c, const std::vector<double>& values) {
  YAML::Node doc = YAML::Clone(s.base);
  const gear::GearDesign& b = s.base_design;
  const double base_fraction = b.tooth_length / b.tooth_pitch();
  doc["input"]["teeth"] = c.teeth;
  doc["stator"]["poles"] = c.stator_poles;
  doc["fast"]["poles"] = c.fast_poles;
  if (c.periods > 0) doc["periods"] = c.periods;
  for (const auto& [key, value] : c.choices) {
    YAML::Node n = child(doc, key);
    n = value;
  }
  double fraction = base_fraction;
  bool tooth_given = false;  // input.tooth.length_mm itself is a free parameter
  for (size_t i = 0; i < values.size(); ++i) {
    const FreeParameter& p = s.parameters[i];
    if (p.pitch_fraction) {
      fraction = values[i];
      continue;
    }
    tooth_given = tooth_given || p.key == "input.tooth.length_mm";
    const double delta = values[i] - number(s.base, p.key);
    set_number(doc, p.key, values[i], p.integer);
    for (const std::string& k : p.also) set_number(doc, k, number(s.base, k) + delta, false);
  }
  // The tooth length last: it depends on the (possibly free) common length and on the counts.
  const double L_mm = number(doc, "common_length_mm");
  if (!tooth_given) set_number(doc, "input.tooth.length_mm", fraction * L_mm / c.teeth, false);
  if (s.derive_lengths) derive_lengths(s, doc);
  return doc;
}

void derive_lengths(const SizingSpec& s, YAML::Node& doc) {
  static const char* kShaft = "fast.shaft.length_mm";
  static const char* kTube = "input.tube.length_mm";
  static const char* kHousing = "stator.housing.length_mm";
  auto derived = [&](const char* key) {
    if (!child(s.base, key)) return false;
    for (const FreeParameter& p : s.parameters) {
      if (p.key == key) return false;
      for (const std::string& a : p.also)
        if (a == key) return false;
    }
    return true;
  };
  const bool shaft = derived(kShaft), tube = derived(kTube), housing = derived(kHousing);
  if (!shaft && !tube && !housing) return;
  // The candidate's stacks: parsed with the derived lengths out of the way (long enough for
  // any stack and travel), then written back at the base's margins.
  YAML::Node probe = YAML::Clone(doc);
  for (const char* k : {kShaft, kTube, kHousing})  // mm: the shaft's travel fits the housing
    if (derived(k)) set_number(probe, k, k == kShaft ? 1e4 : 5e4, false);
  const gear::GearDesign c = gear::load_gear_design(probe, "candidate of " + s.file);
  const gear::GearDesign& b = s.base_design;
  const auto travel = [](const gear::GearDesign& d, double shaft_len) {
    return std::max(d.stator_stack_length(), std::max(shaft_len, d.fast_stack_length()) + 2 * std::abs(gear::kinematic_ratio(d)) * d.stroke);
  };
  const double shaft_len = shaft ? c.fast_stack_length() + (b.shaft_length - b.fast_stack_length()) : c.shaft_length;
  if (shaft) set_number(doc, kShaft, shaft_len * 1e3, false);
  if (tube) set_number(doc, kTube, (c.teeth_stack_length() + b.tube_length - b.teeth_stack_length()) * 1e3, false);
  if (housing)
    set_number(doc, kHousing, (travel(c, shaft_len) + b.housing_length - travel(b, b.shaft_length)) * 1e3, false);
}

gear::GearDesign parse_candidate(const SizingSpec& s, const YAML::Node& doc) {
  return gear::load_gear_design(doc, "candidate of " + s.file);
}

}  // namespace zg::opt
