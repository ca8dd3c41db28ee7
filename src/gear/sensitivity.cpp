#include "gear/sensitivity.hpp"

#include <cmath>
#include <fmt/core.h>

#include "common/input_error.hpp"
#include "gear/design_overrides.hpp"

namespace zg::gear {

std::vector<std::string> SensitivityFigures::names() {
  return {"stall_force_N", "k_input_N_per_m", "k_a_N_per_m", "k_a_effective_N_per_m",
          "natural_frequency_effective_Hz", "fast_mass_kg", "total_mass_kg"};
}

std::vector<double> SensitivityFigures::values() const {
  return {stall_force, k_input, k_a, k_a_effective, natural_frequency_effective, fast_mass, total_mass};
}

SensitivityFigures sensitivity_figures(const GearFigures& g) {
  SensitivityFigures f;
  f.stall_force = g.stall_force, f.k_input = g.k_input, f.k_a = g.k_a, f.k_a_effective = g.k_a_effective;
  f.natural_frequency_effective = g.natural_frequency_effective;
  f.fast_mass = g.masses.fast, f.total_mass = g.masses.total;
  return f;
}

std::vector<SensitivityRow> sensitivities(const std::string& path, const std::vector<std::string>& overrides,
                                          const std::vector<std::string>& keys, double relative_step,
                                          std::optional<MeshPreset> mesh, AnalysisOptions options,
                                          const std::function<void(const std::string&)>& progress) {
  options.temperature_sweep = false;
  options.device = false;
  std::vector<SensitivityRow> rows;
  for (size_t i = 0; i < keys.size(); ++i) {
    SensitivityRow row;
    row.key = keys[i];
    row.value = design_number(path, overrides, row.key, "--sensitivity " + row.key);  // throws if absent
    row.step = std::abs(row.value) * relative_step;
    if (!(row.step > 0)) {
      row.error = "the value is zero: no relative step";
      rows.push_back(row);
      continue;
    }
    try {
      SensitivityFigures at[2];
      for (int side = 0; side < 2; ++side) {
        const double v = row.value + (side ? row.step : -row.step);
        if (progress) progress(fmt::format("sensitivity {}/{}: {} = {:.6g}", i + 1, keys.size(), row.key, v));
        std::vector<std::string> o = overrides;
        o.push_back(fmt::format("{}={:.12g}", row.key, v));
        GearDesign d = load_gear_design_with(path, o);
        if (mesh) set_mesh_preset(d, *mesh);
        at[side] = sensitivity_figures(analyze_gear(d, options));
      }
      row.minus = at[0], row.plus = at[1];
      const auto lo = row.minus.values(), hi = row.plus.values();
      for (size_t k = 0; k < lo.size(); ++k) row.derivative.push_back((hi[k] - lo[k]) / (2 * row.step));
      row.ok = true;
    } catch (const std::exception& e) {  // the moved design breaks its checks, or cannot be meshed
      row.error = e.what();
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace zg::gear
