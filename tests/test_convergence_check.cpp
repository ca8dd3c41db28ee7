// `zgear analyze --check` compares figures by their relative change; the demagnetisation
// margin crosses zero (H.M_hat minus the knee), so its change is measured against the working
// point it is read from. A margin that moves from +1 to -1 kA/m at a working point of
// -1250 kA/m moved that point by 0.16 %: converged at the 0.2 % tolerance, where its change
// relative to itself (200 %) would say nothing.
#include <gtest/gtest.h>

#include "gear/convergence_check.hpp"
#include "report/convergence_report.hpp"

using namespace zg;

TEST(ConvergenceCheck, TheDemagnetisationMarginChangesRelativeToItsWorkingPoint) {
  gear::GearFigures a, b;
  a.stall_force = 1000, b.stall_force = 1001;
  a.demag_min_margin = 1e3, b.demag_min_margin = -1e3;
  a.demag_worst_field = -1249e3, b.demag_worst_field = -1251e3;
  const gear::ConvergenceCheck c = gear::compare_figures(a, b, 2e-3);
  ASSERT_EQ(c.figures.size(), 2u);
  EXPECT_NEAR(c.figures[0].change, 1.0 / 1001, 1e-12);
  EXPECT_NEAR(c.figures[1].change, -2e3 / 1251e3, 1e-12);
  EXPECT_TRUE(c.converged());
  b.demag_min_margin = -4e3;  // the working point 0.4 % off
  EXPECT_FALSE(gear::compare_figures(a, b, 2e-3).converged());
}

// `--check`'s cheaper meshes: each stage one preset coarser where it is not coarse already,
// the other stage kept where it was (an input trial pins the fast stage's preset, which
// otherwise follows mesh_quality down).
TEST(ConvergenceCheck, CoarserTrialsMakeOneStageOnePresetCoarser) {
  gear::GearDesign d;
  d.mesh_quality = gear::MeshPreset::Normal;
  auto trials = gear::coarser_mesh_trials(d);
  ASSERT_EQ(trials.size(), 2u);
  EXPECT_EQ(trials[0].stage, "fast stage");
  EXPECT_EQ(trials[0].design.mesh_quality, gear::MeshPreset::Normal);
  EXPECT_EQ(gear::fast_stage_mesh(trials[0].design), gear::MeshPreset::Draft);
  EXPECT_EQ(trials[1].stage, "input stage");
  EXPECT_EQ(trials[1].design.mesh_quality, gear::MeshPreset::Draft);
  EXPECT_EQ(gear::fast_stage_mesh(trials[1].design), gear::MeshPreset::Normal);
  EXPECT_EQ(trials[1].presets(), "mesh_quality: draft, fast_mesh_quality: normal");
  // gear-n9's presets: draft, its fast stage on coarse: only the input can go coarser.
  d.mesh_quality = gear::MeshPreset::Draft;
  d.fast_mesh_quality = gear::MeshPreset::Coarse;
  trials = gear::coarser_mesh_trials(d);
  ASSERT_EQ(trials.size(), 1u);
  EXPECT_EQ(trials[0].stage, "input stage");
  EXPECT_EQ(trials[0].presets(), "mesh_quality: coarse, fast_mesh_quality: coarse");
  d.mesh_quality = gear::MeshPreset::Coarse;
  EXPECT_TRUE(gear::coarser_mesh_trials(d).empty());
}

// The cheaper meshes' table: each trial's largest change (against the same refined run) and
// whether it stays within the tolerance; a line names the presets of a trial that does.
TEST(ConvergenceCheck, TheReportSaysWhichCheaperMeshKeepsEveryFigure) {
  gear::GearFigures base, refined, fast_coarse, input_coarse;
  base.stall_force = 1000, refined.stall_force = 1001, base.k_a = 50e3, refined.k_a = 50.05e3;
  fast_coarse = base, fast_coarse.k_a = 50.12e3;      // -0.140 % from the refined run
  input_coarse = base, input_coarse.stall_force = 998; // +0.300 %
  gear::GearDesign d;
  d.mesh_quality = gear::MeshPreset::Draft;
  const auto trials = gear::coarser_mesh_trials(d);
  ASSERT_EQ(trials.size(), 2u);
  const gear::ConvergenceCheck cc = gear::compare_figures(base, refined);
  ASSERT_TRUE(cc.converged());
  std::vector<gear::MeshTrialResult> results(2);
  for (int k : {0, 1}) {
    results[k].trial = trials[k];
    results[k].check = gear::compare_figures(k == 0 ? fast_coarse : input_coarse, refined);
    results[k].unknowns = 1, results[k].positions = 2, results[k].time_s = 3.0;
  }
  const std::string md = report::convergence_markdown(cc, base, refined, results);
  EXPECT_NE(md.find("| fast stage | mesh_quality: draft, fast_mesh_quality: coarse |"), std::string::npos) << md;
  EXPECT_NE(md.find("+0.300 % (stall force (cell)) | NO |"), std::string::npos) << md;
  EXPECT_NE(md.find("With mesh_quality: draft, fast_mesh_quality: coarse every figure stays within"), std::string::npos)
      << md;
  EXPECT_EQ(md.find("With mesh_quality: coarse"), std::string::npos) << md;
  const nlohmann::json j = report::convergence_json(cc, base, refined, results);
  ASSERT_EQ(j["coarser_meshes"].size(), 2u);
  EXPECT_TRUE(j["coarser_meshes"][0]["converged"].get<bool>());
  EXPECT_NEAR(j["coarser_meshes"][0]["largest_change"].get<double>(), (50.05e3 - 50.12e3) / 50.05e3, 1e-15);
  EXPECT_EQ(j["coarser_meshes"][1]["largest_change_figure"], "stall force (cell)");
  EXPECT_FALSE(j["coarser_meshes"][1]["converged"].get<bool>());
  // A trial whose analysis failed is a row saying why, and never passes.
  std::vector<gear::MeshTrialResult> failed{results[0]};
  failed[0].error = "the mesher refused a region";
  const std::string fmd = report::convergence_markdown(cc, base, refined, failed);
  EXPECT_NE(fmd.find("| the analysis failed: the mesher refused a region | NO |"), std::string::npos) << fmd;
  EXPECT_EQ(fmd.find("could be meshed so"), std::string::npos) << fmd;
  EXPECT_FALSE(report::convergence_json(cc, base, refined, failed)["coarser_meshes"][0]["converged"].get<bool>());
}

// Why no cheaper mesh was tried: a default that has not converged, or the option that left the
// trials out (check.md's line, check.json's coarser_meshes_not_tried); neither when they ran.
TEST(ConvergenceCheck, TheReportSaysWhyNoCheaperMeshWasTried) {
  gear::GearFigures base, refined;
  base.stall_force = 1000, refined.stall_force = 1001;  // -0.100 %: converged
  const gear::ConvergenceCheck cc = gear::compare_figures(base, refined);
  ASSERT_TRUE(cc.converged());
  EXPECT_EQ(report::convergence_markdown(cc, base, refined).find("not tried"), std::string::npos);
  EXPECT_FALSE(report::convergence_json(cc, base, refined).contains("coarser_meshes_not_tried"));
  const std::string md = report::convergence_markdown(cc, base, refined, {}, "--no-check-trials");
  EXPECT_NE(md.find("Cheaper meshes not tried: left out by --no-check-trials."), std::string::npos) << md;
  EXPECT_EQ(report::convergence_json(cc, base, refined, {}, "--no-check-trials")["coarser_meshes_not_tried"],
            "left out by --no-check-trials");
  refined.stall_force = 1003;  // -0.299 %: not converged, whatever the option
  const gear::ConvergenceCheck nc = gear::compare_figures(base, refined);
  ASSERT_FALSE(nc.converged());
  for (const std::string by : {"", "--no-check-trials"}) {
    EXPECT_NE(report::convergence_markdown(nc, base, refined, {}, by)
                  .find("Cheaper meshes not tried: the default itself has not converged."),
              std::string::npos);
    EXPECT_EQ(report::convergence_json(nc, base, refined, {}, by)["coarser_meshes_not_tried"],
              "the default itself has not converged");
  }
}
