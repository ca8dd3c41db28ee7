// FEM engine, test 2: a ring magnet above a high-permeability half-space against the
// method of images (the image ring has the same magnetisation, tests/analytic).
#include <gtest/gtest.h>

#include <cstdio>

#include "analytic/reference_fields.hpp"
#include "fem_fixtures.hpp"

using namespace zg;

TEST(Images, RingAboveIronHalfSpace) {
  const double mm = 1e-3, Br = 1.39;
  for (double gap : {1.0, 3.0}) {
    model::RegionsModel m;
    m.materials.push_back(zg::testing::magnet_material("pm", Br, 1.0));
    m.materials.push_back(zg::testing::linear_material("iron", 1e5));
    m.regions.push_back(zg::testing::magnet("ring", "ring", "pm", 10 * mm, 20 * mm, gap * mm, (gap + 10) * mm, 90));
    // The half-space: a block much larger than the ring (the leakage field of a dipole
    // decays as 1/R^3, so its finite extent costs ~ (20/600)^3 of the force).
    model::Region block = zg::testing::rect("iron", "iron", "iron", 0, 600 * mm, -600 * mm, 0);
    block.mesh_size = 40 * mm;
    m.regions.push_back(block);
    m.boundary.type = model::Boundary::Type::Open;
    m = zg::testing::finish(m, 1.0, 1e-3, 1.25e-4);
    m.boundary.z_centre = 0;
    study::MagnetostaticStudy s(m, study::StudyOptions{});
    s.run();
    const double exact = analytic::ring_above_iron_force_z({10 * mm, 20 * mm, gap * mm, (gap + 10) * mm, Br});
    const auto& f = s.result().bodies;
    std::printf("gap %.1f mm: images %.4f N, MST %.4f N (%+.1e), energy %.4f N (%+.1e)\n", gap, exact, f[0].fz,
                f[0].fz / exact - 1, f[0].fz_check, f[0].fz_check / exact - 1);
    // mu_r = 1e5 departs from the ideal half-space by ~1/mu_r; mesh error ~1e-4.
    EXPECT_NEAR(f[0].fz, exact, 1e-3 * std::abs(exact));
    EXPECT_NEAR(f[0].fz_check, exact, 1e-3 * std::abs(exact));
  }
}
