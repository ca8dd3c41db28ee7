#include "cli/damping_options.hpp"

namespace zg::cli {

void add_damping_difference_options(CLI::App* c, double& step_mm, double& frequency_Hz) {
  c->add_option("--damping-step", step_mm, "its central differences' half step (mm; default period / 400)")
      ->check(CLI::Range(1e-4, 1e3));
  c->add_option("--damping-frequency", frequency_Hz, "give each conductor's skin depth at this frequency (Hz)")
      ->check(CLI::Range(0.0, 1e6));
}

}  // namespace zg::cli
