// The options shared by the commands that analyse a gear (analyze, validate, export), and the
// run itself with its progress line.
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "gear/gear_analysis.hpp"

namespace zg::cli {

struct GearAnalysisArgs {
  std::string mesh;  // preset overriding the design's, or empty
  std::string device_mesh;  // the device's own preset (paired with that preset's cell), or empty
  std::string fast_curve_mesh;  // the fast curve's preset, or empty (coarse when the cell is finer)
  bool damping_over_stroke = false;
  bool damping_structure = false;
  int damping_along_input = 0;  // shifts over one tooth pitch (0: off)  // the titanium tube, shaft, housing in the field model
  int input_steps = 0;          // 0: from the counts (see AnalysisOptions)
  double fast_step_mm = 0, amplitude_mm = 0;  // 0: from the counts / the design's operating case
  bool no_temperature = false;
  bool amplitude_curve = false;  // k_a effective and f_n against the fast stage's amplitude
  std::string scope;  // cell | device, overriding the design's
  int threads = 2;    // 1: every step on one thread (same figures)
  bool refined = false;  // the --check run: mesh refined once, samples doubled
  std::vector<std::string> overrides;  // --set KEY=VALUE, applied to the design's YAML in order
  const CLI::App* command = nullptr;  // the subcommand these options belong to (its --quiet)
};

// `--set KEY=VALUE` (repeatable): what-ifs on a gear design (gear/design_overrides.hpp).
void add_set_option(CLI::App* c, std::vector<std::string>& overrides);
void add_gear_analysis_options(CLI::App* c, GearAnalysisArgs& a);

// The analysis options these arguments give for design d.
gear::AnalysisOptions analysis_options(const GearAnalysisArgs& a, const gear::GearDesign& d);

// What an analysis's figures depend on, as a key: a 64-bit FNV-1a hash (hex) of the design
// file's bytes and of these options (mesh, sampling, amplitude, temperature, scope, --check,
// --set in order; not the threads, which do not change the figures). Files the design names
// (a B-H table) are not in it. analyze and validate write it to report.json; export --report
// accepts a report only with the same key.
std::string analysis_key(const std::string& design_path, const GearAnalysisArgs& a);

// Loads the design (with the mesh override) and analyses it; `command` names the progress line.
gear::GearFigures run_gear_analysis(const std::string& design_path, const GearAnalysisArgs& a,
                                    const std::string& command, gear::GearDesign& design);
// The same on a design already loaded (e.g. --check's trials on other presets).
gear::GearFigures run_gear_analysis(const gear::GearDesign& design, const GearAnalysisArgs& a, const std::string& command);

}  // namespace zg::cli
