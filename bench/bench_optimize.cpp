// Speed of the sizing optimiser and of batch runs (issue 5). Not run by the tests.
//   ./build/bench/bench_optimize [SPEC] [--batch-only]
// 1. Runs SPEC (default designs/ztva-prototype-spec.yaml) in-process: evaluations per minute,
//    time to the first feasible design, to the best one and to the end (confirmation included).
// 2. Batch throughput: the same four quick items (stall-only specs on the compact n = 4 gear)
//    through `zgear batch` with --jobs 1 and --jobs 2, items per minute.
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <fmt/core.h>

#include "optimizer.hpp"

namespace fs = std::filesystem;

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

int main(int argc, char** argv) {
  // The zgear executable's thread policy (src/cli/main.cpp): libgomp reads it at load time,
  // so set it and re-execute once; the solver runs single-threaded.
  if (!std::getenv("ZGEAR_THREAD_POLICY_SET")) {
    setenv("ZGEAR_THREAD_POLICY_SET", "1", 1);
    setenv("OMP_THREAD_LIMIT", "1", 0);
    setenv("OMP_WAIT_POLICY", "passive", 0);
    setenv("OPENBLAS_NUM_THREADS", "1", 0);
    execv("/proc/self/exe", argv);
  }
  const std::string src = ZGEAR_SOURCE_DIR_BENCH;
  std::string spec_path = src + "/designs/ztva-prototype-spec.yaml";
  bool batch_only = false;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--batch-only") batch_only = true;
    else spec_path = argv[i];
  }
  if (!batch_only) {
    const zg::opt::SizingSpec spec = zg::opt::load_sizing_spec(spec_path);
    const auto t0 = std::chrono::steady_clock::now();
    const zg::opt::SizingRun run = zg::opt::run_sizing(spec, [&](const std::string& s) {
      if (isatty(2)) std::cerr << "\r\033[K" << s << std::flush;
    });
    const double total = seconds_since(t0);
    if (isatty(2)) std::cerr << "\r\033[K";
    const double search = run.history.empty() ? 0 : run.history_time.back();
    fmt::print("spec {}\n", spec_path);
    fmt::print("evaluations {} ({} cache hits) in {:.1f} s of search: {:.2f} evaluations/min\n", run.history.size(),
               run.cache_hits, search, search > 0 ? 60 * run.history.size() / search : 0.0);
    fmt::print("time to first feasible {}, to best {}, to final (with confirmation) {:.1f} s; stop: {}\n",
               run.time_to_feasible_s >= 0 ? fmt::format("{:.1f} s", run.time_to_feasible_s) : "never",
               run.time_to_best_s >= 0 ? fmt::format("{:.1f} s", run.time_to_best_s) : "never", total, run.stop_reason);
    if (run.best) {
      const auto& b = run.history[*run.best];
      fmt::print("best: {:.4g} {} (stall {:.0f} N at {:.0f} C, f_n {:.2f} Hz, m_a {:.3f} kg, total {:.3f} kg)\n",
                 b.objective_value, b.objective_unit, b.stall_hot, spec.T_hot_C, b.f_n, b.m_a, b.m_total);
    }
    if (run.confirmed) fmt::print("confirmation: {}\n", run.confirmed->feasible ? "feasible" : "NOT feasible");
  }
  // Batch throughput.
  const fs::path zgear = fs::canonical("/proc/self/exe").parent_path().parent_path() / "zgear";
  const fs::path dir = fs::temp_directory_path() / "zgear_bench_batch";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string files;
  for (int k = 0; k < 4; ++k) {
    const fs::path p = dir / fmt::format("item{}.yaml", k);
    std::ofstream(p) << "model: gear_spec\nbase: " << src << "/designs/gear-n4-compact.yaml\n"
                     << "parameters:\n  input.tooth.pitch_fraction: [" << 0.4 + 0.05 * k << ", 0.85]\n"
                     << "targets: {min_clearance_mm: 0.5}\nobjective: max_stall_force\n"
                     << "search: {starts: 1, max_evaluations: 3, input_steps: 8, mesh: draft, confirm: false}\n";
    files += " " + p.string();
  }
  for (int jobs : {1, 2}) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::string cmd = fmt::format("{} batch{} --jobs {} --out {} > {} 2>&1", zgear.string(), files, jobs,
                                        (dir / fmt::format("out{}", jobs)).string(), (dir / fmt::format("log{}.txt", jobs)).string());
    const int st = std::system(cmd.c_str());
    const double t = seconds_since(t0);
    fmt::print("batch of 4 items, --jobs {}: {:.1f} s, {:.2f} items/min (exit {})\n", jobs, t, 4 * 60 / t, st);
  }
  return 0;
}
