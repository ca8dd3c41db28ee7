// `zgear sweep MODEL.yaml --move BODY --from A --to B --steps N --out DIR`: force-shift curves.
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/damping_options.hpp"
#include "cli/gear_analysis_options.hpp"
#include "cli/output_check.hpp"
#include "cli/progress.hpp"
#include "gear/any_model.hpp"
#include "common/input_error.hpp"
#include "model/regions_model.hpp"
#include "report/atomic_file.hpp"
#include "report/damping_report.hpp"
#include "report/line_plot.hpp"
#include "study/eddy_damping.hpp"
#include "study/sliding_study.hpp"

namespace zg::cli {

void add_sweep_command(CLI::App& app) {
  struct Args {
    std::string model, out, body;
    double from = 0, to = 0, mesh_size_mm = 0, damping_step_mm = 0, damping_frequency = 0;
    int steps = 20, order = 0;
    bool damping = false;
    std::vector<std::string> overrides;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand(
      "sweep",
      "Force-shift curve: move one body along z in steps, the others held, and record the axial\n"
      "force on every body. Periodic models whose moving body sits between air gaps slide\n"
      "through a band in each gap: each stage keeps its mesh at every position (no re-meshing\n"
      "noise), symbolic factorisations are reused and Newton warm-starts. Other models are\n"
      "re-meshed at every position, and the output says so. Writes DIR/sweep.csv (shift_mm,\n"
      "F_<body>_N), DIR/sweep.json (method, unknowns, analyses, solves, time) and DIR/sweep.png;\n"
      "with --damping also the moving body's eddy damping at every position (DIR/sweep_damping.csv,\n"
      "sweep.json's damping).");
  c->add_option("model", a->model, "regions model, or gear design (model: tubular_gear; its periodic cell is used, or its device with scope: device)")->required();
  c->add_option("--move", a->body, "the body to move")->required();
  c->add_option("--from", a->from, "first shift (mm)")->required();
  c->add_option("--to", a->to, "last shift (mm)")->required();
  c->add_option("--steps", a->steps, "intervals (positions = steps + 1)")->check(CLI::Range(1, 100000));
  c->add_option("--out", a->out, "output directory")->required();
  c->add_option("--mesh-size", a->mesh_size_mm, "global mesh size (mm)")->check(CLI::Range(1e-3, 1e6));
  c->add_option("--order", a->order, "element order 1 or 2")->check(CLI::Range(1, 2));
  c->add_flag("--damping", a->damping,
              "also the moving body's eddy-current damping coefficient at every position (N s/m, the others held; "
              "per conducting region; 3 sliding solves per position; periodic models with a sliding band only)");
  add_damping_difference_options(c, a->damping_step_mm, a->damping_frequency);
  add_set_option(c, a->overrides);
  c->callback([a, c] {
    check_output_directory(a->out);
    std::vector<std::string> warnings;
    const model::RegionsModel m = gear::load_regions_or_gear(a->model, "", &warnings, a->overrides);
    for (const auto& w : warnings) std::cerr << "zgear: warning: " << a->model << ": " << w << "\n";
    if (m.body_index(a->body) < 0) throw InputError(a->model, "--move", "no body named '" + a->body + "'");
    if (!std::isfinite(a->from) || !std::isfinite(a->to) || std::abs(a->from) > 1e6 || std::abs(a->to) > 1e6)
      throw InputError(a->model, "--from/--to", "shifts must be finite numbers of mm");
    study::StudyOptions opt;
    opt.mesh_size = a->mesh_size_mm * 1e-3;
    opt.order = a->order;
    opt.force_check = false;
    // The damping's sliding study, checked before any work (a periodic model with a clean
    // band around the body).
    std::unique_ptr<study::SlidingStudy> sliding;
    if (a->damping) {
      try {
        sliding = std::make_unique<study::SlidingStudy>(m, opt, a->body);
      } catch (const std::invalid_argument& e) {
        throw InputError(a->model, "--damping", std::string("cannot move '") + a->body + "' through a sliding band: " + e.what());
      }
    }
    Progress progress(*c);
    const auto res = study::sweep(m, opt, a->body, a->from * 1e-3, a->to * 1e-3, a->steps,
                                  [&](int k, int n) { progress(fmt::format("position {}/{}", k, n)); });
    progress.finish();
    report::ensure_directory(a->out);
    report::write_atomically(a->out + "/sweep.csv", [&](std::ostream& o) {
      o << "shift_mm";
      for (const auto& b : res.bodies) o << ",F_" << b << "_N";
      o << "\n";
      for (size_t k = 0; k < res.shifts.size(); ++k) {
        o << fmt::format("{:.6f}", res.shifts[k] * 1e3);
        for (double f : res.forces[k]) o << fmt::format(",{:.9g}", f);
        o << "\n";
      }
    });
    report::LinePlot plot;
    plot.title = fmt::format("{}: moving {} ({})", a->model, a->body, res.method);
    plot.x_label = fmt::format("shift of {} [mm]", a->body);
    plot.y_label = "axial force [N]";
    for (size_t b = 0; b < res.bodies.size(); ++b) {
      report::PlotSeries s;
      s.name = res.bodies[b];
      for (size_t k = 0; k < res.shifts.size(); ++k) s.x.push_back(res.shifts[k] * 1e3), s.y.push_back(res.forces[k][b]);
      plot.series.push_back(s);
    }
    report::write_line_plot_png(plot, a->out + "/sweep.png");
    nlohmann::json j = {{"model", a->model},          {"moving_body", a->body},
                        {"method", res.method},       {"fallback_reason", res.fallback_reason},
                        {"positions", res.shifts.size()}, {"unknowns", res.unknowns},
                        {"symbolic_analyses", res.analyses}, {"solves", res.solves},
                        {"newton_iterations", res.newton_iterations}, {"time_s", res.time_s},
                        {"positions_per_s", res.shifts.size() / std::max(res.time_s, 1e-9)}};
    report::write_atomically(a->out + "/sweep.json", [&](std::ostream& o) { o << j.dump(2) << "\n"; });
    // The damping after the forces' outputs (which stay if it fails).
    if (sliding) {
      sliding->setup();
      const double h = a->damping_step_mm > 0 ? a->damping_step_mm * 1e-3 : (m.boundary.z1 - m.boundary.z0) / 400;
      std::vector<study::EddyDamping> per_position;
      for (size_t k = 0; k < res.shifts.size(); ++k) {
        progress(fmt::format("eddy damping, position {}/{}", k + 1, res.shifts.size()));
        per_position.push_back(study::eddy_damping(*sliding, {{a->body, res.shifts[k]}}, {a->body}, h));
      }
      progress.finish();
      report::write_atomically(a->out + "/sweep_damping.csv", [&](std::ostream& o) {
        o << "shift_mm,c_body_" << a->body << "_N_s_per_m";
        for (const auto& cd : per_position.front().conductors) o << ",c_region_" << cd.region << "_N_s_per_m";
        o << "\n";
        for (size_t k = 0; k < res.shifts.size(); ++k) {
          o << fmt::format("{:.6f},{:.9g}", res.shifts[k] * 1e3, per_position[k].C(0, 0));
          for (const auto& cd : per_position[k].conductors) o << fmt::format(",{:.9g}", cd.C(0, 0));
          o << "\n";
        }
      });
      nlohmann::json d = nlohmann::json::array();
      for (size_t k = 0; k < res.shifts.size(); ++k) {
        nlohmann::json x = report::body_damping_json(per_position[k], a->damping_frequency);
        x["shift_mm"] = res.shifts[k] * 1e3;
        d.push_back(x);
      }
      j["damping"] = {{"body", a->body}, {"positions", d}};
      report::write_atomically(a->out + "/sweep.json", [&](std::ostream& o) { o << j.dump(2) << "\n"; });
    }
    std::cout << fmt::format("{} positions by {}{}: {} unknowns, {} symbolic analyses, {} Newton iterations, {:.2f} s ({:.1f} positions/s)\n",
                             res.shifts.size(), res.method,
                             res.fallback_reason.empty() ? "" : " (" + res.fallback_reason + ")", res.unknowns,
                             res.analyses, res.newton_iterations, res.time_s, res.shifts.size() / std::max(res.time_s, 1e-9));
    std::cout << "wrote " << a->out << "/sweep.csv, sweep.json, sweep.png" << (sliding ? ", sweep_damping.csv" : "") << "\n";
  });
}

}  // namespace zg::cli
