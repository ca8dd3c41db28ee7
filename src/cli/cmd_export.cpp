// `zgear export GEAR.yaml --out ztva.yaml`: the Z-TVA parameters of a gear, from its analysis.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include <fmt/core.h>

#include "cli/commands.hpp"
#include "cli/gear_analysis_options.hpp"
#include "cli/output_check.hpp"
#include "common/input_error.hpp"
#include "gear/design_overrides.hpp"
#include "gear/gear_analysis.hpp"
#include "report/atomic_file.hpp"
#include "report/gear_report.hpp"
#include "tva/ztva_parameters.hpp"

namespace zg::cli {
namespace {

// The figures of an earlier analysis of the same design and options (its report.json).
gear::GearFigures figures_of_report(const std::string& file, const std::string& design, const GearAnalysisArgs& args,
                                    gear::GearDesign& d) {
  std::ifstream in(file);
  if (!in) throw InputError(file, "", "cannot be read");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, "", std::string("not JSON: ") + e.what());
  }
  const std::string key = analysis_key(design, args);
  if (!j.contains("analysis_key") || !j["analysis_key"].is_string())
    throw InputError(file, "analysis_key", "missing: not a report.json of this zgear's analyze (re-run it)");
  if (j["analysis_key"].get<std::string>() != key)
    throw InputError(file, "analysis_key",
                     fmt::format("{} was written for another design file or other options than {} with these options "
                                 "(key {}): re-run `zgear analyze` with them, or drop --report",
                                 j["analysis_key"].get<std::string>(), design, key));
  d = gear::load_gear_design_with(design, args.overrides);
  if (!args.mesh.empty()) gear::set_mesh_preset(d, gear::parse_mesh_preset(args.mesh));
  return report::figures_for_export(j, file);
}

}  // namespace

void add_export_command(CLI::App& app) {
  struct Args {
    std::string design, out, stiffness = "effective", report;
    double zeta = std::nan(""), c_a = std::nan(""), friction = 0;
    GearAnalysisArgs analysis;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand(
      "export",
      "Z-TVA parameters of a gear design, from `analyze`'s figures: n (kinematic), k_a (the\n"
      "effective, describing-function stiffness at the working amplitude by default, or the local\n"
      "one at the stable equilibrium), m_a, k_in, f_n, stall force and its temperature slope,\n"
      "masses, envelope, and the damping: by default the computed eddy-current c_a (the fast\n"
      "stage moving, the input held; parts within their skin depth and not laminated), or --zeta /\n"
      "--c-a to override it (e.g. with bushing friction's share); input friction with --friction-N.\n"
      "Writes YAML or JSON by the --out extension; the file is the --absorber input of `zgear tva`.\n"
      "With --report DIR/report.json (from `zgear analyze` of the same design and options) the figures\n"
      "are read from it instead of analysing again.");
  c->add_option("design", a->design, "gear design (YAML, model: tubular_gear)")->required();
  c->add_option("--out", a->out, "output file (.yaml or .json)")->required();
  c->add_option("--zeta", a->zeta, "fast-stage damping ratio (damper to the stator; default: computed)")
      ->check(CLI::Range(0.0, 0.999));
  c->add_option("--c-a", a->c_a, "fast-stage damping coefficient (N s/m; default: computed)")->check(CLI::PositiveNumber);
  c->add_option("--friction-N", a->friction, "Coulomb friction force of the input bearings (N)")->check(CLI::Range(0.0, 1e6));
  c->add_option("--stiffness", a->stiffness, "effective | local")->check(CLI::IsMember({"effective", "local"}));
  c->add_option("--report", a->report,
                "report.json of an earlier `zgear analyze` of this design with the same options (its analysis_key "
                "is checked): no new analysis");
  add_gear_analysis_options(c, a->analysis);
  c->callback([a] {
    const std::string ext = a->out.size() > 5 ? a->out.substr(a->out.find_last_of('.') + 1) : "";
    if (ext != "yaml" && ext != "yml" && ext != "json")
      throw InputError(a->out, "--out", "expected a .yaml or .json file name");
    check_output_file(a->out, /*parent_may_be_created=*/true);
    if (!std::isnan(a->zeta) && !std::isnan(a->c_a))
      throw InputError(a->design, "--zeta/--c-a", "give at most one of --zeta and --c-a (default: the computed eddy damping)");
    gear::GearDesign d;
    const gear::GearFigures g = a->report.empty() ? run_gear_analysis(a->design, a->analysis, "export", d)
                                                  : figures_of_report(a->report, a->design, a->analysis, d);
    const double k = a->stiffness == "effective" ? g.k_a_effective : g.k_a;
    if (!(k > 0)) throw std::runtime_error(a->design + ": the gear has no positive fast-stage stiffness to export");
    tva::ZtvaParameters p;
    p.name = d.description.empty() ? d.file : d.description;
    // The scope's figures: the device's stall force and k_in when the device was solved.
    const bool dev = g.device_done;
    p.source = fmt::format("computed by zgear analyze of {} ({} scope: stall force and k_in of the {}; {} k_a of the cell "
                           "at {:.2f} mm fast-stage amplitude)",
                           d.file, g.scope, dev ? "full device" : "cell x periods", a->stiffness,
                           g.working_amplitude * 1e3);
    p.n = g.ratio_kinematic;
    p.k_a = k;
    p.m_a = g.masses.fast;
    // Damping: given, or the computed eddy c_a of the parts where the low-frequency estimate holds.
    std::string damping_source = "given (--zeta)";
    double c_a = a->c_a;
    if (std::isnan(a->zeta) && std::isnan(a->c_a)) {
      if (!g.damping_done) throw std::runtime_error(a->design + ": eddy damping was not computed: give --zeta or --c-a");
      const bool dev_c = g.device_fast.damping_done;  // the scope's: the full device's when it was solved
      c_a = dev_c ? g.device_c_a_valid : g.c_a_valid;
      damping_source = fmt::format("computed eddy-current c_a {:.2f} N s/m of the {} (parts within their skin depth at "
                                   "{:.1f} Hz; all conducting parts in the field model: {:.2f} N s/m; no bushing friction)",
                                   c_a, dev_c ? "full device" : "cell x periods", g.damping_frequency,
                                   dev_c ? g.device_c_a : g.c_a);
    } else if (!std::isnan(a->c_a)) {
      damping_source = "given (--c-a)";
    }
    p.zeta = std::isnan(a->zeta) ? c_a / (2 * std::sqrt(k * g.masses.fast)) : a->zeta;
    p.source += "; damping " + damping_source;
    p.k_in = dev && g.device_k_input > 0 ? g.device_k_input : g.k_input;
    p.f_n = std::sqrt(k / g.masses.fast) / (2 * M_PI);
    p.stall_force = dev ? g.device_stall_force : g.stall_force;
    p.stall_force_reference_temperature = d.temperature_C;
    p.stall_force_slope = g.temperatures_C.size() >= 2 ? g.stall_slope_N_per_C : 0.0;  // 0: not written
    p.temperature = d.temperature_C;
    p.structural_mass = g.masses.total - g.masses.fast;
    p.envelope.outer_diameter = 2 * d.envelope_radius();
    if (d.housing_length > 0) p.envelope.length = d.housing_length;
    if (d.stroke > 0) p.input_stroke = d.stroke, p.fast_stroke = d.stroke * g.ratio_kinematic;
    p.friction_force = a->friction;
    tva::validate_ztva_parameters(p, a->out);
    const auto parent = std::filesystem::path(a->out).parent_path();
    if (!parent.empty()) report::ensure_directory(parent.string());
    tva::write_ztva_parameters(p, a->out);
    std::cout << fmt::format("n {:.3f}, k_a {:.2f} N/mm ({}), m_a {:.3f} kg, f_n {:.2f} Hz, zeta {:.3f}, stall {:.0f} N\n",
                             p.n, p.k_a * 1e-3, a->stiffness, p.m_a, *p.f_n, p.zeta, *p.stall_force);
    std::cout << "wrote " << a->out << "\n";
  });
}

}  // namespace zg::cli
