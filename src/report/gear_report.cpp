#include "report/gear_report.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

#include "common/input_error.hpp"

namespace zg::report {

nlohmann::json gear_figures_json(const gear::GearDesign& d, const gear::GearFigures& g) {
  auto scaled = [](std::vector<double> v, double f) {
    for (double& x : v) x *= f;
    return v;
  };
  auto or_null = [](double v, bool ok) { return ok ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json j;
  j["design"] = d.file;
  j["gear_ratio"] = {{"kinematic", g.ratio_kinematic},
                     {"displacement", or_null(g.ratio_displacement, g.ratio_displacement != 0)},
                     {"force", g.ratio_force},
                     {"force_gearing_harmonics", g.ratio_force_gearing},
                     {"force_from_peaks", g.ratio_force_peaks},
                     {"stiffness", or_null(g.ratio_stiffness_effective, g.ratio_stiffness_effective > 0)},
                     {"stiffness_local", or_null(g.ratio_stiffness, g.ratio_stiffness > 0)},
                     {"stiffness_gearing", or_null(g.ratio_stiffness_gearing, g.ratio_stiffness_gearing > 0)},
                     {"definitions",
                      "kinematic N_s/(N_s - p0); displacement (x*(+S) - x*(-S))/2S over the input stroke S; force: "
                      "input / fast-stage force in the stall configuration (_gearing_harmonics: first-harmonic "
                      "amplitudes of the two curves; _from_peaks: stall / fast stall); stiffness sqrt(k_in / "
                      "k_a_effective), _local with k_a at the stable point, _gearing with k_a of the first harmonic"}};
  j["displacement_span_mm"] = g.displacement_span * 1e3;
  j["stall_force_N"] = g.stall_force;
  j["stall_shift_mm"] = g.stall_shift * 1e3;
  j["fast_stall_force_N"] = g.fast_stall_force;
  j["k_input_N_per_mm"] = g.k_input * 1e-3;
  j["input_equilibrium_mm"] = g.input_equilibrium * 1e3;
  j["k_a_N_per_mm"] = g.k_a * 1e-3;
  j["fast_equilibrium_mm"] = g.fast_equilibrium * 1e3;
  j["k_a_effective_N_per_mm"] = g.k_a_effective * 1e-3;
  j["k_a_gearing_N_per_mm"] = g.k_a_gearing * 1e-3;
  j["gearing_force_N"] = {{"input", g.gearing_force_input}, {"fast", g.gearing_force_fast}};
  j["working_amplitude_mm"] = g.working_amplitude * 1e3;
  j["mass_kg"] = {{"fast", g.masses.fast},       {"input", g.masses.input},           {"stator", g.masses.stator},
                  {"housing", g.masses.housing}, {"structural", g.masses.structural}, {"total", g.masses.total}};
  j["geometry"] = {{"envelope_outer_diameter_mm", 2 * d.envelope_radius() * 1e3},
                   {"housing_length_mm", d.housing_length * 1e3},
                   {"active_length_mm", d.periods * d.L * 1e3},
                   {"common_length_mm", d.L * 1e3},
                   {"periods", d.periods},
                   {"running_clearance_mm", {{"inner", d.inner_clearance() * 1e3}, {"outer", d.outer_clearance() * 1e3}}},
                   {"magnet_volume_cm3", {{"stator", g.masses.stator_magnet_volume * 1e6}, {"fast", g.masses.fast_magnet_volume * 1e6}}},
                   {"magnet_mass_kg", {{"stator", g.masses.stator_magnet_mass}, {"fast", g.masses.fast_magnet_mass}}}};
  for (const auto& [stage, v] : {std::pair{"stator", &d.stator_sleeve}, std::pair{"fast", &d.fast_sleeve}})
    if (v->present())
      j["geometry"]["sleeves"].push_back({{"stage", stage}, {"material", v->material.name}, {"thickness_mm", v->thickness * 1e3}});
  j["natural_frequency_Hz"] = g.natural_frequency;
  j["natural_frequency_effective_Hz"] = g.natural_frequency_effective;
  j["temperature_C"] = g.temperature_C;
  j["stall_force_vs_temperature"] = {{"temperature_C", g.temperatures_C}, {"stall_force_N", g.stall_vs_T}};
  // Not computed (no temperature sweep): null, not 0.
  j["stall_force_slope_N_per_C"] = or_null(g.stall_slope_N_per_C, g.temperatures_C.size() >= 2);
  const bool test = g.k_input_test > 0;
  j["static_test"] = {{"half_range_mm", or_null(g.static_test_half_range * 1e3, test)},
                      {"k_input_N_per_mm", or_null(g.k_input_test * 1e-3, test)},
                      {"k_a_N_per_mm", or_null(g.k_a_test * 1e-3, g.k_a_test > 0)},
                      {"ratio_stiffness", or_null(g.ratio_stiffness_test, g.ratio_stiffness_test > 0)},
                      {"scope", "cell (forces x periods: no end effects)"},
                      {"definition",
                       "the paper's static test (Fig. 10): fast stage locked, input moved over +-half_range about "
                       "its equilibrium; k_input = max |dF_in/dx|, k_a = max |dF_fast/dx_in| / n over that range "
                       "(n kinematic), ratio_stiffness = sqrt(k_input / k_a) (eq. 24); the slopes from the "
                       "curves' interpolants, each corrected by its error at the equilibrium, where k_in's "
                       "stencil gives both slopes"}};
  j["cogging_N"] = {{"input", g.cogging_input}, {"fast", g.cogging_fast}};
  j["cogging_period_mm"] = {{"input", g.cogging_period_input * 1e3}, {"fast", g.cogging_period_fast * 1e3}};
  const bool demag = std::isfinite(g.demag_min_margin);
  j["demagnetisation"] = {{"min_margin_kA_per_m", or_null(g.demag_min_margin * 1e-3, demag)},
                          {"ok", demag ? nlohmann::json(g.demag_ok) : nlohmann::json(nullptr)},
                          {"worst", g.demag_worst},
                          {"unchecked_stacks", g.demag_unchecked},
                          {"margin_by_temperature",
                           [&] {
                             nlohmann::json a = nlohmann::json::array();
                             for (const auto& [T, m] : g.demag_margin_vs_T)
                               a.push_back({{"temperature_C", T}, {"min_margin_kA_per_m", m * 1e-3}});
                             return a;
                           }()},
                          {"knee_fraction_of_Hcj", g.demag_knee_fraction},
                          {"volume_share_past_knee",
                           [&] {
                             nlohmann::json o = nlohmann::json::object();
                             for (const auto& [stack, k] : g.demag_past_knee)
                               o[stack] = {{"share", k.share}, {"where", k.where}};
                             return o;
                           }()},
                          {"definition",
                           "least H.M_hat + knee over magnets, positions solved and temperatures, the knee being "
                           "knee_fraction_of_Hcj x Hcj(T); H.M_hat is the value all but 0.5 % of a magnet's volume "
                           "stays above (sampled at the elements' quadrature points); volume_share_past_knee: per stack, the largest "
                           "share of one magnet's volume past its knee (the same points)"}};
  if (g.device_done) {
    const gear::DeviceStaticTest& t = g.device;
    nlohmann::json curve = nlohmann::json::array();
    for (size_t k = 0; k < t.shift.size(); ++k)
      curve.push_back({{"input_shift_mm", t.shift[k] * 1e3}, {"input_force_N", t.f_input[k]}, {"fast_force_N", t.f_fast[k]}});
    j["device"] = {{"stall_force_N", g.device_stall_force},
                   {"stall_shift_mm", g.device_stall_shift * 1e3},
                   {"k_input_N_per_mm", g.device_k_input * 1e-3},
                   {"input_equilibrium_mm", t.equilibrium * 1e3},
                   {"cell_minus_device_percent", 100 * (g.stall_force - g.device_stall_force) / g.device_stall_force},
                   {"mesh", gear::to_string(t.mesh)},
                   {"end_effects_from", t.paired ? "the device minus the " + gear::to_string(t.mesh) + " cell at the same shifts (static test; --device-mesh sets the preset)"
                                                 : std::string("the device minus this analysis's cell curve")},
                   {"static_test",
                    {{"half_range_mm", t.half_range * 1e3},
                     {"k_input_test_N_per_mm", t.k_input_test * 1e-3},
                     {"k_a_test_N_per_mm", t.k_a_test * 1e-3},
                     {"k_a_test_at_input_shift_mm", t.k_a_test_shift * 1e3},
                     {"gear_ratio_stiffness_test", t.ratio_test},
                     {"gear_ratio_force_at_stall", t.force_ratio},
                     {"definition",
                      "the paper's Fig. 10 on the full device: fast stage locked, the input moved over +-half_range "
                      "about its equilibrium; k_in,test = max |dF_in/dx|, k_a,test = max |dF_fast/dx_in| / n, "
                      "ratio = sqrt(k_in,test / k_a,test)"},
                     {"curve", curve}}},
                   {"interpolation_check", t.interpolation_change},
                   {"fast_stage",
                    g.device_fast.done
                        ? nlohmann::json{{"k_a_effective_N_per_mm", g.device_fast.k_effective * 1e-3},
                                         {"amplitude_mm", g.device_fast.amplitude * 1e3},
                                         {"cell_k_a_effective_N_per_mm", g.k_a_effective * 1e-3},
                                         {"end_effect_N_per_mm", g.device_fast.difference * 1e-3},
                                         {"quadrature_check", g.device_fast.change},
                                         {"positions", g.device_fast.positions},
                                         {"natural_frequency_effective_Hz", g.device_natural_frequency_effective},
                                         {"definition",
                                          "describing-function stiffness of the fast stage moving on the full device, "
                                          "input held: the cell's k_a effective plus the describing function of the "
                                          "device-minus-cell force at 16 quadrature points (check: 8)"}}
                        : nlohmann::json(nullptr)},
                   {"box_length_mm", t.box_length * 1e3},
                   {"box_radius_mm", t.box_radius * 1e3},
                   {"mirror_symmetric", t.mirror_symmetric},
                   {"demagnetisation_min_margin_kA_per_m",
                    std::isfinite(t.worst_margin.margin) ? nlohmann::json(t.worst_margin.margin * 1e-3)
                                                         : nlohmann::json(nullptr)},
                   {"demagnetisation_worst_region", t.worst_margin.region},
                   {"positions", t.positions},
                   {"unknowns", g.device_unknowns},
                   {"newton_iterations", g.device_solves},
                   {"symbolic_analyses", t.analyses},
                   {"time_s", g.device_time_s}};
  }
  if (g.damping_done) {
    nlohmann::json parts = nlohmann::json::array();
    for (const auto& p : g.damping_shares)
      parts.push_back({{"region", p.region},
                       {"body", p.body},
                       {"material", p.material},
                       {"conductivity_MS_per_m", p.conductivity * 1e-6},
                       {"c_input_N_s_per_m", p.c_input},
                       {"c_fast_N_s_per_m", p.c_fast},
                       {"skin_depth_mm", std::isfinite(p.skin_depth) ? nlohmann::json(p.skin_depth * 1e3) : nlohmann::json(nullptr)},
                       {"thickness_mm", p.thickness * 1e3},
                       {"low_frequency_valid", p.thickness <= p.skin_depth}});
    j["damping"] = {
        {"matrix_N_s_per_m", {{g.damping_matrix[0][0], g.damping_matrix[0][1]}, {g.damping_matrix[1][0], g.damping_matrix[1][1]}}},
        {"stages", {"input", "fast"}},
        {"c_a_N_s_per_m", g.c_a},
        {"c_a_valid_parts_N_s_per_m", g.c_a_valid},
        {"zeta_a", g.zeta_a},
        {"skin_depth_frequency_Hz", g.damping_frequency},
        {"difference_step_mm", g.damping_step * 1e3},
        {"by_region", parts},
        {"structure_in_field", d.structure_in_field},  // the titanium tube, shaft, housing, spacers counted
        {"scope", "cell x periods (no end effects), at the equilibrium"},
        {"device",
         g.device_fast.damping_done
             ? nlohmann::json{{"c_a_N_s_per_m", g.device_c_a},
                              {"c_a_valid_parts_N_s_per_m", g.device_c_a_valid},
                              {"zeta_a", g.device_zeta_a > 0 ? nlohmann::json(g.device_zeta_a) : nlohmann::json(nullptr)},
                              {"end_effects_N_s_per_m", g.device_c_a - g.c_a},
                              {"mesh", gear::to_string(g.device.mesh)},  // the static test's preset (coarse by default)
                              {"definition",
                               "the fast stage's c_a on the full device at its equilibrium, input held (the stacks' "
                               "ends included); zeta_a with the device's k_a effective"}}
             : nlohmann::json(nullptr)},
        {"along_input",
         g.damping_along_input.empty()
             ? nlohmann::json(nullptr)
             : nlohmann::json{{"input_shift_mm", scaled(g.damping_input_shift, 1e3)},
                              {"matrix_N_s_per_m",
                               [&] {
                                 nlohmann::json a = nlohmann::json::array();
                                 for (const auto& c : g.damping_along_input) a.push_back({{c[0], c[1]}, {c[2], c[3]}});
                                 return a;
                               }()},
                              {"pitch_check", g.damping_along_input_check},
                              {"definition",
                               "the damping matrix of (input, fast) at input shifts over one tooth pitch from the input's "
                               "equilibrium, the fast stage locked at its cell position (as the input curve); the last "
                               "shift is one pitch on, where the cell repeats: pitch_check is the largest change of an "
                               "entry there against C(input) + C(fast) at the first"}}},
        {"over_stroke",
         g.c_a_stroke.empty()
             ? nlohmann::json(nullptr)
             : nlohmann::json{{"amplitude_mm", g.working_amplitude * 1e3},
                              {"fast_shift_from_equilibrium_mm", scaled(g.c_a_stroke_shift, 1e3)},
                              {"c_a_N_s_per_m", g.c_a_stroke},
                              {"c_a_effective_N_s_per_m", g.c_a_effective},
                              {"zeta_a_effective", g.zeta_a_effective},
                              {"quadrature_check", g.c_a_effective_change},
                              {"definition",
                               "c_a at x_eq + X sin t over 16 phases, input held; c_a_effective = <c cos^2 t> / <cos^2 t>: "
                               "the viscous coefficient dissipating the same energy per cycle at amplitude X"}}},
        {"definition",
         "motional eddy currents at low magnetic Reynolds number: C_jl = sum over conductors of sigma * integral "
         "D_j A D_l A dV, D_j A the derivative of A_phi in the conductor's frame for stage j's motion (central "
         "differences of sliding solves); c_a = C(fast, fast), the fast stage moving with the input held; zeta_a = "
         "c_a / (2 sqrt(k_a_effective m_fast)); parts thicker than their skin depth at the frequency "
         "(mu_r: a B-H table's largest B/(mu0 H)) are outside the estimate's validity (an upper bound there); "
         "bushing friction and other losses are not included"}};
  }
  j["curve_sampling"] = {{"input_positions", g.input_curve.shift.size()},
                         {"fast_positions", g.fast_curve.shift.size()},
                         {"input_interpolation_error", g.input_curve_error},
                         {"fast_interpolation_error", g.fast_curve_error},
                         {"fast_curve_mesh", gear::to_string(g.fast_curve_mesh)},
                         {"input_curve_mesh", gear::to_string(g.fast_curve_mesh)},
                         {"input_slope_change", g.input_slope_change},
                         {"fast_stiffness_positions", g.fast_stiffness_positions},
                         {"k_in_uncertainty_N_per_mm", g.k_input_uncertainty * 1e-3},
                         {"k_in_stencil_step_mm", g.k_input_stencil_step * 1e3},
                         {"k_in_stencil_on_band_lattice", g.k_input_on_band_lattice},
                         {"k_in_of_the_input_curve_N_per_mm", g.k_input_curve * 1e-3},
                         {"fast_force_slope_at_input_equilibrium_N_per_mm", g.fast_slope_vs_input * 1e-3},
                         {"fast_force_slope_of_the_input_curve_N_per_mm", g.fast_slope_vs_input_curve * 1e-3},
                         {"k_a_uncertainty_N_per_mm", g.k_a_uncertainty * 1e-3},
                         {"k_a_stencil_step_mm", g.k_a_stencil_step * 1e3},
                         {"k_a_stencil_on_band_lattice", g.k_a_on_band_lattice},
                         {"k_a_inner_gap_layers", {g.k_a_gap_layers.first, g.k_a_gap_layers.second}},
                         {"k_a_at_inner_gap_layers_N_per_mm", {g.k_a_at_gap_layers.first * 1e-3, g.k_a_at_gap_layers.second * 1e-3}},
                         {"k_a_effective_quadrature_points", g.describing_points},
                         {"k_a_effective_correction_points", g.describing_correction_points},
                         {"k_a_effective_change", g.k_a_effective_change},
                         {"converged", g.curves_converged},
                         {"definition",
                          "interpolation error: interpolant of every other sample against the skipped samples, "
                          "fraction of the peak (the input curve is refined until it is within tolerance; the fast "
                          "curve is not: it serves the gearing harmonic, cogging and plots); both curves are solved on fast_curve_mesh "
                          "(= input_curve_mesh), their figures by direct solves on the cell's mesh; input "
                          "slope change: "
                          "largest change of the interpolant's slope between the two, fraction of the largest slope; "
                          "k_in from a stencil at the input's stable point, every point solved (on the band lattice: x -+ S/2, "
                          "-+ 3S/2 with S = k_in_stencil_step_mm, else x -+ d, -+ 2d), not the input curve's slope "
                          "(k_in_of_the_input_curve_N_per_mm: the band's error off its lattice enters each sample "
                          "differently and the slope weights harmonic j by j); the fast force's slope against the "
                          "input at the input's stable point from the same stencil's solves "
                          "(fast_force_slope_at_input_equilibrium_N_per_mm; its interpolant's: "
                          "fast_force_slope_of_the_input_curve_N_per_mm), which the static tests' k_a,test take their "
                          "correction from; "
                          "k_a from a stencil at the stable point, every point solved (on the band lattice: "
                          "x -+ S/2, -+ 3S/2 with S = k_a_stencil_step_mm, where the sliding band's error cancels; else "
                          "x -+ d, -+ 2d; uncertainty: its difference from the central difference), at two layer counts across the "
                          "inner gap (k_a_inner_gap_layers; k_a_at_inner_gap_layers_N_per_mm), and k_a their extrapolation to "
                          "infinitely many layers (the slope converges at first order in them); k_a effective from the describing function's trapezoid quadrature "
                          "(change: from half the points; where the fast curve has a mesh of its own, its quadrature there on "
                          "k_a_effective_quadrature_points plus that of the difference from the cell's mesh on "
                          "k_a_effective_correction_points, the two changes summed); converged: input curve and k_a effective within "
                          "tolerance"}};
  nlohmann::json steps = nlohmann::json::object();
  for (const auto& [name, t] : g.step_times) steps[name] = t;
  j["model"] = {{"scope", g.scope},
                {"threads", g.threads},
                {"mirror_symmetric", g.mirror_symmetric},
                {"step_time_s", steps},
                {"unknowns", g.unknowns},
                {"solves", g.solves},
                {"positions", g.positions},
                {"newton_iterations", g.newton_iterations},
                {"factorizations", g.factorizations},
                {"symbolic_analyses", g.analyses},
                {"time_s", g.time_s}};
  if (!g.amplitude_curve.amplitude.empty()) {
    nlohmann::json a;
    a["what"] = "k_a effective (describing function) and f_n against the fast stage's amplitude, from a grid of "
                "direct solves between the stable point and the slip amplitude";
    a["grid_step_mm"] = g.amplitude_grid_step * 1e3;
    a["check_at_working_amplitude"] = g.amplitude_curve_check;
    for (size_t i = 0; i < g.amplitude_curve.amplitude.size(); ++i) {
      const double k = g.amplitude_curve.k_effective[i];
      a["amplitude_mm"].push_back(g.amplitude_curve.amplitude[i] * 1e3);
      a["k_a_effective_N_per_mm"].push_back(k * 1e-3);
      a["natural_frequency_Hz"].push_back(k > 0 && g.masses.fast > 0 ? nlohmann::json(std::sqrt(k / g.masses.fast) / (2 * M_PI))
                                                                      : nlohmann::json(nullptr));
    }
    j["amplitude_curve"] = a;
  }
  j["notes"] = g.notes;
  return j;
}

std::string gear_figures_markdown(const gear::GearDesign& d, const gear::GearFigures& g) {
  std::string s = fmt::format("# Gear analysis: {}\n\n{}\n\n| quantity | value |\n|---|---|\n", d.file, d.description);
  auto row = [&](const std::string& q, const std::string& v) { s += "| " + q + " | " + v + " |\n"; };
  row("gear ratio, kinematic", fmt::format("{:.3f}", g.ratio_kinematic));
  row("gear ratio, displacement (fast equilibria over the input stroke)",
      fmt::format("{:.3f} (input at -/+ {:.1f} mm)", g.ratio_displacement, g.displacement_span * 1e3));
  row("gear ratio, force at stall (gearing harmonics; raw peaks)",
      fmt::format("{:.3f} ({:.3f}; {:.3f})", g.ratio_force, g.ratio_force_gearing, g.ratio_force_peaks));
  row("gear ratio, sqrt(k_in / k_a) effective / local / gearing",
      fmt::format("{:.3f} / {:.3f} / {:.3f}", g.ratio_stiffness_effective, g.ratio_stiffness, g.ratio_stiffness_gearing));
  row("stall force (input, fast locked)", fmt::format("{:.1f} N at {:.3f} mm", g.stall_force, g.stall_shift * 1e3));
  if (g.device_done) {
    const gear::DeviceStaticTest& t = g.device;
    row("stall force, full device (sliding in a periodic box)",
        fmt::format("{:.1f} N at {:.3f} mm (cell {:+.2f} % off; k_in {:.1f} N/mm; {} positions, {} unknowns, {:.1f} s)",
                    g.device_stall_force, g.device_stall_shift * 1e3,
                    100 * (g.stall_force - g.device_stall_force) / g.device_stall_force, g.device_k_input * 1e-3,
                    t.positions, g.device_unknowns, g.device_time_s));
    if (g.device_fast.done)
      row("fast-stage stiffness k_a, effective, on the full device / f_n",
          fmt::format("{:.2f} N/mm at {:.2f} mm amplitude (cell {:.2f}: end effects {:+.2f} N/mm; quadrature within "
                      "{:.1e}) / {:.2f} Hz",
                      g.device_fast.k_effective * 1e-3, g.device_fast.amplitude * 1e3, g.k_a_effective * 1e-3,
                      g.device_fast.difference * 1e-3, g.device_fast.change, g.device_natural_frequency_effective));
    row("static test (Fig. 10) on the full device: k_in,test / k_a,test / sqrt ratio / force ratio at stall",
        fmt::format("{:.1f} N/mm / {:.2f} N/mm / {:.3f} / {:.3f} (max slopes over +-{:.1f} mm of input, fast locked; "
                    "interpolation within {:.1e})",
                    t.k_input_test * 1e-3, t.k_a_test * 1e-3, t.ratio_test, t.force_ratio, t.half_range * 1e3,
                    t.interpolation_change));
  }
  row("fast-stage stall force", fmt::format("{:.1f} N", g.fast_stall_force));
  row("input stiffness k_in", fmt::format("{:.1f} N/mm (equilibrium {:.3f} mm)", g.k_input * 1e-3, g.input_equilibrium * 1e3));
  row("fast-stage stiffness k_a, local", fmt::format("{:.2f} N/mm (equilibrium {:.2f} mm)", g.k_a * 1e-3, g.fast_equilibrium * 1e3));
  row("fast-stage stiffness k_a, effective", fmt::format("{:.2f} N/mm at {:.2f} mm amplitude", g.k_a_effective * 1e-3, g.working_amplitude * 1e3));
  row("fast-stage stiffness of the gearing harmonic alone", fmt::format("{:.2f} N/mm", g.k_a_gearing * 1e-3));
  row("natural frequency, local / effective", fmt::format("{:.2f} / {:.2f} Hz", g.natural_frequency, g.natural_frequency_effective));
  row("masses fast / input / stator / housing / structural / total",
      fmt::format("{:.3f} / {:.3f} / {:.3f} / {:.3f} / {:.3f} / {:.3f} kg", g.masses.fast, g.masses.input, g.masses.stator,
                  g.masses.housing, g.masses.structural, g.masses.total));
  row("envelope, active length; magnets stator / fast",
      fmt::format("{:.1f} mm OD x {:.0f} mm, {} x {:.1f} mm active; {:.0f} / {:.0f} cm3, {:.3f} / {:.3f} kg",
                  2 * d.envelope_radius() * 1e3, d.housing_length * 1e3, d.periods, d.L * 1e3,
                  g.masses.stator_magnet_volume * 1e6, g.masses.fast_magnet_volume * 1e6, g.masses.stator_magnet_mass,
                  g.masses.fast_magnet_mass));
  {
    std::string sleeves;
    for (const auto& [stage, v] : {std::pair{"stator bore", &d.stator_sleeve}, std::pair{"fast magnets", &d.fast_sleeve}})
      if (v->present()) sleeves += fmt::format("; {:.2f} mm {} sleeve on the {}", v->thickness * 1e3, v->material.name, stage);
    row("running clearances inner / outer", fmt::format("{:.2f} / {:.2f} mm{}", d.inner_clearance() * 1e3, d.outer_clearance() * 1e3, sleeves));
  }
  row("cogging input / fast (largest period)", fmt::format("{:.1f} N ({:.2f} mm) / {:.1f} N ({:.2f} mm)", g.cogging_input,
                                                            g.cogging_period_input * 1e3, g.cogging_fast, g.cogging_period_fast * 1e3));
  if (std::isfinite(g.demag_min_margin))
    row("demagnetisation: least margin to the knee", fmt::format("{:.0f} kA/m ({}) — {}", g.demag_min_margin * 1e-3,
                                                                   g.demag_ok ? "ok" : "LOST", g.demag_worst));
  if (!g.demag_past_knee.empty()) {
    std::string t;
    for (const auto& [stack, k] : g.demag_past_knee)
      t += fmt::format("{}{}: {:.2f} %{}", t.empty() ? "" : "; ", stack, 100 * k.share,
                       k.share > 0 ? " (" + k.where + ")" : std::string());
    row("demagnetisation: largest share of a magnet's volume past its knee", t);
  }
  if (g.demag_margin_vs_T.size() > 1) {
    std::string t;
    for (const auto& [T, m] : g.demag_margin_vs_T) t += fmt::format("{}{:.0f} kA/m at {:.0f} C", t.empty() ? "" : ", ", m * 1e-3, T);
    row("demagnetisation margin by temperature", t);
  }
  row("stall force slope", g.temperatures_C.size() >= 2 ? fmt::format("{:.2f} N/C", g.stall_slope_N_per_C)
                                                         : std::string("not computed (no temperature sweep)"));
  if (g.k_input_test > 0)
    row("static test (Fig. 10) on the cell: k_in,test / k_a,test / sqrt ratio",
        fmt::format("{:.1f} N/mm / {:.2f} N/mm / {:.3f} (max slopes over +-{:.1f} mm of input, fast locked)",
                    g.k_input_test * 1e-3, g.k_a_test * 1e-3, g.ratio_stiffness_test, g.static_test_half_range * 1e3));
  if (g.damping_done)
    row("eddy damping c_a (fast stage moving, input held) / zeta_a",
        fmt::format("{:.2f} N s/m / {:.4f} (input stage {:.1f} N s/m, coupling {:.2f} N s/m; parts within their skin "
                    "depth at {:.1f} Hz: c_a {:.2f} N s/m)",
                    g.c_a, g.zeta_a, g.damping_matrix[0][0], g.damping_matrix[0][1], g.damping_frequency, g.c_a_valid));
  if (g.device_fast.damping_done)
    row("eddy damping on the full device: c_a / zeta_a",
        fmt::format("{:.2f} N s/m / {:.4f} (the stacks' ends {:+.2f} N s/m against the cell x periods)", g.device_c_a,
                    g.device_zeta_a, g.device_c_a - g.c_a));
  if (!g.damping_along_input.empty()) {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (const auto& c : g.damping_along_input)
      for (int i = 0; i < 3; ++i) {
        const double v = c[i == 0 ? 0 : i == 1 ? 1 : 3];
        lo[i] = std::min(lo[i], v), hi[i] = std::max(hi[i], v);
      }
    row("eddy damping along the input curve (one tooth pitch): C(input) / coupling / C(fast)",
        fmt::format("{:.2f} .. {:.2f} / {:.2f} .. {:.2f} / {:.2f} .. {:.2f} N s/m ({} shifts; one pitch on: {:.1e})", lo[0],
                    hi[0], lo[1], hi[1], lo[2], hi[2], g.damping_along_input.size(), g.damping_along_input_check));
  }
  if (!g.c_a_stroke.empty())
    row("eddy damping over the stroke: c_a effective / zeta_a effective",
        fmt::format("{:.2f} N s/m / {:.4f} at {:.2f} mm amplitude (c_a from {:.2f} to {:.2f} N s/m along it; quadrature check {:.1e})",
                    g.c_a_effective, g.zeta_a_effective, g.working_amplitude * 1e3,
                    *std::min_element(g.c_a_stroke.begin(), g.c_a_stroke.end()),
                    *std::max_element(g.c_a_stroke.begin(), g.c_a_stroke.end()), g.c_a_effective_change));
  row("model", fmt::format("{} scope, {} unknowns, {} positions, {} Newton iterations ({} factorisations), {} solves, {:.1f} s",
                           g.scope, g.unknowns, g.positions, g.newton_iterations, g.factorizations, g.solves, g.time_s));
  row("curve sampling (positions; interpolation error; slope change)",
      fmt::format("input {} ({:.1e}; {:.1e}), fast {} ({:.1e})", g.input_curve.shift.size(), g.input_curve_error,
                  g.input_slope_change, g.fast_curve.shift.size(), g.fast_curve_error));
  row("input stiffness (direct solves)",
      fmt::format("k_in ± {:.2f} N/mm (stencil vs central difference; points {:.3f} mm apart{}); the input curve's slope "
                  "{:.1f} N/mm",
                  g.k_input_uncertainty * 1e-3, g.k_input_stencil_step * 1e3,
                  g.k_input_on_band_lattice ? ", on the band's lattice" : "", g.k_input_curve * 1e-3));
  row("fast-stage stiffnesses (direct solves)",
      fmt::format("{} positions; k_a ± {:.2f} N/mm (stencil vs central difference; points {:.3f} mm apart{}), {:.2f} "
                  "and {:.2f} N/mm at {:.0f} and {:.0f} layers across the inner gap, extrapolated in the layers; k_a "
                  "effective from {} quadrature points{}, {:.1e} from half of them",
                  g.fast_stiffness_positions, g.k_a_uncertainty * 1e-3, g.k_a_stencil_step * 1e3,
                  g.k_a_on_band_lattice ? ", on the band's lattice" : "", g.k_a_at_gap_layers.first * 1e-3,
                  g.k_a_at_gap_layers.second * 1e-3, g.k_a_gap_layers.first, g.k_a_gap_layers.second, g.describing_points,
                  g.describing_correction_points > 0
                      ? fmt::format(" on the fast curve's mesh plus the difference from the cell's on {}",
                                    g.describing_correction_points)
                      : std::string(),
                  g.k_a_effective_change));
  s += "\nNotes:\n";
  for (const auto& n : g.notes) s += "- " + n + "\n";
  return s;
}

// --- read back for `zgear export`

gear::GearFigures figures_for_export(const nlohmann::json& j, const std::string& file) {
  // A number at a '/'-separated path of the report; `optional`: absent or null gives NaN.
  auto number = [&](const std::string& path, bool optional = false) {
    const nlohmann::json* v = &j;
    size_t at = 0;
    while (at <= path.size()) {
      const size_t next = std::min(path.find('/', at), path.size());
      const std::string key = path.substr(at, next - at);
      if (!v->is_object() || !v->contains(key)) {
        v = nullptr;
        break;
      }
      v = &(*v)[key];
      at = next + 1;
    }
    if (v && v->is_number()) return v->get<double>();
    if (optional && (!v || v->is_null())) return std::nan("");
    throw InputError(file, path, v ? "expected a number" : "missing (not a report.json of zgear analyze?)");
  };
  gear::GearFigures g;
  g.ratio_kinematic = number("gear_ratio/kinematic");
  g.k_a = number("k_a_N_per_mm") * 1e3;
  g.k_a_effective = number("k_a_effective_N_per_mm") * 1e3;
  g.working_amplitude = number("working_amplitude_mm") * 1e-3;
  g.masses.fast = number("mass_kg/fast");
  g.masses.total = number("mass_kg/total");
  g.k_input = number("k_input_N_per_mm") * 1e3;
  g.stall_force = number("stall_force_N");
  g.temperature_C = number("temperature_C");
  const double slope = number("stall_force_slope_N_per_C", true);
  if (std::isfinite(slope)) g.stall_slope_N_per_C = slope, g.temperatures_C = {g.temperature_C, g.temperature_C};
  g.scope = j.contains("model") && j["model"].contains("scope") && j["model"]["scope"].is_string()
                ? j["model"]["scope"].get<std::string>()
                : "cell";
  if (j.contains("device") && j["device"].is_object()) {
    g.device_done = true;
    g.device_stall_force = number("device/stall_force_N");
    g.device_k_input = number("device/k_input_N_per_mm") * 1e3;
  }
  if (j.contains("damping") && j["damping"].is_object()) {
    g.damping_done = true;
    g.c_a = number("damping/c_a_N_s_per_m");
    g.c_a_valid = number("damping/c_a_valid_parts_N_s_per_m");
    g.damping_frequency = number("damping/skin_depth_frequency_Hz");
  }
  return g;
}

}  // namespace zg::report
