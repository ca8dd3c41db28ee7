// Issue 11: a demagnetisation margin constrained on a search mesh coarser than the
// confirmation's. The margin is the worst 0.5 % of a magnet's volume, next to its corners.
// Before the magnets' corners were meshed for that share (gear_expand.cpp,
// magnet_corner_size), gear-n4-compact's coarse mesh read it 19.6 kA/m below the normal mesh's,
// and a spec whose bound lay between the two was met only through the calibration at the
// base, which carries the search's margin to the confirming mesh's.
//
// The design space is pinned to the base design (the tooth fraction within 1e-4 of it), so
// that every point the search tries has the base's figures. Asserted:
// - the calibration measured at the base (the default whenever the meshes differ and the
//   margin is constrained) is now small: |offset| < 3 kA/m (measured -1.6: the corner rule's
//   convergence, coarse against normal), and the confirmed margin is the search's plus that
//   offset, the same design re-meshed (within 2 kA/m);
// - the offset is what a candidate is assessed with: a bound 10 kA/m above the search's
//   margin is met with an offset of +15 kA/m and not without it, nor with 6 kA/m of headroom.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/core.h>

#include "candidate.hpp"
#include "evaluation.hpp"
#include "optimizer.hpp"
#include "search_context.hpp"

namespace fs = std::filesystem;
using namespace zg;

namespace {
const std::string kBase = std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml";
}  // namespace

TEST(SizingCalibration, DemagnetisationMarginCarriedToTheConfirmingMesh) {
  const fs::path dir = fs::temp_directory_path() / ("zgear_calibration_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const gear::GearDesign base = gear::load_gear_design(kBase);
  const double fraction = base.tooth_length / base.tooth_pitch();
  std::ofstream(dir / "spec.yaml")
      << "model: gear_spec\nbase: " << kBase << "\n"
      << "parameters: {input.tooth.pitch_fraction: [" << fmt::format("{:.9f}, {:.9f}", fraction - 1e-4, fraction + 1e-4) << "]}\n"
      << "targets: {min_clearance_mm: 0.5, demagnetisation_margin_kA_per_m: {min: -10000}}\n"
      << "objective: min_total_mass\n"
      << "search: {starts: 1, max_evaluations: 3, input_steps: 8, fast_step_mm: 12, mesh: coarse, confirm: true,\n"
      << "         confirm_scope: cell, confirm_mesh: normal, confirm_rounds: 1}\n";
  opt::SizingSpec spec = opt::load_sizing_spec((dir / "spec.yaml").string());
  const std::vector<double> xb = opt::normalised(spec, {fraction});  // the base design's point
  opt::Evaluation search = opt::evaluate_candidate(spec, 0, xb, opt::EvalMode::Search);
  ASSERT_TRUE(search.ok) << search.reason;
  const double m_search = search.figures.demag_min_margin;
  ASSERT_TRUE(std::isfinite(m_search));

  // A bound 5 kA/m below the search's margin: met on both meshes.
  spec.demag_min_margin = m_search - 5e3;
  const opt::SizingRun calibrated = opt::run_sizing(spec);
  ASSERT_EQ(calibrated.calibrations.size(), 1u);
  const double offset = calibrated.calibrations[0].demag_margin;
  std::printf("demagnetisation margin at the base: %.2f kA/m (coarse, search), %+.2f kA/m on normal (the calibration)\n",
              m_search * 1e-3, offset * 1e-3);
  EXPECT_LT(std::abs(offset), 3e3);
  ASSERT_TRUE(calibrated.best.has_value()) << calibrated.stop_reason;
  ASSERT_TRUE(calibrated.confirmed.has_value());
  EXPECT_TRUE(calibrated.feasible());
  EXPECT_NEAR(calibrated.confirmed->figures.demag_min_margin, m_search + offset, 2e3);  // the same design, re-meshed

  // The offset enters the assessment: the constraint's value is the margin plus the offset.
  spec.demag_min_margin = m_search + 10e3;
  opt::Calibration carried;
  carried.demag_margin = 15e3;
  opt::assess(spec, carried, search);
  EXPECT_EQ(search.max_violation, 0);
  opt::assess(spec, opt::Calibration{}, search);
  EXPECT_GT(search.max_violation, 0);
  // The headroom is asked on top: 15 - 6 kA/m falls short of the 10 the bound asks, 15 - 4 not.
  carried.demag_headroom = 6e3;
  opt::assess(spec, carried, search);
  EXPECT_GT(search.max_violation, 0);
  carried.demag_headroom = 4e3;
  opt::assess(spec, carried, search);
  EXPECT_EQ(search.max_violation, 0);
  fs::remove_all(dir);
}

// The rule the search assesses candidates by: of the calibrations measured at a place, the
// nearest to the candidate (normalised parameters) within its count combination when one was
// measured there; with none placed, the one handed over (e.g. the quantile factor alone). On
// the prototype spec the base's calibration was 0.4 % (stall force) and 12.6 kA/m (margin) off
// at a winner 0.3 of the box away: applied everywhere after that winner's confirmation, the
// winner's own would have condemned the base's neighbourhood, where the base's holds.
TEST(SizingCalibration, EachCandidateTakesTheCalibrationMeasuredNearestToIt) {
  opt::SizingSpec spec;
  const opt::Progress progress;
  const std::function<void(const opt::SizingRun&)> after;
  opt::SizingRun run;
  opt::search::Context ctx{spec, progress, after, run, opt::search::Clock::now(), {}, {}, false, {}, nullptr, {}, {}, {}};
  ctx.calibration.stall_quantile = 0.97;  // handed over, no place
  opt::Evaluation e;
  e.combo = 0, e.x = {0.5, 0.5};
  EXPECT_EQ(ctx.calibration_for(e).stall_quantile, 0.97);  // nothing placed yet
  const auto placed = [&](double stall, std::vector<double> x, int combo) {
    opt::Calibration c;
    c.stall = stall, c.x = std::move(x), c.combo = combo;
    run.calibrations.push_back(c);
  };
  placed(0.95, {0.5, 0.5}, 0);  // the base
  placed(0.94, {0.8, 0.3}, 0);  // a failed winner
  placed(0.90, {0.45, 0.5}, 1);  // another count combination's
  e.x = {0.55, 0.5};
  EXPECT_EQ(ctx.calibration_for(e).stall, 0.95);
  e.x = {0.7, 0.35};
  EXPECT_EQ(ctx.calibration_for(e).stall, 0.94);
  e.combo = 1, e.x = {0.8, 0.3};  // its own combination's, although farther
  EXPECT_EQ(ctx.calibration_for(e).stall, 0.90);
  e.combo = 2, e.x = {0.46, 0.5};  // no calibration in its combination: the nearest of all
  EXPECT_EQ(ctx.calibration_for(e).stall, 0.90);
  // The newest calibration's headroom applies everywhere, the base's neighbourhood included.
  run.calibrations.back().demag_headroom = 1.4e3;
  e.combo = 0, e.x = {0.55, 0.5};
  EXPECT_EQ(ctx.calibration_for(e).stall, 0.95);
  EXPECT_EQ(ctx.calibration_for(e).demag_headroom, 1.4e3);
}

// The headroom is the spread of the calibrations measured in the run: the prototype spec's
// margin offsets +0.6, +0.2, -0.8 kA/m and stall factors 0.9516, 0.9509, 0.9506 (the base and
// two winners) ask 1.4 kA/m and 0.9516 / 0.9506 - 1 = 1.05e-3; one calibration asks none.
TEST(SizingCalibration, TheSearchAsksTheCalibrationsSpreadAsHeadroom) {
  const auto cal = [](double stall, double margin) {
    opt::Calibration c;
    c.stall = stall, c.demag_margin = margin;
    return c;
  };
  const opt::Calibration alone = opt::with_headroom({}, cal(0.9516, 0.6e3));
  EXPECT_EQ(alone.demag_headroom, 0);
  EXPECT_EQ(alone.stall_headroom, 0);
  const opt::Calibration third = opt::with_headroom({cal(0.9516, 0.6e3), cal(0.9509, 0.2e3)}, cal(0.9506, -0.8e3));
  EXPECT_NEAR(third.demag_headroom, 1.4e3, 1e-9);
  EXPECT_NEAR(third.stall_headroom, 0.9516 / 0.9506 - 1, 1e-12);
  EXPECT_EQ(third.demag_margin, -0.8e3);  // the calibration itself unchanged
}
