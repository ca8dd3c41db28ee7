// `zgear validate GEAR.yaml`: computed gear figures against the measured prototype.
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <iostream>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/gear_analysis_options.hpp"
#include "cli/output_check.hpp"
#include "common/input_error.hpp"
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
      "Exit 0 whatever the agreement, unless --strict (then 1 when a figure is out of tolerance).");
  c->add_option("design", a->design, "gear design (YAML, model: tubular_gear)")->required();
  c->add_option("--out", a->out, "output directory")->required();
  c->add_option("--measured", a->measured, "measured figures (default: the shipped prototype's)");
  add_gear_analysis_options(c, a->analysis);
  c->add_flag("--strict", a->strict, "exit 1 if any figure is outside its tolerance");
  c->callback([a] {
    check_output_directory(a->out);
    const std::string mfile = a->measured.empty() ? model::data_directory() + "/prototype-measured.yaml" : a->measured;
    YAML::Node meas;
    try {
      meas = YAML::LoadFile(mfile);
    } catch (const YAML::Exception& e) {
      throw InputError(mfile, "", std::string("cannot read measured figures: ") + e.what());
    }
    gear::GearDesign d;
    // The measured stall force is the real device's: validate against the full device's
    // (the cell's is ~5 % higher: no ends), unless --scope cell is asked for.
    if (a->analysis.scope.empty()) a->analysis.scope = "device";
    const gear::GearFigures g = run_gear_analysis(a->design, a->analysis, "validate", d);
    const std::pair<const char*, double> computed[] = {
        {"stall_force_N", g.device_done ? g.device_stall_force : g.stall_force},
        {"k_a_N_per_mm", g.k_a_effective * 1e-3},
        {"k_input_N_per_mm", (g.device_done && g.device_k_input > 0 ? g.device_k_input : g.k_input) * 1e-3},
        {"gear_ratio_stiffness", g.ratio_stiffness_effective},
        {"natural_frequency_Hz", g.natural_frequency_effective},
        {"fast_mass_kg", g.masses.fast},
        {"total_mass_kg", g.masses.total},
        {"stall_force_slope_N_per_C", g.stall_slope_N_per_C}};
    nlohmann::json j;
    j["design"] = d.file;
    j["measured_file"] = mfile;
    bool all_ok = true;
    std::cout << fmt::format("{:<28} {:>12} {:>12} {:>10} {:>10}  {}\n", "figure", "computed", "measured",
                             "deviation", "tolerance", "within");
    for (const auto& [key, value] : computed) {
      const YAML::Node m = meas[key];
      if (!m || !m["value"] || !m["tolerance"]) throw InputError(mfile, key, "missing value or tolerance");
      const double mv = m["value"].as<double>(), tol = m["tolerance"].as<double>();
      const bool ok = std::isfinite(value) && std::abs(value - mv) <= tol;
      all_ok = all_ok && ok;
      j["figures"][key] = {{"computed", value}, {"measured", mv}, {"deviation", value - mv}, {"tolerance", tol},
                           {"within_tolerance", ok}, {"note", m["note"] ? m["note"].as<std::string>() : ""}};
      std::cout << fmt::format("{:<28} {:>12.4g} {:>12.4g} {:>+10.3g} {:>10.3g}  {}\n", key, value, mv, value - mv, tol,
                               ok ? "yes" : "NO");
    }
    j["all_within_tolerance"] = all_ok;
    j["notes"] = g.notes;
    report::ensure_directory(a->out);
    report::write_atomically(a->out + "/report.json", [&](std::ostream& os) { os << report::gear_figures_json(d, g).dump(2) << "\n"; });
    report::write_atomically(a->out + "/report.md", [&](std::ostream& os) { os << report::gear_figures_markdown(d, g); });
    report::write_atomically(a->out + "/validation.json", [&](std::ostream& os) { os << j.dump(2) << "\n"; });
    std::cout << "wrote " << a->out << "/validation.json, report.json, report.md\n";
    if (a->strict && !all_ok) throw std::runtime_error("figures outside their tolerance (see validation.json)");
  });
}

}  // namespace zg::cli
