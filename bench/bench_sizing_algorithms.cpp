// The sizing algorithms compared on a problem whose optimum is known (the three-parameter
// known-optimum problem of tests/test_optimize_known_optimum.cpp: minimum mass of the compact
// n = 4 gear with the stall force at least the engine's own at tooth fraction f* = 0.45; the
// optimum is (0.45, 200 mm, 260 mm)). For each algorithm and start: analyses used, distance
// from the optimum, time. Not run by the tests.
//   ./build/bench/bench_sizing_algorithms [max_evaluations]
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <fmt/core.h>

#include "evaluation.hpp"
#include "optimizer.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (!std::getenv("ZGEAR_THREAD_POLICY_SET")) {  // as the zgear executable (src/cli/main.cpp)
    setenv("ZGEAR_THREAD_POLICY_SET", "1", 1);
    setenv("OMP_THREAD_LIMIT", "1", 0);
    setenv("OMP_WAIT_POLICY", "passive", 0);
    setenv("OPENBLAS_NUM_THREADS", "1", 0);
    execv("/proc/self/exe", argv);
  }
  const int budget = argc > 1 ? std::atoi(argv[1]) : 60;
  const std::string base = std::string(ZGEAR_SOURCE_DIR_BENCH) + "/designs/gear-n4-compact.yaml";
  zg::gear::GearDesign d = zg::gear::load_gear_design(base);
  d.mesh_quality = zg::gear::MeshPreset::Coarse;
  d.temperature_C = d.T_hi_C;
  d.tooth_length = 0.45 * d.tooth_pitch();
  const double F_min = zg::opt::stall_force_only(d, 8);
  const fs::path dir = fs::temp_directory_path() / ("zgear_bench_alg_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fmt::print("| algorithm | start | analyses | fraction - 0.45 | shaft - 200 mm | housing - 260 mm | stall / F_min - 1 | time [s] |\n"
             "|---|---|---|---|---|---|---|---|\n");
  for (const char* alg : {"cobyla", "auglag_bobyqa"}) {
    for (int starts : {1, 3}) {
      const fs::path p = dir / fmt::format("{}_{}.yaml", alg, starts);
      std::ofstream(p) << "model: gear_spec\nbase: " << base << "\n"
                       << "parameters:\n  input.tooth.pitch_fraction: [0.3, 0.6]\n  fast.shaft.length_mm: [200, 230]\n"
                       << "  stator.housing.length_mm: [260, 300]\n"
                       << "targets: {min_clearance_mm: 0.5, stall_force_N: {min: " << fmt::format("{:.6f}", F_min) << "}}\n"
                       << "search: {algorithm: " << alg << ", starts: " << starts << ", seed: 5, max_evaluations: " << budget * starts
                       << ", xtol_rel: 0.0005, ftol_rel: 1e-9, initial_step: 0.2, input_steps: 8, mesh: coarse, confirm: false}\n";
      const auto t0 = std::chrono::steady_clock::now();
      const zg::opt::SizingRun run = zg::opt::run_sizing(zg::opt::load_sizing_spec(p.string()));
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      for (const auto& st : run.starts) {
        if (!st.best) {
          fmt::print("| {} | {} | {} | none feasible | | | | |\n", alg, st.start + 1, st.evaluations);
          continue;
        }
        const auto& b = run.history[*st.best];
        fmt::print("| {} | {} of {} | {} | {:+.2e} | {:+.3f} | {:+.3f} | {:+.1e} | {:.0f} (run) |\n", alg, st.start + 1, starts,
                   st.evaluations, b.values[0] - 0.45, b.values[1] - 200, b.values[2] - 260, b.stall_hot / F_min - 1, t);
      }
    }
  }
  fs::remove_all(dir);
  return 0;
}
