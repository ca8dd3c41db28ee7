// Benchmark: `analyze` on gear designs: wall time of the periodic-cell analysis and of the
// full device's stall force and k_in, unknowns, positions solved, Newton (and chord) steps per
// position, numeric factorisations per position, linear solves (CG iterations included),
// symbolic analyses, the curves' measured interpolation errors,
// and the wall time of every named step (steps on the two threads overlap); for the device,
// its static test's figures, positions and Newton steps.
// Usage: bench_analyze [mesh preset for every study | - for the design's own] [threads (2)] [design.yaml ...]
// (default: the shipped n = 4, n = 5 and prototype designs; the device for the prototype).
#include <cstdio>
#include <string>
#include <vector>

#include "common/allocator_policy.hpp"
#include "gear/gear_analysis.hpp"
#include "gear/gear_design.hpp"

int main(int argc, char** argv) {
  zg::keep_freed_memory_in_the_heap();  // as zgear does (common/allocator_policy.hpp)
  using namespace zg;
  const std::string dir = std::string(ZGEAR_DATA_DIR) + "/../designs/";
  const std::string preset = argc > 1 ? argv[1] : "-";
  const int threads = argc > 2 ? std::stoi(argv[2]) : 2;
  std::vector<std::string> files;
  for (int i = 3; i < argc; ++i) files.push_back(argv[i]);
  if (files.empty()) files = {dir + "gear-n4-compact.yaml", dir + "gear-n5-low-cogging.yaml", dir + "ztva-prototype.yaml"};
  std::printf("%-26s %12s %3s %9s %5s %8s %8s %6s %8s %8s %8s %7s %8s %9s\n", "design", "mesh", "thr", "unknowns", "pos",
              "Nwt/pos", "fac/pos", "solves", "analyses", "err in", "keff chg", "cell s", "device s", "dev. unk.");
  for (const auto& f : files) {
    gear::GearDesign d = gear::load_gear_design(f);
    if (preset != "-") gear::set_mesh_preset(d, gear::parse_mesh_preset(preset));  // every study on it
    gear::AnalysisOptions o;
    o.threads = threads;
    o.device = f.find("ztva-prototype") != std::string::npos;
    const gear::GearFigures g = gear::analyze_gear(d, o);
    const std::string name = f.substr(f.find_last_of('/') + 1);
    // "draft/coarse": the design's fast stage on a preset of its own (fast_mesh_quality).
    const gear::MeshPreset fast_mesh = gear::fast_stage_mesh(d);
    const std::string mesh =
        gear::to_string(d.mesh_quality) + (fast_mesh != d.mesh_quality ? "/" + gear::to_string(fast_mesh) : "");
    std::printf("%-26s %12s %3d %9d %5d %8.2f %8.2f %6d %8d %8.1e %8.1e %7.1f %8.1f %9d\n", name.c_str(),
                mesh.c_str(), threads, g.unknowns, g.positions, double(g.newton_iterations) / g.positions,
                double(g.factorizations) / g.positions, g.solves, g.analyses, std::max(g.input_curve_error, g.input_slope_change),
                g.k_a_effective_change, g.time_s - (threads < 2 ? g.device_time_s : 0),
                g.device_time_s, g.device_unknowns);
    std::printf("    steps:");
    for (const auto& [step, t] : g.step_times) std::printf("  %s %.1f s", step.c_str(), t);
    std::printf("\n    figures: stall %.1f N, k_in %.1f N/mm, k_a %.2f (+- %.2f) / eff %.2f N/mm (%d points), f_n %.3f Hz, device stall %.1f N\n",
                g.stall_force, g.k_input * 1e-3, g.k_a * 1e-3, g.k_a_uncertainty * 1e-3, g.k_a_effective * 1e-3, g.describing_points, g.natural_frequency,
                g.device_stall_force);
    if (g.device.done) {
      const auto& t = g.device;
      std::printf("    device static test (box %.0f x %.0f mm): %d positions, %.2f Newton/pos, %d analyses; stall %.1f N at %.3f mm, "
                  "k_in %.1f N/mm, k_in,test %.1f N/mm, k_a,test %.2f N/mm, ratio %.3f; interpolation check %.1e\n",
                  t.box_length * 1e3, t.box_radius * 1e3, t.positions, double(t.newton_iterations) / t.positions,
                  t.analyses, t.stall_force, t.stall_shift * 1e3, t.k_input * 1e-3, t.k_input_test * 1e-3,
                  t.k_a_test * 1e-3, t.ratio_test, t.interpolation_change);
      if (g.device_fast.done)
        std::printf("    device fast stage: k_a effective %.3f N/mm at %.2f mm (cell %.3f; end effects %+.3f, quadrature "
                    "check %.1e; %d positions), f_n %.3f Hz\n",
                    g.device_fast.k_effective * 1e-3, g.device_fast.amplitude * 1e3, g.k_a_effective * 1e-3,
                    g.device_fast.difference * 1e-3, g.device_fast.change, g.device_fast.positions,
                    g.device_natural_frequency_effective);
    }
    std::fflush(stdout);
  }
  return 0;
}
