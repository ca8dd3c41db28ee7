#include "report/gear_report.hpp"

#include <fmt/core.h>

namespace zg::report {

nlohmann::json gear_figures_json(const gear::GearDesign& d, const gear::GearFigures& g) {
  auto or_null = [](double v, bool ok) { return ok ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json j;
  j["design"] = d.file;
  j["gear_ratio"] = {{"kinematic", g.ratio_kinematic},
                     {"displacement", or_null(g.ratio_displacement, g.ratio_displacement != 0)},
                     {"force", g.ratio_force},
                     {"stiffness", or_null(g.ratio_stiffness, g.ratio_stiffness > 0)},
                     {"stiffness_effective", or_null(g.ratio_stiffness_effective, g.ratio_stiffness_effective > 0)}};
  j["stall_force_N"] = g.stall_force;
  j["stall_shift_mm"] = g.stall_shift * 1e3;
  j["fast_stall_force_N"] = g.fast_stall_force;
  j["k_input_N_per_mm"] = g.k_input * 1e-3;
  j["input_equilibrium_mm"] = g.input_equilibrium * 1e3;
  j["k_a_N_per_mm"] = g.k_a * 1e-3;
  j["fast_equilibrium_mm"] = g.fast_equilibrium * 1e3;
  j["k_a_effective_N_per_mm"] = g.k_a_effective * 1e-3;
  j["working_amplitude_mm"] = g.working_amplitude * 1e3;
  j["mass_kg"] = {{"fast", g.masses.fast},       {"input", g.masses.input},           {"stator", g.masses.stator},
                  {"housing", g.masses.housing}, {"structural", g.masses.structural}, {"total", g.masses.total}};
  j["natural_frequency_Hz"] = g.natural_frequency;
  j["natural_frequency_effective_Hz"] = g.natural_frequency_effective;
  j["temperature_C"] = g.temperature_C;
  j["stall_force_vs_temperature"] = {{"temperature_C", g.temperatures_C}, {"stall_force_N", g.stall_vs_T}};
  j["stall_force_slope_N_per_C"] = g.stall_slope_N_per_C;
  j["cogging_N"] = {{"input", g.cogging_input}, {"fast", g.cogging_fast}};
  j["demagnetisation"] = {{"min_margin_kA_per_m", nullptr}, {"ok", nullptr}, {"note", "not computed yet"}};
  j["model"] = {{"scope", g.scope}, {"unknowns", g.unknowns}, {"solves", g.solves},
                {"positions", g.positions}, {"symbolic_analyses", g.analyses}, {"time_s", g.time_s}};
  j["notes"] = g.notes;
  return j;
}

std::string gear_figures_markdown(const gear::GearDesign& d, const gear::GearFigures& g) {
  std::string s = fmt::format("# Gear analysis: {}\n\n{}\n\n| quantity | value |\n|---|---|\n", d.file, d.description);
  auto row = [&](const std::string& q, const std::string& v) { s += "| " + q + " | " + v + " |\n"; };
  row("gear ratio, kinematic", fmt::format("{:.3f}", g.ratio_kinematic));
  row("gear ratio, displacement (d x_fast* / d s_input)", fmt::format("{:.3f}", g.ratio_displacement));
  row("gear ratio, force (stall input / stall fast)", fmt::format("{:.3f}", g.ratio_force));
  row("gear ratio, sqrt(k_in / k_a) local / effective", fmt::format("{:.3f} / {:.3f}", g.ratio_stiffness, g.ratio_stiffness_effective));
  row("stall force (input, fast locked)", fmt::format("{:.1f} N at {:.3f} mm", g.stall_force, g.stall_shift * 1e3));
  row("fast-stage stall force", fmt::format("{:.1f} N", g.fast_stall_force));
  row("input stiffness k_in", fmt::format("{:.1f} N/mm (equilibrium {:.3f} mm)", g.k_input * 1e-3, g.input_equilibrium * 1e3));
  row("fast-stage stiffness k_a, local", fmt::format("{:.2f} N/mm (equilibrium {:.2f} mm)", g.k_a * 1e-3, g.fast_equilibrium * 1e3));
  row("fast-stage stiffness k_a, effective", fmt::format("{:.2f} N/mm at {:.2f} mm amplitude", g.k_a_effective * 1e-3, g.working_amplitude * 1e3));
  row("natural frequency, local / effective", fmt::format("{:.2f} / {:.2f} Hz", g.natural_frequency, g.natural_frequency_effective));
  row("masses fast / input / stator / housing / structural / total",
      fmt::format("{:.3f} / {:.3f} / {:.3f} / {:.3f} / {:.3f} / {:.3f} kg", g.masses.fast, g.masses.input, g.masses.stator,
                  g.masses.housing, g.masses.structural, g.masses.total));
  row("cogging input / fast", fmt::format("{:.1f} / {:.1f} N", g.cogging_input, g.cogging_fast));
  row("stall force slope", fmt::format("{:.2f} N/C", g.stall_slope_N_per_C));
  row("model", fmt::format("{} scope, {} unknowns, {} solves, {:.1f} s", g.scope, g.unknowns, g.solves, g.time_s));
  s += "\nNotes:\n";
  for (const auto& n : g.notes) s += "- " + n + "\n";
  return s;
}

}  // namespace zg::report
