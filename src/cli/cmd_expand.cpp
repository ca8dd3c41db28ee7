// `zgear expand GEAR.yaml [--scope cell|device] [--input-shift MM] [--fast-shift MM] [--out FILE]`:
// the gear as the equivalent `model: regions` file, which `zgear solve` reads as it is.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/core.h>

#include "cli/commands.hpp"
#include "cli/gear_analysis_options.hpp"
#include "gear/design_overrides.hpp"
#include "cli/output_check.hpp"
#include "gear/gear_design.hpp"
#include "gear/regions_yaml.hpp"
#include "model/regions_model.hpp"
#include "report/atomic_file.hpp"

namespace zg::cli {
namespace {

std::string header(const gear::GearDesign& d, gear::Scope scope, double in_mm, double fast_mm,
                   const model::RegionsModel& m) {
  const auto ms = gear::gear_masses(d);
  std::string h = fmt::format(
      "Expanded by `zgear expand` from {} (model: tubular_gear); do not edit, re-expand.\n"
      "scope {}, input shift {} mm, fast shift {} mm, temperature {} C (magnets' Br and Hcj at it)\n"
      "common length {} mm, {} stator poles, {} teeth, {} fast poles per common length: kinematic ratio n = {:.6g}\n"
      "masses (kg, full device): fast {:.4f}, input {:.4f}, stator {:.4f}, housing {:.4f}, structural {:.4f}, total {:.4f}\n"
      "Bodies stator, input, fast; titanium and other mu_r = 1 parts are left out (air to the field).\n",
      d.file, gear::to_string(scope), in_mm, fast_mm, d.temperature_C, d.L * 1e3, d.stator.poles, d.teeth, d.fast.poles,
      gear::kinematic_ratio(d), ms.fast, ms.input, ms.stator, ms.housing, ms.structural, ms.total);
  if (m.boundary.type == model::Boundary::Type::AntiPeriodic)
    h += "Anti-periodic half cell: the teeth count is even and the stator pole pairs odd, so A(z + L/2) = -A(z).\n";
  else if (m.boundary.type == model::Boundary::Type::Periodic)
    h += "Periodic cell over one common length.\n";
  return h;
}

}  // namespace

void add_expand_command(CLI::App& app) {
  struct Args {
    std::string gear, out, scope;
    double input_shift_mm = 0, fast_shift_mm = 0;
    std::vector<std::string> overrides;
  };
  auto args = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand(
      "expand",
      "Expand a tubular gear design (model: tubular_gear) into the equivalent regions model\n"
      "(model: regions), which `zgear solve` accepts as it is. Cell: one common length with\n"
      "periodic (or anti-periodic) boundaries; device: the finite stacks in an open boundary.\n"
      "Prints the YAML, or writes it (atomically) to --out.");
  c->add_option("gear", args->gear, "gear design (YAML, model: tubular_gear)")->required();
  c->add_option("--scope", args->scope, "cell | device (default: the design's scope, else cell)")
      ->check(CLI::IsMember(gear::scopes()));
  c->add_option("--input-shift", args->input_shift_mm, "axial shift of the input stage (mm)")->check(CLI::Range(-1e5, 1e5));
  c->add_option("--fast-shift", args->fast_shift_mm, "axial shift of the fast stage (mm)")->check(CLI::Range(-1e5, 1e5));
  c->add_option("--out", args->out, "write the regions model to this file instead of printing it");
  add_set_option(c, args->overrides);
  c->callback([args] {
    if (!args->out.empty()) check_output_file(args->out, /*parent_may_be_created=*/false);
    const gear::GearDesign d = gear::load_gear_design_with(args->gear, args->overrides);
    for (const auto& w : d.warnings) std::cerr << "zgear: warning: " << d.file << ": " << w << "\n";
    const gear::Scope scope = args->scope.empty() ? d.scope : gear::parse_scope(args->scope);
    const model::RegionsModel m =
        gear::expand_gear(d, scope, args->input_shift_mm * 1e-3, args->fast_shift_mm * 1e-3);
    std::ostringstream yaml;
    gear::write_expanded_gear(yaml, d, m, header(d, scope, args->input_shift_mm, args->fast_shift_mm, m));

    // Read the result back through the regions loader before anyone else sees it: an
    // expansion the generic engine would refuse is our bug (exit 1), never a user's file.
    const std::string tmp = (std::filesystem::temp_directory_path() /
                             ("zgear-expand-" + std::to_string(::getpid()) + ".yaml")).string();
    {
      std::ofstream f(tmp);
      f << yaml.str();
      if (!f) throw std::runtime_error("cannot write the check file " + tmp);
    }
    try {
      model::load_regions_model(tmp);
    } catch (const std::exception& e) {
      std::remove(tmp.c_str());
      throw std::runtime_error(std::string("internal error: the expansion is not a valid regions model: ") + e.what());
    }
    std::remove(tmp.c_str());

    if (args->out.empty()) {
      std::cout << yaml.str() << std::flush;
    } else {
      report::write_atomically(args->out, [&](std::ostream& o) { o << yaml.str(); });
      std::cout << fmt::format("wrote {} ({} regions, {} scope)\n", args->out, m.regions.size(), gear::to_string(scope));
    }
  });
}

}  // namespace zg::cli
