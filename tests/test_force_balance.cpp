// FEM engine, test 5: Newton's third law for a three-body nonlinear case, and the
// independence of the force from where the open boundary is.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fem_fixtures.hpp"
#include "solver/vtu_writer.hpp"

using namespace zg;

namespace {

constexpr double mm = 1e-3;

// Two magnet rings (attracting, 2 mm apart) and an AISI 1010 washer 1 mm beyond the second,
// thin enough to saturate where the magnet's flux crosses it.
model::RegionsModel three_bodies(double size, double radius) {
  model::RegionsModel m;
  m.materials.push_back(zg::testing::magnet_material("pm", 1.39, 1.05));
  m.materials.push_back(zg::testing::steel_1010());
  m.regions.push_back(zg::testing::magnet("A", "A", "pm", 10 * mm, 20 * mm, 0, 10 * mm, 90));
  m.regions.push_back(zg::testing::magnet("B", "B", "pm", 10 * mm, 20 * mm, 12 * mm, 22 * mm, 90));
  m.regions.push_back(zg::testing::rect("washer", "C", "steel", 8 * mm, 22 * mm, 23 * mm, 25 * mm));
  m.boundary.type = model::Boundary::Type::Open;
  return zg::testing::finish(m, radius, size, size / 8);
}

model::RegionsModel magnet_pair(double size, double radius) {
  model::RegionsModel m;
  m.materials.push_back(zg::testing::magnet_material("pm", 1.39, 1.05));
  m.regions.push_back(zg::testing::magnet("A", "A", "pm", 10 * mm, 20 * mm, 0, 10 * mm, 90));
  m.regions.push_back(zg::testing::magnet("B", "B", "pm", 10 * mm, 20 * mm, 12 * mm, 22 * mm, -90));
  m.boundary.type = model::Boundary::Type::Open;
  return zg::testing::finish(m, radius, size, size / 8);
}

using zg::testing::max_b_in_label;

}  // namespace

// Three bodies, open boundary at 150 mm, P2, 1 mm (14404 unknowns). Measured forces:
// A +228.258 N, B -65.042 N, C -163.218 N; sum -1.7e-3 N = 7.6e-6 of the largest (1.5e-5 at
// 2 mm, 5.7e-6 at 0.5 mm); |B| max in the washer 1.92 T. Asserted: |sum| <= 1e-4 of the
// largest |fz| (the task asks 1e-3; 13x the measured value).
// fz against fz_check: the check differentiates the discrete energy under a virtual
// displacement that stretches the air by w^2, while the stress tensor is weighted by w; they
// agree up to discretisation error (measured 2e-6..2e-5 here; with the same w they would agree
// to O(delta^2), being the same discrete quantity). Asserted: 0.1 %, the figure.
TEST(ForceBalance, ThreeBodiesNonlinear) {
  study::MagnetostaticStudy s(three_bodies(1 * mm, 150 * mm), study::StudyOptions{});
  s.run();
  const auto& b = s.result().bodies;
  ASSERT_EQ(b.size(), 3u);
  double sum = 0, fmax = 0;
  for (const auto& f : b) sum += f.fz, fmax = std::max(fmax, std::abs(f.fz));
  const double bmax = max_b_in_label(s.system(), s.solution(), 2);
  std::printf("%d unknowns, %d Newton steps, |B| max in the washer %.3f T\n", s.result().unknowns,
              s.result().newton.iterations, bmax);
  for (const auto& f : b)
    std::printf("  %s: fz %+.6f N, fz_check %+.6f N (%+.1e)\n", f.name.c_str(), f.fz, f.fz_check, f.fz_check / f.fz - 1);
  std::printf("  sum %+.3e N = %+.2e of the largest\n", sum, sum / fmax);
  EXPECT_GT(bmax, 1.8);  // the washer is saturated: the case is nonlinear
  EXPECT_LE(std::abs(sum), 1e-4 * fmax);
  // The check stretches the air by w^2, the stress tensor weighs by w: two different
  // discrete quantities that agree up to discretisation error (measured 2e-6..2e-5 here);
  // the issue asks for agreement within 0.1 %.
  for (const auto& f : b) EXPECT_NEAR(f.fz_check, f.fz, 1e-3 * std::abs(f.fz)) << f.name;
}

// The magnet pair (repelling, 2 mm gap), P2, 1 mm, open boundary at 75, 150, 300 mm:
// measured F_B = 208.11586, 208.03836, 208.03647 N (0.5 mm: 208.12984, 208.05103,
// 208.04798). Doubling 150 -> 300 mm changes F by -9.1e-6 (1 mm) / -1.5e-5 (0.5 mm), which
// is the size of the mesh noise itself (the mesh is regenerated); 75 -> 150 mm by -3.7e-4,
// so the dipole-order condition's error falls by ~25x per doubling (~R^-4.6), and at
// R = 150 mm (7.5 outer radii) it is ~1e-5. Asserted: |F(300) / F(150) - 1| <= 1e-4, and
// F_A = -F_B within 1e-5 at each radius (measured <= 3.3e-6).
TEST(ForceBalance, FarBoundary) {
  double f[2];
  for (int k = 0; k < 2; ++k) {
    study::StudyOptions opt;
    opt.force_check = false;
    study::MagnetostaticStudy s(magnet_pair(1 * mm, k == 0 ? 150 * mm : 300 * mm), opt);
    s.run();
    const auto& b = s.result().bodies;
    f[k] = b[1].fz;
    std::printf("open boundary R = %.0f mm, %d unknowns: F_A %.6f N, F_B %.6f N\n", k == 0 ? 150.0 : 300.0,
                s.result().unknowns, b[0].fz, b[1].fz);
    EXPECT_NEAR(b[0].fz, -b[1].fz, 1e-5 * std::abs(b[1].fz));
  }
  std::printf("change on doubling the radius: %+.2e\n", f[1] / f[0] - 1);
  EXPECT_GT(f[0], 100);  // repelling
  EXPECT_NEAR(f[1], f[0], 1e-4 * std::abs(f[0]));
}
