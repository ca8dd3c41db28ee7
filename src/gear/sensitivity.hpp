// Which dimension moves which figure: central differences of the gear figures over design
// keys (`zgear analyze --sensitivity KEY ...`), each key moved by +-step of its value through
// the same what-if path as --set, every other key held. Two analyses per key, on the cell,
// without the temperature sweep or the device (the figures' derivatives, not their values).
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gear/gear_analysis.hpp"

namespace zg::gear {

// The figures a sensitivity follows (SI: N, N/m, Hz, kg).
struct SensitivityFigures {
  double stall_force = 0, k_input = 0, k_a = 0, k_a_effective = 0, natural_frequency_effective = 0;
  double fast_mass = 0, total_mass = 0;
  static std::vector<std::string> names();  // with units, in the order of values()
  std::vector<double> values() const;
};
SensitivityFigures sensitivity_figures(const GearFigures& g);

struct SensitivityRow {
  std::string key;
  double value = 0, step = 0;            // the key's value and the step, in the file's unit
  bool ok = false;
  std::string error;                     // why a moved design could not be analysed
  SensitivityFigures minus, plus;        // at value - step, value + step
  std::vector<double> derivative;        // per figure, per unit of the key
};

// `options` as for the main analysis (temperature sweep and device are switched off here);
// `mesh` the preset to use (unset: the design's). A key whose moved design fails its checks
// gives a row with ok = false and the reason; a key the design lacks throws InputError.
std::vector<SensitivityRow> sensitivities(const std::string& path, const std::vector<std::string>& overrides,
                                          const std::vector<std::string>& keys, double relative_step,
                                          std::optional<MeshPreset> mesh, AnalysisOptions options,
                                          const std::function<void(const std::string&)>& progress = {});

}  // namespace zg::gear
