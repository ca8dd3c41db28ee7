#include "report/solve_report.hpp"

#include <cmath>

#include "report/atomic_file.hpp"
#include "report/field_map.hpp"
#include "solver/vtu_writer.hpp"

namespace zg::report {

nlohmann::json solve_result_json(const study::MagnetostaticStudy& s) {
  const auto& r = s.result();
  nlohmann::json j;
  j["model"] = s.model().file;
  for (const auto& b : r.bodies) {
    j["bodies"][b.name]["force_z_N"] = b.fz;
    j["bodies"][b.name]["force_z_check_N"] = std::isnan(b.fz_check) ? nlohmann::json(nullptr) : nlohmann::json(b.fz_check);
    j["bodies"][b.name]["force_z_method"] = "weighted Maxwell stress tensor";
    j["bodies"][b.name]["force_z_check_method"] = "energy difference under a virtual displacement";
  }
  j["coenergy_J"] = r.coenergy;
  j["mesh"] = {{"nodes", r.nodes}, {"triangles", r.triangles}, {"unknowns", r.unknowns}, {"order", r.order}};
  j["solver"] = {{"newton_iterations", r.newton.iterations},
                 {"residual", r.newton.residual},
                 {"residual_history", r.newton.residual_history},
                 {"converged", r.newton.converged},
                 {"linear_solver", r.newton.linear_solver},
                 {"line_search_cuts", r.newton.line_search_cuts},
                 {"force_check_newton_iterations", r.check_solves}};
  j["timing_s"] = {{"mesh", r.t_mesh},
                   {"setup", r.t_setup},
                   {"analyze", r.t_analyze},
                   {"assemble", r.newton.time_assemble},
                   {"factorize", r.newton.time_factorize},
                   {"solve", r.newton.time_solve},
                   {"forces", r.t_forces},
                   {"force_check", r.t_check},
                   {"total", r.t_total}};
  j["warnings"] = r.warnings;
  return j;
}

void write_solve_outputs(const study::MagnetostaticStudy& s, const std::string& dir, const std::string& title) {
  ensure_directory(dir);
  const auto& m = s.model();
  const auto& sys = s.system();
  std::vector<solver::CellTag> tags(2);
  tags[0].name = "region";
  tags[1].name = "body";
  tags[0].legend.push_back({-1, "background_air"});
  for (size_t i = 0; i < m.regions.size(); ++i) tags[0].legend.push_back({static_cast<int>(i), m.regions[i].name});
  tags[1].legend.push_back({-1, "none"});
  for (size_t i = 0; i < m.bodies.size(); ++i) tags[1].legend.push_back({static_cast<int>(i), m.bodies[i]});
  // The magnets' demagnetisation margin H . M_hat + knee per element (kA/m; the knee is
  // knee_fraction Hcj; negative: past it), 0 outside magnets and where the material gives no Hcj.
  solver::CellField demag{"magnet_demag_margin_kA_per_m", {}};
  const std::vector<double> A = sys.field_values(s.solution());
  for (size_t e = 0; e < sys.labels().size(); ++e) {
    const int l = sys.labels()[e];
    tags[0].values.push_back(l);
    tags[1].values.push_back(s.body_of_label()[l + 1]);
    const auto& law = sys.physics_of_element(static_cast<int>(e)).law;
    const double hcj = l >= 0 ? m.material_of(m.regions[l]).knee() : 0.0;
    const double br = std::hypot(law.br_r, law.br_z);
    double margin = 0;
    if (law.kind == solver::MaterialLaw::Kind::Magnet && hcj > 0 && br > 0) {
      double Br, Bz;
      solver::centroid_flux_density(sys, A, static_cast<int>(e), Br, Bz);
      const auto mp = solver::evaluate(law, Br, Bz);
      margin = ((mp.Hr * law.br_r + mp.Hz * law.br_z) / br + hcj) * 1e-3;
    }
    demag.values.push_back(margin);
  }
  write_atomically(dir + "/field.vtu",
                   [&](std::ostream& o) { solver::write_vtu(o, sys, s.solution(), tags, {demag}); });
  FieldMapView v{1e300, -1e300, 1e300, -1e300, title.empty() ? m.file : title, 30, 0};
  std::vector<Outline> outlines;
  for (const auto& r : m.regions) {
    v.r0 = std::min(v.r0, r.r0), v.r1 = std::max(v.r1, r.r1);
    v.z0 = std::min(v.z0, r.z0), v.z1 = std::max(v.z1, r.z1);
    outlines.push_back({r.r0, r.r1, r.z0, r.z1});
  }
  if (m.boundary.type == model::Boundary::Type::Periodic || m.boundary.type == model::Boundary::Type::AntiPeriodic) {
    v.r0 = 0, v.r1 = m.boundary.r_max, v.z0 = m.boundary.z0, v.z1 = m.boundary.z1;
  } else {  // the regions and a margin of half their size
    const double mr = 0.5 * (v.r1 - v.r0) + 1e-3, mz = 0.5 * (v.z1 - v.z0) + 1e-3;
    v.r0 = 0, v.r1 = std::min(v.r1 + mr, m.boundary.radius);
    v.z0 -= mz, v.z1 += mz;
  }
  write_field_map_png(dir + "/field.png", sys, s.solution(), v, outlines);
  write_atomically(dir + "/result.json", [&](std::ostream& o) { o << solve_result_json(s).dump(2) << '\n'; });
}

}  // namespace zg::report
