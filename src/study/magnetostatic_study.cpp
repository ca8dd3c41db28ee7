#include "study/magnetostatic_study.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "solver/constants.hpp"
#include "solver/reference_element.hpp"

namespace zg::study {
namespace {
using clock_type = std::chrono::steady_clock;
double since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}
}  // namespace

std::vector<solver::RegionPhysics> region_physics(const model::RegionsModel& m) {
  std::vector<solver::RegionPhysics> ph(m.regions.size() + 1);  // [0]: background air
  for (size_t i = 0; i < m.regions.size(); ++i) {
    const auto& r = m.regions[i];
    const auto& mat = m.material_of(r);
    auto& p = ph[i + 1];
    switch (mat.type) {
      case model::Material::Type::Magnet:
        p.law = solver::MaterialLaw::magnet(mat.mu_rec, mat.Br * std::cos(r.magnetization_angle),
                                            mat.Br * std::sin(r.magnetization_angle));
        break;
      case model::Material::Type::Linear:
        p.law = solver::MaterialLaw::linear(mat.mu_r);
        break;
      case model::Material::Type::BHTable:
        p.law = solver::MaterialLaw::nonlinear(mat.curve);
        break;
    }
    p.current_density = r.current_density;
  }
  return ph;
}

mesh::MeshSpec mesh_spec(const model::RegionsModel& m, const StudyOptions& opt) {
  mesh::MeshSpec s;
  const double scale = std::pow(0.5, opt.refine);
  s.size = (opt.mesh_size > 0 ? opt.mesh_size : m.mesh.size) * scale;
  s.min_size = std::min(m.mesh.min_size * scale, s.size);
  // First-order elements need a gentler grading: measured on the ring test, their force
  // error is set by the graded region around the magnets (4.8e-3 at grading 0.3, 8e-4 at 0.1).
  const int order = opt.order > 0 ? opt.order : m.mesh.order;
  s.grading = m.mesh.grading > 0 ? m.mesh.grading : (order == 1 ? 0.1 : 0.3);
  s.min_angle_deg = m.mesh.min_angle_deg;
  s.corner_factor = m.mesh.corner_factor;
  s.gap_layers = m.mesh.gap_layers;
  const auto& b = m.boundary;
  if (b.type == model::Boundary::Type::Periodic || b.type == model::Boundary::Type::AntiPeriodic) {
    s.domain.kind = mesh::Domain::Kind::Box;
    s.domain.r_min = 0, s.domain.r_max = b.r_max, s.domain.z_min = b.z0, s.domain.z_max = b.z1;
    s.domain.periodic_z = true;
  } else {
    s.domain.kind = mesh::Domain::Kind::HalfDisk;
    s.domain.radius = b.radius;
    s.domain.z_centre = b.z_centre;
  }
  for (size_t i = 0; i < m.regions.size(); ++i) {
    const auto& r = m.regions[i];
    s.rects.push_back({r.r0, r.r1, r.z0, r.z1, static_cast<int>(i), r.mesh_size * scale, r.corner_size * scale});
  }
  return s;
}

solver::BoundarySpec boundary_spec(const model::RegionsModel& m) {
  solver::BoundarySpec bc;
  switch (m.boundary.type) {
    case model::Boundary::Type::Open: bc.outer = solver::BoundarySpec::Outer::Asymptotic; break;
    case model::Boundary::Type::Dirichlet: bc.outer = solver::BoundarySpec::Outer::Dirichlet; break;
    case model::Boundary::Type::Periodic: bc.axial = solver::BoundarySpec::Axial::Periodic; break;
    case model::Boundary::Type::AntiPeriodic: bc.axial = solver::BoundarySpec::Axial::AntiPeriodic; break;
  }
  return bc;
}

MagnetostaticStudy::MagnetostaticStudy(model::RegionsModel model, StudyOptions options)
    : model_(std::move(model)), opt_(options) {}

void MagnetostaticStudy::setup() {
  auto t0 = clock_type::now();
  spec_ = mesh_spec(model_, opt_);
  mesh_ = mesh::generate_mesh(spec_);
  result_.t_mesh = since(t0);
  t0 = clock_type::now();
  const int order = opt_.order > 0 ? opt_.order : model_.mesh.order;
  system_ = std::make_unique<solver::MagnetostaticSystem>(mesh_, spec_.domain, boundary_spec(model_), order,
                                                          region_physics(model_));
  body_of_label_.assign(model_.regions.size() + 1, -1);
  for (size_t i = 0; i < model_.regions.size(); ++i)
    body_of_label_[i + 1] = model_.body_index(model_.regions[i].body);
  masks_ = std::make_unique<solver::ForceMasks>(*system_, body_of_label_, static_cast<int>(model_.bodies.size()));
  for (const auto& [a, b] : masks_->touching_bodies())
    result_.warnings.push_back("bodies '" + model_.bodies[a] + "' and '" + model_.bodies[b] +
                               "' touch: the force between them is not resolved (leave an air gap)");
  result_.t_setup = since(t0);
  newton_ = std::make_unique<solver::NewtonSolver>(*system_, opt_.newton);
  result_.t_analyze = newton_->analyze_time();
  result_.nodes = static_cast<int>(system_->space().nodes.size());
  result_.triangles = static_cast<int>(mesh_.triangles.size());
  result_.unknowns = system_->num_dofs();
  result_.order = order;
}

void MagnetostaticStudy::solve() {
  const auto forces = [&](const Eigen::VectorXd& x) { return solver::maxwell_stress_forces(*system_, *masks_, x); };
  result_.newton = newton_->solve(x_, forces);
  if (!result_.newton.converged) throw std::runtime_error(model_.file + ": " + result_.newton.message);
}

double MagnetostaticStudy::energy_difference_force(int body) {
  // Virtual displacement of the body by +-delta along z, the vacuum stretched by w^2, not
  // by the Maxwell-stress mask w itself: with w the energy derivative would equal the
  // weighted-stress force at the discrete level (both are the same discrete quantity), so
  // a different stretching field makes the two forces differ by the discretisation error
  // only, which is what a check should expose.
  const double delta = 1e-3 * spec_.min_size;
  const auto& w = masks_->mask(body);
  const std::vector<mesh::Point> base = mesh_.nodes;
  double pi[2];
  solver::NewtonOptions tight = opt_.newton;
  tight.residual_tol = std::min(tight.residual_tol, 1e-11);
  for (int k = 0; k < 2; ++k) {
    std::vector<mesh::Point> moved = base;
    const double s = k == 0 ? delta : -delta;
    for (size_t i = 0; i < moved.size(); ++i) moved[i].z += s * w[i] * w[i];
    system_->move_vertices(moved);
    Eigen::VectorXd x = x_;
    solver::NewtonSolver newton(*system_, tight);
    const auto rep = newton.solve(x);
    result_.check_solves += rep.iterations;
    if (!rep.converged) throw std::runtime_error("force check: " + rep.message);
    pi[k] = system_->energy(x);
  }
  system_->move_vertices(base);
  return -(pi[0] - pi[1]) / (2 * delta);
}

void MagnetostaticStudy::compute_forces() {
  auto t0 = clock_type::now();
  const auto F = solver::maxwell_stress_forces(*system_, *masks_, x_);
  result_.coenergy = coenergy(*system_, x_);
  result_.t_forces = since(t0);
  result_.bodies.clear();
  for (size_t b = 0; b < F.size(); ++b) result_.bodies.push_back({model_.bodies[b], F[b], std::nan("")});
  t0 = clock_type::now();
  if (opt_.force_check)
    for (size_t b = 0; b < F.size(); ++b) result_.bodies[b].fz_check = energy_difference_force(static_cast<int>(b));
  result_.t_check = since(t0);
  result_.t_total = result_.t_mesh + result_.t_setup + result_.t_analyze + result_.newton.time_assemble +
                    result_.newton.time_factorize + result_.newton.time_solve + result_.t_forces + result_.t_check;
}

double coenergy(const solver::MagnetostaticSystem& sys, const Eigen::VectorXd& x) {
  const std::vector<double> A = sys.field_values(x);
  const auto& s = sys.space();
  double total = 0;
  for (size_t e = 0; e < s.elements.size(); ++e) {
    const auto& p0 = s.corners[e][0];
    const auto& p1 = s.corners[e][1];
    const auto& p2 = s.corners[e][2];
    const double det = std::abs((p1.r - p0.r) * (p2.z - p0.z) - (p2.r - p0.r) * (p1.z - p0.z));
    const auto& law = sys.physics_of_element(static_cast<int>(e)).law;
    for (const auto& q : solver::triangle_rule()) {
      double Br, Bz, r, z;
      sys.flux_density(static_cast<int>(e), A, q.xi, q.eta, Br, Bz, r, z);
      const auto mp = solver::evaluate(law, Br, Bz);
      total += 2 * solver::kPi * r * det * q.weight * (Br * mp.Hr + Bz * mp.Hz - mp.psi);
    }
  }
  return total;
}

}  // namespace zg::study
