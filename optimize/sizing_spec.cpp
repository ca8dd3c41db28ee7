// Reading `model: gear_spec` files. Each check names the key it is about.
#include "sizing_spec.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "candidate.hpp"
#include "common/named_choice.hpp"
#include "model/yaml_access.hpp"

namespace zg::opt {
namespace fs = std::filesystem;

const char* objective_name(Objective o) {
  switch (o) {
    case Objective::MinTotalMass: return "min_total_mass";
    case Objective::MaxStallForce: return "max_stall_force";
    case Objective::MinMagnetVolume: return "min_magnet_volume";
  }
  return "?";
}

bool is_sizing_spec(const YAML::Node& root) {
  return root.IsMap() && root["model"] && root["model"].IsScalar() && root["model"].Scalar() == "gear_spec";
}

// Relative `file:` entries (B-H tables) become absolute, so that the candidate documents and
// best.yaml resolve them wherever they are written.
void absolutise_files(YAML::Node n, const fs::path& dir) {
  if (!n.IsMap() && !n.IsSequence()) return;
  if (n.IsMap()) {
    for (auto kv : n) {
      if (kv.first.Scalar() == "file" && kv.second.IsScalar()) {
        fs::path p = kv.second.Scalar();
        if (p.is_relative()) kv.second = fs::absolute(dir / p).lexically_normal().string();
      } else {
        absolutise_files(kv.second, dir);
      }
    }
  } else {
    for (auto e : n) absolutise_files(e, dir);
  }
}

namespace {

std::pair<double, double> bounds_of(const model::YamlAccess& y, const YAML::Node& n, const std::string& key) {
  return y.interval(n, key);
}

void read_parameters(const model::YamlAccess& y, const YAML::Node& p, SizingSpec& s) {
  y.require_map(p, "parameters");
  y.unique_keys(p, "parameters");
  for (const auto& kv : p) {
    FreeParameter f;
    f.key = kv.first.Scalar();
    const std::string key = "parameters." + f.key;
    const bool detailed = kv.second.IsMap();
    // reset(), not `=`: assigning one yaml-cpp node to another overwrites the first's content.
    YAML::Node b;
    b.reset(kv.second);
    if (detailed) {
      y.allow_keys(kv.second, key, {"bounds", "also", "integer"});
      b.reset(kv.second["bounds"]);
      if (const YAML::Node a = kv.second["also"]) {
        if (!a.IsSequence()) y.fail(key + ".also", "expected a list of key paths");
        for (const auto& e : a) f.also.push_back(y.text(e, key + ".also"));
      }
      if (kv.second["integer"]) f.integer = kv.second["integer"].as<bool>(false);
    }
    std::tie(f.lo, f.hi) = bounds_of(y, b, detailed ? key + ".bounds" : key);
    if (f.key == "input.teeth" || f.key == "stator.poles" || f.key == "fast.poles")
      y.fail(key, "counts are discrete choices: give them under counts:, not as a free parameter");
    f.pitch_fraction = f.key == "input.tooth.pitch_fraction";
    if (f.pitch_fraction && !(f.lo > 0 && f.hi < 1)) y.fail(key, "a fraction of the tooth pitch: bounds inside (0, 1)");
    if (f.key == "periods") f.integer = true;
    const std::string target = f.pitch_fraction ? "input.tooth.length_mm" : f.key;
    for (const std::string& k : [&] { auto v = f.also; v.insert(v.begin(), target); return v; }()) {
      const YAML::Node v = node_at(s.base, k);
      if (!v || !v.IsScalar()) y.fail(key, "'" + k + "' is not a number in the base design " + s.base_file);
      const double b = y.number(v, k);
      // Bounds a factor 10 or more away from the base value: a unit mistake (metres for mm),
      // which would otherwise show only as analyses failing in no time.
      if (k == target && !f.pitch_fraction && b > 0 && (f.hi * 10 <= b || f.lo >= 10 * b))
        y.fail(key, fmt::format("bounds [{:g}, {:g}] lie orders of magnitude from the base design's value {:g} (in {}): "
                                "bounds are in the base file's units (lengths in mm); a unit mistake?",
                                f.lo, f.hi, b, s.base_file));
    }
    if (f.integer && (f.lo != std::floor(f.lo) || f.hi != std::floor(f.hi)))
      y.fail(key, "an integer parameter needs whole-number bounds");
    s.parameters.push_back(f);
  }
  if (s.parameters.empty()) y.fail("parameters", "no free parameter given");
}

int whole(const model::YamlAccess& y, const YAML::Node& n, const std::string& key) {
  const double v = y.number(n, key);
  if (v != std::floor(v) || v < 1 || v > 1000) y.fail(key, "expected a whole number from 1 to 1000");
  return static_cast<int>(v);
}

// Count combinations: listed as [teeth, stator_poles] (fast poles follow), or enumerated over
// ranges, keeping those whose kinematic ratio is within the ratio tolerance.
void read_counts(const model::YamlAccess& y, const YAML::Node& c, SizingSpec& s) {
  const gear::GearDesign& b = s.base_design;
  auto admit = [&](int t, int ps) {
    const int p0 = ps / 2;
    if (ps % 2 || t == p0 || std::abs(t - p0) == p0) return false;
    const CountCombination k{t, ps, 2 * std::abs(t - p0), 0, {}};
    if (s.ratio && std::abs(k.ratio() - *s.ratio) > *s.ratio_tol) return false;
    s.combinations.push_back(k);
    return true;
  };
  if (!c) {
    admit(b.teeth, b.stator.poles);
    s.combinations_note = "the base design's counts";
  } else if (c.IsSequence()) {
    for (size_t i = 0; i < c.size(); ++i) {
      const std::string key = "counts[" + std::to_string(i) + "]";
      if (!c[i].IsSequence() || c[i].size() != 2) y.fail(key, "expected [teeth, stator_poles]");
      const int t = whole(y, c[i][0], key), ps = whole(y, c[i][1], key);
      if (ps % 2) y.fail(key, "stator poles must be even");
      admit(t, ps);
    }
    s.combinations_note = "listed combinations";
  } else {
    y.allow_keys(c, "counts", {"teeth", "stator_poles", "periods"});
    const auto [t0, t1] = y.interval(c["teeth"], "counts.teeth");
    const auto [p0, p1] = y.interval(c["stator_poles"], "counts.stator_poles");
    if (t1 - t0 > 200 || p1 - p0 > 400) y.fail("counts", "ranges too wide (at most 200 teeth, 400 poles)");
    for (int t = static_cast<int>(std::ceil(t0)); t <= t1; ++t)
      for (int ps = static_cast<int>(std::ceil(p0)); ps <= p1; ++ps) admit(t, ps);
    s.combinations_note = "enumerated over the count ranges";
    // The number of common lengths is discrete too: every combination once per periods value.
    if (const YAML::Node pr = c["periods"]) {
      for (const auto& f : s.parameters)
        if (f.key == "periods") y.fail("counts.periods", "periods is also a free parameter: give it in one place");
      const auto [q0, q1] = y.interval(pr, "counts.periods");
      if (q0 < 1 || q1 > 100 || q0 != std::floor(q0) || q1 != std::floor(q1)) y.fail("counts.periods", "whole numbers from 1 to 100");
      std::vector<CountCombination> all;
      for (const auto& k : s.combinations)
        for (int q = static_cast<int>(q0); q <= q1; ++q) all.push_back(k), all.back().periods = q;
      s.combinations = all;
      s.combinations_note += ", times periods " + std::to_string(static_cast<int>(q0)) + ".." + std::to_string(static_cast<int>(q1));
    }
  }
  if (s.combinations.size() > 12) s.combinations.resize(12), s.combinations_note += " (first 12 kept)";
}

// Discrete choices of text keys (materials, a sleeve's material): every count combination once
// per combination of the choices, in the order given.
void read_choices(const model::YamlAccess& y, const YAML::Node& c, SizingSpec& s) {
  if (!c) return;
  y.require_map(c, "choices");
  y.unique_keys(c, "choices");
  for (const auto& kv : c) {
    const std::string key = kv.first.Scalar(), where = "choices." + key;
    const YAML::Node v = node_at(s.base, key);
    if (!v || !v.IsScalar()) y.fail(where, "'" + key + "' is not a value of the base design " + s.base_file);
    for (const auto& f : s.parameters)
      if (f.key == key) y.fail(where, "'" + key + "' is also a free parameter: give it in one place");
    if (!kv.second.IsSequence() || kv.second.size() == 0) y.fail(where, "expected a list of values, e.g. [copper, aluminium]");
    std::vector<std::string> values;
    for (const auto& e : kv.second) {
      const std::string t = y.text(e, where);
      if (std::find(values.begin(), values.end(), t) != values.end()) y.fail(where, "'" + t + "' is listed twice");
      values.push_back(t);
    }
    std::vector<CountCombination> all;
    for (const auto& k : s.combinations)
      for (const auto& t : values) all.push_back(k), all.back().choices.emplace_back(key, t);
    s.combinations = all;
    s.combinations_note += ", times " + key + " " + std::to_string(values.size()) + " ways";
  }
  if (s.combinations.size() > 12) s.combinations.resize(12), s.combinations_note += " (first 12 kept)";
}

void read_targets(const model::YamlAccess& y, const YAML::Node& t, SizingSpec& s) {
  if (!t) return;
  y.require_map(t, "targets");
  y.allow_keys(t, "targets", {"ratio", "natural_frequency_Hz", "stall_force_N", "fast_mass_kg", "effective_mass_kg",
                              "envelope", "stroke_mm", "min_clearance_mm", "demagnetisation_margin_kA_per_m", "demagnetisation_past_knee_percent", "fast_cogging",
                              "damping_ratio"});
  auto value_tol = [&](const char* name, std::optional<double>& v, std::optional<double>& tol, std::initializer_list<const char*> extra) {
    const YAML::Node n = t[name];
    if (!n) return n;
    const std::string key = std::string("targets.") + name;
    y.require_map(n, key);
    std::vector<const char*> keys{"value", "tolerance"};
    keys.insert(keys.end(), extra);
    for (const auto& kv : n) {
      bool ok = false;
      for (const char* k : keys) ok = ok || kv.first.Scalar() == k;
      if (!ok) y.fail(key + "." + kv.first.Scalar(), "unknown key (expected value, tolerance)");
    }
    v = y.positive(n["value"], key + ".value");
    tol = y.positive(n["tolerance"], key + ".tolerance");
    return n;
  };
  value_tol("ratio", s.ratio, s.ratio_tol, {});
  if (const YAML::Node f = value_tol("natural_frequency_Hz", s.f_n, s.f_n_tol, {"stiffness", "scope"})) {
    const std::string k = f["stiffness"] ? y.text(f["stiffness"], "targets.natural_frequency_Hz.stiffness") : "effective";
    if (k != "effective" && k != "local") y.fail("targets.natural_frequency_Hz.stiffness", "expected effective or local");
    s.f_n_effective = k == "effective";
    const std::string sc = f["scope"] ? y.text(f["scope"], "targets.natural_frequency_Hz.scope") : "cell";
    if (sc != "cell" && sc != "device") y.fail("targets.natural_frequency_Hz.scope", "expected cell or device");
    s.f_n_device = sc == "device";
    if (s.f_n_device && !s.f_n_effective)
      y.fail("targets.natural_frequency_Hz.scope", "device: only with stiffness: effective (the device's local k_a is not computed)");
  }
  value_tol("fast_mass_kg", s.m_a, s.m_a_tol, {});
  value_tol("effective_mass_kg", s.m_eff, s.m_eff_tol, {});
  if (value_tol("damping_ratio", s.zeta, s.zeta_tol, {}) && *s.zeta >= 1)
    y.fail("targets.damping_ratio.value", "a damping ratio below 1 (an absorber's optimum is ~0.1-0.2)");
  if (const YAML::Node f = t["stall_force_N"]) {
    y.require_map(f, "targets.stall_force_N");
    y.allow_keys(f, "targets.stall_force_N", {"min", "temperature_C", "quantile"});
    if (f["quantile"]) {
      s.stall_quantile = y.number(f["quantile"], "targets.stall_force_N.quantile");
      if (!(s.stall_quantile >= 0.5 && s.stall_quantile < 1))
        y.fail("targets.stall_force_N.quantile", "a fraction of the units built that must reach min: in [0.5, 1)");
    }
    s.stall_min = y.positive(f["min"], "targets.stall_force_N.min");
    if (f["temperature_C"]) s.T_hot_C = y.number(f["temperature_C"], "targets.stall_force_N.temperature_C");
    const auto& b = s.base_design;
    if (s.T_hot_C < b.temperature_C)
      y.fail("targets.stall_force_N.temperature_C", "below the base design's temperature_C: give the hottest temperature of use");
    for (const gear::MagnetStack* m : {&b.stator, &b.fast})
      if (s.T_hot_C > m->magnet.T_max_C)
        y.fail("targets.stall_force_N.temperature_C", "above the maximum working temperature of '" + m->magnet.name + "'");
  }
  if (const YAML::Node e = t["envelope"]) {
    y.require_map(e, "targets.envelope");
    y.allow_keys(e, "targets.envelope", {"outer_diameter_mm", "length_mm"});
    if (e["outer_diameter_mm"]) s.od_max = 1e-3 * y.positive(e["outer_diameter_mm"], "targets.envelope.outer_diameter_mm");
    if (e["length_mm"]) s.length_max = 1e-3 * y.positive(e["length_mm"], "targets.envelope.length_mm");
  }
  if (const YAML::Node n = t["stroke_mm"]) {
    y.require_map(n, "targets.stroke_mm");
    y.allow_keys(n, "targets.stroke_mm", {"min"});
    s.stroke_min = 1e-3 * y.positive(n["min"], "targets.stroke_mm.min");
  }
  if (t["min_clearance_mm"]) s.min_clearance = 1e-3 * y.positive(t["min_clearance_mm"], "targets.min_clearance_mm");
  if (const YAML::Node n = t["demagnetisation_margin_kA_per_m"]) {
    y.require_map(n, "targets.demagnetisation_margin_kA_per_m");
    y.allow_keys(n, "targets.demagnetisation_margin_kA_per_m", {"min"});
    s.demag_min_margin = 1e3 * y.number(n["min"], "targets.demagnetisation_margin_kA_per_m.min");
  }
  if (const YAML::Node n = t["demagnetisation_past_knee_percent"]) {
    const std::string key = "targets.demagnetisation_past_knee_percent";
    y.require_map(n, key);
    y.allow_keys(n, key, {"max"});
    const double p = y.number(n["max"], key + ".max");
    if (!(p >= 0 && p <= 100)) y.fail(key + ".max", "expected 0 .. 100 (% of one magnet's volume)");
    s.demag_max_share = p / 100;
  }
  if (const YAML::Node n = t["fast_cogging"]) {
    y.require_map(n, "targets.fast_cogging");
    y.allow_keys(n, "targets.fast_cogging", {"tolerance"});
    s.cogging_tol = y.positive(n["tolerance"], "targets.fast_cogging.tolerance");
  }
}

void read_search(const model::YamlAccess& y, const YAML::Node& n, SearchSettings& s) {
  if (!n) return;
  y.require_map(n, "search");
  y.allow_keys(n, "search", {"algorithm", "starts", "seed", "max_evaluations", "max_time_s", "xtol_rel", "ftol_rel",
                             "initial_step", "mesh", "input_steps", "fast_step_mm", "input_amplitude_mm", "confirm",
                             "confirm_mesh", "confirm_scope", "confirm_rounds", "calibrate_at_base", "parallel_starts"});
  auto num = [&](const char* k, double lo, double hi, double def) {
    if (!n[k]) return def;
    const double v = y.number(n[k], std::string("search.") + k);
    if (v < lo || v > hi) y.fail(std::string("search.") + k, "out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  };
  // A closed choice by name: false if the key is absent, else true with v one of ok.
  auto preset = [&](const char* k, std::string& v, const std::vector<std::string>& ok) {
    if (!n[k]) return false;
    v = y.text(n[k], std::string("search.") + k);
    std::string list;
    for (const auto& o : ok) list += (list.empty() ? "" : ", ") + o;
    if (std::find(ok.begin(), ok.end(), v) == ok.end())
      y.fail(std::string("search.") + k, "unexpected value '" + v + "' (expected one of " + list + ")");
    return true;
  };
  std::string name;
  if (preset("algorithm", name, search_algorithms())) s.algorithm = parse_search_algorithm(name);
  s.starts = static_cast<int>(num("starts", 1, 100, s.starts));
  s.seed = static_cast<unsigned>(num("seed", 0, 4e9, s.seed));
  s.max_evaluations = static_cast<int>(num("max_evaluations", 1, 100000, s.max_evaluations));
  s.max_time_s = num("max_time_s", 1, 1e7, s.max_time_s);
  s.xtol_rel = num("xtol_rel", 0, 1, s.xtol_rel);
  s.ftol_rel = num("ftol_rel", 0, 1, s.ftol_rel);
  s.initial_step = num("initial_step", 1e-3, 1, s.initial_step);
  if (preset("mesh", name, gear::mesh_presets())) s.mesh = gear::parse_mesh_preset(name);
  s.input_steps = static_cast<int>(num("input_steps", 0, 2000, s.input_steps));  // 0: analyze_gear chooses
  s.fast_step = 1e-3 * num("fast_step_mm", 0, 50, s.fast_step * 1e3);
  if (s.input_steps > 0 && s.input_steps < 8) y.fail("search.input_steps", "at least 8 (or 0: analyze_gear's choice)");
  s.input_amplitude = 1e-3 * num("input_amplitude_mm", 1e-3, 100, s.input_amplitude * 1e3);
  if (n["confirm"]) s.confirm = y.boolean(n["confirm"], "search.confirm");
  if (n["calibrate_at_base"]) s.calibrate_at_base = y.boolean(n["calibrate_at_base"], "search.calibrate_at_base");
  if (preset("confirm_mesh", name, gear::mesh_presets())) s.confirm_mesh = gear::parse_mesh_preset(name);
  if (preset("confirm_scope", name, gear::scopes())) s.confirm_scope = gear::parse_scope(name);
  s.confirm_rounds = static_cast<int>(num("confirm_rounds", 1, 10, s.confirm_rounds));
  s.parallel_starts = static_cast<int>(num("parallel_starts", 1, 64, s.parallel_starts));
}

}  // namespace

const std::vector<std::string>& search_algorithms() {
  static const std::vector<std::string> names{"cobyla", "auglag_bobyqa", "isres", "direct"};  // SearchAlgorithm's order
  return names;
}
SearchAlgorithm parse_search_algorithm(const std::string& s) {
  return parse_choice<SearchAlgorithm>(search_algorithms(), s, "search algorithm");
}
std::string to_string(SearchAlgorithm a) { return choice_name(search_algorithms(), a); }

std::string CountCombination::choices_text() const {
  std::string t;
  for (const auto& [k, v] : choices) t += (t.empty() ? "" : "; ") + k + "=" + v;
  return t;
}

SizingSpec load_sizing_spec(const std::string& path) {
  model::YamlAccess y(path);
  const YAML::Node root = y.load();
  y.allow_keys(root, "",
               {"model", "description", "base", "parameters", "counts", "choices", "targets", "objective", "lengths", "tolerances",
                "search"});
  if (y.text(root["model"], "model") != "gear_spec") y.fail("model", "expected 'gear_spec'");
  SizingSpec s;
  s.file = path;
  fs::path base = y.text(root["base"], "base");
  if (base.is_relative()) base = fs::path(path).parent_path() / base;
  s.base_file = fs::absolute(base).lexically_normal().string();
  try {
    s.base = YAML::LoadFile(s.base_file);
    s.base_design = gear::load_gear_design(s.base_file);
  } catch (const InputError& e) {
    y.fail("base", e.what());
  } catch (const std::exception& e) {
    y.fail("base", std::string("cannot read the base design: ") + e.what());
  }
  absolutise_files(s.base, fs::path(s.base_file).parent_path());
  normalise_common_length(s.base, s.base_design);
  s.T_hot_C = s.base_design.T_hi_C;  // the hottest temperature of the base design's range, unless targets say
  read_targets(y, root["targets"], s);
  read_parameters(y, root["parameters"], s);
  read_counts(y, root["counts"], s);
  read_choices(y, root["choices"], s);
  if (root["objective"]) {
    const std::string o = y.text(root["objective"], "objective");
    if (o == "min_total_mass") s.objective = Objective::MinTotalMass;
    else if (o == "max_stall_force") s.objective = Objective::MaxStallForce;
    else if (o == "min_magnet_volume") s.objective = Objective::MinMagnetVolume;
    else y.fail("objective", "expected min_total_mass, max_stall_force or min_magnet_volume (got '" + o + "')");
  }
  if (root["lengths"]) {
    const std::string l = y.text(root["lengths"], "lengths");
    if (l != "derived" && l != "fixed") y.fail("lengths", "expected derived or fixed (got '" + l + "')");
    s.derive_lengths = l == "derived";
  }
  if (const YAML::Node t = root["tolerances"]) {
    y.require_map(t, "tolerances");
    y.unique_keys(t, "tolerances");
    for (const auto& kv : t) {
      ToleranceItem it;
      it.key = kv.first.Scalar();
      it.half_width = y.positive(kv.second, "tolerances." + it.key);
      if (it.key == "stator.magnet.Br_percent" || it.key == "fast.magnet.Br_percent") {
        it.kind = it.key[0] == 's' ? ToleranceItem::Kind::StatorBr : ToleranceItem::Kind::FastBr;
        if (it.half_width >= 20) y.fail("tolerances." + it.key, "a remanence spread of 20 % or more is not a tolerance");
      } else {
        const YAML::Node v = node_at(s.base, it.key);
        if (!v || !v.IsScalar())
          y.fail("tolerances." + it.key, "not a number in the base design " + s.base_file +
                                             " (or stator.magnet.Br_percent, fast.magnet.Br_percent)");
        y.number(v, it.key);
      }
      s.tolerances.push_back(it);
    }
  }
  if (s.stall_quantile > 0 && s.tolerances.empty())
    y.fail("targets.stall_force_N.quantile", "needs tolerances: (the spread it is a quantile of)");
  read_search(y, root["search"], s.search);
  if (s.f_n_device && (!s.search.confirm || s.search.confirm_scope != gear::Scope::Device))
    y.fail("targets.natural_frequency_Hz.scope", "device needs search.confirm: true and search.confirm_scope: device");
  return s;
}

}  // namespace zg::opt
