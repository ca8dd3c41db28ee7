// Benchmark: `analyze` on gear designs (issue 3's speed figures): wall time of the periodic
// cell analysis and of the full device's stall force, unknowns, positions solved, Newton
// iterations per position (warm-started through the sliding band), linear solves.
// Usage: bench_analyze [mesh preset (draft)] [design.yaml ...] (default: the shipped n = 4,
// n = 5 and prototype designs; the device for the prototype only).
#include <cstdio>
#include <string>
#include <vector>

#include "gear/gear_analysis.hpp"
#include "gear/gear_design.hpp"

int main(int argc, char** argv) {
  using namespace zg;
  const std::string dir = std::string(ZGEAR_DATA_DIR) + "/../designs/";
  const std::string preset = argc > 1 ? argv[1] : "draft";
  std::vector<std::string> files;
  for (int i = 2; i < argc; ++i) files.push_back(argv[i]);
  if (files.empty()) files = {dir + "gear-n4-compact.yaml", dir + "gear-n5-low-cogging.yaml", dir + "ztva-prototype.yaml"};
  std::printf("%-28s %6s %9s %9s %10s %7s %9s %10s %9s\n", "design", "mesh", "unknowns", "positions", "Newton/pos",
              "solves", "cell s", "device s", "dev. unk.");
  for (const auto& f : files) {
    gear::GearDesign d = gear::load_gear_design(f);
    d.mesh_quality = preset;
    gear::AnalysisOptions o;
    o.device = f.find("ztva-prototype") != std::string::npos;
    const gear::GearFigures g = gear::analyze_gear(d, o);
    const std::string name = f.substr(f.find_last_of('/') + 1);
    std::printf("%-28s %6s %9d %9d %10.2f %7d %9.1f %10.1f %9d\n", name.c_str(), preset.c_str(), g.unknowns,
                g.positions, double(g.newton_iterations) / g.positions, g.solves, g.time_s - g.device_time_s,
                g.device_time_s, g.device_unknowns);
  }
  return 0;
}
