// Reciprocity of the two stages' forces (issue 10): both are derivatives of one magnetic
// co-energy W(x_in, x_fast), F_in = dW/dx_in and F_fast = dW/dx_fast, so the mixed slopes
// agree, dF_fast/dx_in = dF_in/dx_fast. The two sides come from different studies — the input
// moved through its own sliding band (fast locked), the fast stage through another (input
// locked), different meshes and bands — and from different bodies' Maxwell-stress integrals:
// nothing in the code makes them equal but the physics. Measured on the compact n = 4 gear's
// cell, draft mesh, central differences over +-pitch/400 (0.03 / 0.12 mm: below the fast
// side's cogging ripple, which at pitch/100 puts 10 % into the fast-side difference; at
// pitch/1000 the band's jitter shows, 0.5 %) at the nominal position (mixed slope -2.7 N/mm)
// and a quarter tooth pitch off (50.6 N/mm): differences 2.3e-3 and 3.2e-3 of the larger
// slope; asserted within 1e-2 of it (normal mesh: 3.8e-3, so not a mesh effect to refine away).
// The static test's k_a (max |dF_fast/dx_in| / n) stands on the left-hand side.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "gear/gear_design.hpp"
#include "study/sliding_study.hpp"

using namespace zg;

TEST(GearReciprocity, MixedForceSlopesAgreeAcrossTheTwoStudies) {
  gear::GearDesign d = gear::load_gear_design(std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml");
  d.mesh_quality = zg::gear::MeshPreset::Draft;
  const double ls = d.tooth_pitch(), lf = 2 * d.L / d.fast.poles;
  double a[2], b[2];
  for (int k = 0; k < 2; ++k) {
    const double x_in = k * 0.25 * ls;
    const model::RegionsModel cell = gear::expand_gear(d, gear::Scope::Cell, x_in, 0);
    study::StudyOptions o;
    o.force_check = false;
    o.newton.residual_tol = 1e-9;
    const int i_in = cell.body_index("input"), i_fast = cell.body_index("fast");
    study::SlidingStudy in(cell, o, "input"), fast(cell, o, "fast");
    in.setup(), fast.setup();
    const double h_in = ls / 400, h_fast = lf / 400;
    a[k] = (in.solve_at(h_in)[i_fast] - in.solve_at(-h_in)[i_fast]) / (2 * h_in);
    b[k] = (fast.solve_at(h_fast)[i_in] - fast.solve_at(-h_fast)[i_in]) / (2 * h_fast);
    std::printf("input at %.3f mm: dF_fast/dx_in %.3f N/mm, dF_in/dx_fast %.3f N/mm\n", x_in * 1e3, a[k] * 1e-3,
                b[k] * 1e-3);
  }
  const double scale = std::max(std::abs(b[0]), std::abs(b[1]));
  for (int k = 0; k < 2; ++k) {
    std::printf("position %d: difference %.2e of the larger slope\n", k, std::abs(a[k] - b[k]) / scale);
    EXPECT_LT(std::abs(a[k] - b[k]), 1e-2 * scale) << k;
  }
}
