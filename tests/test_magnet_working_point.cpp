// The magnet working-point post-operation (solver/magnet_working_points.hpp) against a closed
// form: a uniformly magnetised solid cylinder (mu_rec = 1, radius R, length L) in free space
// is a current sheet M on its mantle, so on its axis at the centre
//   B_z = mu0 M L / sqrt(L^2 + 4 R^2),   H_z = B_z / mu0 - M = -M (1 - L / sqrt(L^2 + 4 R^2)).
// The element means near the centre must approach that value; the field opposes M there.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fem_fixtures.hpp"
#include "solver/constants.hpp"
#include "solver/magnet_working_points.hpp"
#include "study/magnetostatic_study.hpp"

using namespace zg;

TEST(MagnetWorkingPoint, CylinderCentreFieldMatchesTheCurrentSheet) {
  constexpr double mm = 1e-3, R = 10 * mm, L = 8 * mm, Br = 1.2;
  model::RegionsModel m;
  m.materials.push_back(zg::testing::magnet_material("pm", Br, 1.0));
  m.regions.push_back(zg::testing::magnet("pm", "magnet", "pm", 0, R, -L / 2, L / 2, 90));
  m.boundary.type = model::Boundary::Type::Open;
  m = zg::testing::finish(m, 80 * mm, 0.5 * mm, 0.05 * mm);
  study::StudyOptions o;
  o.force_check = false;
  study::MagnetostaticStudy s(m, o);
  s.run();
  const auto h = solver::magnet_field_along_magnetisation(s.system(), s.solution());
  // Elements whose corners all lie within 0.6 mm of the centre.
  const auto& fe = s.system().space();
  double sum = 0;
  int n = 0;
  for (size_t e = 0; e < h.size(); ++e) {
    bool near = true;
    for (int k = 0; k < 3; ++k) near = near && std::hypot(fe.corners[e][k].r, fe.corners[e][k].z) < 0.6 * mm;
    if (near && std::isfinite(h[e])) sum += h[e], ++n;
  }
  ASSERT_GT(n, 0);
  const double M = Br / solver::kMu0, exact = -M * (1 - L / std::sqrt(L * L + 4 * R * R));
  std::printf("H.M_hat near the centre %.2f kA/m (%d elements), closed form %.2f kA/m, rel. diff %.2e\n",
              sum / n * 1e-3, n, exact * 1e-3, std::abs(sum / n - exact) / std::abs(exact));
  // The field varies by ~0.5 % over 0.6 mm at the centre (its curvature); the elements
  // average over that: asserted to 1 %.
  EXPECT_NEAR(sum / n, exact, 0.01 * std::abs(exact));
}

// The share of a magnet's volume past its knee (MagnetWorkingPoint::share_past_knee) against
// a closed form. A magnet ring r in [a, b] fills a z-periodic box (so nothing depends on z:
// B_r = 0) and carries a uniform azimuthal current density J. Ampere's law, dH_z/dr = -J_phi,
// makes H_z linear across the ring:
//   H_z = H0 (r < a),  H0 - J (r - a) (a < r < b),  H0 - J (b - a) (b < r < R),
// and A = 0 at r = R (no net flux) fixes the constant H0:
//   0 = mu0 H0 a^2/2 + mu0 (H0 - J (b - a)) (R^2 - b^2)/2 + int_a^b (mu0 mu_rec H_z + Br) r dr.
// The outer air region's zero net flux keeps H_z small there, so with J < 0 the field in the
// ring climbs from about J (b - a) at r = a towards 0 at r = b. With the ring magnetised along
// +z, H . M_hat = H_z, which lies below the knee -k up to r_c = a + (H0 + k) / J: the share past
// it is (r_c^2 - a^2) / (b^2 - a^2).
TEST(MagnetWorkingPoint, ShareOfVolumePastTheKneeMatchesALinearFieldAcrossTheRing) {
  constexpr double mm = 1e-3, a = 10 * mm, b = 20 * mm, R = 60 * mm, P = 4 * mm;
  constexpr double Br = 1.2, mu_rec = 1.05, J = -1e8, knee = 9e5;  // T, -, A/m^2, A/m
  model::RegionsModel m;
  m.materials.push_back(zg::testing::magnet_material("pm", Br, mu_rec));
  model::Region ring = zg::testing::magnet("ring", "ring", "pm", a, b, 0, P, 90);
  ring.current_density = J;
  m.regions.push_back(ring);
  m.boundary.type = model::Boundary::Type::Periodic;
  m.boundary.z0 = 0, m.boundary.z1 = P, m.boundary.r_max = R;
  m = zg::testing::finish(m, R, 0.2 * mm, 0.1 * mm);
  study::StudyOptions o;
  o.force_check = false;
  study::MagnetostaticStudy s(m, o);
  s.run();

  const double mu0 = solver::kMu0, w = b - a;
  // int_a^b H_z r dr with H_z = H0 - J (r - a): H0 (b^2 - a^2)/2 - J [(b^3 - a^3)/3 - a (b^2 - a^2)/2].
  const double ring_r = (b * b - a * a) / 2, ring_jr = (b * b * b - a * a * a) / 3 - a * ring_r;
  // Linear in H0: coef * H0 + rest = 0.
  const double coef = mu0 * a * a / 2 + mu0 * (R * R - b * b) / 2 + mu0 * mu_rec * ring_r;
  const double rest = -mu0 * J * w * (R * R - b * b) / 2 - mu0 * mu_rec * J * ring_jr + Br * ring_r;
  const double H0 = -rest / coef;
  const double r_c = a + (H0 + knee) / J;
  ASSERT_GT(r_c, a);
  ASSERT_LT(r_c, b);
  const double exact = (r_c * r_c - a * a) / (b * b - a * a);

  const auto points = solver::magnet_working_points(s.system(), s.solution(), 0.005, {{0, -knee}});
  ASSERT_EQ(points.size(), 1u);
  // And the working point all but 0.5 % of the volume stays above: H_z near r = a.
  const double r_q = std::sqrt(a * a + 0.005 * (b * b - a * a));
  const double field_q = H0 - J * (r_q - a);
  std::printf("H0 %.1f kA/m; share past the knee %.6f, closed form %.6f; 0.5 %% quantile %.2f kA/m, closed form %.2f\n",
              H0 * 1e-3, points[0].share_past_knee, exact, points[0].field * 1e-3, field_q * 1e-3);
  // The quadrature points quantise the crossing: the layer of points at r_c counts whole on
  // one side or the other. Measured at sizes 0.8 / 0.4 / 0.2 mm: -3e-6 / -3.0e-4 / +5.9e-5 of
  // the share (which side a layer falls on, not a trend; element means, before: +2.6e-4 /
  // +2.7e-3 / -2.6e-4); the quantile field 1.0e-4 / 1.0e-4 / 6e-5 of itself. At 0.2 mm the
  // share asserted to 1e-3 (the worst layer measured, three times), the quantile to 3e-4.
  EXPECT_NEAR(points[0].share_past_knee, exact, 1e-3);
  EXPECT_NEAR(points[0].field, field_q, 3e-4 * std::abs(field_q));
  // Without a knee for the label, no share is claimed.
  EXPECT_EQ(solver::magnet_working_points(s.system(), s.solution(), 0.005)[0].share_past_knee, 0.0);
}
