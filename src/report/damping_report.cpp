#include "report/damping_report.hpp"

namespace zg::report {

nlohmann::json body_damping_json(const study::EddyDamping& ed, double frequency_Hz) {
  nlohmann::json regions = nlohmann::json::array();
  for (const auto& cd : ed.conductors) {
    nlohmann::json x = {{"region", cd.region},       {"body", cd.body},
                        {"material", cd.material},   {"conductivity_MS_per_m", cd.conductivity * 1e-6},
                        {"c_N_s_per_m", cd.C(0, 0)}, {"thickness_mm", cd.thickness * 1e3}};
    if (frequency_Hz > 0) {
      const double d = study::skin_depth(cd.conductivity, cd.mu_r, frequency_Hz);
      x["skin_depth_mm"] = d * 1e3;
      x["low_frequency_valid"] = cd.thickness <= d;
    }
    regions.push_back(x);
  }
  return {{"c_N_s_per_m", ed.C(0, 0)},
          {"by_region", regions},
          {"difference_step_mm", ed.step * 1e3},
          {"definition", "motional eddy currents at low magnetic Reynolds number: sigma * integral (D A)^2 dV over "
                         "the conducting, non-laminated regions, D A the derivative of A_phi in each conductor's "
                         "frame as the body moves (central differences of sliding solves)"}};
}

}  // namespace zg::report
