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
