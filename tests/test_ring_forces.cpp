// Test 1 of the FEM engine: forces between coaxial axially magnetised rings in air
// (mu_rec = 1) against the closed form of equivalent surface currents (elliptic
// integrals, tests/analytic), for several axial gaps and concentric ring-in-ring offsets.
#include <gtest/gtest.h>

#include <cstdio>

#include "analytic/reference_fields.hpp"
#include "fem_fixtures.hpp"

using namespace zg;
using zg::testing::finish;

namespace {

struct Case {
  double ra0, ra1, za0, za1, rb0, rb1, zb0, zb1;  // mm
  double sb;                                       // sign of ring B's magnetisation
};

struct Outcome {
  double fem, check, exact;
  int unknowns;
};

Outcome solve_case(const Case& c, double size, double radius, int order = 2) {
  const double mm = 1e-3, Br = 1.39;
  model::RegionsModel m;
  m.materials.push_back(zg::testing::magnet_material("pm", Br, 1.0));
  m.regions.push_back(zg::testing::magnet("A", "A", "pm", c.ra0 * mm, c.ra1 * mm, c.za0 * mm, c.za1 * mm, 90));
  m.regions.push_back(zg::testing::magnet("B", "B", "pm", c.rb0 * mm, c.rb1 * mm, c.zb0 * mm, c.zb1 * mm,
                                          c.sb > 0 ? 90 : -90));
  m.boundary.type = model::Boundary::Type::Open;
  m = finish(m, radius, size, size / 8, order);
  study::StudyOptions opt;
  study::MagnetostaticStudy s(m, opt);
  s.run();
  analytic::Ring a{c.ra0 * mm, c.ra1 * mm, c.za0 * mm, c.za1 * mm, Br};
  analytic::Ring b{c.rb0 * mm, c.rb1 * mm, c.zb0 * mm, c.zb1 * mm, c.sb * Br};
  return {s.result().bodies[1].fz, s.result().bodies[1].fz_check, analytic::ring_ring_force_z(a, b),
          s.result().unknowns};
}

}  // namespace

TEST(RingForces, ExplorationPrint) {
  const Case c{10, 20, 0, 10, 10, 20, 12, 22, -1};
  for (int order : {1, 2})
  for (double h : {4e-3, 2e-3, 1e-3, 0.5e-3, 0.25e-3}) {
    if (order == 1 && h > 2e-3) continue;
    const Outcome o = solve_case(c, h, 0.3, order);
    std::printf("p=%d ", order);
    std::printf("h=%.2g mm unknowns=%d fem=%.6f check=%.6f exact=%.6f err=%.2e errc=%.2e\n", h * 1e3, o.unknowns,
                o.fem, o.check, o.exact, o.fem / o.exact - 1, o.check / o.exact - 1);
  }
}
