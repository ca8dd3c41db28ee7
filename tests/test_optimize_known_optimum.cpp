// Issue 5, test 1: on a problem with a known optimum the optimiser finds it. Maximise the stall
// force of the compact n = 4 gear (draft mesh) over one dimension, the tooth length as a
// fraction of the tooth pitch: no modulation at either end (no tooth, or teeth merging into a
// tube), so a clear interior maximum. The reference is a scan done here, on the design struct
// directly (not through the spec's YAML key paths), with a parabola through the best three
// points. Also: the Latin-hypercube starts are reproducible and space-filling.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/core.h>

#include "cli_runner.hpp"
#include "evaluation.hpp"
#include "optimizer.hpp"

namespace fs = std::filesystem;
using namespace zg;

TEST(OptimizeKnownOptimum, LatinHypercubeIsReproducibleAndStratified) {
  const auto a = opt::latin_hypercube(7, 3, 42), b = opt::latin_hypercube(7, 3, 42), c = opt::latin_hypercube(7, 3, 43);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (int j = 0; j < 3; ++j) {
    std::vector<int> strata;
    for (const auto& p : a) strata.push_back(static_cast<int>(p[j] * 7));
    std::sort(strata.begin(), strata.end());
    for (int i = 0; i < 7; ++i) EXPECT_EQ(strata[i], i) << "dimension " << j;  // one point per stratum
  }
}

TEST(OptimizeKnownOptimum, StallForceOverToothFraction) {
  const fs::path dir = fs::temp_directory_path() / ("zgear_opt_known_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string base = std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml";
  const int steps = 8;  // input positions per tooth pitch in both the scan and the search
  {
    std::ofstream s(dir / "spec.yaml");
    s << "model: gear_spec\nbase: " << base << "\n"
      << "parameters:\n  input.tooth.pitch_fraction: [0.3, 0.9]\n"
      << "targets: {min_clearance_mm: 0.5}\n"  // the design runs 0.8 mm clearances
      << "objective: max_stall_force\n"
      << "search: {starts: 1, max_evaluations: 12, xtol_rel: 0.005, initial_step: 0.2, input_steps: " << steps
      << ", mesh: draft, confirm: false}\n";
  }
  const opt::SizingSpec spec = opt::load_sizing_spec((dir / "spec.yaml").string());
  ASSERT_FALSE(opt::needs_fast_stage(spec));  // stall-only evaluations
  const opt::SizingRun run = opt::run_sizing(spec);
  ASSERT_TRUE(run.best.has_value()) << run.stop_reason;
  const opt::Evaluation& best = run.history[*run.best];
  const double f_opt = best.values[0], F_opt = best.stall_hot;

  // The scan: fractions 0.50 .. 0.80 in steps of 0.05, same mesh preset and temperature (T_hot).
  gear::GearDesign d = gear::load_gear_design(base);
  d.mesh_quality = zg::gear::MeshPreset::Draft;
  d.temperature_C = d.T_hi_C;
  std::vector<double> fr, F;
  for (double f = 0.5; f < 0.801; f += 0.05) {
    d.tooth_length = f * d.tooth_pitch();
    fr.push_back(f), F.push_back(opt::stall_force_only(d, steps));
  }
  const size_t k = std::max_element(F.begin(), F.end()) - F.begin();
  ASSERT_GT(k, 0u);
  ASSERT_LT(k, F.size() - 1);  // interior maximum
  // Parabola through the best grid point and its neighbours (uniform spacing h).
  const double h = 0.05, fm = F[k - 1], f0 = F[k], fp = F[k + 1];
  const double curv = fm - 2 * f0 + fp;
  const double f_peak = fr[k] + 0.5 * h * (fm - fp) / curv, F_peak = f0 - (fp - fm) * (fp - fm) / (8 * curv);
  std::cout << "scan peak " << f_peak << " (" << F_peak << " N); optimiser " << f_opt << " (" << F_opt << " N) after "
            << run.history.size() << " evaluations\n";
  // Tolerances: the optimiser's force is at least the best scanned force (less 0.1 %: mesh
  // noise between nearby designs) and at most 0.3 % above the parabola's peak (the parabola
  // over +-0.05 misjudges the flat top by about that). Its location within 0.03 of the
  // parabola's: the top is flat, F changes by < 1 % over +-0.03.
  EXPECT_GE(F_opt, F[k] * (1 - 1e-3));
  EXPECT_LE(F_opt, F_peak * (1 + 3e-3));
  EXPECT_NEAR(f_opt, f_peak, 0.03);
  fs::remove_all(dir);
}

// Issue 11: a constrained optimum in three parameters, known by construction. Minimise the
// total mass of the compact n = 4 gear over the tooth fraction, the shaft length and the
// housing length, with a stall force of at least F_min. The two lengths only add titanium:
// their optimum is their lower bounds. A steel tooth is denser than the titanium spacer it
// replaces, so the mass grows with the tooth fraction, while the stall force rises with it up
// to its peak (~0.6, the test above): the optimum fraction is the smallest one that still
// gives F_min. F_min is taken as the engine's own stall force at f* = 0.45, solved on the
// design directly (not through the spec), so the optimum is (0.45, 200 mm, 260 mm) with the
// stall constraint active.
TEST(OptimizeKnownOptimum, MinimumMassOnTheStallConstraintInThreeParameters) {
  const fs::path dir = fs::temp_directory_path() / ("zgear_opt_known3_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string base = std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml";
  const int steps = 8;
  const double f_star = 0.45;
  gear::GearDesign d = gear::load_gear_design(base);
  d.mesh_quality = zg::gear::MeshPreset::Coarse;
  d.temperature_C = d.T_hi_C;
  d.tooth_length = f_star * d.tooth_pitch();
  const double F_min = opt::stall_force_only(d, steps);
  {
    std::ofstream s(dir / "spec.yaml");
    s << "model: gear_spec\nbase: " << base << "\n"
      << "parameters:\n  input.tooth.pitch_fraction: [0.3, 0.6]\n  fast.shaft.length_mm: [200, 230]\n"
      << "  stator.housing.length_mm: [260, 300]\n"
      << "targets: {min_clearance_mm: 0.5, stall_force_N: {min: " << fmt::format("{:.6f}", F_min) << "}}\n"
      << "objective: min_total_mass\n"
      << "search: {starts: 1, max_evaluations: 60, xtol_rel: 0.0005, ftol_rel: 1e-9, initial_step: 0.2, input_steps: " << steps
      << ", mesh: coarse, confirm: false}\n";
  }
  const opt::SizingSpec spec = opt::load_sizing_spec((dir / "spec.yaml").string());
  ASSERT_FALSE(opt::needs_fast_stage(spec));
  const opt::SizingRun run = opt::run_sizing(spec);
  ASSERT_TRUE(run.best.has_value()) << run.stop_reason;
  const opt::Evaluation& best = run.history[*run.best];
  std::cout << "optimum fraction " << best.values[0] << " (f* " << f_star << "), shaft " << best.values[1] << " mm, housing "
            << best.values[2] << " mm, stall " << best.stall_hot << " N (F_min " << F_min << ") after " << run.history.size()
            << " evaluations, " << run.time_s << " s; " << run.starts[0].stop << "\n";
  // Measured: 0.450004, 200.000, 260.000 after 31 evaluations (COBYLA ends by xtol 1e-5 outside
  // the stall bound; 6 of them the feasibility restoration's). Tolerances: a few times the
  // search's xtol_rel (5e-4 of the normalised point, 7.5e-5 in the fraction).
  EXPECT_NEAR(best.values[0], f_star, 5e-4);
  EXPECT_NEAR(best.values[1], 200.0, 0.1);
  EXPECT_NEAR(best.values[2], 260.0, 0.1);
  EXPECT_GE(best.stall_hot, F_min * (1 - 1e-4));  // NLopt's constraint tolerance
  fs::remove_all(dir);
}

// Issue 12: a damping sleeve sized to a damping ratio, the optimum known by construction, and
// its material as well as its thickness (`choices:`). Minimise the total mass of the n = 4 gear
// with a sleeve lining its stator bore over the sleeve's thickness, the material copper or
// aluminium (6061-T6), with the eddy damping ratio zeta_a at least zeta*: the sleeve only adds
// metal, and zeta_a grows with its thickness, so each material's optimum is the thickness
// whose zeta_a is zeta*. zeta* is the engine's own zeta_a for an aluminium sleeve of t* = 0.3
// mm (the search's evaluation of that point), so the aluminium branch's optimum is t* by
// construction. (Each branch is a 1-D search; the copper-only 1-D test this one grew from was
// dropped in the thirty-third session: the same search on the same gear, 41 s of CI.) A thin
// sleeve's damping grows as sigma t and its mass as rho t, so the copper branch needs ~t*
// sigma_Al / sigma_Cu and weighs rho_Cu sigma_Al / (rho_Al sigma_Cu) = 1.43 times the
// aluminium sleeve: aluminium wins.
TEST(OptimizeKnownOptimum, SleeveMaterialAndThicknessSizedToADampingRatio) {
  zg::testing::TempDir dir("zgear_opt_sleeve_choice");
  {
    YAML::Node d = YAML::LoadFile(std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml");
    d["stator"]["sleeve"] = YAML::Load("{material: aluminium, thickness_mm: 0.2}");
    std::ofstream(dir.path / "base.yaml") << d;
  }
  const double lo = 0.05, hi = 0.6, t_star = 0.3;
  const auto write_spec = [&](double zeta_lo) {
    const double tol = 0.5;  // a wide band above zeta*: only its lower end can bind
    std::ofstream s(dir.path / "spec.yaml");
    s << "model: gear_spec\nbase: " << (dir.path / "base.yaml").string() << "\n"
      << "parameters:\n  stator.sleeve.thickness_mm: [" << lo << ", " << hi << "]\n"
      << "choices:\n  stator.sleeve.material: [aluminium, copper]\n"
      << "targets: {min_clearance_mm: 0.1, damping_ratio: {value: " << fmt::format("{:.9f}", zeta_lo + tol)
      << ", tolerance: " << tol << "}}\n"
      << "objective: min_total_mass\n"
      << "search: {starts: 1, max_evaluations: 32, xtol_rel: 0.002, initial_step: 0.2, input_steps: 8, mesh: coarse, confirm: false}\n";
  };
  write_spec(0.01);
  opt::SizingSpec spec = opt::load_sizing_spec((dir.path / "spec.yaml").string());
  ASSERT_EQ(spec.combinations.size(), 2u);
  ASSERT_EQ(spec.combinations[0].choices_text(), "stator.sleeve.material=aluminium");
  ASSERT_EQ(spec.combinations[1].choices_text(), "stator.sleeve.material=copper");
  ASSERT_TRUE(opt::needs_fast_stage(spec));
  const opt::Evaluation at = opt::evaluate_candidate(spec, 0, {(t_star - lo) / (hi - lo)}, opt::EvalMode::Search);
  ASSERT_TRUE(at.ok) << at.reason;
  EXPECT_EQ(at.design.stator_sleeve.material.name, "aluminium");
  const double zeta_star = at.figures.zeta_a;
  ASSERT_GT(zeta_star, 0);
  write_spec(zeta_star);
  spec = opt::load_sizing_spec((dir.path / "spec.yaml").string());
  const opt::SizingRun run = opt::run_sizing(spec);
  ASSERT_TRUE(run.best.has_value()) << run.stop_reason;
  const opt::Evaluation& best = run.history[*run.best];
  // The copper branch's best feasible point.
  const opt::Evaluation* cu = nullptr;
  for (const auto& e : run.history)
    if (e.combo == 1 && e.feasible && (!cu || e.objective_value < cu->objective_value)) cu = &e;
  ASSERT_NE(cu, nullptr);
  std::cout << "winner " << spec.combinations[best.combo].choices_text() << " " << best.values[0] << " mm (t* " << t_star
            << "), zeta_a " << best.figures.zeta_a << " (zeta* " << zeta_star << "); copper " << cu->values[0] << " mm, "
            << cu->m_total << " kg against " << best.m_total << " kg, after " << run.history.size() << " evaluations\n";
  // Measured: aluminium 0.30007 mm, zeta_a 0.13746 (zeta* 0.137456); copper 0.1304 mm (0.435
  // of it), 3.2241 kg against 3.2151 kg; 16 evaluations.
  EXPECT_EQ(best.combo, 0);  // aluminium
  EXPECT_GE(best.figures.zeta_a, zeta_star);
  EXPECT_NEAR(best.values[0], t_star, 0.002);  // the 1-D test's tolerance (xtol_rel 0.002)
  EXPECT_GT(cu->m_total, best.m_total);
  // The copper sleeve that damps as much is thinner by about sigma_Al / sigma_Cu = 0.43
  // (thin-sleeve law; the field across the sleeve is not uniform, so not exactly).
  EXPECT_NEAR(cu->values[0] / best.values[0], 25.0 / 58.0, 0.05);
}
