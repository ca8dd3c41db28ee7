// `zgear tva`: the Z-TVA's absorber dynamics on a host structure (issue 4). Reads a host file and
// a Z-TVA parameter file (as written by `zgear export`), and writes tva.json, CSV curves, PNG
// plots and a summary. Bad input is a zg::InputError (exit 2) raised before any file is written.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "cli/output_check.hpp"
#include "common/input_error.hpp"
#include "tva/host.hpp"
#include "tva/tva_report.hpp"
#include "tva/tva_study.hpp"
#include "tva/ztva_parameters.hpp"

namespace zg::cli {
namespace {

struct TvaArgs {
  std::string host_file, absorber_file, out_dir;
  std::optional<double> f_min, f_max, zeta, friction, input_amplitude_mm;
  int points = 2001;
};

const char* const kCommandLine = "command line";

tva::StudyOptions study_options(const TvaArgs& a) {
  tva::StudyOptions o;
  if (a.f_min && !(*a.f_min > 0)) throw InputError(kCommandLine, "--fmin", "must be a positive frequency in Hz");
  if (a.f_max && !(*a.f_max > 0)) throw InputError(kCommandLine, "--fmax", "must be a positive frequency in Hz");
  if (a.f_min && a.f_max && !(*a.f_max > *a.f_min))
    throw InputError(kCommandLine, "--fmax", "must be larger than --fmin");
  if (a.points < 2 || a.points > 1000000) throw InputError(kCommandLine, "--points", "must be in [2, 1e6]");
  if (a.input_amplitude_mm && !(*a.input_amplitude_mm > 0))
    throw InputError(kCommandLine, "--input-amplitude-mm", "must be positive");
  o.f_min_Hz = a.f_min;
  o.f_max_Hz = a.f_max;
  o.points = a.points;
  if (a.input_amplitude_mm) o.input_amplitude = *a.input_amplitude_mm * 1e-3;
  return o;
}

// The reader's words for a zgear model file are about the absorber; a host is a different file.
tva::HostStructure read_host_file(const std::string& path) {
  try {
    return tva::read_host(path);
  } catch (const InputError& e) {
    if (e.key() != "model") throw;
    throw InputError(path, "model", "a zgear model file, not a host file (a host file gives m_kg, k_N_per_m, zeta)");
  }
}

void run_tva(const TvaArgs& a) {
  check_output_directory(a.out_dir);
  const tva::HostStructure host = read_host_file(a.host_file);
  tva::ZtvaParameters absorber = tva::read_ztva_parameters(a.absorber_file);
  if (a.zeta) absorber.zeta = *a.zeta;
  if (a.friction) absorber.friction_force = *a.friction;
  // Re-validate with the overrides; a bad override is named by its option.
  try {
    tva::validate_ztva_parameters(absorber, a.absorber_file);
  } catch (const InputError& e) {
    if (a.zeta && e.key() == "zeta") throw InputError(kCommandLine, "--zeta", "the damping ratio must be in [0, 1)");
    if (a.friction && e.key() == "friction_N")
      throw InputError(kCommandLine, "--friction-N", "the friction force must not be negative");
    throw;
  }
  if (!(absorber.classic_equivalent_mass() < host.m))
    throw InputError(a.absorber_file, "m_a_kg",
                     fmt::format("n^2 m_a = {:g} kg is not smaller than the host mass {:g} kg ({}): "
                                 "no equal-peak tuning exists",
                                 absorber.classic_equivalent_mass(), host.m, a.host_file));
  const tva::StudyOptions options = study_options(a);
  const auto [f0, f1] = tva::curve_range_Hz(host, absorber, options);
  if (!(f1 > f0))
    throw InputError(kCommandLine, a.f_min ? "--fmin" : "--fmax",
                     fmt::format("the frequency range [{:g}, {:g}] Hz is empty; give both --fmin and --fmax", f0, f1));

  const tva::TvaStudy study = tva::run_tva_study(host, absorber, options);
  const auto files = tva::write_tva_report(study, a.out_dir);
  std::cout << tva::summarise_study(study);
  std::cout << "wrote:";
  for (const auto& f : files) std::cout << " " << f;
  std::cout << "\n";
}

}  // namespace

void add_tva_command(CLI::App& app) {
  auto args = std::make_shared<TvaArgs>();
  CLI::App* cmd = app.add_subcommand(
      "tva",
      "Absorber dynamics of a Z-TVA on a host structure (mass, spring, damper to ground).\n"
      "Computes the optimum tuning of the Z-TVA (damper to the stator) and of the equivalent\n"
      "classic TVA (mass n^2 m_a on the host) in closed form and by numerical minimax of the\n"
      "host peak (NLopt, structural damping included), the host response and the force\n"
      "transmitted to the ground for no absorber / classic / Z-TVA, the Z-TVA's input force and\n"
      "strokes against its stall force, the converse sizing, and the forced-input sweep of the\n"
      "Z-TVA alone. Writes DIR/tva.json, DIR/*.csv (units in every column name) and DIR/*.png.");
  cmd->add_option("--host", args->host_file, "host file (.yaml/.json): m_kg, k_N_per_m, zeta")->required();
  cmd->add_option("--absorber", args->absorber_file, "Z-TVA parameter file (.yaml/.json), e.g. from zgear export")
      ->required();
  cmd->add_option("--out", args->out_dir, "output directory (created if missing)")->required();
  cmd->add_option("--fmin", args->f_min, "lowest curve frequency [Hz] (default 0.25 x lowest resonance)");
  cmd->add_option("--fmax", args->f_max, "highest curve frequency [Hz] (default 2 x highest resonance)");
  cmd->add_option("--points", args->points, "number of curve frequencies")->capture_default_str();
  cmd->add_option("--zeta", args->zeta, "override the absorber's damping ratio zeta");
  cmd->add_option("--friction-N", args->friction, "override the input bearings' Coulomb friction force [N]");
  cmd->add_option("--input-amplitude-mm", args->input_amplitude_mm,
                  "input amplitude of the forced-input sweep [mm] (default 0.7, as in the paper)");
  cmd->callback([args]() { run_tva(*args); });
}

}  // namespace zg::cli
