// The optimiser's subcommands of the zgear executable (issue 5); registered by src/cli/main.cpp.
#pragma once
#include <CLI/CLI.hpp>

namespace zg::cli {

void add_optimize_command(CLI::App& app);  // size a gear to a spec with NLopt
void add_batch_command(CLI::App& app);     // analyse designs and run specs, N child processes at a time

}  // namespace zg::cli
