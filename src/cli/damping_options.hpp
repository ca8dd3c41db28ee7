// The eddy damping's difference step and skin-depth frequency, as `solve --damping` and
// `sweep --damping` take them.
#pragma once
#include <CLI/CLI.hpp>

namespace zg::cli {

void add_damping_difference_options(CLI::App* c, double& step_mm, double& frequency_Hz);

}  // namespace zg::cli
