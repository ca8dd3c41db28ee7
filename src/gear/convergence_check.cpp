#include "gear/convergence_check.hpp"

#include <cmath>

namespace zg::gear {

bool ConvergenceCheck::converged() const {
  for (const auto& f : figures)
    if (!f.within) return false;
  return true;
}

AnalysisOptions refined_options(const AnalysisOptions& base) {
  AnalysisOptions o = base;
  o.refine = base.refine + 1;
  o.sample_factor = 2 * base.sample_factor;
  return o;
}

ConvergenceCheck compare_figures(const GearFigures& a, const GearFigures& b, double tolerance) {
  ConvergenceCheck c;
  c.tolerance = tolerance;
  auto add = [&](const std::string& name, const std::string& unit, double scale, double va, double vb) {
    if (!(va != 0 && vb != 0 && std::isfinite(va) && std::isfinite(vb))) return;
    FigureChange f{name, unit, va * scale, vb * scale, (vb - va) / std::abs(vb), true};
    f.within = std::abs(f.change) <= tolerance;
    c.figures.push_back(f);
  };
  add("stall force (cell)", "N", 1, a.stall_force, b.stall_force);
  add("input stiffness k_in (cell)", "N/mm", 1e-3, a.k_input, b.k_input);
  add("fast-stage stiffness k_a, local", "N/mm", 1e-3, a.k_a, b.k_a);
  add("fast-stage stiffness k_a, effective", "N/mm", 1e-3, a.k_a_effective, b.k_a_effective);
  add("fast-stage stiffness k_a, gearing harmonic", "N/mm", 1e-3, a.k_a_gearing, b.k_a_gearing);
  add("fast-stage stall force (cell)", "N", 1, a.fast_stall_force, b.fast_stall_force);
  add("natural frequency, local", "Hz", 1, a.natural_frequency, b.natural_frequency);
  add("natural frequency, effective", "Hz", 1, a.natural_frequency_effective, b.natural_frequency_effective);
  add("displacement ratio", "", 1, a.ratio_displacement, b.ratio_displacement);
  add("static test k_a,test (cell)", "N/mm", 1e-3, a.k_a_test, b.k_a_test);
  // The demagnetisation margin crosses zero: its change is measured against the working point
  // it is read from (H.M_hat at the least margin), the quantity the mesh has to resolve.
  if (std::isfinite(a.demag_min_margin) && std::isfinite(b.demag_min_margin) && std::abs(b.demag_worst_field) > 0) {
    FigureChange f{"demagnetisation margin (change of the working point H.M)", "kA/m", a.demag_min_margin * 1e-3,
                   b.demag_min_margin * 1e-3, (b.demag_min_margin - a.demag_min_margin) / std::abs(b.demag_worst_field), true};
    f.within = std::abs(f.change) <= tolerance;
    c.figures.push_back(f);
  }
  if (a.device_done && b.device_done) {
    add("stall force (device)", "N", 1, a.device_stall_force, b.device_stall_force);
    add("input stiffness k_in (device)", "N/mm", 1e-3, a.device_k_input, b.device_k_input);
    add("static test k_in,test (device)", "N/mm", 1e-3, a.device.k_input_test, b.device.k_input_test);
    add("static test k_a,test (device)", "N/mm", 1e-3, a.device.k_a_test, b.device.k_a_test);
    add("fast-stage stiffness k_a, effective (device)", "N/mm", 1e-3, a.device_fast.k_effective, b.device_fast.k_effective);
    add("natural frequency, effective (device)", "Hz", 1, a.device_natural_frequency_effective,
        b.device_natural_frequency_effective);
  }
  return c;
}

std::string MeshTrial::presets() const {
  return "mesh_quality: " + to_string(design.mesh_quality) + ", fast_mesh_quality: " + to_string(fast_stage_mesh(design));
}

std::vector<MeshTrial> coarser_mesh_trials(const GearDesign& d) {
  // MeshPreset lists the presets coarsest first.
  const auto coarser = [](MeshPreset p) { return static_cast<MeshPreset>(static_cast<int>(p) - 1); };
  const MeshPreset input = d.mesh_quality, fast = fast_stage_mesh(d);
  std::vector<MeshTrial> trials;
  if (fast != MeshPreset::Coarse) {
    MeshTrial t{"fast stage", d};
    t.design.fast_mesh_quality = coarser(fast);
    trials.push_back(std::move(t));
  }
  if (input != MeshPreset::Coarse) {
    MeshTrial t{"input stage", d};
    t.design.mesh_quality = coarser(input);
    t.design.fast_mesh_quality = fast;
    trials.push_back(std::move(t));
  }
  return trials;
}

}  // namespace zg::gear
