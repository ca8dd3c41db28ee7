// Benchmark: a nonlinear gear-cell sweep through the sliding band, stage by stage.
// The input stage over one tooth pitch at 0.5 mm steps (fast stage locked), then the fast
// stage over its pole-pair pitch at 3 mm steps (input locked; the analysis's fast curve takes
// steps that long) and at 0.5 mm steps (the sweep issue 9 asks for), on the expanded periodic cell
// of a gear design. Prints unknowns, positions, symbolic analyses, Newton (and chord) steps
// per position, numeric factorisations and Newton's local corrections per position,
// positions solved by chord steps on the previous position's factorisation
// ("chord": no analysis), positions per second, and where the time goes per position: band/space/
// pattern build, force masks, symbolic analysis, assembly, numeric factorisation, solves,
// forces, magnet working points.
// Usage: bench_gear_sweep [design.yaml (prototype)] [mesh preset (the design's)] [auto|cholmod|ldlt]
//        [corner factor (the preset's, 0: keep)] [krylov|factor (krylov: as the gear analysis;
//        factor: every Newton step factorises, with chord steps, as before Krylov steps)]
// Run single-threaded as zgear runs (it sets these itself):
//   OMP_THREAD_LIMIT=1 OMP_WAIT_POLICY=passive OPENBLAS_NUM_THREADS=1 ./bench_gear_sweep ...
// With ZG_DEFAULT_MALLOC set, glibc's default allocator policy instead of zgear's
// (common/allocator_policy.hpp). With ZG_TRACE set in the environment, each position's
// relative residual history (and its
// factorisations, local corrections and line-search cuts) is printed as it is solved.
// The linear solver's column is what solver::cholmod_crossover is set from on gear cells.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>

#include "common/allocator_policy.hpp"
#include "gear/gear_analysis.hpp"
#include "gear/gear_design.hpp"
#include "study/sliding_study.hpp"

int main(int argc, char** argv) {
  using namespace zg;
  if (!std::getenv("ZG_DEFAULT_MALLOC")) keep_freed_memory_in_the_heap();
  const std::string file = argc > 1 ? argv[1] : std::string(ZGEAR_DATA_DIR) + "/../designs/ztva-prototype.yaml";
  gear::GearDesign d = gear::load_gear_design(file);
  if (argc > 2) d.mesh_quality = gear::parse_mesh_preset(argv[2]);
  model::RegionsModel cell = gear::expand_gear(d, gear::Scope::Cell);
  if (argc > 4 && std::atof(argv[4]) > 0) cell.mesh.corner_factor = std::atof(argv[4]);
  study::StudyOptions so;
  so.force_check = false;
  so.newton = gear::gear_newton_options();  // as the gear analysis
  if (argc > 3) so.newton.linear_solver = solver::parse_solver_choice(argv[3]);
  if (argc > 5) so.newton.krylov = std::string(argv[5]) == "krylov";
  std::printf("%s, mesh %s (corner factor %.2f), linear solver %s, Newton steps %s;", file.c_str(), gear::to_string(d.mesh_quality).c_str(),
              cell.mesh.corner_factor, argc > 3 ? argv[3] : "auto", so.newton.krylov ? "krylov" : "factor");
  for (const char* v : {"OMP_THREAD_LIMIT", "OMP_WAIT_POLICY", "OPENBLAS_NUM_THREADS"}) {
    const char* e = std::getenv(v);
    std::printf(" %s=%s", v, e ? e : "(unset)");
  }
  std::printf("\n");
  std::printf("%-6s %6s %8s %6s %8s %6s %7s %7s %7s %7s %6s | ms/pos: %6s %6s %6s %6s %6s %6s %6s %6s %6s\n", "stage", "step",
              "unknowns", "pos", "analyses", "chord", "Nwt/pos", "fac/pos", "cg/pos", "loc/pos", "pos/s", "build", "masks", "analyz", "assem",
              "factor", "solve", "local", "forces", "demag");
  std::string solvers, last_stage;
  for (const auto& [stage, step] : {std::pair{"input", 0.5e-3}, std::pair{"fast", 3e-3}, std::pair{"fast", 0.5e-3}}) {
    const bool input = std::string(stage) == "input";
    const double period = input ? d.tooth_pitch() : 2 * d.L / d.fast.poles;
    const int n = static_cast<int>(std::lround(period / step));
    study::SlidingStudy st(cell, so, stage);
    const auto t0 = std::chrono::steady_clock::now();
    st.setup();
    const bool trace = std::getenv("ZG_TRACE") != nullptr;
    for (int k = 0; k < n; ++k) {
      st.solve_at(period * k / n);
      if (!trace) continue;
      std::printf("  %s %.2f mm:", stage, period * k / n * 1e3);
      for (double r : st.last_report().residual_history) std::printf(" %.1e", r);
      std::printf("  (fac %d, cg %d/%d, loc %d, cuts %d)\n", st.last_report().factorizations, st.last_report().krylov_steps,
                  st.last_report().krylov_iterations, st.last_report().local_corrections, st.last_report().line_search_cuts);
    }
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto& s = st.times();
    const double ms = 1e3 / n;
    std::printf("%-6s %6.2f %8d %6d %8d %6d %7.2f %7.2f %7.2f %7.2f %6.2f | ms/pos: %6.1f %6.1f %6.1f %6.1f %6.1f %6.1f %6.1f %6.1f %6.1f\n",
                stage, step * 1e3, st.unknowns(), n, st.analyses(), st.foreign_chords(), double(st.newton_iterations()) / n,
                double(st.factorizations()) / n, double(st.krylov_iterations()) / n, double(st.local_corrections()) / n, n / t, s.build * ms, s.masks * ms,
                s.analyze * ms, s.assemble * ms, s.factorize * ms, s.solve * ms, s.local * ms, s.forces * ms, s.demag * ms);
    if (stage != last_stage)  // once per stage: its unknowns are the same at either step
      solvers += std::string(solvers.empty() ? "" : ", ") + stage + ": " + st.last_report().linear_solver;
    last_stage = stage;
  }
  std::printf("linear solvers: %s\n", solvers.c_str());
  return 0;
}
