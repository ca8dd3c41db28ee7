// The shipped materials: NdFeB grades (data/magnets.csv) and B-H tables (data/bh/*.csv).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "solver/bh_curve.hpp"

namespace zg::model {

struct MagnetGrade {
  std::string name;
  double Br_T = 0;            // typical remanence at 20 C
  double Br_min_T = 0, Br_max_T = 0, BHmax_min_kJ_per_m3 = 0;
  double Hcb_kA_per_m = 0, Hcj_kA_per_m = 0;
  double mu_rec = 1.05;
  double alpha_Br_per_C = 0;  // fractional (e.g. -0.0012)
  double alpha_Hcj_per_C = 0;
  double T_max_C = 0;
  double density_kg_per_m3 = 0;
  double conductivity_S_per_m = 0;
};

std::string data_directory();
// Throws std::out_of_range if the grade is not shipped.
MagnetGrade magnet_grade(const std::string& name);
std::vector<std::string> magnet_grade_names();  // the shipped grades, in file order
// A B-H table from a CSV file with columns B (T), H (A/m); '#' lines are comments.
// Throws std::invalid_argument (bad data) or std::runtime_error (cannot read).
std::shared_ptr<const solver::BHCurve> load_bh_table(const std::string& path);
// A shipped table by name (e.g. "aisi1010"); empty pointer if there is none.
std::shared_ptr<const solver::BHCurve> shipped_bh_table(const std::string& name);

}  // namespace zg::model
