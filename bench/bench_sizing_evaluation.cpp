// Benchmark: one sizing evaluation (what `optimize` pays per candidate; issue 9's target
// <= 3 s): the spec's base design evaluated as the search does (EvalMode::Search: the lean
// analysis on the search mesh), three times in a row, each from scratch. Prints the wall
// time, unknowns, positions, Newton steps per position and the figures the constraints read.
// Usage: bench_sizing_evaluation [spec.yaml (designs/ztva-prototype-spec.yaml)] [runs (3)]
// Run as zgear runs: OMP_THREAD_LIMIT=1 OMP_WAIT_POLICY=passive OPENBLAS_NUM_THREADS=1.
#include <chrono>
#include <cstdio>
#include <string>

#include "common/allocator_policy.hpp"
#include "evaluation.hpp"
#include "sizing_spec.hpp"

int main(int argc, char** argv) {
  zg::keep_freed_memory_in_the_heap();  // as zgear does (common/allocator_policy.hpp)
  using namespace zg;
  const std::string file =
      argc > 1 ? argv[1] : std::string(ZGEAR_SOURCE_DIR_BENCH) + "/designs/ztva-prototype-spec.yaml";
  const int runs = argc > 2 ? std::stoi(argv[2]) : 3;
  const opt::SizingSpec spec = opt::load_sizing_spec(file);
  std::printf("%-5s %7s %9s %5s %8s %11s %9s %11s\n", "run", "time s", "unknowns", "pos", "Nwt/pos", "stall hot N",
              "f_n Hz", "k_a N/mm");
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const opt::Evaluation e = opt::evaluate_document(spec, 0, spec.base, opt::EvalMode::Search);
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!e.ok) {
      std::printf("evaluation failed: %s\n", e.reason.c_str());
      return 1;
    }
    const auto& g = e.figures;
    std::printf("%-5d %7.2f %9d %5d %8.2f %11.1f %9.4f %11.3f\n", r, t, g.unknowns, g.positions,
                g.positions > 0 ? double(g.newton_iterations) / g.positions : 0.0, e.stall_hot, e.f_n, e.k_a * 1e-3);
    std::printf("      steps:");
    for (const auto& [step, ts] : g.step_times) std::printf("  %s %.2f s", step.c_str(), ts);
    std::printf("\n");
  }
  return 0;
}
