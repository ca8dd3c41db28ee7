// Issue 11: the tolerance spread and the mass-vs-stall-force front, on the compact n = 4 gear
// (coarse mesh, stall force only: ~1 s an analysis).
// 1. Remanence tolerances do not re-mesh, and for +-0.5 % the stall force is linear in them to
//    second order: every Monte-Carlo sample must then equal the nominal plus the first-order
//    effects weighted by its own draw (a superposition the code does not use: it computes the
//    two estimates separately).
// 2. The front's levels on the known-optimum problem of test_optimize_known_optimum.cpp: with
//    the stall minimum at the engine's own stall force for tooth fractions 0.40 and 0.45, the
//    lightest designs are those fractions (the lengths at their lower bounds).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/core.h>

#include "evaluation.hpp"
#include "pareto.hpp"
#include "tolerance.hpp"

namespace fs = std::filesystem;
using namespace zg;

namespace {
const std::string kBase = std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml";

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}
// The base design as the stall-only search engine sees it: coarse mesh, at its hottest temperature.
gear::GearDesign coarse_hot_base() {
  gear::GearDesign d = gear::load_gear_design(kBase);
  d.mesh_quality = zg::gear::MeshPreset::Coarse;
  d.temperature_C = d.T_hi_C;
  return d;
}
}  // namespace

TEST(SizingSpread, RemanenceSpreadIsFirstOrderSampleBySample) {
  const fs::path dir = scratch("zgear_spread");
  std::ofstream(dir / "spec.yaml") << "model: gear_spec\nbase: " << kBase << "\n"
                                   << "parameters: {input.tooth.pitch_fraction: [0.4, 0.7]}\n"
                                   << "targets: {min_clearance_mm: 0.5}\n"
                                   << "tolerances: {stator.magnet.Br_percent: 0.5, fast.magnet.Br_percent: 0.5}\n"
                                   << "search: {input_steps: 8, mesh: coarse, confirm: false}\n";
  const opt::SizingSpec spec = opt::load_sizing_spec((dir / "spec.yaml").string());
  const opt::ToleranceSpread t = opt::tolerance_spread(spec, spec.base, "n4", 4, 3);
  ASSERT_EQ(t.figures.size(), 1u);  // stall force only: the spec reads no fast-stage figure
  const opt::ToleranceFigure& F = t.figures[0];
  ASSERT_EQ(F.samples.size(), 4u);
  // Both stacks' remanence raise the force: the stator's more (it drives the teeth's field).
  EXPECT_GT(F.effect[0], 0);
  EXPECT_GT(F.effect[1], 0);
  double worst = 0;
  for (size_t n = 0; n < F.samples.size(); ++n) {
    double predicted = F.nominal;
    for (size_t i = 0; i < t.items.size(); ++i) predicted += F.effect[i] * t.draws[n][i];
    worst = std::max(worst, std::abs(F.samples[n] - predicted) / F.nominal);
  }
  std::cout << "stall " << F.nominal << " N, effects " << F.effect[0] << " / " << F.effect[1]
            << " N at +0.5 %; worst sample off the first order by " << worst << "\n";
  // Second order: (0.5 %)^2 ~ 2.5e-5 of the force, and the Newton tolerance (1e-5).
  EXPECT_LT(worst, 1e-4);
  // Reproducible draws.
  const opt::ToleranceSpread again = opt::tolerance_spread(spec, spec.base, "n4", 2, 3);
  EXPECT_EQ(again.draws[0], t.draws[0]);
  fs::remove_all(dir);
}

TEST(SizingSpread, ParetoLevelsLandOnTheKnownOptima) {
  const fs::path dir = scratch("zgear_pareto");
  const int steps = 8;
  gear::GearDesign d = coarse_hot_base();
  std::vector<double> F;
  for (double f : {0.40, 0.45}) {
    d.tooth_length = f * d.tooth_pitch();
    F.push_back(opt::stall_force_only(d, steps));
  }
  ASSERT_LT(F[0], F[1]);  // the rising side of the stall force over the fraction
  std::ofstream(dir / "spec.yaml") << "model: gear_spec\nbase: " << kBase << "\n"
                                   << "parameters:\n  input.tooth.pitch_fraction: [0.3, 0.6]\n"
                                   << "  fast.shaft.length_mm: [200, 230]\n  stator.housing.length_mm: [260, 300]\n"
                                   << "targets: {min_clearance_mm: 0.5, stall_force_N: {min: 1000}}\n"
                                   << "search: {xtol_rel: 0.0005, ftol_rel: 1e-9, initial_step: 0.2, input_steps: " << steps
                                   << ", mesh: coarse, confirm: false}\n";
  const opt::SizingSpec spec = opt::load_sizing_spec((dir / "spec.yaml").string());
  const opt::ParetoFront front = opt::pareto_front(spec, F[0], F[1], 2, 40);
  ASSERT_EQ(front.levels.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    ASSERT_TRUE(front.levels[i].best.has_value()) << "level " << i;
    const opt::Evaluation& b = *front.levels[i].best;
    std::cout << "level " << F[i] << " N: fraction " << b.values[0] << ", shaft " << b.values[1] << ", housing "
              << b.values[2] << ", " << b.m_total << " kg after " << front.levels[i].evaluations << " analyses\n";
    EXPECT_NEAR(b.values[0], i == 0 ? 0.40 : 0.45, 5e-4);
    EXPECT_NEAR(b.values[1], 200.0, 0.1);
    EXPECT_NEAR(b.values[2], 260.0, 0.1);
  }
  EXPECT_LT(front.levels[0].best->m_total, front.levels[1].best->m_total);  // a stronger gear is heavier
  opt::write_pareto_outputs(spec, front, dir.string());
  EXPECT_TRUE(fs::exists(dir / "pareto.png"));
  fs::remove_all(dir);
}

// 3. Feasibility at a quantile: with the stator's remanence +-1 % and 90 % of the units required
//    to reach F_min, the search must size the nominal stall force to F_min / (1 - z sigma_rel),
//    z = 1.28155 (the normal's 90 % point), sigma_rel the first-order spread of a uniform +-1 %
//    remanence at the base design: computed here on the design directly (Br scaled by hand).
TEST(SizingSpread, StallForceQuantileSizesTheNominalAboveTheMinimum) {
  const fs::path dir = scratch("zgear_quantile");
  const int steps = 8;
  gear::GearDesign d = coarse_hot_base();
  const double F_base = opt::stall_force_only(d, steps);
  gear::GearDesign up = d;
  up.stator.magnet.Br *= 1.01, up.stator.magnet.name += " (+1 %)";
  const double sigma_rel = (opt::stall_force_only(up, steps) - F_base) / std::sqrt(3.0) / F_base;
  const double factor = 1 - 1.28155 * sigma_rel;
  d.tooth_length = 0.45 * d.tooth_pitch();
  const double F_min = opt::stall_force_only(d, steps);
  std::ofstream(dir / "spec.yaml") << "model: gear_spec\nbase: " << kBase << "\n"
                                   << "parameters:\n  input.tooth.pitch_fraction: [0.3, 0.6]\n"
                                   << "targets: {min_clearance_mm: 0.5, stall_force_N: {min: " << fmt::format("{:.6f}", F_min)
                                   << ", quantile: 0.9}}\n"
                                   << "tolerances: {stator.magnet.Br_percent: 1}\n"
                                   << "search: {starts: 1, max_evaluations: 40, xtol_rel: 0.0005, ftol_rel: 1e-9, "
                                      "initial_step: 0.2, input_steps: "
                                   << steps << ", mesh: coarse, confirm: false}\n";
  const opt::SizingSpec spec = opt::load_sizing_spec((dir / "spec.yaml").string());
  const opt::SizingRun run = opt::run_sizing(spec);
  ASSERT_TRUE(run.best.has_value()) << run.stop_reason;
  const opt::Evaluation& b = run.history[*run.best];
  std::cout << "sigma_rel " << sigma_rel << ", factor " << factor << "; nominal stall " << b.stall_hot << " N vs F_min / factor "
            << F_min / factor << " at fraction " << b.values[0] << "\n";
  EXPECT_NEAR(b.calibration.stall_quantile, factor, 1e-6);
  EXPECT_NEAR(b.stall_hot / (F_min / factor), 1.0, 2e-4);  // the constraint active at the quantile
  EXPECT_GT(b.values[0], 0.45);
  fs::remove_all(dir);
}
