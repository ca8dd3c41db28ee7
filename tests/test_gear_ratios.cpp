// Gear ratios and stiffnesses from the FEM against field-modulation kinematics (issue 3,
// tests 1 and 2). The independent reference is the kinematic ratio n = N_s / (N_s - p0),
// from the counts alone, and energy conservation of an ideal gear: F_in = n F_fast and
// k_in = n^2 k_a. They hold for the FEM where the fast stage's cogging on the teeth is weak
// against the gearing: the shipped n = 5, 7 and 9 designs cancel its main harmonic with
// fast concentrators 6.27 mm long (designs/ztva-prototype.yaml explains the choice).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "gear/gear_analysis.hpp"
#include "gear/gear_design.hpp"
#include "gear/gear_equilibrium.hpp"
#include "study/sliding_study.hpp"

using namespace zg;

namespace {
const std::string kDesigns = std::string(ZGEAR_SOURCE_DIR) + "/designs/";
}  // namespace

// Test 1 (n = 5 and 9; n = 7 below): hold the input at the ends of its stroke -/+S, let the
// fast stage settle, n = (x*(+S) - x*(-S)) / 2S, within 1 % of the kinematic ratio.
TEST(GearRatios, DisplacementRatioIsKinematicOnLowCoggingGears) {
  for (const char* name : {"gear-n5-low-cogging.yaml", "gear-n9-low-cogging.yaml"}) {
    gear::GearDesign d = gear::load_gear_design(kDesigns + name);
    d.mesh_quality = zg::gear::MeshPreset::Draft;
    const double n = gear::kinematic_ratio(d);
    const gear::FastEquilibria e = gear::displacement_ratio(d, d.stroke);
    std::printf("%s: kinematic %.3f, displacement %.4f (x* %.4f / %.4f mm, %d solves)\n", name, n, e.ratio,
                e.x_minus * 1e3, e.x_plus * 1e3, e.positions);
    ASSERT_TRUE(e.ok) << name;
    EXPECT_NEAR(e.ratio, n, 0.01 * n) << name;
  }
}

// Tests 1 and 2 on the prototype (n = 7): displacement ratio over the +-6 mm stroke within 1 % of 7, force ratio
// at stall within 3 % of 7, stiffness ratio sqrt(k_in / k_a_effective) within the measured
// 6.8 +- 0.8, and the stiffnesses of the gearing harmonics (2 pi / lambda x first-harmonic
// amplitude of each curve) k_in,1 = n^2 k_a,1 within 3 % (energy conservation of the gearing
// term). The local k_a at the stable point is not compared with k_in / n^2: the fast stage
// carries short cogging harmonics (periods 2.3 and 1.75 mm on the prototype) whose slopes the
// input does not see. On the coarse mesh: these relations hold to ~0.1 % of mesh effects
// (coarse vs draft on the prototype: stall +0.04 %, k_in +0.15 %, k_a effective 0.0 %,
// bench_analyze), far inside their tolerances, at a fifth of the draft's time.
TEST(GearRatios, PrototypeRatiosAndStiffnesses) {
  gear::GearDesign d = gear::load_gear_design(kDesigns + "ztva-prototype.yaml");
  d.mesh_quality = zg::gear::MeshPreset::Coarse;
  gear::AnalysisOptions o;
  o.temperature_sweep = false;
  const gear::GearFigures g = gear::analyze_gear(d, o);
  const double n = g.ratio_kinematic;
  std::printf("prototype: n kinematic %.3f, displacement %.4f, force %.4f, stiffness %.4f (local %.4f); "
              "k_in %.1f N/mm, k_a %.2f N/mm (n^2 k_a %.1f), k_a effective %.2f N/mm; %d positions, %.1f s\n",
              n, g.ratio_displacement, g.ratio_force, g.ratio_stiffness_effective, g.ratio_stiffness,
              g.k_input * 1e-3, g.k_a * 1e-3, n * n * g.k_a * 1e-3, g.k_a_effective * 1e-3, g.positions, g.time_s);
  EXPECT_DOUBLE_EQ(n, 7.0);
  EXPECT_NEAR(g.ratio_displacement, n, 0.01 * n);
  EXPECT_NEAR(g.ratio_force, n, 0.03 * n);
  EXPECT_NEAR(g.ratio_stiffness_effective, 6.8, 0.8);
  const double k_in_gearing = 2 * M_PI / d.tooth_pitch() * g.gearing_force_input;
  EXPECT_NEAR(k_in_gearing, n * n * g.k_a_gearing, 0.03 * k_in_gearing);
}

// The displacement ratio is mirror-invariant. On a mirror-symmetric cell (F(-s, -x) =
// -F(s, x)) the release at -a from x_ref - n a is the image of the release at +a from
// -x_ref + n a, so releasing from a stable point x_ref and from its image -x_ref measures the
// same two wells: the same ratio. gear-n11's cogging (local k_a ~10x its gearing harmonic's)
// moves its stable point off the plane, to ~2.74 mm, where x*(-a) = -x*(+a) does not hold:
// taken as a shortcut it gave 12.14 from +2.74 mm and 10.77 from -2.74 mm (the analysis,
// draft). On coarse, both sides solved: the two agree within the roots' tolerance.
TEST(GearRatios, DisplacementRatioIsMirrorInvariantOffTheMirrorPlane) {
  gear::GearDesign d = gear::load_gear_design(kDesigns + "gear-n11-high-ratio.yaml");
  d.mesh_quality = zg::gear::MeshPreset::Coarse;
  const model::RegionsModel cell = gear::expand_gear(d, gear::Scope::Cell);
  study::StudyOptions so;
  so.force_check = false;
  so.newton = gear::gear_newton_options();
  study::SlidingStudy base(cell, so, "input");
  base.setup();
  const int i_fast = cell.body_index("fast");
  const double n = gear::kinematic_ratio(d), a = d.stroke, x_ref = 2.74e-3, h = 0.1e-3;
  const double ftol = 1e-6 * 500, xtol = 1e-4 * n * a;  // as the analysis: 1e-6 of the fast stall
  double ratio[2];
  for (int k = 0; k < 2; ++k) {
    const double x = k == 0 ? x_ref : -x_ref;
    auto st = base.twin();
    auto F = [&](double xf) { return st->solve_at(std::map<std::string, double>{{"input", 0.0}, {"fast", xf}})[i_fast]; };
    const double k_cell = -(F(x + h) - F(x - h)) / (2 * h);
    ASSERT_GT(k_cell, 0) << "not a stable point of the fast stage: " << x;
    const gear::FastEquilibria e = gear::fast_equilibria(*st, i_fast, n, x, a, k_cell, 1.5e-3, ftol, xtol, true);
    ASSERT_TRUE(e.ok);
    ratio[k] = e.ratio;
    std::printf("gear-n11 (coarse), released from %+.2f mm: x*(-/+ %.0f mm) %.4f / %.4f mm, ratio %.4f (%d solves)\n",
                x * 1e3, a * 1e3, e.x_minus * 1e3, e.x_plus * 1e3, e.ratio, e.positions);
  }
  EXPECT_NEAR(ratio[0], ratio[1], 4 * xtol / (2 * a));  // each root within ~xtol
}
