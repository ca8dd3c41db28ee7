// FEM engine, test 1: forces between coaxial, axially magnetised rings in air
// (mu_rec = 1) against the closed form of equivalent surface currents (elliptic integrals,
// tests/analytic), for several axial gaps and concentric ring-in-ring offsets; and the
// convergence of the force under refinement.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analytic/reference_fields.hpp"
#include "fem_fixtures.hpp"

using namespace zg;

namespace {

struct Case {
  const char* what;
  double ra0, ra1, za0, za1, rb0, rb1, zb0, zb1;  // mm
  double sb;                                       // sign of ring B's magnetisation (A is +z)
};

struct Outcome {
  double fem, check, exact, sum;
  int unknowns;
};

Outcome solve_case(const Case& c, double size, int order = 2) {
  const double mm = 1e-3, Br = 1.39;
  model::RegionsModel m;
  m.materials.push_back(zg::testing::magnet_material("pm", Br, 1.0));
  m.regions.push_back(zg::testing::magnet("A", "A", "pm", c.ra0 * mm, c.ra1 * mm, c.za0 * mm, c.za1 * mm, 90));
  m.regions.push_back(zg::testing::magnet("B", "B", "pm", c.rb0 * mm, c.rb1 * mm, c.zb0 * mm, c.zb1 * mm,
                                          c.sb > 0 ? 90 : -90));
  m.boundary.type = model::Boundary::Type::Open;
  m = zg::testing::finish(m, 0.3, size, size / 8, order);
  study::MagnetostaticStudy s(m, study::StudyOptions{});
  s.run();
  const analytic::Ring a{c.ra0 * mm, c.ra1 * mm, c.za0 * mm, c.za1 * mm, Br};
  const analytic::Ring b{c.rb0 * mm, c.rb1 * mm, c.zb0 * mm, c.zb1 * mm, c.sb * Br};
  const auto& f = s.result().bodies;
  return {f[1].fz, f[1].fz_check, analytic::ring_ring_force_z(a, b), f[0].fz + f[1].fz, s.result().unknowns};
}

const Case kCases[] = {
    {"stacked, 2 mm gap, repelling", 10, 20, 0, 10, 10, 20, 12, 22, -1},
    {"stacked, 0.5 mm gap, attracting", 10, 20, 0, 10, 10, 20, 10.5, 20.5, +1},
    {"stacked, 5 mm gap, other radii", 5, 12, 0, 8, 8, 20, 13, 19, +1},
    {"concentric, offset 3 mm", 21, 30, 0, 10, 10, 20, 3, 13, +1},
    {"concentric, offset 7 mm, opposed", 21, 30, 0, 10, 10, 20, 7, 17, -1},
    {"concentric, overlap 2 mm", 21, 30, 0, 10, 10, 20, 8, 18, +1},
};

}  // namespace

// Every case within 0.1 % of the closed form, by both force methods, at 1 mm (order 2).
TEST(RingForces, AgreeWithClosedFormWithinATenthOfAPercent) {
  for (const Case& c : kCases) {
    const Outcome o = solve_case(c, 1e-3);
    std::printf("%-36s exact %10.4f N  MST %10.4f N (%+.1e)  energy %10.4f N (%+.1e)  %d unknowns\n", c.what,
                o.exact, o.fem, o.fem / o.exact - 1, o.check, o.check / o.exact - 1, o.unknowns);
    EXPECT_NEAR(o.fem, o.exact, 1e-3 * std::abs(o.exact)) << c.what;
    EXPECT_NEAR(o.check, o.exact, 1e-3 * std::abs(o.exact)) << c.what;
    // Newton's third law: the forces on the two rings cancel.
    EXPECT_NEAR(o.sum, 0.0, 1e-3 * std::abs(o.exact)) << c.what;
  }
}

// Convergence under refinement (order 2): the error falls with the mesh size; the table
// printed here is the one quoted in the README.
TEST(RingForces, ConvergeUnderRefinement) {
  const Case& c = kCases[0];
  std::printf("mesh size (mm)  unknowns  F_MST (N)     rel. error\n");
  double first = 0, last = 0;
  for (double h : {4e-3, 2e-3, 1e-3, 0.5e-3, 0.25e-3}) {
    const Outcome o = solve_case(c, h);
    const double err = std::abs(o.fem / o.exact - 1);
    std::printf("%8.2f      %8d  %.6f  %.2e\n", h * 1e3, o.unknowns, o.fem, err);
    if (h == 4e-3) first = err;
    last = err;
  }
  EXPECT_LT(last, 5e-5);
  EXPECT_LT(last, first / 5);
}
