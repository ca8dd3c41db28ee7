// Example 2: the eddy-current damping of a copper sleeve moving past a magnet array.
//
// What it shows: a periodic regions model in code (a 20 mm period of two axially magnetised
// rings, mu_rec 1, and a copper sleeve 1 mm outside them), a sliding study that moves the
// sleeve (SlidingStudy), and study::eddy_damping: the damping coefficient c (N s/m per
// period) from central differences of the sliding solves, per conductor, with the sleeve's
// skin depth at 18 Hz (the low-frequency estimate needs the sleeve thinner than it). The
// sleeve does not disturb the field (mu_r 1), so its currents are J = sigma v B_r and c is
// sigma * integral of B_r^2 over it: the program computes that from the flux density of the
// same solve and fails (exit 1) if the two differ by more than 5e-4 (measured: 9.5e-5).
//
// Run: ./ex2_eddy_damping        (prints c both ways, per region, and the skin depth)
#include <cmath>
#include <cstdio>

#include "fem_fixtures.hpp"
#include "solver/reference_element.hpp"
#include "study/eddy_damping.hpp"

int main() {
  using namespace zg;
  const double mm = 1e-3, sigma_cu = 58e6;

  // The model: two opposite NdFeB rings (body "magnets") under a 1 mm copper sleeve (body
  // "sleeve"), periodic over 20 mm (tests/fem_fixtures.hpp).
  const model::RegionsModel m = zg::testing::magnets_under_copper_sleeve(0.5 * mm);

  // The sleeve moves; the magnets are held. Central differences 0.05 mm either side.
  study::StudyOptions o;
  o.force_check = false;
  study::SlidingStudy st(m, o, "sleeve");
  st.setup();
  const study::EddyDamping d = study::eddy_damping(st, {{"sleeve", 0.0}}, {"sleeve"}, 0.05 * mm);

  // sigma * integral of B_r^2 dV over the sleeve, from the flux density of the solve at 0
  // (the visitor sees each solved position's system and solution).
  double closed = 0;
  st.set_visitor([&](const solver::MagnetostaticSystem& sys, const Eigen::VectorXd& x, int strip_elements) {
    closed = zg::testing::sigma_br2_integral(sys, x, 2, sigma_cu, strip_elements);  // the sleeve: region 2
  });
  st.solve_at(0.0);

  std::printf("eddy damping of the sleeve, per 20 mm period: %.5f N s/m (sliding differences)\n", d.C(0, 0));
  std::printf("                          sigma * int B_r^2 dV: %.5f N s/m (flux density of the solve)\n", closed);
  for (const auto& c : d.conductors)
    std::printf("  %-6s %-7s %6.2f MS/m  c %.4g N s/m  skin depth at 18 Hz %.1f mm (thickness %.1f mm)\n", c.region.c_str(),
                c.body.c_str(), c.conductivity * 1e-6, c.C(0, 0), study::skin_depth(c.conductivity, c.mu_r, 18) / mm,
                c.thickness / mm);
  const double err = std::abs(d.C(0, 0) / closed - 1);
  std::printf("difference %.2e (limit 5e-4)\n", err);
  return err < 5e-4 ? 0 : 1;
}
