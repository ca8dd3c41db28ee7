// Example 1: the force between two ring magnets.
//
// What it shows: building a regions model in code (two coaxial NdFeB rings facing like
// poles, recoil permeability 1, in open space), solving it with MagnetostaticStudy
// (setup -> solve -> compute_forces), and reading the force on each body by the weighted
// Maxwell stress tensor and by the energy-difference check. The result is compared with
// the closed form of equivalent surface currents; the program fails (exit 1) if they
// differ by more than 0.1 %, so it doubles as a test.
//
// Run: ./ex1_ring_pair            (prints forces, error, unknowns and time)
#include <cmath>
#include <cstdio>

#include "analytic/reference_fields.hpp"
#include "model/regions_model.hpp"
#include "study/magnetostatic_study.hpp"

int main() {
  using namespace zg;
  const double mm = 1e-3, Br = 1.39;

  // Materials: one magnet grade, linear recoil line through Br with mu_rec = 1.
  model::RegionsModel m;
  m.file = "ex1_ring_pair";
  model::Material pm;
  pm.name = "pm";
  pm.type = model::Material::Type::Magnet;
  pm.Br = Br;
  pm.mu_rec = 1.0;
  m.materials.push_back(pm);

  // Regions: ring A (+z) below ring B (-z), 2 mm apart; each is its own body.
  auto ring = [&](const char* name, double z0, double angle_deg) {
    model::Region r;
    r.name = r.body = name;
    r.material = "pm";
    r.r0 = 10 * mm, r.r1 = 20 * mm, r.z0 = z0, r.z1 = z0 + 10 * mm;
    r.has_magnetization = true;
    r.magnetization_angle = angle_deg * M_PI / 180;
    return r;
  };
  m.regions = {ring("A", 0, 90), ring("B", 12 * mm, -90)};
  m.bodies = {"A", "B"};

  // Open boundary: a half disk of 150 mm with the dipole-order asymptotic condition.
  m.boundary.type = model::Boundary::Type::Open;
  m.boundary.radius = 150 * mm;
  m.boundary.z_centre = 11 * mm;
  m.mesh.size = 1 * mm;
  m.mesh.min_size = 0.125 * mm;

  study::MagnetostaticStudy s(m, study::StudyOptions{});
  s.setup();
  s.solve();
  s.compute_forces();
  const auto& r = s.result();

  // The independent reference: rings as pairs of azimuthal current sheets.
  const analytic::Ring a{10 * mm, 20 * mm, 0, 10 * mm, Br}, b{10 * mm, 20 * mm, 12 * mm, 22 * mm, -Br};
  const double exact = analytic::ring_ring_force_z(a, b);

  std::printf("unknowns %d (order %d), Newton iterations %d, %.3f s\n", r.unknowns, r.order,
              r.newton.iterations, r.t_total);
  for (const auto& f : r.bodies)
    std::printf("body %s: F_z = %+.5f N (stress tensor), %+.5f N (energy difference)\n", f.name.c_str(), f.fz,
                f.fz_check);
  const double err = r.bodies[1].fz / exact - 1;
  std::printf("closed form on B: %+.5f N; relative error %.2e\n", exact, err);
  return std::abs(err) < 1e-3 && std::abs(r.bodies[1].fz_check / exact - 1) < 1e-3 ? 0 : 1;
}
