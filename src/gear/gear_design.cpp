// Reading and validating `model: tubular_gear` files. Every check names the key it is about;
// the radial and axial consistency checks are the ones that make an expansion always valid.
#include "gear/gear_design.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "common/named_choice.hpp"
#include "gear/gear_materials.hpp"
#include "model/yaml_access.hpp"

namespace zg::gear {
namespace {
constexpr double kMm = 1e-3;
constexpr double kMinFeature = 0.01 * kMm;  // the mesher works down to ~1e-3 mm; keep a margin
constexpr double kMaxLength = 1e5 * kMm;
constexpr double kMaxStructuralMass = 100;  // kg; more is a unit slip (grams), not a tubular gear's hardware

std::string mm(double metres) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", metres / kMm);
  return b;
}

const char* const kMetresHint = "every length in the file is below 1 mm: lengths are in mm: were they typed in metres?";

// The lengths of a document (keys ending in _mm, at any depth): how many, and the largest.
void scan_lengths(const YAML::Node& n, int& count, double& largest) {
  if (n.IsSequence())
    for (const auto& e : n) scan_lengths(e, count, largest);
  if (!n.IsMap()) return;
  for (const auto& kv : n) {
    const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
    if (kv.second.IsScalar() && k.size() > 3 && k.compare(k.size() - 3, 3, "_mm") == 0) {
      const char* text = kv.second.Scalar().c_str();
      char* end = nullptr;
      const double v = std::strtod(text, &end);
      if (end != text && std::isfinite(v)) ++count, largest = std::max(largest, std::abs(v));
    } else {
      scan_lengths(kv.second, count, largest);
    }
  }
}

// True when the file gives lengths and every one of them is below 1 mm.
bool lengths_look_like_metres(const YAML::Node& root) {
  int count = 0;
  double largest = 0;
  scan_lengths(root, count, largest);
  return count > 0 && largest < 1;
}

std::string fmt_C(double T) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", T);
  return b;
}

class Parser {
 public:
  explicit Parser(const std::string& path) : y_(path), base_(std::filesystem::path(path).parent_path()) {}
  // An already loaded document; `name` stands for its file in messages and anchors relative paths.
  Parser(const YAML::Node& root, const std::string& name) : Parser(name) { root_ = root, in_memory_ = true; }
  Parser(const Parser&) = delete;  // materials_ refers to y_
  Parser& operator=(const Parser&) = delete;
  GearDesign parse();

 private:
  GearDesign parse_document(const YAML::Node& root);
  // A length in mm (> 0 and >= 0.01 mm, or >= 0 when `zero_ok`), returned in metres.
  double length(const YAML::Node& n, const std::string& key, bool zero_ok = false) const {
    const double v = y_.number(n, key) * kMm;
    if (zero_ok ? v < 0 : !(v > 0)) y_.fail(key, zero_ok ? "must be >= 0" : "must be > 0 (got " + n.Scalar() + ")");
    if (v > 0 && v < kMinFeature) y_.fail(key, "is below 0.01 mm: too small to mesh (lengths are in mm: typed in metres?)");
    if (v > kMaxLength) y_.fail(key, "is above 1e5 mm");
    return v;
  }
  int count(const YAML::Node& n, const std::string& key, bool even) const {
    const double v = y_.number(n, key);
    if (v != std::floor(v) || v < 1 || v > 10000) y_.fail(key, "expected a whole number from 1 to 10000");
    if (even && static_cast<int>(v) % 2 != 0)
      y_.fail(key, "must be even: magnetisation alternates +z/-z, so a common length holds whole pole pairs (got " +
                       n.Scalar() + ")");
    return static_cast<int>(v);
  }
  GearMaterial material(const YAML::Node& n, const std::string& key) const { return materials_.material(n, key); }
  MagnetStack stack(const YAML::Node& n, const std::string& key, double& pitch_L) const;
  // `sleeve: {material: copper, thickness_mm: 0.5}` under stator: or fast:.
  Sleeve sleeve(const YAML::Node& n, const std::string& key) const {
    Sleeve v;
    if (!n) return v;
    y_.require_map(n, key);
    y_.allow_keys(n, key, {"material", "thickness_mm"});
    v.material = material(n["material"], key + ".material");
    if (!v.material.magnetically_air())
      y_.fail(key + ".material", "'" + v.material.name + "' is magnetic: a damping sleeve must be non-magnetic (copper, aluminium, ...)");
    if (!(v.material.conductivity > 0) || v.material.laminated)
      y_.fail(key + ".material", "'" + v.material.name + "' carries no eddy current (not conducting, or laminated): a sleeve would only add mass");
    v.thickness = length(n["thickness_mm"], key + ".thickness_mm");
    return v;
  }
  void radii(const YAML::Node& n, const std::string& key, double& r0, double& r1) const {
    r0 = length(n["r_inner_mm"], key + ".r_inner_mm", true);
    r1 = length(n["r_outer_mm"], key + ".r_outer_mm");
    if (!(r1 > r0)) y_.fail(key + ".r_outer_mm", "must exceed r_inner_mm (" + mm(r0) + " mm)");
    if (r1 - r0 < kMinFeature)
      y_.fail(key + ".r_outer_mm", "radial thickness " + mm(r1 - r0) + " mm, below 0.01 mm: too thin to mesh (lengths are in mm: typed in metres?)");
  }
  // Checks the common length given directly or through a pitch; the first one given wins.
  void common_length(double L, const std::string& key, GearDesign& d) const {
    if (d.L == 0) {
      d.L = L, L_key_ = key;
    } else if (std::abs(L - d.L) > 1e-4 * d.L) {
      y_.fail(key, "gives a common length of " + mm(L) + " mm but " + L_key_ + " gives " + mm(d.L) + " mm");
    }
  }

  model::YamlAccess y_;
  std::filesystem::path base_;
  GearMaterialReader materials_{y_, base_};
  mutable std::string L_key_;
  YAML::Node root_;  // the document, when in_memory_ (else the file is loaded)
  bool in_memory_ = false;
};


MagnetStack Parser::stack(const YAML::Node& n, const std::string& key, double& pitch_L) const {
  MagnetStack s;
  s.poles = count(n["poles"], key + ".poles", true);
  s.magnet = material(n["magnet"], key + ".magnet");
  if (s.magnet.kind != GearMaterial::Kind::Magnet) y_.fail(key + ".magnet", "'" + s.magnet.name + "' is not a magnet");
  radii(n, key, s.r_inner, s.r_outer);
  if (const YAML::Node c = n["concentrator"]) {
    const std::string ck = key + ".concentrator";
    y_.require_map(c, ck);
    y_.allow_keys(c, ck, {"material", "length_mm"});
    s.has_concentrator = true;
    s.concentrator = material(c["material"], ck + ".material");
    if (s.concentrator.kind == GearMaterial::Kind::Magnet) y_.fail(ck + ".material", "a concentrator is not a magnet");
    s.concentrator_length = length(c["length_mm"], ck + ".length_mm");
  }
  pitch_L = n["pole_pitch_mm"] ? length(n["pole_pitch_mm"], key + ".pole_pitch_mm") * s.poles : 0;
  return s;
}

GearDesign Parser::parse() {
  if (in_memory_ && !root_.IsMap()) y_.fail("", "expected a YAML map at the top level");
  const YAML::Node root = in_memory_ ? root_ : y_.load();
  // Lengths typed in metres fail somewhere ("too thin to mesh", a gap of 0 mm): say why.
  const bool metres = lengths_look_like_metres(root);
  try {
    GearDesign d = parse_document(root);
    if (metres) d.warnings.push_back(kMetresHint);
    return d;
  } catch (const InputError& e) {
    if (!metres) throw;
    throw InputError(e.file(), e.key(), e.detail() + " (" + kMetresHint + ")");
  }
}

GearDesign Parser::parse_document(const YAML::Node& root) {
  y_.allow_keys(root, "", {"model", "description", "temperature_C", "temperature_range_C", "scope", "mesh_quality",
                           "fast_mesh_quality",
                           "common_length_mm", "periods", "structural_mass_kg", "materials", "stator", "input", "fast",
                           "operating_case"});
  const std::string kind = y_.text(root["model"], "model");
  if (kind != "tubular_gear") y_.fail("model", "expected 'tubular_gear' here (got '" + kind + "')");
  GearDesign d;
  d.file = y_.file();
  if (root["description"]) d.description = y_.text(root["description"], "description");
  if (const YAML::Node m = root["materials"]) {
    y_.require_map(m, "materials");
    y_.unique_keys(m, "materials");
    for (const auto& kv : m) {
      const std::string name = kv.first.Scalar();
      if (name == "gap_air") y_.fail("materials.gap_air", "reserved: the expansion names the air gaps' material so");
      materials_.define(name, kv.second, "materials." + name);
    }
  }

  d.temperature_C = y_.number_or(root, "temperature_C", "temperature_C", 20);
  if (d.temperature_C < -273.15) y_.fail("temperature_C", "below absolute zero");
  d.T_lo_C = 15, d.T_hi_C = 95;  // the default study range
  if (const YAML::Node t = root["temperature_range_C"]) {
    if (!t.IsSequence() || t.size() != 2) y_.fail("temperature_range_C", "expected [low, high] in C");
    d.T_lo_C = y_.number(t[0], "temperature_range_C[0]"), d.T_hi_C = y_.number(t[1], "temperature_range_C[1]");
    if (!(d.T_hi_C > d.T_lo_C))
      y_.fail("temperature_range_C", "reversed or empty range [" + t[0].Scalar() + ", " + t[1].Scalar() +
                                         "]: give [low, high] with low < high");
    if (d.T_lo_C < -273.15) y_.fail("temperature_range_C", "below absolute zero");
  }
  if (root["scope"]) {
    const std::string scope = y_.text(root["scope"], "scope");
    try {
      d.scope = parse_scope(scope);
    } catch (const std::invalid_argument&) {
      y_.fail("scope", "expected cell or device (got '" + scope + "')");
    }
  }
  // A mesh preset named at `key`, refused naming the presets otherwise.
  const auto preset_at = [&](const char* key) {
    const std::string preset = y_.text(root[key], key);
    try {
      return parse_mesh_preset(preset);
    } catch (const std::invalid_argument&) {
      y_.fail(key, "expected " + mesh_presets_text() + " (got '" + preset + "')");
    }
  };
  if (root["mesh_quality"]) d.mesh_quality = preset_at("mesh_quality");
  if (root["fast_mesh_quality"]) d.fast_mesh_quality = preset_at("fast_mesh_quality");
  if (const YAML::Node oc = root["operating_case"]) {
    // The motion the working-amplitude figures (k_a effective, f_n effective) are for: the
    // input's amplitude (the fast stage's is n times it) or the fast stage's own, and where
    // it comes from.
    y_.require_map(oc, "operating_case");
    y_.allow_keys(oc, "operating_case", {"input_amplitude_mm", "fast_amplitude_mm", "source"});
    if (!oc["source"]) y_.fail("operating_case.source", "missing: say where the amplitude comes from");
    d.operating_source = y_.text(oc["source"], "operating_case.source");
    if (!oc["input_amplitude_mm"] == !oc["fast_amplitude_mm"])
      y_.fail("operating_case", "give exactly one of input_amplitude_mm and fast_amplitude_mm");
    if (oc["input_amplitude_mm"]) d.operating_input_amplitude = length(oc["input_amplitude_mm"], "operating_case.input_amplitude_mm");
    if (oc["fast_amplitude_mm"]) d.operating_fast_amplitude = length(oc["fast_amplitude_mm"], "operating_case.fast_amplitude_mm");
  }
  d.periods = count(root["periods"], "periods", false);
  d.structural_mass = y_.number_or(root, "structural_mass_kg", "structural_mass_kg", 0);
  if (d.structural_mass < 0) y_.fail("structural_mass_kg", "must be >= 0 kg");
  if (d.structural_mass > kMaxStructuralMass)
    y_.fail("structural_mass_kg", "is " + root["structural_mass_kg"].Scalar() +
                                      " kg: implausible for a gear's bearings, end caps and fasteners (kg expected: grams?); at most 100 kg");
  if (root["common_length_mm"]) common_length(length(root["common_length_mm"], "common_length_mm"), "common_length_mm", d);

  // --- stator and housing
  const YAML::Node st = root["stator"];
  y_.require_map(st, "stator");
  y_.allow_keys(st, "stator", {"poles", "magnet", "concentrator", "r_inner_mm", "r_outer_mm", "pole_pitch_mm", "housing", "sleeve"});
  double L_from = 0;
  d.stator = stack(st, "stator", L_from);
  d.stator_sleeve = sleeve(st["sleeve"], "stator.sleeve");
  if (L_from > 0) common_length(L_from, "stator.pole_pitch_mm", d);
  if (const YAML::Node h = st["housing"]) {
    y_.require_map(h, "stator.housing");
    y_.allow_keys(h, "stator.housing", {"material", "r_outer_mm", "length_mm", "fins"});
    d.housing = material(h["material"], "stator.housing.material");
    if (d.housing.kind == GearMaterial::Kind::Magnet) y_.fail("stator.housing.material", "a housing is not a magnet");
    d.housing_r_outer = length(h["r_outer_mm"], "stator.housing.r_outer_mm");
    if (d.housing_r_outer - d.stator.r_outer < kMinFeature)
      y_.fail("stator.housing.r_outer_mm", "the housing must lie outside the stator magnets (r_outer " +
                                               mm(d.stator.r_outer) + " mm)");
    if (h["length_mm"]) d.housing_length = length(h["length_mm"], "stator.housing.length_mm");
    if (const YAML::Node f = h["fins"]) {
      y_.require_map(f, "stator.housing.fins");
      y_.allow_keys(f, "stator.housing.fins", {"r_outer_mm", "fill_fraction"});
      d.has_fins = true;
      d.fins_r_outer = length(f["r_outer_mm"], "stator.housing.fins.r_outer_mm");
      if (d.fins_r_outer - d.housing_r_outer < kMinFeature)
        y_.fail("stator.housing.fins.r_outer_mm", "fins must reach beyond the housing wall (" + mm(d.housing_r_outer) + " mm)");
      d.fins_fill = y_.positive(f["fill_fraction"], "stator.housing.fins.fill_fraction");
      if (d.fins_fill > 1) y_.fail("stator.housing.fins.fill_fraction", "a fraction of the fin annulus: at most 1");
      if (!d.housing.magnetically_air())
        y_.fail("stator.housing.fins", "fins are modelled by their mass only: allowed on a non-magnetic housing only");
    }
  }

  // --- input stage
  const YAML::Node in = root["input"];
  y_.require_map(in, "input");
  y_.allow_keys(in, "input", {"teeth", "tooth_pitch_mm", "tooth", "spacer", "tube", "stroke_mm"});
  d.teeth = count(in["teeth"], "input.teeth", false);
  if (in["tooth_pitch_mm"]) common_length(length(in["tooth_pitch_mm"], "input.tooth_pitch_mm") * d.teeth, "input.tooth_pitch_mm", d);
  const YAML::Node tooth = in["tooth"];
  y_.require_map(tooth, "input.tooth");
  y_.allow_keys(tooth, "input.tooth", {"material", "length_mm", "r_inner_mm", "r_outer_mm"});
  d.tooth = material(tooth["material"], "input.tooth.material");
  if (d.tooth.kind == GearMaterial::Kind::Magnet || d.tooth.magnetically_air())
    y_.fail("input.tooth.material", "teeth must be soft magnetic (steel): they modulate the stator field");
  d.tooth_length = length(tooth["length_mm"], "input.tooth.length_mm");
  radii(tooth, "input.tooth", d.tooth_r_inner, d.tooth_r_outer);
  d.spacer = in["spacer"] ? material(in["spacer"], "input.spacer") : materials_.library("air", "input.spacer");
  if (d.spacer.kind == GearMaterial::Kind::Magnet) y_.fail("input.spacer", "a spacer is not a magnet");
  if (const YAML::Node t = in["tube"]) {
    y_.require_map(t, "input.tube");
    y_.allow_keys(t, "input.tube", {"material", "thickness_mm", "side", "length_mm"});
    d.tube = material(t["material"], "input.tube.material");
    if (d.tube.kind == GearMaterial::Kind::Magnet) y_.fail("input.tube.material", "a tube is not a magnet");
    d.tube_thickness = length(t["thickness_mm"], "input.tube.thickness_mm");
    const std::string side = t["side"] ? y_.text(t["side"], "input.tube.side") : "outer";
    if (side != "outer" && side != "inner") y_.fail("input.tube.side", "expected outer or inner (got '" + side + "')");
    d.tube_outer_side = side == "outer";
    if (t["length_mm"]) d.tube_length = length(t["length_mm"], "input.tube.length_mm");
  }
  if (in["stroke_mm"]) d.stroke = length(in["stroke_mm"], "input.stroke_mm");

  // --- fast stage and shaft
  const YAML::Node fa = root["fast"];
  y_.require_map(fa, "fast");
  y_.allow_keys(fa, "fast", {"poles", "magnet", "concentrator", "r_inner_mm", "r_outer_mm", "pole_pitch_mm", "shaft", "sleeve"});
  d.fast = stack(fa, "fast", L_from);
  d.fast_sleeve = sleeve(fa["sleeve"], "fast.sleeve");
  if (L_from > 0) common_length(L_from, "fast.pole_pitch_mm", d);
  if (const YAML::Node s = fa["shaft"]) {
    y_.require_map(s, "fast.shaft");
    y_.allow_keys(s, "fast.shaft", {"material", "r_outer_mm", "length_mm"});
    d.shaft = material(s["material"], "fast.shaft.material");
    if (d.shaft.kind == GearMaterial::Kind::Magnet) y_.fail("fast.shaft.material", "a shaft is not a magnet");
    d.shaft_r_outer = length(s["r_outer_mm"], "fast.shaft.r_outer_mm");
    if (s["length_mm"]) d.shaft_length = length(s["length_mm"], "fast.shaft.length_mm");
  }
  if (d.L == 0)
    y_.fail("common_length_mm", "missing: give it, or one of input.tooth_pitch_mm, stator.pole_pitch_mm, fast.pole_pitch_mm");

  // --- gearing. The teeth (N_s per L) modulate the stator's p_0-pole-pair field; the product
  // has space harmonics |N_s -+ p_0|. The fast stage couples to the difference harmonic only
  // if its own pole pairs p_f equal |N_s - p_0| (derivation in gear_expand.cpp); any other
  // count averages to no net force over L: no gearing. p_f = p_0 would instead lock the fast
  // stage to the stator's fundamental directly (N_s = 2 p_0: a 2:1 ratio in name only).
  const int p0 = d.stator.poles / 2, pf = d.fast.poles / 2;
  if (d.teeth == p0) y_.fail("input.teeth", "equals the stator pole pairs: the modulated field has no travelling harmonic");
  if (pf != std::abs(d.teeth - p0))
    y_.fail("fast.poles", "gives " + std::to_string(pf) + " pole pair(s) per common length; gearing needs |teeth - stator pole pairs| = |" +
                              std::to_string(d.teeth) + " - " + std::to_string(p0) + "| = " + std::to_string(std::abs(d.teeth - p0)) +
                              " pole pair(s), i.e. fast.poles: " + std::to_string(2 * std::abs(d.teeth - p0)));
  if (pf == p0) y_.fail("fast.poles", "equals stator.poles: the fast stage would lock to the stator field directly");

  // --- axial consistency within a pitch
  const auto pitch_check = [&](const MagnetStack& s, const std::string& key) {
    const double tau = d.L / s.poles;
    if (s.has_concentrator && s.concentrator_length > tau - kMinFeature)
      y_.fail(key + ".concentrator.length_mm", "is " + mm(s.concentrator_length) + " mm, not shorter than the pole pitch " +
                                                   mm(tau) + " mm (common length / poles): no room for the magnet");
  };
  pitch_check(d.stator, "stator");
  pitch_check(d.fast, "fast");
  if (d.tooth_length > d.tooth_pitch() - kMinFeature)
    y_.fail("input.tooth.length_mm", "is " + mm(d.tooth_length) + " mm, not shorter than the tooth pitch " + mm(d.tooth_pitch()) +
                                         " mm (common length / teeth): the teeth would merge into a tube");

  // --- radial order from the axis: shaft, fast magnets, gap, teeth (tube), gap, stator, housing
  const auto gap = [&](double r_in, double r_out, const std::string& key, const std::string& what) {
    if (r_out - r_in < kMinFeature)
      y_.fail(key, what + (r_out < r_in ? ": the stages overlap by " + mm(r_in - r_out) + " mm"
                                        : ": the gap is " + mm(r_out - r_in) + " mm (it must be > 0)"));
  };
  if (fa["shaft"] && d.shaft_r_outer > d.fast.r_inner + 1e-12)
    y_.fail("fast.shaft.r_outer_mm", "the shaft (r <= " + mm(d.shaft_r_outer) + " mm) overlaps the fast magnets (from r = " +
                                         mm(d.fast.r_inner) + " mm)");
  gap(d.fast.r_outer, d.tooth_r_inner, "input.tooth.r_inner_mm", "inner air gap between fast magnets and teeth");
  gap(d.tooth_r_outer, d.stator.r_inner, "stator.r_inner_mm", "outer air gap between teeth and stator magnets");
  // Running clearances: from the sleeves' faces to the teeth or the tube.
  const double r_in_out = d.tooth_r_outer + (in["tube"] && d.tube_outer_side ? d.tube_thickness : 0);
  const double r_in_in = d.tooth_r_inner - (in["tube"] && !d.tube_outer_side ? d.tube_thickness : 0);
  const std::string inner_face = in["tube"] && !d.tube_outer_side ? "tube" : "teeth";
  const std::string outer_face = in["tube"] && d.tube_outer_side ? "tube" : "teeth";
  if (in["tube"]) {
    if (d.tube_outer_side)
      gap(r_in_out, d.stator.r_inner, "input.tube.thickness_mm", "clearance between tube and stator");
    else
      gap(d.fast.r_outer, r_in_in, "input.tube.thickness_mm", "clearance between fast magnets and tube");
  }
  if (d.stator_sleeve.present())
    gap(r_in_out, d.stator_r_running(), "stator.sleeve.thickness_mm", "clearance between " + outer_face + " and the stator's sleeve");
  if (d.fast_sleeve.present())
    gap(d.fast_r_running(), r_in_in, "fast.sleeve.thickness_mm", "clearance between the fast stage's sleeve and " + inner_face);

  // --- lengths of the parts that run beyond the stacks (defaults: the stack lengths)
  const auto at_least = [&](double& v, double stack, const std::string& key, const std::string& what) {
    if (v == 0) v = stack;
    if (v < stack - 1e-9) y_.fail(key, "is " + mm(v) + " mm, shorter than the " + what + " (" + mm(stack) + " mm)");
  };
  if (st["housing"]) at_least(d.housing_length, d.stator_stack_length(), "stator.housing.length_mm", "stator stack");
  if (in["tube"]) at_least(d.tube_length, d.teeth_stack_length(), "input.tube.length_mm", "teeth stack");
  if (fa["shaft"]) at_least(d.shaft_length, d.fast_stack_length(), "fast.shaft.length_mm", "fast stack");
  // The fast stage travels n times the input stroke each way inside the housing.
  if (d.stroke > 0 && st["housing"]) {
    const double fast_len = std::max(d.shaft_length, d.fast_stack_length());
    const double need = fast_len + 2 * std::abs(kinematic_ratio(d)) * d.stroke;
    if (need > d.housing_length + 1e-9)
      y_.fail("input.stroke_mm", "+-" + mm(d.stroke) + " mm at the input moves the fast stage +-" +
                                     mm(std::abs(kinematic_ratio(d)) * d.stroke) + " mm: it needs " + mm(need) +
                                     " mm of housing, stator.housing.length_mm is " + mm(d.housing_length) + " mm");
  }

  // --- magnets within their temperature limits over the whole range
  for (const MagnetStack* s : {&d.stator, &d.fast}) {
    const auto limit = [&](double T, const char* key) {
      if (T > s->magnet.T_max_C)
        y_.fail(key, "reaches " + fmt_C(T) + " C, above the maximum working temperature of '" + s->magnet.name + "' (" +
                         fmt_C(s->magnet.T_max_C) + " C)");
      if (s->magnet.Br_at(T) <= 0) y_.fail(key, "the remanence of '" + s->magnet.name + "' falls to zero at " + fmt_C(T) + " C");
    };
    limit(d.temperature_C, "temperature_C");
    limit(d.T_hi_C, "temperature_range_C");
    limit(d.T_lo_C, "temperature_range_C");
  }
  return d;
}

}  // namespace

double GearDesign::stator_stack_length() const {
  return periods * L + (stator.has_concentrator ? stator.concentrator_length : 0);
}
double GearDesign::fast_stack_length() const { return periods * L + (fast.has_concentrator ? fast.concentrator_length : 0); }
double GearDesign::teeth_stack_length() const { return periods * L - tooth_pitch() + tooth_length; }

// Shifting by L/2 moves the teeth by N_s/2 pitches (onto teeth only if N_s is even) and every
// magnet stack by p pole pitches (reversing it if p is odd). With N_s even and p_0 odd,
// p_f = |N_s - p_0| is odd too: the whole field reverses, A(z + L/2) = -A(z).
bool GearDesign::antiperiodic_half_cell() const { return teeth % 2 == 0 && (stator.poles / 2) % 2 == 1; }

const std::vector<std::string>& mesh_presets() {
  static const std::vector<std::string> presets{"coarse", "draft", "normal", "fine"};  // MeshPreset's order
  return presets;
}
std::string mesh_presets_text() { return choices_text(mesh_presets()); }

int gap_layers(MeshPreset p) {
  switch (p) {
    case MeshPreset::Coarse: return 2;
    case MeshPreset::Draft: return 3;
    case MeshPreset::Normal: return 4;
    case MeshPreset::Fine: return 6;
  }
  return 3;
}
MeshPreset fast_stage_mesh(const GearDesign& d) { return d.fast_mesh_quality.value_or(d.mesh_quality); }

void set_mesh_preset(GearDesign& d, MeshPreset p) {
  d.mesh_quality = p;
  d.fast_mesh_quality.reset();
}

MeshPreset parse_mesh_preset(const std::string& s) { return parse_choice<MeshPreset>(mesh_presets(), s, "mesh preset"); }
std::string to_string(MeshPreset p) { return choice_name(mesh_presets(), p); }

const std::vector<std::string>& scopes() {
  static const std::vector<std::string> names{"cell", "device"};  // Scope's order
  return names;
}
Scope parse_scope(const std::string& s) { return parse_choice<Scope>(scopes(), s, "scope"); }
std::string to_string(Scope s) { return choice_name(scopes(), s); }

GearDesign load_gear_design(const std::string& path) { return Parser(path).parse(); }
GearDesign load_gear_design(const YAML::Node& root, const std::string& name_for_errors) {
  return Parser(root, name_for_errors).parse();
}

}  // namespace zg::gear
