#include "tva/ztva_parameters.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "common/input_error.hpp"
#include "report/atomic_file.hpp"
#include "tva/parameter_file.hpp"

namespace zg::tva {
namespace {

constexpr double kMm = 1e-3;        // [m per mm]
constexpr double kNPerMm = 1e3;     // [N/m per N/mm]
constexpr double kAbsoluteZero = -273.15;

std::optional<double> scaled(const std::optional<double>& x, double factor) {
  if (!x) return std::nullopt;
  return *x * factor;
}

// 12 significant digits: unit conversions (0.082 m -> 82 mm) print without binary noise, and the
// value read back differs by < 1e-12 relative.
std::string num(double x) { return fmt::format("{:.12g}", x); }

}  // namespace

double ZtvaParameters::c_a() const { return 2 * zeta * std::sqrt(k_a * m_a); }
double ZtvaParameters::omega_a() const { return std::sqrt(k_a / m_a); }
double ZtvaParameters::natural_frequency_Hz() const { return omega_a() / (2 * M_PI); }

std::optional<double> ZtvaParameters::stall_force_at_temperature() const {
  if (!stall_force) return std::nullopt;
  if (!temperature || !stall_force_reference_temperature) return stall_force;
  return *stall_force + stall_force_slope * (*temperature - *stall_force_reference_temperature);
}

std::optional<double> ZtvaParameters::fast_stroke_limit() const {
  if (fast_stroke) return fast_stroke;
  if (input_stroke) return n * *input_stroke;
  return std::nullopt;
}

void validate_ztva_parameters(const ZtvaParameters& p, const std::string& file) {
  auto bad = [&](const std::string& key, const std::string& what) { throw InputError(file, key, what); };
  // The gear multiplies the input motion; n < 1 would be a reducer, which cannot match impedances
  // the way the Z-TVA needs (n = 1 is the plain absorber, allowed for comparisons).
  if (!(p.n >= 1) || !std::isfinite(p.n)) bad("n", "the gear ratio must be a number >= 1");
  if (!(p.k_a > 0) || !std::isfinite(p.k_a)) bad("k_a_N_per_mm", "the fast-stage stiffness must be positive");
  if (!(p.m_a > 0) || !std::isfinite(p.m_a)) bad("m_a_kg", "the fast-stage mass must be positive");
  // zeta >= 1 is an over-damped absorber: no tuned resonance, and eq. 25 has no meaning.
  if (!(p.zeta >= 0 && p.zeta < 1)) bad("zeta", "the damping ratio must be in [0, 1)");
  if (p.k_in && !(*p.k_in > 0)) bad("k_in_N_per_mm", "the input stiffness must be positive");
  if (p.f_n && !(*p.f_n > 0)) bad("f_n_Hz", "the natural frequency must be positive");
  if (p.stall_force && !(*p.stall_force > 0)) bad("stall_force_N", "the stall force must be positive");
  if (p.stall_force_reference_temperature && !(*p.stall_force_reference_temperature > kAbsoluteZero))
    bad("stall_force_reference_temperature_C", "below absolute zero");
  if (p.temperature && !(*p.temperature > kAbsoluteZero)) bad("temperature_C", "below absolute zero");
  if (!(p.structural_mass >= 0)) bad("structural_mass_kg", "the structural mass must not be negative");
  if (p.envelope.outer_diameter && !(*p.envelope.outer_diameter > 0))
    bad("envelope.outer_diameter_mm", "must be positive");
  if (p.envelope.length && !(*p.envelope.length > 0)) bad("envelope.length_mm", "must be positive");
  if (p.input_stroke && !(*p.input_stroke > 0)) bad("input_stroke_mm", "must be positive");
  if (p.fast_stroke && !(*p.fast_stroke > 0)) bad("fast_stroke_mm", "must be positive");
  if (!(p.friction_force >= 0)) bad("friction_N", "the Coulomb friction force must not be negative");
  const auto stall = p.stall_force_at_temperature();
  if (stall && !(*stall > 0)) bad("temperature_C", "the stall force extrapolated to this temperature is not positive");
}

ZtvaParameters ztva_parameters_from_file(const ParameterFile& f) {
  // "derived.*" holds figures written for people (f_a, c_a, n^2 k_a, ...); they are recomputed.
  f.reject_unknown_keys({"name", "source", "n", "k_a_N_per_mm", "m_a_kg", "zeta", "c_a_N_s_per_m",
                         "k_in_N_per_mm", "f_n_Hz", "stall_force_N", "stall_force_reference_temperature_C",
                         "stall_force_slope_N_per_C", "temperature_C", "structural_mass_kg",
                         "total_mass_kg", "envelope.outer_diameter_mm", "envelope.length_mm",
                         "input_stroke_mm", "fast_stroke_mm", "friction_N"},
                        "derived.");
  ZtvaParameters p;
  p.name = f.text("name", "ztva");
  p.source = f.text("source", "");
  p.n = f.number("n");
  p.k_a = require_positive(f, "k_a_N_per_mm") * kNPerMm;
  p.m_a = require_positive(f, "m_a_kg");

  // Damping: the ratio or the coefficient; both are accepted when they agree (JSON export has both).
  const auto zeta = f.optional_number("zeta");
  const auto c_a = optional_non_negative(f, "c_a_N_s_per_m");
  if (!zeta && !c_a) f.fail("zeta", "is missing: give zeta or c_a_N_s_per_m");
  p.zeta = zeta ? *zeta : *c_a / (2 * std::sqrt(p.k_a * p.m_a));
  if (zeta && c_a && std::abs(p.c_a() - *c_a) > 1e-3 * std::max(*c_a, 1e-9))
    f.fail("c_a_N_s_per_m", fmt::format("disagrees with zeta (zeta gives {} N s/m)", num(p.c_a())));

  p.k_in = scaled(optional_positive(f, "k_in_N_per_mm"), kNPerMm);
  p.f_n = optional_positive(f, "f_n_Hz");
  p.stall_force = optional_positive(f, "stall_force_N");
  p.stall_force_reference_temperature = f.optional_number("stall_force_reference_temperature_C");
  p.stall_force_slope = f.optional_number("stall_force_slope_N_per_C").value_or(0.0);
  p.temperature = f.optional_number("temperature_C");

  const auto structural = optional_non_negative(f, "structural_mass_kg");
  const auto total = optional_positive(f, "total_mass_kg");
  if (total && *total < p.m_a) f.fail("total_mass_kg", "is smaller than the fast-stage mass m_a_kg");
  p.structural_mass = structural ? *structural : (total ? *total - p.m_a : 0.0);
  if (structural && total && std::abs(*total - p.total_mass()) > 0.01 + 0.005 * *total)
    f.fail("total_mass_kg", fmt::format("disagrees with m_a_kg + structural_mass_kg = {} kg",
                                        num(p.total_mass())));

  p.envelope.outer_diameter = scaled(optional_positive(f, "envelope.outer_diameter_mm"), kMm);
  p.envelope.length = scaled(optional_positive(f, "envelope.length_mm"), kMm);
  p.input_stroke = scaled(optional_positive(f, "input_stroke_mm"), kMm);
  p.fast_stroke = scaled(optional_positive(f, "fast_stroke_mm"), kMm);
  p.friction_force = optional_non_negative(f, "friction_N").value_or(0.0);
  validate_ztva_parameters(p, f.file());
  return p;
}

ZtvaParameters read_ztva_parameters(const std::string& path) {
  return ztva_parameters_from_file(ParameterFile::load(path));
}

std::string ztva_parameters_to_yaml(const ZtvaParameters& p) {
  std::string s;
  auto line = [&](const std::string& key, const std::string& value, const std::string& comment) {
    s += fmt::format("{}: {}", key, value);
    if (!comment.empty()) s += "   # " + comment;
    s += "\n";
  };
  auto opt = [&](const std::string& key, const std::optional<double>& x, double to_file_units,
                 const std::string& comment) {
    if (x) line(key, num(*x / to_file_units), comment);
  };
  // JSON strings are valid YAML double-quoted scalars: this quotes any name safely.
  s += "# Z-TVA parameters (zgear). Units are part of every key; read by `zgear tva --absorber`.\n";
  line("name", nlohmann::json(p.name).dump(), "");
  if (!p.source.empty()) line("source", nlohmann::json(p.source).dump(), "");
  line("n", num(p.n), "gear ratio: fast-stage / input displacement");
  line("k_a_N_per_mm", num(p.k_a / kNPerMm), "fast-stage magnetic stiffness");
  line("m_a_kg", num(p.m_a), "fast-stage (inertial) mass");
  line("zeta", num(p.zeta), fmt::format("fast-stage damping ratio (c_a = {} N s/m, to the stator)", num(p.c_a())));
  opt("k_in_N_per_mm", p.k_in, kNPerMm,
      fmt::format("input stiffness, fast stage locked (n^2 k_a = {} N/mm)", num(p.input_stiffness_from_gear() / kNPerMm)));
  opt("f_n_Hz", p.f_n, 1.0, fmt::format("natural frequency, as the source gives it (sqrt(k_a/m_a)/2pi = {} Hz)", num(p.natural_frequency_Hz())));
  opt("stall_force_N", p.stall_force, 1.0, "maximum transmittable input force");
  opt("stall_force_reference_temperature_C", p.stall_force_reference_temperature, 1.0, "");
  if (p.stall_force_slope != 0) line("stall_force_slope_N_per_C", num(p.stall_force_slope), "");
  opt("temperature_C", p.temperature, 1.0, "working temperature");
  line("structural_mass_kg", num(p.structural_mass), "stator, input stage, housing, bearings");
  line("total_mass_kg", num(p.total_mass()), "m_a + structural mass");
  if (p.envelope.outer_diameter || p.envelope.length) {
    s += "envelope:\n";
    if (p.envelope.outer_diameter) s += "  outer_diameter_mm: " + num(*p.envelope.outer_diameter / kMm) + "\n";
    if (p.envelope.length) s += "  length_mm: " + num(*p.envelope.length / kMm) + "\n";
  }
  opt("input_stroke_mm", p.input_stroke, kMm, "allowed input displacement amplitude");
  opt("fast_stroke_mm", p.fast_stroke, kMm, "allowed fast-stage displacement amplitude");
  line("friction_N", num(p.friction_force), "Coulomb friction force of the input bearings");
  return s;
}

nlohmann::json ztva_parameters_to_json(const ZtvaParameters& p) {
  nlohmann::json j;
  auto opt = [&](const char* key, const std::optional<double>& x, double to_file_units) {
    if (x) j[key] = *x / to_file_units;
  };
  j["name"] = p.name;
  if (!p.source.empty()) j["source"] = p.source;
  j["n"] = p.n;
  j["k_a_N_per_mm"] = p.k_a / kNPerMm;
  j["m_a_kg"] = p.m_a;
  j["zeta"] = p.zeta;
  j["c_a_N_s_per_m"] = p.c_a();
  opt("k_in_N_per_mm", p.k_in, kNPerMm);
  opt("f_n_Hz", p.f_n, 1.0);
  opt("stall_force_N", p.stall_force, 1.0);
  opt("stall_force_reference_temperature_C", p.stall_force_reference_temperature, 1.0);
  j["stall_force_slope_N_per_C"] = p.stall_force_slope;
  opt("temperature_C", p.temperature, 1.0);
  j["structural_mass_kg"] = p.structural_mass;
  j["total_mass_kg"] = p.total_mass();
  if (p.envelope.outer_diameter) j["envelope"]["outer_diameter_mm"] = *p.envelope.outer_diameter / kMm;
  if (p.envelope.length) j["envelope"]["length_mm"] = *p.envelope.length / kMm;
  opt("input_stroke_mm", p.input_stroke, kMm);
  opt("fast_stroke_mm", p.fast_stroke, kMm);
  j["friction_N"] = p.friction_force;
  j["derived"] = {{"f_a_Hz", p.natural_frequency_Hz()},
                  {"n2_k_a_N_per_mm", p.input_stiffness_from_gear() / kNPerMm},
                  {"n2_m_a_kg", p.classic_equivalent_mass()}};
  return j;
}

void write_ztva_parameters(const ZtvaParameters& p, const std::string& path) {
  const std::string ext = extension_of(path);
  if (ext != ".yaml" && ext != ".yml" && ext != ".json")
    throw InputError(path, "", "unknown output type '" + ext + "': use .yaml, .yml or .json");
  const std::string text = ext == ".json" ? ztva_parameters_to_json(p).dump(2) + "\n" : ztva_parameters_to_yaml(p);
  report::write_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace zg::tva
