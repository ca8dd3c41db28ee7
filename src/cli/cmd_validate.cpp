// `zgear validate GEAR.yaml`: computed gear figures against the measured prototype.
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/gear_analysis_options.hpp"
#include "cli/output_check.hpp"
#include "common/input_error.hpp"
#include "model/yaml_access.hpp"
#include "gear/gear_analysis.hpp"
#include "model/material_library.hpp"
#include "report/atomic_file.hpp"
#include "report/gear_report.hpp"

namespace zg::cli {

void add_validate_command(CLI::App& app) {
  struct Args {
    std::string design, out, measured;
    GearAnalysisArgs analysis;
    bool strict = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand(
      "validate",
      "Analyse a gear design and compare its figures with the measured prototype (data/\n"
      "prototype-measured.yaml: stall force, k_a, k_in, gear ratio from stiffnesses, natural\n"
      "frequency, masses, stall-force temperature slope): prints computed vs measured with the\n"
      "deviation and the tolerance and writes DIR/validation.json (and the analysis reports).\n"
      "The damping is predicted with the titanium structure in the field model (--no-damping-structure:\n"
      "without it, faster). Exit 0 whatever the agreement, unless --strict (then 1 when a figure is out\n"
      "of tolerance).");
  c->add_option("design", a->design, "gear design (YAML, model: tubular_gear)")->required();
  c->add_option("--out", a->out, "output directory")->required();
  c->add_option("--measured", a->measured, "measured figures (default: the shipped prototype's)");
  // The prototype's damping is predicted for the reconstruction as built: its titanium tube,
  // shaft, housing and spacers conduct, so they are in the field model unless dropped
  // (prototype, draft, with the device: 70 s instead of 39 s).
  a->analysis.damping_structure = true;
  add_gear_analysis_options(c, a->analysis);
  c->add_flag("--strict", a->strict, "exit 1 if any figure is outside its tolerance");
  c->callback([a] {
    check_output_directory(a->out);
    const std::string mfile = a->measured.empty() ? model::data_directory() + "/prototype-measured.yaml" : a->measured;
    YAML::Node meas;
    try {
      meas = YAML::LoadFile(mfile);
      model::check_walkable(meas, mfile);
    } catch (const YAML::Exception& e) {
      throw InputError(mfile, "", std::string("cannot read measured figures: ") + e.what());
    }
    gear::GearDesign d;
    // The measured stall force is the real device's: validate against the full device's
    // (the cell's is ~5 % higher: no ends), unless --scope cell is asked for.
    if (a->analysis.scope.empty()) a->analysis.scope = "device";
    const gear::GearFigures g = run_gear_analysis(a->design, a->analysis, "validate", d);
    // Each computed figure on the scope and definition the paper measured, or saying how it
    // differs. NaN: not computed.
    struct Computed {
      const char* key;
      double value;
      std::string scope, definition;
    };
    const double nan = std::nan("");
    const bool dev = g.device_done;
    const std::vector<Computed> computed = {
        {"stall_force_N", dev ? g.device_stall_force : g.stall_force, dev ? "device" : "cell x periods (no ends)",
         "largest input force, fast stage locked (parabola through solves at the peak)"},
        {"k_input_N_per_mm", (dev && g.device_k_input > 0 ? g.device_k_input : g.k_input_test) * 1e-3,
         dev && g.device_k_input > 0 ? "device" : "cell x periods",
         dev && g.device_k_input > 0
             ? fmt::format("slope at the input's stable point (the device's largest slope over +-{:.1f} mm is {:+.2f} % "
                           "from it)",
                           g.device.half_range * 1e3,
                           g.device_k_input > 0 ? 100 * (g.device.k_input_test / g.device_k_input - 1) : 0.0)
             : "static test: max |dF_in/dx| over the test's range"},
        {"k_a_N_per_mm", (dev ? g.device.k_a_test : g.k_a_test > 0 ? g.k_a_test : nan) * 1e-3,
         dev ? "device" : "cell x periods",
         dev ? fmt::format("static test: max |dF_fast/dx_in| / n over +-{:.1f} mm of input, fast stage locked (the "
                           "cell's: {:.2f} N/mm)",
                           g.device.half_range * 1e3, g.k_a_test * 1e-3)
             : fmt::format("static test: max |dF_fast/dx_in| / n over +-{:.1f} mm of input, fast stage locked",
                           g.static_test_half_range * 1e3)},
        {"gear_ratio_stiffness", dev ? g.device.ratio_test : g.ratio_stiffness_test > 0 ? g.ratio_stiffness_test : nan,
         dev ? "device" : "cell", "sqrt(k_in,test / k_a,test), eq. 24"},
        {"natural_frequency_Hz",
         g.device_natural_frequency_effective > 0 ? g.device_natural_frequency_effective
         : g.natural_frequency_effective > 0      ? g.natural_frequency_effective
                                                  : nan,
         g.device_natural_frequency_effective > 0 ? "device" : "cell",
         fmt::format("sqrt(k_a,eff / m_a) with k_a effective at {:.2f} mm fast-stage amplitude{} (the test: a "
                     "resonance sweep at 0.7 mm input, whose fast-side amplitude is not modelled here)",
                     g.working_amplitude * 1e3,
                     g.device_natural_frequency_effective > 0
                         ? fmt::format(" on the full device (the cell's: {:.2f} Hz; the device's stack ends add "
                                       "{:+.1f} N/mm)",
                                       g.natural_frequency_effective, g.device_fast.difference * 1e-3)
                         : std::string())},
        {"damping_ratio",
         g.device_zeta_a > 0 ? g.device_zeta_a : g.damping_done && g.zeta_a > 0 ? g.zeta_a : nan,
         g.device_zeta_a > 0 ? "device" : "cell x periods",
         fmt::format("eddy currents only: c_a / (2 sqrt(k_a,eff m_a)), c_a {:.2f} N s/m from every conducting part in "
                     "the field model{} ({:.2f} N s/m from those thinner than their skin depth; {}bushing friction "
                     "not modelled): not like for like with the measured total",
                     g.device_zeta_a > 0 ? g.device_c_a : g.c_a,
                     g.device_zeta_a > 0 ? fmt::format(" of the full device (the cell x periods: {:.2f})", g.c_a) : std::string(),
                     g.device_zeta_a > 0 ? g.device_c_a_valid : g.c_a_valid,
                     d.structure_in_field ? "" : "titanium parts (--damping-structure) and ")},
        {"fast_mass_kg", g.masses.fast, "design", "fast stage's parts"},
        {"total_mass_kg", g.masses.total, "design", "all parts and the structural allowance"},
        {"stall_force_slope_N_per_C",
         g.temperatures_C.size() >= 2 ? g.stall_slope_N_per_C * (dev && g.stall_force > 0 ? g.device_stall_force / g.stall_force : 1.0)
                                      : nan,
         dev ? "device (the cell's relative slope)" : "cell",
         dev ? fmt::format("least-squares slope of the cell's stall force over the design's temperature range ({:.2f} "
                           "N/C), scaled to the device by its stall force (end effects barely depend on Br)",
                           g.stall_slope_N_per_C)
             : "least-squares slope of the stall force over the design's temperature range"}};
    nlohmann::json j;
    j["design"] = d.file;
    j["measured_file"] = mfile;
    bool all_ok = true;
    std::map<std::string, std::pair<int, int>> by_role;  // role -> (within, total)
    std::cout << fmt::format("{:<26} {:>10} {:>10} {:>10} {:>9}  {:<6} {:<10} {}\n", "figure", "computed", "measured",
                             "deviation", "tolerance", "within", "role", "scope");
    for (const auto& c : computed) {
      const YAML::Node m = meas[c.key];
      if (!m || !m["value"] || !m["tolerance"]) throw InputError(mfile, c.key, "missing value or tolerance");
      const auto text = [&](const char* k) { return m[k] ? m[k].as<std::string>() : std::string(); };
      const double mv = m["value"].as<double>(), tol = m["tolerance"].as<double>();
      const bool have = std::isfinite(c.value);
      const bool ok = have && std::abs(c.value - mv) <= tol;
      const std::string role = m["role"] ? text("role") : "unstated";
      all_ok = all_ok && ok;
      auto& r = by_role[role];
      r.second++;
      if (ok) r.first++;
      const auto num = [&](double v) { return have ? nlohmann::json(v) : nlohmann::json(nullptr); };
      j["figures"][c.key] = {{"computed", num(c.value)},
                             {"measured", mv},
                             {"deviation", num(c.value - mv)},
                             {"tolerance", tol},
                             {"tolerance_source", text("tolerance_source")},
                             {"within_tolerance", ok},
                             {"scope", c.scope},
                             {"definition", c.definition},
                             {"test", text("test")},
                             {"role", role},
                             {"calibrated_by", text("calibrated_by")},
                             {"relation", text("relation")},
                             {"note", text("note")}};
      std::cout << fmt::format("{:<26} {:>10} {:>10.4g} {:>10} {:>9.3g}  {:<6} {:<10} {}\n", c.key,
                               have ? fmt::format("{:.4g}", c.value) : "n/a", mv,
                               have ? fmt::format("{:+.3g}", c.value - mv) : "n/a", tol,
                               have ? (ok ? "yes" : "NO") : "n/a", role, c.scope);
    }
    std::string summary;
    for (const char* role : {"predicted", "derived", "calibrated", "unstated"}) {
      const auto it = by_role.find(role);
      if (it == by_role.end()) continue;
      summary += fmt::format("{}{} within tolerance {}/{}", summary.empty() ? "" : "; ", role, it->second.first,
                             it->second.second);
    }
    summary += " (calibrated figures were set to match: they check the reconstruction, not the model; only "
               "predicted ones test it)";
    j["summary"] = summary;
    std::cout << summary << "\n";
    // What the measured temperature slope implies: to first order the stall force's slope
    // scales with the magnets' alpha_Br (F ~ Br^2 in the linear regime, both stacks alike).
    const double alpha = d.stator.magnet.alpha_Br;
    const YAML::Node ms = meas["stall_force_slope_N_per_C"];
    for (const auto& c : computed)
      if (std::string(c.key) == "stall_force_slope_N_per_C" && std::isfinite(c.value) && c.value != 0 && alpha != 0 &&
          ms && ms["value"]) {
        const double implied = alpha * ms["value"].as<double>() / c.value;
        std::string nearest;
        double best = 1e9, best_alpha = 0;
        for (const auto& name : model::magnet_grade_names()) {
          const double ag = model::magnet_grade(name).alpha_Br_per_C;
          if (std::abs(ag - implied) < best) best = std::abs(ag - implied), nearest = name, best_alpha = ag;
        }
        const std::string text = fmt::format(
            "the measured stall-force slope {:.2f} N/C implies alpha_Br ~ {:.3f} %/C in both stacks (the slope scales "
            "with alpha_Br to first order; the design's magnets have {:.3f} %/C); nearest shipped grade: {} ({:.3f} %/C)",
            ms["value"].as<double>(), 100 * implied, 100 * alpha, nearest, 100 * best_alpha);
        j["temperature_slope_implies"] = {{"alpha_Br_pct_per_C", 100 * implied},
                                          {"design_alpha_Br_pct_per_C", 100 * alpha},
                                          {"nearest_shipped_grade", nearest},
                                          {"nearest_grade_alpha_Br_pct_per_C", 100 * best_alpha},
                                          {"text", text}};
        std::cout << text << "\n";
      }
    j["all_within_tolerance"] = all_ok;
    j["notes"] = g.notes;
    report::ensure_directory(a->out);
    report::write_atomically(a->out + "/report.json", [&](std::ostream& os) { 
      auto rj = report::gear_figures_json(d, g);
      rj["analysis_key"] = analysis_key(a->design, a->analysis);
      os << rj.dump(2) << "\n";
    });
    report::write_atomically(a->out + "/report.md", [&](std::ostream& os) { os << report::gear_figures_markdown(d, g); });
    report::write_atomically(a->out + "/validation.json", [&](std::ostream& os) { os << j.dump(2) << "\n"; });
    std::cout << "wrote " << a->out << "/validation.json, report.json, report.md\n";
    if (a->strict && !all_ok) throw std::runtime_error("figures outside their tolerance (see validation.json)");
  });
}

}  // namespace zg::cli
