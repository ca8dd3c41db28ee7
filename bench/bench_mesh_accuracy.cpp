// Benchmark: what the mesh costs and what it buys, on a gear design's periodic cell.
// For each mesh configuration: unknowns of the two sliding studies, time, and the figures
// the gear analysis is made of, from fixed positions solved through the sliding band:
// the input force a quarter tooth pitch off (near stall), the input slope at 0 (central
// difference over +-pitch/48: k_in), the fast-stage force a quarter pole-pair pitch off and
// its slope at 0 (k_a). Each is printed with its relative distance from the last
// configuration (the reference: put the finest last).
// Usage: bench_mesh_accuracy DESIGN.yaml CONFIG...
//   CONFIG: comma-separated key=value over preset (draft|normal|fine), refine (int),
//   size (mm), grading, corner, gap_layers, gap_div (layers of the labelled gaps), angle.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "common/allocator_policy.hpp"
#include "gear/gear_design.hpp"
#include "study/sliding_study.hpp"

namespace {
using namespace zg;

struct Figures {
  int unknowns_in = 0, unknowns_fast = 0;
  double time = 0, f_in = 0, k_in = 0, f_fast = 0, k_fast = 0;
};

Figures measure(const gear::GearDesign& d, const std::string& config) {
  gear::GearDesign dd = d;
  study::StudyOptions so;
  so.force_check = false;
  std::vector<std::pair<std::string, std::string>> kv;
  std::stringstream ss(config);
  for (std::string item; std::getline(ss, item, ',');) {
    const auto eq = item.find('=');
    kv.push_back({item.substr(0, eq), item.substr(eq + 1)});
  }
  for (const auto& [k, v] : kv)
    if (k == "preset") dd.mesh_quality = gear::parse_mesh_preset(v);
  model::RegionsModel cell = gear::expand_gear(dd, gear::Scope::Cell);
  for (const auto& [k, v] : kv) {
    const double x = k == "preset" ? 0 : std::stod(v);
    if (k == "refine") so.refine = static_cast<int>(x);
    else if (k == "size") cell.mesh.size = x * 1e-3;
    else if (k == "grading") cell.mesh.grading = x;
    else if (k == "corner") cell.mesh.corner_factor = x;
    else if (k == "gap_layers") cell.mesh.gap_layers = x;
    else if (k == "angle") cell.mesh.min_angle_deg = x;
    else if (k == "gap_div")
      for (auto& r : cell.regions)
        if (r.name == "gap_inner" || r.name == "gap_outer") r.mesh_size = (r.r1 - r.r0) / x;
  }
  Figures f;
  const auto t0 = std::chrono::steady_clock::now();
  const int i_in = cell.body_index("input"), i_fast = cell.body_index("fast");
  const double ls = d.tooth_pitch(), lf = 2 * d.L / d.fast.poles;
  {
    study::SlidingStudy st(cell, so, "input");
    st.setup();
    const double fm = st.solve_at(-ls / 48)[i_in], fp = st.solve_at(ls / 48)[i_in];
    f.k_in = -(fp - fm) / (2 * ls / 48);
    f.f_in = st.solve_at(ls / 4)[i_in];
    f.unknowns_in = st.unknowns();
  }
  {
    study::SlidingStudy st(cell, so, "fast");
    st.setup();
    const double fm = st.solve_at(-lf / 96)[i_fast], fp = st.solve_at(lf / 96)[i_fast];
    f.k_fast = -(fp - fm) / (2 * lf / 96);
    f.f_fast = st.solve_at(lf / 4)[i_fast];
    f.unknowns_fast = st.unknowns();
  }
  f.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  zg::keep_freed_memory_in_the_heap();  // as zgear does (common/allocator_policy.hpp)
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench_mesh_accuracy DESIGN.yaml CONFIG... (see the source header)\n");
    return 2;
  }
  const gear::GearDesign d = gear::load_gear_design(argv[1]);
  std::vector<std::string> configs(argv + 2, argv + argc);
  std::vector<Figures> figs;
  for (const auto& c : configs) {
    figs.push_back(measure(d, c));
    std::fprintf(stderr, "done %s\n", c.c_str());
  }
  const Figures& ref = figs.back();
  auto rel = [](double a, double b) { return b != 0 ? (a - b) / std::abs(b) : 0.0; };
  std::printf("%-44s %8s %8s %7s %10s %9s %10s %9s %10s %9s %10s %9s\n", "config", "unk.in", "unk.fast", "time s",
              "F_in N", "rel", "k_in N/mm", "rel", "F_fast N", "rel", "k_f N/mm", "rel");
  for (size_t i = 0; i < figs.size(); ++i) {
    const Figures& f = figs[i];
    std::printf("%-44s %8d %8d %7.2f %10.3f %9.1e %10.3f %9.1e %10.4f %9.1e %10.4f %9.1e\n", configs[i].c_str(),
                f.unknowns_in, f.unknowns_fast, f.time, f.f_in, rel(f.f_in, ref.f_in), f.k_in * 1e-3,
                rel(f.k_in, ref.k_in), f.f_fast, rel(f.f_fast, ref.f_fast), f.k_fast * 1e-3, rel(f.k_fast, ref.k_fast));
  }
  return 0;
}
