// Builders of regions models in code, for the FEM tests (lengths in metres).
#pragma once
#include <cmath>
#include <string>

#include "model/material_library.hpp"
#include "model/regions_model.hpp"
#include "solver/reference_element.hpp"
#include "solver/vtu_writer.hpp"
#include "study/magnetostatic_study.hpp"

namespace zg::testing {

inline model::Material magnet_material(const std::string& name, double Br, double mu_rec = 1.0) {
  model::Material m;
  m.name = name;
  m.type = model::Material::Type::Magnet;
  m.Br = Br;
  m.mu_rec = mu_rec;
  return m;
}
inline model::Material linear_material(const std::string& name, double mu_r) {
  model::Material m;
  m.name = name;
  m.type = model::Material::Type::Linear;
  m.mu_r = mu_r;
  return m;
}
inline model::Material steel_1010(const std::string& name = "steel") {
  model::Material m;
  m.name = name;
  m.type = model::Material::Type::BHTable;
  m.curve = model::shipped_bh_table("aisi1010");
  return m;
}

inline model::Region rect(const std::string& name, const std::string& body, const std::string& material,
                          double r0, double r1, double z0, double z1) {
  model::Region g;
  g.name = name, g.body = body, g.material = material;
  g.r0 = r0, g.r1 = r1, g.z0 = z0, g.z1 = z1;
  return g;
}
inline model::Region magnet(const std::string& name, const std::string& body, const std::string& material,
                            double r0, double r1, double z0, double z1, double angle_deg) {
  model::Region g = rect(name, body, material, r0, r1, z0, z1);
  g.has_magnetization = true;
  g.magnetization_angle = angle_deg * M_PI / 180;
  return g;
}

// Completes a model: bodies from the regions, an open boundary around them.
inline model::RegionsModel finish(model::RegionsModel m, double radius, double size, double min_size, int order = 2) {
  m.file = "<test>";
  for (const auto& r : m.regions)
    if (!r.body.empty() && m.body_index(r.body) < 0) m.bodies.push_back(r.body);
  if (m.boundary.type == model::Boundary::Type::Open || m.boundary.type == model::Boundary::Type::Dirichlet) {
    double zlo = 1e9, zhi = -1e9;
    for (const auto& r : m.regions) zlo = std::min(zlo, r.z0), zhi = std::max(zhi, r.z1);
    m.boundary.radius = radius;
    m.boundary.z_centre = 0.5 * (zlo + zhi);
  }
  m.mesh.size = size;
  m.mesh.min_size = min_size;
  m.mesh.order = order;
  return m;
}

// The saturated case of the Newton tests: an axially magnetised N48H-like ring (Br 1.39 T)
// with a thin AISI 1010 washer on its face, whose flux has to turn radially inside the 1 mm
// washer (|B| well above 2 T next to the magnet's edges); open boundary, mesh size `size` (m).
inline model::RegionsModel saturated_washer(double size = 1e-3) {
  constexpr double mm = 1e-3;
  model::RegionsModel m;
  m.materials.push_back(magnet_material("pm", 1.39, 1.05));
  m.materials.push_back(steel_1010());
  m.regions.push_back(magnet("magnet", "magnet", "pm", 10 * mm, 20 * mm, 0, 10 * mm, 90));
  m.regions.push_back(rect("washer", "washer", "steel", 8 * mm, 22 * mm, 10.5 * mm, 11.5 * mm));
  m.boundary.type = model::Boundary::Type::Open;
  return finish(m, 150 * mm, size, size / 8);
}

// Largest element-centroid |B| (T) over the elements of the given label.
// Two axially magnetised NdFeB rings (r 10-20 mm, 9 mm long, opposite, NdFeB's 0.67 MS/m)
// under a 1 mm copper sleeve (58 MS/m, r 21-22 mm), periodic over 20 mm, A = 0 at 40 mm:
// the eddy-damping cell of tests/test_eddy_damping.cpp and examples/ex2_eddy_damping.cpp.
// Bodies "magnets" and `sleeve` (the sleeve's region and body name); mesh size h.
inline model::RegionsModel magnets_under_copper_sleeve(double h, const std::string& sleeve = "sleeve") {
  const double mm = 1e-3;
  model::RegionsModel m;
  model::Material pm = magnet_material("pm", 1.3, 1.0);
  pm.conductivity = 0.67e6;
  model::Material cu = linear_material("cu", 1.0);
  cu.conductivity = 58e6;
  m.materials = {pm, cu};
  m.regions.push_back(magnet("pm0", "magnets", "pm", 10 * mm, 20 * mm, 0.5 * mm, 9.5 * mm, 90));
  m.regions.push_back(magnet("pm1", "magnets", "pm", 10 * mm, 20 * mm, 10.5 * mm, 19.5 * mm, -90));
  m.regions.push_back(rect(sleeve, sleeve, "cu", 21 * mm, 22 * mm, 0, 20 * mm));
  m.boundary.type = model::Boundary::Type::Periodic;
  m.boundary.z0 = 0, m.boundary.z1 = 20 * mm, m.boundary.r_max = 40 * mm;
  return finish(m, 0, h, h / 8);
}

// One 20 mm period of magnets +z / -z at r 10..20 mm (body "stator") and two steel teeth at
// r 21..25 mm (body "teeth", linear mu_r 1000) across a 1 mm air gap, A = 0 at 40 mm: the
// sliding cell of tests/test_sliding.cpp and tests/test_solution_transfer.cpp; mesh size h.
inline model::RegionsModel sliding_teeth_cell(double h) {
  const double mm = 1e-3;
  model::RegionsModel m;
  m.materials.push_back(magnet_material("pm", 1.3, 1.05));
  m.materials.push_back(linear_material("iron", 1000));
  m.regions.push_back(magnet("pm0", "stator", "pm", 10 * mm, 20 * mm, 1 * mm, 9 * mm, 90));
  m.regions.push_back(magnet("pm1", "stator", "pm", 10 * mm, 20 * mm, 11 * mm, 19 * mm, -90));
  m.regions.push_back(rect("t0", "teeth", "iron", 21 * mm, 25 * mm, 3.5 * mm, 8.5 * mm));
  m.regions.push_back(rect("t1", "teeth", "iron", 21 * mm, 25 * mm, 13.5 * mm, 18.5 * mm));
  m.boundary.type = model::Boundary::Type::Periodic;
  m.boundary.z0 = 0, m.boundary.z1 = 20 * mm, m.boundary.r_max = 40 * mm;
  return finish(m, 0, h, h / 8);
}

// sigma * integral of B_r^2 2 pi r dr dz over the elements labelled `label` among the first
// `elements` (all: -1), from the solution x: the low-frequency damping of a conductor moving
// axially through a field that does not move with it (the eddy-damping closed form).
inline double sigma_br2_integral(const solver::MagnetostaticSystem& sys, const Eigen::VectorXd& x, int label,
                                 double sigma, int elements = -1) {
  const std::vector<double> A = sys.field_values(x);
  const int n = elements >= 0 ? elements : static_cast<int>(sys.space().elements.size());
  double total = 0;
  for (int e = 0; e < n; ++e) {
    if (sys.labels()[e] != label) continue;
    const auto& c = sys.space().corners[e];
    const double det = std::abs((c[1].r - c[0].r) * (c[2].z - c[0].z) - (c[2].r - c[0].r) * (c[1].z - c[0].z));
    for (const auto& q : solver::triangle_rule()) {
      double Br, Bz, r, z;
      sys.flux_density(e, A, q.xi, q.eta, Br, Bz, r, z);
      total += sigma * Br * Br * 2 * M_PI * r * det * q.weight;
    }
  }
  return total;
}

inline double max_b_in_label(const solver::MagnetostaticSystem& sys, const Eigen::VectorXd& x, int label) {
  const auto A = sys.field_values(x);
  double bmax = 0;
  for (size_t e = 0; e < sys.space().elements.size(); ++e) {
    if (sys.labels()[e] != label) continue;
    double br, bz;
    solver::centroid_flux_density(sys, A, static_cast<int>(e), br, bz);
    bmax = std::max(bmax, std::hypot(br, bz));
  }
  return bmax;
}

}  // namespace zg::testing
