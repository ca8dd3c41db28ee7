// Motional eddy damping from sliding solves (study/eddy_damping.hpp) on a periodic cell:
// a ring of axially magnetised magnets (mu_rec 1, so the field is that of its sources alone
// and moves rigidly with them) and a thin copper tube 1 mm outside it. Independent checks:
//   - relative motion: the magnets moving past the still tube dissipate what the tube
//     moving past the still magnets does (the same relative velocity, the same currents);
//   - the magnets, moving with the only field source, carry no current of their own;
//   - the thin tube's loss against its closed form: a conductor moving along z through a
//     field it does not disturb carries J = sigma v B_r, so C = sigma * integral of B_r^2
//     dV, with B_r from a separate, re-meshed solve's flux density (not the differences);
//   - the central differences converge in their step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fem_fixtures.hpp"
#include "solver/reference_element.hpp"
#include "study/eddy_damping.hpp"
#include "study/magnetostatic_study.hpp"

using namespace zg;

namespace {
constexpr double mm = 1e-3;
constexpr double kSigmaCu = 58e6;  // the sleeve's copper (tests/fem_fixtures.hpp)

model::RegionsModel cell(double h) { return zg::testing::magnets_under_copper_sleeve(h, "tube"); }

study::StudyOptions options() {
  study::StudyOptions o;
  o.force_check = false;
  return o;
}

// The damping of `moving` shifted by `at` (the other body still), with difference step h.
study::EddyDamping damping(double mesh, const std::string& moving, double at, double h) {
  study::SlidingStudy st(cell(mesh), options(), moving);
  st.setup();
  return study::eddy_damping(st, {{moving, at}}, {moving}, h);
}

double share(const study::EddyDamping& d, const std::string& region) {
  for (const auto& c : d.conductors)
    if (c.region == region) return c.C(0, 0);
  ADD_FAILURE() << "no conductor " << region;
  return 0;
}

// sigma * integral over the tube of B_r^2 2 pi r dr dz, from the flux density of a re-meshed
// solve with the magnets at `at` (the tube spans the period: only the relative shift counts).
double tube_closed_form(double mesh, double at) {
  study::MagnetostaticStudy s(study::shifted_model(cell(mesh), "magnets", at), options());
  s.run();
  const int tube = 2;  // region index = element label
  return zg::testing::sigma_br2_integral(s.system(), s.solution(), tube, kSigmaCu);
}
}  // namespace

TEST(EddyDamping, RelativeMotionAndTheClosedForm) {
  const double mesh = 0.5 * mm, h = 0.05 * mm;
  const study::EddyDamping a = damping(mesh, "magnets", 0.3 * mm, h);
  const study::EddyDamping b = damping(mesh, "tube", -0.3 * mm, h);
  const double tube_a = share(a, "tube"), tube_b = share(b, "tube");
  const double magnets_a = share(a, "pm0") + share(a, "pm1"), magnets_b = share(b, "pm0") + share(b, "pm1");
  const double closed = tube_closed_form(mesh, 0.3 * mm);
  std::printf("tube: magnets moving %.6e, tube moving %.6e, sigma int B_r^2 dV %.6e N s/m\n", tube_a, tube_b, closed);
  std::printf("magnets' own share: magnets moving %.3e, tube moving %.3e N s/m\n", magnets_a, magnets_b);
  // Measured at 0.5 mm: 3.0e-4 between the two motions (two band connectivities, two sets
  // of differences), 3.8e-4 and 8e-5 against the closed form (the FE gradient of A of
  // another mesh against its differences in the shift); the magnets' own share ~3e-12 of
  // the tube's (rounding).
  EXPECT_NEAR(tube_a, tube_b, 1e-3 * tube_b);
  EXPECT_NEAR(tube_b, closed, 1.5e-3 * closed);
  EXPECT_NEAR(tube_a, closed, 1.5e-3 * closed);
  EXPECT_LT(magnets_a, 1e-9 * tube_a);
  EXPECT_LT(magnets_b, 1e-9 * tube_b);
  EXPECT_NEAR(a.C(0, 0), tube_a + magnets_a, 1e-12 * tube_a);
}

TEST(EddyDamping, CentralDifferencesConvergeInTheStep) {
  const double mesh = 0.5 * mm;
  const double c1 = damping(mesh, "magnets", 0.3 * mm, 0.2 * mm).C(0, 0);
  const double c2 = damping(mesh, "magnets", 0.3 * mm, 0.1 * mm).C(0, 0);
  const double c4 = damping(mesh, "magnets", 0.3 * mm, 0.05 * mm).C(0, 0);
  std::printf("C at steps 0.2 / 0.1 / 0.05 mm: %.8e %.8e %.8e N s/m\n", c1, c2, c4);
  // Second order: halving the step cuts the change about four-fold.
  const double d1 = std::abs(c1 - c2), d2 = std::abs(c2 - c4);
  EXPECT_LT(d2, 0.4 * d1);
  EXPECT_LT(d2, 1e-3 * c4);
}

TEST(EddyDamping, SkinDepthOfCopperAt18Hz) {
  // sqrt(2 / (omega mu0 sigma)) = sqrt(2 / (113.10 * 72.885)) m = 15.58 mm for copper at
  // 18 Hz (the issue's ~15 mm).
  EXPECT_NEAR(study::skin_depth(58e6, 1, 18), 15.58e-3, 0.01e-3);
  EXPECT_TRUE(std::isinf(study::skin_depth(0, 1, 18)));
}
