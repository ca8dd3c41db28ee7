// zgear: the command-line front end. Subcommands live in src/cli/cmd_*.cpp.
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <unistd.h>

#include "cli/command_suggestion.hpp"
#include "cli/commands.hpp"
#include "cli/optimize_commands.hpp"  // optimize/cli/
#include "common/allocator_policy.hpp"
#include "common/input_error.hpp"
#include "common/version.hpp"

namespace {

// Thread policy, decided here on purpose (see STACK-NOTES): CHOLMOD 3.0.14 hard-codes
// num_threads(4) in its OpenMP pragmas, and libgomp spin-waits, which on a busy 2-core
// machine makes the supernodal factorisation many times slower. libgomp reads its
// environment when it is loaded, before main(), so we set the variables and re-execute
// ourselves once. The solver is single-threaded; parallelism comes from `batch --jobs`.
// A user who sets OMP_THREAD_LIMIT themselves keeps their choice.
void apply_thread_policy(char** argv) {
  if (std::getenv("ZGEAR_THREAD_POLICY_SET")) return;
  setenv("ZGEAR_THREAD_POLICY_SET", "1", 1);
  setenv("OMP_THREAD_LIMIT", "1", 0);
  setenv("OMP_WAIT_POLICY", "passive", 0);
  setenv("OPENBLAS_NUM_THREADS", "1", 0);
  execv("/proc/self/exe", argv);
  // If exec fails we simply carry on with whatever threading the libraries chose.
}

// The first word that is not an option is the command; a word that names none is answered
// here with the nearest command (CLI11 would say "A subcommand is required").
bool unknown_command(const CLI::App& app, int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] == '-') continue;
    std::vector<std::string> names;
    for (const CLI::App* c : app.get_subcommands({})) names.push_back(c->get_name());
    if (std::find(names.begin(), names.end(), argv[i]) != names.end()) return false;
    std::cerr << "zgear: error: " << zg::cli::unknown_command_message(argv[i], names) << "\n";
    return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  apply_thread_policy(argv);
  zg::keep_freed_memory_in_the_heap();
  CLI::App app{
      "zgear: magnetostatic design and optimisation of tubular linear magnetic gears\n"
      "and of the impedance-matching tuned vibration absorber (Z-TVA) built on one."};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("zgear ") + zg::kVersion);
  app.add_flag("--quiet", "no progress display (cli/progress.hpp); results and errors still print");
  app.fallthrough();  // --quiet may also follow the command
  zg::cli::add_solve_command(app);
  zg::cli::add_tva_command(app);
  zg::cli::add_expand_command(app);
  zg::cli::add_sweep_command(app);
  zg::cli::add_analyze_command(app);
  zg::cli::add_validate_command(app);
  zg::cli::add_export_command(app);
  zg::cli::add_optimize_command(app);
  zg::cli::add_batch_command(app);
  if (unknown_command(app, argc, argv)) return 2;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version end here with status 0; usage errors get the documented 2.
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const zg::InputError& e) {
    std::cerr << "zgear: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "zgear: failed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
