// Gear force-shift curves (issue 3): no re-mesh noise at the stall position, convergence of
// the same curve under mesh refinement, and the exact s^2 scaling of every force with the
// remanence when all materials are linear.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "gear/gear_analysis.hpp"
#include "gear/gear_design.hpp"
#include "study/sliding_study.hpp"

using namespace zg;

namespace {
constexpr double mm = 1e-3;
const std::string kDesigns = std::string(ZGEAR_SOURCE_DIR) + "/designs/";

study::StudyOptions no_check() {
  study::StudyOptions o;
  o.force_check = false;
  return o;
}

// Input force (N, cell) at shifts s0 + k h, k = 0..10, the fast stage locked.
std::vector<double> input_forces_near(const gear::GearDesign& d, double s0, double h) {
  const model::RegionsModel cell = gear::expand_gear(d, gear::Scope::Cell);
  study::SlidingStudy s(cell, no_check(), "input");
  s.setup();
  std::vector<double> f;
  for (int k = 0; k <= 10; ++k) f.push_back(s.solve_at(s0 + k * h)[cell.body_index("input")]);
  return f;
}

// Largest deviation of samples from their least-squares quadratic (the true curve's slope
// and curvature over 0.1 mm), i.e. the position-to-position noise.
double deviation_from_quadratic(const std::vector<double>& f) {
  const int n = static_cast<int>(f.size());
  // Normal equations for f ~ a + b t + c t^2 with t = k - 5 (symmetric: b decouples).
  double s0 = n, s2 = 0, s4 = 0, f0 = 0, f1 = 0, f2 = 0;
  for (int k = 0; k < n; ++k) {
    const double t = k - 0.5 * (n - 1);
    s2 += t * t, s4 += t * t * t * t, f0 += f[k], f1 += t * f[k], f2 += t * t * f[k];
  }
  const double b = f1 / s2, c = (s0 * f2 - s2 * f0) / (s0 * s4 - s2 * s2), a = (f0 - c * s2) / s0;
  double worst = 0;
  for (int k = 0; k < n; ++k) {
    const double t = k - 0.5 * (n - 1);
    worst = std::max(worst, std::abs(f[k] - (a + b * t + c * t * t)));
  }
  return worst;
}
}  // namespace

namespace {
// The n = 4 gear's 11 stall-region forces (0.01 mm apart) on a mesh preset and on `normal`:
// the stall force (normal), each one's position noise and their largest difference, as
// fractions of it.
struct PresetComparison {
  double stall = 0, noise = 0, noise_normal = 0, diff = 0;
};
PresetComparison compare_with_normal(const std::string& preset) {
  gear::GearDesign d = gear::load_gear_design(kDesigns + "gear-n4-compact.yaml");
  const double s_stall = 0.25 * d.tooth_pitch();  // F ~ sin(2 pi s / lambda_s): the peak, to within cogging
  d.mesh_quality = gear::parse_mesh_preset(preset);
  const auto test = input_forces_near(d, s_stall - 0.05 * mm, 0.01 * mm);
  d.mesh_quality = zg::gear::MeshPreset::Normal;
  const auto fine = input_forces_near(d, s_stall - 0.05 * mm, 0.01 * mm);
  PresetComparison c;
  for (double f : fine) c.stall = std::max(c.stall, std::abs(f));
  for (size_t k = 0; k < fine.size(); ++k) c.diff = std::max(c.diff, std::abs(fine[k] - test[k]) / c.stall);
  c.noise = deviation_from_quadratic(test) / c.stall;
  c.noise_normal = deviation_from_quadratic(fine) / c.stall;
  std::printf("stall-region force %.3f N (cell); position noise %s %.2e, normal %.2e of it; %s vs normal %.2e of it\n",
              c.stall, preset.c_str(), c.noise, c.noise_normal, preset.c_str(), c.diff);
  return c;
}
}  // namespace

// Issue 3, test 3: 11 positions 0.01 mm apart at the stall position of the compact n = 4
// gear change the input force smoothly: no sample leaves the curve by more than 1e-4 of
// the stall force (the whole band of 0.1 mm moves the force by about 0.3 % of it); and the
// same 11 forces on a mesh twice as fine (normal vs draft: half the sizes) agree within 0.5 %
// of the stall force.
TEST(GearMotion, NoRemeshNoiseAtStallAndConvergesUnderRefinement) {
  const PresetComparison c = compare_with_normal("draft");
  EXPECT_LT(c.noise, 1e-4);
  EXPECT_LT(c.noise_normal, 1e-4);
  EXPECT_LT(c.diff, 5e-3);
}

// The coarse preset (searches): the same 11 stall-region forces of the n = 4 gear stay smooth
// (noise within 1e-4 of the stall force) and within 8e-4 of the stall force from the normal
// mesh. Measured: noise 3.6e-5, coarse vs normal 2.1e-4 (the prototype cell: 6e-4 from a mesh
// refined twice, bench_mesh_accuracy).
TEST(GearMotion, CoarseMeshIsSmoothAndCloseToNormal) {
  const PresetComparison c = compare_with_normal("coarse");
  EXPECT_LT(c.noise, 1e-4);
  EXPECT_LT(c.diff, 8e-4);
}

// Issue 3, test 5: with linear materials only, A is linear in the remanence, so every force
// (quadratic in B) scales with s^2 exactly — to round-off and the solver's tolerance.
TEST(GearMotion, ForcesScaleWithRemanenceSquaredWhenLinear) {
  gear::GearDesign d = gear::load_gear_design(kDesigns + "gear-n4-compact.yaml");
  d.mesh_quality = zg::gear::MeshPreset::Draft;
  model::RegionsModel cell = gear::expand_gear(d, gear::Scope::Cell, 1.3 * mm, 0.7 * mm);
  for (auto& m : cell.materials)
    if (m.type == model::Material::Type::BHTable) m.type = model::Material::Type::Linear, m.mu_r = 800, m.curve.reset();
  const double s = 1.7;
  model::RegionsModel scaled = cell;
  for (auto& m : scaled.materials)
    if (m.type == model::Material::Type::Magnet) m.Br *= s;
  study::StudyOptions o = no_check();
  o.newton.residual_tol = 1e-13;
  study::SlidingStudy a(cell, o, "input"), b(scaled, o, "input");
  a.setup(), b.setup();
  double worst = 0;
  for (double shift : {0.0, 2.1 * mm}) {
    const auto fa = a.solve_at(shift), fb = b.solve_at(shift);
    double big = 0;
    for (double f : fa) big = std::max(big, std::abs(f));
    for (size_t i = 0; i < fa.size(); ++i) {
      worst = std::max(worst, std::abs(fb[i] - s * s * fa[i]) / big);
      std::printf("shift %.1f mm body %zu: F %.6f N, scaled %.6f N, ratio %.12f\n", shift / mm, i, fa[i], fb[i],
                  fb[i] / fa[i]);
    }
  }
  std::printf("largest deviation from s^2 scaling: %.2e of the largest force\n", worst);
  EXPECT_LT(worst, 1e-9);
}
