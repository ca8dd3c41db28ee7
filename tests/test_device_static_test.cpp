// Issue 10: the paper's static test on the full device (gear/device_static_test.hpp), checked
// against what does not depend on its sampling or its interpolant, on the compact n = 4 gear:
// - the periodic box stands in for open space: the input's force at the stall shift agrees
//   with the open-boundary device's (re-meshed, asymptotic boundary condition);
// - action and reaction: the three bodies' forces in the box sum to zero;
// - no re-meshing noise: at 0.01 mm steps near the stall the curve's second difference stays
//   below 0.05 % of the stall force (the bound; the curvature itself is ~3e-5 there);
// - the analysis's device figures agree with direct solves that bypass the interpolant: the
//   stall force with a parabola through three box solves at its shift, k_a,test with a
//   Richardson-extrapolated central difference at the shift where it is read, each within the
//   interpolation check the analysis states (every other sample dropped: an upper bound).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "gear/gear_analysis.hpp"
#include "gear/local_stiffness.hpp"
#include "study/magnetostatic_study.hpp"
#include "study/eddy_damping.hpp"
#include "study/sliding_study.hpp"

using namespace zg;

namespace {
gear::GearDesign n4() {
  gear::GearDesign d = gear::load_gear_design(std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml");
  d.mesh_quality = zg::gear::MeshPreset::Coarse;
  return d;
}
study::StudyOptions options() {
  study::StudyOptions o;
  o.force_check = false;
  o.newton = gear::gear_newton_options();
  return o;
}
}  // namespace

TEST(DeviceStaticTest, BoxStandsInForOpenSpaceAndForcesBalance) {
  const gear::GearDesign d = n4();
  const double shift = 0.27 * d.tooth_pitch();  // near the stall
  study::MagnetostaticStudy open(gear::expand_gear(d, gear::Scope::Device, shift, 0), options());
  open.run();
  double f_open = 0;
  for (const auto& b : open.result().bodies)
    if (b.name == "input") f_open = b.fz;
  const model::RegionsModel box = gear::expand_device_in_box(d);
  study::SlidingStudy st(box, options(), "input");
  st.setup();
  const std::vector<double> f = st.solve_at(shift);
  const double f_box = f[box.body_index("input")];
  const double sum = f[box.body_index("input")] + f[box.body_index("fast")] + f[box.body_index("stator")];
  std::printf("input force at %.3f mm: open %.3f N, box %.3f N (%.1e); sum of the box's forces %.2e N\n", shift * 1e3,
              f_open, f_box, f_box / f_open - 1, sum);
  EXPECT_NEAR(f_box, f_open, 2e-3 * std::abs(f_open));  // measured 3.9e-4 (prototype, draft: 8.6e-4)
  EXPECT_LT(std::abs(sum), 2e-5 * std::abs(f_box));  // measured 5e-6 (prototype, draft: 4e-7)
}

TEST(DeviceStaticTest, FiguresMatchDirectSolvesWithoutRemeshingNoise) {
  const gear::GearDesign d = n4();
  gear::AnalysisOptions o;
  o.device = true, o.damping = false, o.temperature_sweep = false;
  const gear::GearFigures g = gear::analyze_gear(d, o);
  const gear::DeviceStaticTest& t = g.device;
  ASSERT_TRUE(t.done);
  std::printf("device: %d positions (mirrored: %d), stall %.2f N at %.3f mm, k_in %.2f, k_in,test %.2f, k_a,test %.3f N/mm "
              "at %.3f mm, interpolation check %.1e\n",
              t.positions, t.mirror_symmetric, t.stall_force, t.stall_shift * 1e3, t.k_input * 1e-3,
              t.k_input_test * 1e-3, t.k_a_test * 1e-3, t.k_a_test_shift * 1e3, t.interpolation_change);
  ASSERT_GT(t.interpolation_change, 0);
  const model::RegionsModel box = gear::expand_device_in_box(d);
  const int i_in = box.body_index("input"), i_fast = box.body_index("fast");
  study::SlidingStudy st(box, options(), "input");
  st.setup();
  // Jitter at 0.01 mm steps, and the stall by a parabola through three solves.
  const double s = t.stall_shift, dj = 1e-5;
  const double f0 = st.solve_at(s - dj)[i_in], f1 = st.solve_at(s)[i_in], f2 = st.solve_at(s + dj)[i_in];
  const double jitter = std::abs(f0 - 2 * f1 + f2);
  const double dp = d.tooth_pitch() / 48;
  const double fm = std::abs(st.solve_at(s - dp)[i_in]), fp = std::abs(st.solve_at(s + dp)[i_in]);
  const double a = std::abs(f1), curv = fm - 2 * a + fp;
  const double tpar = 0.5 * (fm - fp) / curv, stall = a + 0.25 * (fp - fm) * tpar;
  // k_a,test: central differences at +-2h and +-h, Richardson-combined (error O(h^4)).
  const double x = t.k_a_test_shift, h = 0.1e-3;
  const double g1 = st.solve_at(x + h)[i_fast] - st.solve_at(x - h)[i_fast];
  const double g2 = st.solve_at(x + 2 * h)[i_fast] - st.solve_at(x - 2 * h)[i_fast];
  const double slope = (4 * g1 / (2 * h) - g2 / (4 * h)) / 3;
  const double k_a_direct = std::abs(slope) / std::abs(g.ratio_kinematic);
  std::printf("direct: second difference at 0.01 mm %.2e of stall; stall %.2f N (%.1e); k_a,test %.3f N/mm (%.1e)\n",
              jitter / a, stall, t.stall_force / stall - 1, k_a_direct * 1e-3, t.k_a_test / k_a_direct - 1);
  EXPECT_LT(jitter, 5e-4 * a);
  EXPECT_NEAR(t.stall_force, stall, t.interpolation_change * stall);
  EXPECT_NEAR(t.k_a_test, k_a_direct, t.interpolation_change * k_a_direct);
}

// The device's k_a effective (the cell's plus the describing function of the device-minus-cell
// difference at 16 points) against the describing function of the device's own forces at 32
// points (direct box solves, the fast stage moving), within the two quadratures' stated checks
// and the cell's.
TEST(DeviceStaticTest, FastStageEffectiveStiffnessMatchesTheDevicesOwnQuadrature) {
  const gear::GearDesign d = n4();
  gear::AnalysisOptions o;
  o.device = true, o.temperature_sweep = false;
  const gear::GearFigures g = gear::analyze_gear(d, o);
  ASSERT_TRUE(g.device_fast.done);
  const model::RegionsModel box = gear::expand_device_in_box(d);
  study::SlidingStudy st(box, options(), "fast");
  st.setup();
  const int i_fast = box.body_index("fast");
  // The device's c_a as the analysis reports it (after its sweep's solves, warm) against the
  // same damping on this fresh study: equal to the solver's tolerance, which the central
  // difference amplifies (measured 2.2e-5).
  ASSERT_TRUE(g.device_fast.damping_done);
  const double c_direct = study::eddy_damping(st, {{"fast", g.fast_equilibrium}}, {"fast"}, g.damping_step).C(0, 0);
  std::printf("device c_a %.6f N s/m, on a fresh study %.6f (%.1e apart)\n", g.device_c_a, c_direct, g.device_c_a / c_direct - 1);
  EXPECT_NEAR(g.device_c_a, c_direct, 1e-4 * c_direct);
  const gear::DescribingStiffness direct = gear::describing_stiffness_by_solves(
      [&](double x) { return st.solve_at(x)[i_fast]; }, g.fast_equilibrium, g.device_fast.amplitude, 32, 0.0, 0);
  const double tol = g.device_fast.change + direct.change + g.k_a_effective_change * g.k_a_effective / direct.k;
  std::printf("device k_a effective at %.2f mm: %.3f N/mm (cell %.3f, end effects %+.3f; check %.1e), direct 32-point "
              "quadrature %.3f N/mm (check %.1e): %.1e apart, allowed %.1e\n",
              g.device_fast.amplitude * 1e3, g.device_fast.k_effective * 1e-3, g.k_a_effective * 1e-3,
              g.device_fast.difference * 1e-3, g.device_fast.change, direct.k * 1e-3, direct.change,
              g.device_fast.k_effective / direct.k - 1, tol);
  EXPECT_NEAR(g.device_fast.k_effective, direct.k, tol * direct.k);
}

// The device paired with a cell of its own mesh (device_static_test.hpp: the end effects as
// device minus that cell at the same shifts, added to the analysis's cell curve). Paired with
// the analysis's own cell mesh the pair's cell forces at the samples are the cell curve's own
// values there, so the figures must be the unpaired ones up to the cell curve's interpolation
// error (the unpaired difference subtracts the interpolant): a check of the pair's scale,
// bodies and mirroring.
TEST(DeviceStaticTest, PairedWithItsOwnCellMeshGivesTheUnpairedFigures) {
  const gear::GearDesign d = n4();
  gear::AnalysisOptions o;
  o.device = true, o.damping = false, o.temperature_sweep = false, o.device_fast_stiffness = false;
  const gear::GearFigures g = gear::analyze_gear(d, o);
  ASSERT_TRUE(g.device.done);
  gear::CellInputCurves c;
  c.input = &g.input_curve, c.fast = &g.fast_force_vs_input, c.period = d.tooth_pitch();
  c.equilibrium = g.input_equilibrium, c.stall_shift = g.stall_shift, c.ratio = g.ratio_kinematic;
  gear::DeviceStaticTestSweep paired(d, options(), c, 4.5e-3, true);
  paired.solve_part(0), paired.solve_part(1);
  // Both with the cell's k_in stencil and its fast-force slope.
  const gear::DeviceStaticTest p = paired.figures(g.k_input, g.fast_slope_vs_input), &t = g.device;
  // The cell curve's measured interpolation errors: of its values and of its slopes.
  const double tol = g.input_curve_error, tol_slope = std::max(g.input_curve_error, g.input_slope_change);
  std::printf("paired / unpaired: stall %.3f / %.3f N, k_in %.3f / %.3f, k_a,test %.4f / %.4f N/mm; cell curve's "
              "interpolation error %.1e, of its slopes %.1e\n",
              p.stall_force, t.stall_force, p.k_input * 1e-3, t.k_input * 1e-3, p.k_a_test * 1e-3, t.k_a_test * 1e-3, tol, tol_slope);
  EXPECT_EQ(p.shift, t.shift);
  EXPECT_EQ(p.f_input, t.f_input);  // the same device solves
  EXPECT_NEAR(p.stall_force, t.stall_force, tol * t.stall_force);
  EXPECT_NEAR(p.k_input, t.k_input, tol_slope * t.k_input);
  EXPECT_NEAR(p.k_input_test, t.k_input_test, tol_slope * t.k_input_test);
  EXPECT_NEAR(p.k_a_test, t.k_a_test, tol_slope * t.k_a_test);
}

// The fast stage's eddy damping on the full device converges under mesh refinement (coarse
// against draft, the same difference step), and the stacks' ends it carries (device minus the
// cell times its periods, each on its mesh) are the same on both meshes to that convergence.
// Measured: 7.0e-4 apart, the ends -2.3695 / -2.3636 N s/m (1.6e-4 of c_a).
TEST(DeviceStaticTest, FastStageDampingOnTheDeviceConvergesUnderRefinement) {
  double c[2] = {0, 0}, cell[2] = {0, 0};
  const char* meshes[2] = {"coarse", "draft"};
  for (int k = 0; k < 2; ++k) {
    gear::GearDesign d = n4();
    d.mesh_quality = gear::parse_mesh_preset(meshes[k]);
    const auto damping = [](const model::RegionsModel& m) {
      study::SlidingStudy st(m, options(), "fast");
      st.setup();
      return study::eddy_damping(st, {{"fast", 0.0}}, {"fast"}, 0.1e-3).C(0, 0);
    };
    c[k] = damping(gear::expand_device_in_box(d));
    const model::RegionsModel m = gear::expand_gear(d, gear::Scope::Cell);
    cell[k] = damping(m) * d.periods * d.L / (m.boundary.z1 - m.boundary.z0);
  }
  std::printf("device c_a coarse %.4f / draft %.4f N s/m (%.1e apart); cell x periods %.4f / %.4f; ends %+.4f / %+.4f\n",
              c[0], c[1], c[0] / c[1] - 1, cell[0], cell[1], c[0] - cell[0], c[1] - cell[1]);
  EXPECT_NEAR(c[0], c[1], 2e-3 * c[1]);
  EXPECT_NEAR(c[0] - cell[0], c[1] - cell[1], 5e-4 * c[1]);
}
