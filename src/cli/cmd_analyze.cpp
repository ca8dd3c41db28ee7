// `zgear analyze GEAR.yaml --out DIR`: the gear figures of a tubular magnetic gear.
#include <unistd.h>

#include <cmath>
#include <iostream>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "gear/gear_analysis.hpp"
#include "report/atomic_file.hpp"
#include "report/line_plot.hpp"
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

}  // namespace

void add_analyze_command(CLI::App& app) {
  struct Args {
    std::string design, out;
    int input_steps = 56;
    std::string mesh;
    double fast_step_mm = 0.7, amplitude_mm = 1.0;
    bool no_temperature = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand(
      "analyze",
      "Gear figures of a tubular gear design (model: tubular_gear), from force-shift curves of its\n"
      "periodic cell through the sliding band: stall force (searched), fast-stage stall force,\n"
      "k_in and k_a at the real stable equilibria, effective k_a at the working amplitude,\n"
      "gear ratio (kinematic, force, stiffness), cogging, masses, natural frequency, stall force\n"
      "over temperature. Writes DIR/report.json, report.md, input_curve.csv, fast_curve.csv,\n"
      "curves.png, stall_vs_temperature.png and DIR/stall_field/ (field.png, field.vtu).");
  c->add_option("design", a->design, "gear design (YAML, model: tubular_gear)")->required();
  c->add_option("--out", a->out, "output directory")->required();
  c->add_option("--mesh", a->mesh, "mesh quality preset, overriding the design's: draft | normal | fine")
      ->check(CLI::IsMember({"draft", "normal", "fine"}));
  c->add_option("--input-steps", a->input_steps, "positions over one tooth pitch")->check(CLI::Range(8, 2000));
  c->add_option("--fast-step", a->fast_step_mm, "step of the fast-stage curve (mm)")->check(CLI::Range(0.01, 50.0));
  c->add_option("--input-amplitude", a->amplitude_mm, "input amplitude defining the working amplitude (mm)")
      ->check(CLI::Range(1e-3, 100.0));
  c->add_flag("--no-temperature", a->no_temperature, "skip the stall force over temperature");
  c->callback([a] {
    gear::GearDesign d = gear::load_gear_design(a->design);
    if (!a->mesh.empty()) d.mesh_quality = a->mesh;
    gear::AnalysisOptions o;
    o.input_steps = a->input_steps;
    o.fast_step = a->fast_step_mm * 1e-3;
    o.input_amplitude = a->amplitude_mm * 1e-3;
    o.temperature_sweep = !a->no_temperature;
    const bool tty = isatty(2);
    const gear::GearFigures g = gear::analyze_gear(d, o, [&](const std::string& s) {
      if (tty) std::cerr << "\r\033[Kzgear analyze: " << s << std::flush;
    });
    if (tty) std::cerr << "\r\033[K" << std::flush;
    report::ensure_directory(a->out);
    write_curve(a->out + "/input_curve.csv", g.input_curve, "F_input_N");
    write_curve(a->out + "/fast_curve.csv", g.fast_curve, "F_fast_N");
    report::LinePlot p;
    p.title = "Force-shift curves (device forces)";
    p.x_label = "shift of the moving stage [mm]";
    p.y_label = "axial force on the moving stage [N]";
    auto series = [](const std::string& name, const gear::ForceCurve& c) {
      report::PlotSeries s;
      s.name = name;
      for (size_t k = 0; k < c.shift.size(); ++k) s.x.push_back(c.shift[k] * 1e3), s.y.push_back(c.force[k]);
      return s;
    };
    p.series = {series("input moved, fast locked", g.input_curve), series("fast moved, input locked", g.fast_curve)};
    report::write_line_plot_png(p, a->out + "/curves.png");
    if (g.temperatures_C.size() >= 2) {
      report::LinePlot t;
      t.title = "Stall force over temperature";
      t.x_label = "temperature [C]";
      t.y_label = "stall force [N]";
      report::PlotSeries s;
      s.name = fmt::format("slope {:.2f} N/C", g.stall_slope_N_per_C);
      s.x = g.temperatures_C, s.y = g.stall_vs_T;
      t.series = {s};
      report::write_line_plot_png(t, a->out + "/stall_vs_temperature.png");
    }
    // Field at the stall position (one re-meshed solve of the shifted cell, for pictures).
    study::StudyOptions so;
    so.force_check = false;
    study::MagnetostaticStudy field(gear::expand_gear(d, gear::Scope::Cell, g.stall_shift, 0), so);
    field.run();
    report::write_solve_outputs(field, a->out + "/stall_field");
    const auto j = report::gear_figures_json(d, g);
    report::write_atomically(a->out + "/report.md", [&](std::ostream& os) { os << report::gear_figures_markdown(d, g); });
    report::write_atomically(a->out + "/report.json", [&](std::ostream& os) { os << j.dump(2) << "\n"; });
    std::cout << report::gear_figures_markdown(d, g);
    std::cout << "wrote " << a->out << "/report.json, report.md, curves, plots, stall_field/\n";
  });
}

}  // namespace zg::cli
