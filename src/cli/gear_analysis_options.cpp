#include "gear/gear_design.hpp"
#include "cli/gear_analysis_options.hpp"

#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/core.h>

#include "cli/progress.hpp"
#include "gear/convergence_check.hpp"
#include "gear/design_overrides.hpp"
#include "report/content_hash.hpp"

namespace zg::cli {

void add_set_option(CLI::App* c, std::vector<std::string>& overrides) {
  c->add_option("--set", overrides,
                "KEY=VALUE: a what-if on the gear design without editing it, KEY a dotted path the file has (as in "
                "sizing specs: common_length_mm=100, input.tooth.pitch_fraction=0.6); repeatable")
      ->take_all()
      ->allow_extra_args(false);
}

void add_gear_analysis_options(CLI::App* c, GearAnalysisArgs& a) {
  a.command = c;
  c->add_option("--mesh", a.mesh, "mesh quality preset for every study, overriding the design's (its fast_mesh_quality too): coarse | draft | normal | fine")
      ->check(CLI::IsMember(gear::mesh_presets()));
  add_set_option(c, a.overrides);
  c->add_option("--input-steps", a.input_steps, "positions over one tooth pitch (default: from the counts, >= 3 per shortest cogging period)")->check(CLI::Range(8, 2000));
  c->add_option("--fast-step", a.fast_step_mm, "step of the fast-stage curve (mm; default: from the counts)")->check(CLI::Range(0.01, 50.0));
  c->add_option("--input-amplitude", a.amplitude_mm,
                "input amplitude defining the working amplitude (mm; default: the design's operating_case, else 1 mm)")
      ->check(CLI::Range(1e-3, 100.0));
  c->add_option("--scope", a.scope,
                 "cell: the periodic cell only; device: also the paper's static test on the full finite device "
                 "(fast stage locked, input over +-4.5 mm): its stall force, k_in, k_in,test, k_a,test and force "
                 "ratio, and how far the cell is from it (default: the design's scope)")
      ->check(CLI::IsMember(gear::scopes()));
  c->add_option("--device-mesh", a.device_mesh,
                "with the device: solve both its parts (static test, fast-stage stiffness) on this preset beside that "
                "preset's cell at the same shifts, the end effects (their difference) added to the analysis's cell; the "
                "cell's own preset: no pair (default: the static test on coarse, paired, within ~1e-3 of a normal device at "
                "a third of the cost; the fast-stage stiffness on the cell's mesh, whose k_a effective a coarse pair moves "
                "by ~3e-3; README)")
      ->check(CLI::IsMember(gear::mesh_presets()));
  c->add_option("--fast-curve-mesh", a.fast_curve_mesh,
                "the force curves' mesh, the fast curve's and the input curve's (the fast curve's samples, 3 mm apart "
                "on the prototype, resolve it to ~4e-2 of its peak: a hundred times the coarse mesh's force error); "
                "the figures stay direct solves on the cell's mesh; the cell's own preset: the curves on it too "
                "(default: coarse when the cell is finer)")
      ->check(CLI::IsMember(gear::mesh_presets()));
  c->add_flag("--damping-over-stroke", a.damping_over_stroke,
              "also c_a along the fast stage's working stroke and c_a effective at the working amplitude (the "
              "viscous coefficient dissipating the same energy per cycle; 3 solves per shift, 16 phases)");
  c->add_option("--damping-along-input", a.damping_along_input,
                "N: also the 2x2 damping matrix of (input, fast) at N input shifts over one tooth pitch from the "
                "input's equilibrium, the fast stage locked as the input curve has it, and one pitch on as the check "
                "(9 solves per shift)")
      ->check(CLI::Range(2, 64));
  c->add_flag("--damping-structure,!--no-damping-structure", a.damping_structure,
              std::string("also the conducting parts that are magnetically air (a titanium tube, shaft, housing, spacers) "
                          "as regions of the field model, so that their eddy currents count in c_a (their thin regions "
                          "cost mesh: more unknowns, longer runs; the forces do not change); default: ") +
                  (a.damping_structure ? "on (--no-damping-structure drops them)" : "off"));
  c->add_flag("--no-temperature", a.no_temperature, "skip the stall force over temperature");
  c->add_flag("--amplitude-curve", a.amplitude_curve,
              "also k_a effective and f_n against the fast stage's amplitude, 0.1 mm to the slip amplitude "
              "(direct solves on a grid of 1/8 of the fast curve's spacing; analyze: amplitude.csv, amplitude.png)");
  c->add_option("--threads", a.threads, "threads for the independent steps (1 or 2; the figures do not depend on it)")
      ->check(CLI::Range(1, 2));
}

gear::AnalysisOptions analysis_options(const GearAnalysisArgs& a, const gear::GearDesign& d) {
  gear::AnalysisOptions o;
  o.input_steps = a.input_steps;
  o.fast_step = a.fast_step_mm * 1e-3;
  o.input_amplitude = a.amplitude_mm * 1e-3;
  o.temperature_sweep = !a.no_temperature;
  o.amplitude_curve = a.amplitude_curve;
  o.device = (a.scope.empty() ? d.scope : gear::parse_scope(a.scope)) == gear::Scope::Device;
  o.threads = a.threads;
  if (!a.device_mesh.empty()) o.device_mesh = gear::parse_mesh_preset(a.device_mesh);
  if (!a.fast_curve_mesh.empty()) o.fast_curve_mesh = gear::parse_mesh_preset(a.fast_curve_mesh);
  o.damping_over_stroke = a.damping_over_stroke;
  o.damping_along_input = a.damping_along_input;
  if (a.refined) o = gear::refined_options(o);
  return o;
}

std::string analysis_key(const std::string& design_path, const GearAnalysisArgs& a) {
  std::ostringstream text;
  text << report::file_bytes(design_path);
  text << "\n--zgear analysis options--\nmesh=" << a.mesh << "\ninput_steps=" << a.input_steps
       << "\nfast_step_mm=" << fmt::format("{:.17g}", a.fast_step_mm) << "\namplitude_mm=" << fmt::format("{:.17g}", a.amplitude_mm)
       << "\nno_temperature=" << a.no_temperature << "\namplitude_curve=" << a.amplitude_curve << "\nscope=" << a.scope
       << "\nrefined=" << a.refined << (a.device_mesh.empty() ? "" : "\ndevice_mesh=" + a.device_mesh)
       << (a.fast_curve_mesh.empty() ? "" : "\nfast_curve_mesh=" + a.fast_curve_mesh)
       << (a.damping_over_stroke ? "\ndamping_over_stroke=1" : "") << (a.damping_structure ? "\ndamping_structure=1" : "")
       << (a.damping_along_input > 0 ? "\ndamping_along_input=" + std::to_string(a.damping_along_input) : "");
  for (const auto& s : a.overrides) text << "\nset=" << s;
  return report::fnv1a_hex(text.str());
}

gear::GearFigures run_gear_analysis(const std::string& design_path, const GearAnalysisArgs& a,
                                    const std::string& command, gear::GearDesign& d) {
  d = gear::load_gear_design_with(design_path, a.overrides);
  for (const auto& w : d.warnings) std::cerr << "zgear: warning: " << d.file << ": " << w << "\n";
  if (!a.mesh.empty()) gear::set_mesh_preset(d, gear::parse_mesh_preset(a.mesh));
  d.structure_in_field = a.damping_structure;
  return run_gear_analysis(d, a, command);
}

gear::GearFigures run_gear_analysis(const gear::GearDesign& d, const GearAnalysisArgs& a, const std::string& command) {
  const gear::AnalysisOptions o = analysis_options(a, d);
  Progress progress("zgear " + command, a.command && quiet_requested(*a.command), std::cerr, isatty(2) != 0);
  return gear::analyze_gear(d, o, [&](const std::string& s) { progress(s); });
}

}  // namespace zg::cli
