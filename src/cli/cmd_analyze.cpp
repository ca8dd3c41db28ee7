// `zgear analyze GEAR.yaml --out DIR`: the gear figures of a tubular magnetic gear.
#include <unistd.h>

#include <cmath>
#include <exception>
#include <functional>
#include <iostream>
#include <optional>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/gear_analysis_options.hpp"
#include "cli/output_check.hpp"
#include "cli/progress.hpp"
#include "gear/convergence_check.hpp"
#include "gear/gear_analysis.hpp"
#include "report/atomic_file.hpp"
#include "report/convergence_report.hpp"
#include "report/line_plot.hpp"
#include "gear/design_overrides.hpp"
#include "gear/sensitivity.hpp"
#include "report/gear_plots.hpp"
#include "report/sensitivity_report.hpp"
#include "report/gear_report.hpp"
#include "report/solve_report.hpp"
#include "study/magnetostatic_study.hpp"

namespace zg::cli {
namespace {

void write_curve(const std::string& path, const gear::ForceCurve& c, const std::string& col) {
  report::write_atomically(path, [&](std::ostream& o) {
    o << "shift_mm," << col << "\n";
    for (size_t k = 0; k < c.shift.size(); ++k) o << fmt::format("{:.6f},{:.9g}\n", c.shift[k] * 1e3, c.force[k]);
  });
}

// Pictures come after the results: a failed picture (a plot, or the stall field's extra
// re-meshed solve) is a note on stderr and in report.md, never a lost analysis.
void picture(const std::string& what, std::vector<std::string>& notes, const std::function<void()>& make) {
  try {
    make();
  } catch (const std::exception& e) {
    notes.push_back(what + " not written: " + e.what());
    std::cerr << "zgear analyze: note: " << notes.back() << "\n";
  }
}

// report.md again with the notes appended (when there are any); returns its text.
std::string with_notes(const std::string& path, const std::string& md, std::vector<std::string>& notes) {
  if (notes.empty()) return md;
  std::string text = md + "\n";
  for (const auto& n : notes) text += "- note: " + n + "\n";
  picture("the notes in report.md", notes, [&] { report::write_atomically(path, [&](std::ostream& os) { os << text; }); });
  return text;
}

}  // namespace

void add_analyze_command(CLI::App& app) {
  struct Args {
    std::string design, out;
    GearAnalysisArgs analysis;
    bool check = false, no_check_trials = false;
    std::vector<std::string> sensitivity_keys;
    double sensitivity_step_pct = 2;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand(
      "analyze",
      "Gear figures of a tubular gear design (model: tubular_gear), from force-shift curves of its\n"
      "periodic cell through the sliding band (no re-meshing): stall force (searched), fast-stage\n"
      "stall force, k_in and k_a at the real stable equilibria, effective k_a at the working\n"
      "amplitude, gear ratio four ways (kinematic, displacement over the stroke, force at stall,\n"
      "stiffness), cogging of each stage, masses, natural frequency, stall force over temperature,\n"
      "demagnetisation margins; with --scope device also the paper's static test on the full device\n"
      "(fast stage locked, input over +-4.5 mm, sliding in a periodic box: its stall force, k_in,\n"
      "k_in,test, k_a,test; device_static_test.csv and .png). Writes DIR/report.json, report.md,\n"
      "input_curve.csv, fast_curve.csv, fast_solves.csv (the fast stage's direct solves on the cell's\n"
      "mesh), curves.png (both curves over their own periods), input_curve.png and fast_curve.png\n"
      "(each in mm, equilibrium, stall and stroke marked; the fast one with its direct solves),\n"
      "stall_vs_temperature.png and DIR/stall_field/ (field.png, field.vtu).");
  c->add_option("design", a->design, "gear design (YAML, model: tubular_gear)")->required();
  c->add_option("--out", a->out, "output directory")->required();
  add_gear_analysis_options(c, a->analysis);
  c->add_option("--sensitivity", a->sensitivity_keys,
                "KEY ...: after the results, the figures' sensitivity to design keys (dotted paths as for --set, "
                "e.g. input.tooth.pitch_fraction stator.r_outer_mm): central differences, two cell analyses per "
                "key without the temperature sweep; DIR/sensitivity.json, .csv, .md (% per % of each figure)")
      ->expected(1, -1);
  c->add_option("--sensitivity-step", a->sensitivity_step_pct, "relative step of --sensitivity (%, default 2)")
      ->check(CLI::Range(0.01, 20.0));
  CLI::Option* check_flag = c->add_flag("--check", a->check,
              "also run the analysis on a mesh refined once with twice the curve samples, and report each "
              "figure's change (DIR/check.json, check.md; converged: every change within 0.2 %); where converged, "
              "also each stage's preset one step coarser against the same refined run, so that check.md says "
              "whether a cheaper mesh would do");
  c->add_flag("--no-check-trials", a->no_check_trials,
              "with --check: the refined comparison alone, without the coarser presets' trials (they cost one or two "
              "more analyses)")
      ->needs(check_flag);
  c->callback([a, c] {
    check_output_directory(a->out);
    // The sensitivity keys are checked before any work (a typo found after minutes is no help).
    for (const auto& k : a->sensitivity_keys) gear::design_number(a->design, a->analysis.overrides, k, "--sensitivity " + k);
    gear::GearDesign d;
    const gear::GearFigures g = run_gear_analysis(a->design, a->analysis, "analyze", d);
    report::ensure_directory(a->out);
    write_curve(a->out + "/input_curve.csv", g.input_curve, "F_input_N");
    write_curve(a->out + "/fast_curve.csv", g.fast_curve, "F_fast_N");
    report::write_atomically(a->out + "/fast_solves.csv", [&](std::ostream& o) {
      o << "shift_mm,F_fast_N\n";
      for (const auto& [x, f] : g.fast_solves) o << fmt::format("{:.6f},{:.9g}\n", x * 1e3, f);
    });
    auto j = report::gear_figures_json(d, g);
    j["analysis_key"] = analysis_key(a->design, a->analysis);
    const std::string md = report::gear_figures_markdown(d, g);
    report::write_atomically(a->out + "/report.md", [&](std::ostream& os) { os << md; });
    report::write_atomically(a->out + "/report.json", [&](std::ostream& os) { os << j.dump(2) << "\n"; });
    if (g.device.done)
      report::write_atomically(a->out + "/device_static_test.csv",
                               [&](std::ostream& os) { os << report::device_static_test_csv(g); });
    std::vector<std::string> notes;
    if (g.device.done)
      picture("device_static_test.png", notes, [&] {
        report::write_line_plot_png(report::device_static_test_plot(d, g), a->out + "/device_static_test.png");
      });
    picture("curves.png", notes,
            [&] { report::write_line_plot_png(report::curves_overview(d, g), a->out + "/curves.png"); });
    picture("input_curve.png", notes, [&] {
      report::write_line_plot_png(report::stage_curve(d, g, report::GearStage::input), a->out + "/input_curve.png");
    });
    if (!g.amplitude_curve.amplitude.empty()) {
      report::write_atomically(a->out + "/amplitude.csv", [&](std::ostream& os) { os << report::amplitude_csv(g); });
      picture("amplitude.png", notes, [&] { report::write_line_plot_png(report::amplitude_plot(d, g), a->out + "/amplitude.png"); });
    }
    picture("fast_curve.png", notes, [&] {
      report::write_line_plot_png(report::stage_curve(d, g, report::GearStage::fast), a->out + "/fast_curve.png");
    });
    if (g.temperatures_C.size() >= 2) picture("stall_vs_temperature.png", notes, [&] {
      report::LinePlot t;
      t.title = "Stall force over temperature";
      t.x_label = "temperature [C]";
      t.y_label = "stall force [N]";
      report::PlotSeries s;
      s.name = fmt::format("slope {:.2f} N/C", g.stall_slope_N_per_C);
      s.x = g.temperatures_C, s.y = g.stall_vs_T;
      t.series = {s};
      report::write_line_plot_png(t, a->out + "/stall_vs_temperature.png");
    });
    // Field at the stall position (one re-meshed solve of the shifted cell, for pictures).
    picture("stall_field/", notes, [&] {
      study::StudyOptions so;
      so.force_check = false;
      study::MagnetostaticStudy field(gear::expand_gear(d, gear::Scope::Cell, g.stall_shift, 0), so);
      field.run();
      report::write_solve_outputs(field, a->out + "/stall_field",
                                  fmt::format("Periodic cell at stall: input at {:.2f} mm, fast stage at 0, {:.0f} C",
                                              g.stall_shift * 1e3, d.temperature_C));
    });
    const std::string all_md = with_notes(a->out + "/report.md", md, notes);
    std::cout << all_md;
    if (!a->sensitivity_keys.empty()) {
      const double step = a->sensitivity_step_pct / 100;
      Progress progress("zgear analyze --sensitivity", quiet_requested(*c), std::cerr, isatty(2) != 0);
      // The base's presets: --mesh's for every study, else the design's own (both stages').
      const std::optional<gear::MeshPreset> mesh =
          a->analysis.mesh.empty() ? std::nullopt : std::optional<gear::MeshPreset>(d.mesh_quality);
      const auto rows = gear::sensitivities(a->design, a->analysis.overrides, a->sensitivity_keys, step, mesh,
                                            analysis_options(a->analysis, d), [&](const std::string& s) { progress(s); });
      const gear::SensitivityFigures base = gear::sensitivity_figures(g);
      const std::string smd = report::sensitivity_markdown(rows, base, step, gear::to_string(d.mesh_quality));
      report::write_atomically(a->out + "/sensitivity.json",
                               [&](std::ostream& os) { os << report::sensitivity_json(rows, base, step).dump(2) << "\n"; });
      report::write_atomically(a->out + "/sensitivity.csv", [&](std::ostream& os) { os << report::sensitivity_csv(rows, base); });
      report::write_atomically(a->out + "/sensitivity.md", [&](std::ostream& os) { os << smd; });
      std::cout << "\n" << smd;
    }
    if (a->check) {
      GearAnalysisArgs refined = a->analysis;
      refined.refined = true;
      gear::GearDesign dr;
      const gear::GearFigures gr = run_gear_analysis(a->design, refined, "analyze --check", dr);
      const gear::ConvergenceCheck cc = gear::compare_figures(g, gr);
      const std::string not_tried = a->no_check_trials ? "--no-check-trials" : "";  // the option that skips the trials
      const auto write_check = [&](const std::vector<gear::MeshTrialResult>& trials) {
        report::write_atomically(a->out + "/check.json", [&](std::ostream& os) {
          os << report::convergence_json(cc, g, gr, trials, not_tried).dump(2) << "\n";
        });
        const std::string cmd = report::convergence_markdown(cc, g, gr, trials, not_tried);
        report::write_atomically(a->out + "/check.md", [&](std::ostream& os) { os << cmd; });
        return cmd;
      };
      std::string cmd = write_check({});  // the check itself first: the trials are optional
      // Where the default has converged, each stage one preset coarser against the same
      // refined run: whether a cheaper mesh would do (check.md's last table). A trial that
      // fails (its mesh, its solve) is a row saying why.
      std::vector<gear::MeshTrialResult> trials;
      if (cc.converged() && !a->no_check_trials)
        for (gear::MeshTrial& t : gear::coarser_mesh_trials(d)) {
          gear::MeshTrialResult r;
          r.trial = t;
          try {
            const gear::GearFigures gt = run_gear_analysis(t.design, a->analysis, "analyze --check, the " + t.stage + " coarser");
            r.check = gear::compare_figures(gt, gr);
            r.unknowns = gt.unknowns, r.positions = gt.positions, r.time_s = gt.time_s;
          } catch (const std::exception& e) {
            r.error = e.what();
          }
          trials.push_back(std::move(r));
        }
      if (!trials.empty()) cmd = write_check(trials);
      std::cout << "\n" << cmd;
    }
    std::cout << "wrote " << a->out << "/report.json, report.md, curves" << (notes.empty() ? ", plots, stall_field/" : "")
              << (a->sensitivity_keys.empty() ? "" : ", sensitivity.json, .csv, .md") << (a->check ? ", check.json, .md" : "")
              << "\n";
  });
}

}  // namespace zg::cli
