// Each subcommand of the zgear executable registers itself on the CLI11 app.
// A command's callback throws zg::InputError for bad input (exit 2) and any other
// std::exception for failures (exit 1); main() turns those into messages.
#pragma once
#include <CLI/CLI.hpp>

namespace zg::cli {

void add_solve_command(CLI::App& app);   // generic regions model: one magnetostatic solve
void add_tva_command(CLI::App& app);     // absorber dynamics on a host structure (issue 4)
void add_expand_command(CLI::App& app);  // gear design -> equivalent regions model (issue 3)
void add_sweep_command(CLI::App& app);   // force-shift curves, sliding band or re-meshed
void add_analyze_command(CLI::App& app); // gear figures of a tubular gear (issue 3)
void add_validate_command(CLI::App& app); // computed vs measured prototype figures
void add_export_command(CLI::App& app);  // Z-TVA parameters from a gear analysis (issue 4)

}  // namespace zg::cli
