// `zgear solve MODEL.yaml --out DIR`: one magnetostatic solve of a regions model.
#include <cmath>
#include <iostream>

#include <fmt/core.h>

#include "cli/commands.hpp"
#include "cli/damping_options.hpp"
#include "cli/gear_analysis_options.hpp"
#include "cli/output_check.hpp"
#include "cli/progress.hpp"
#include "gear/any_model.hpp"
#include "model/regions_model.hpp"
#include "common/input_error.hpp"
#include "report/atomic_file.hpp"
#include "report/solve_report.hpp"
#include "report/damping_report.hpp"
#include "study/eddy_damping.hpp"
#include "study/magnetostatic_study.hpp"
#include "study/sliding_study.hpp"

namespace zg::cli {

void add_solve_command(CLI::App& app) {
  struct Args {
    std::string model, out, solver = "auto";
    double mesh_size_mm = 0, damping_step_mm = 0, damping_frequency = 0;
    std::string damping;
    int refine = 0, order = 0;
    bool no_check = false;
    std::vector<std::string> overrides;
  };
  auto args = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand(
      "solve",
      "Solve one magnetostatic problem given as a regions model (rectangles in the r-z plane).\n"
      "Writes DIR/result.json (forces per body by the weighted Maxwell stress tensor and by\n"
      "an energy difference, co-energy, mesh and solver figures, timings), DIR/field.vtu\n"
      "(ParaView) and DIR/field.png (|B| map with flux lines).");
  c->add_option("model", args->model, "regions model, or gear design (model: tubular_gear; its periodic cell is used, or its device with scope: device)")->required();
  c->add_option("--out", args->out, "output directory")->required();
  c->add_option("--mesh-size", args->mesh_size_mm, "global mesh size (mm), overrides the model's")
      ->check(CLI::Range(1e-3, 1e6));
  c->add_option("--refine", args->refine, "halve every mesh size this many times (convergence studies)")
      ->check(CLI::Range(0, 6));
  c->add_option("--order", args->order, "element order 1 or 2 (default: the model's, 2)")->check(CLI::Range(1, 2));
  c->add_option("--linear-solver", args->solver, "auto | cholmod | ldlt")->check(CLI::IsMember({"auto", "cholmod", "ldlt"}));
  c->add_flag("--no-force-check", args->no_check, "skip the energy-difference force check");
  c->add_option("--damping", args->damping,
                "also the eddy-current damping coefficient of BODY moving with the others held (N s/m, per "
                "conducting region; periodic models: through a sliding band)");
  add_damping_difference_options(c, args->damping_step_mm, args->damping_frequency);
  add_set_option(c, args->overrides);
  c->callback([args, c] {
    check_output_directory(args->out);
    std::vector<std::string> warnings;
    model::RegionsModel m = gear::load_regions_or_gear(args->model, "", &warnings, args->overrides);
    for (const auto& w : warnings) std::cerr << "zgear: warning: " << args->model << ": " << w << "\n";
    study::StudyOptions opt;
    opt.mesh_size = args->mesh_size_mm * 1e-3;
    opt.refine = args->refine;
    opt.order = args->order;
    opt.force_check = !args->no_check;
    opt.newton.linear_solver = solver::parse_solver_choice(args->solver);
    // The damping's sliding study, checked before any work (a periodic model with a clean
    // band around the body).
    std::unique_ptr<study::SlidingStudy> sliding;
    if (!args->damping.empty()) {
      if (m.body_index(args->damping) < 0) throw InputError(args->model, "--damping", "no body named '" + args->damping + "'");
      try {
        study::StudyOptions so = opt;
        so.force_check = false;
        sliding = std::make_unique<study::SlidingStudy>(m, so, args->damping);
      } catch (const std::invalid_argument& e) {
        throw InputError(args->model, "--damping", std::string("cannot move '") + args->damping + "' through a sliding band: " + e.what());
      }
    }
    const double period = m.boundary.z1 - m.boundary.z0;
    study::MagnetostaticStudy s(std::move(m), opt);
    Progress progress(*c);
    progress("meshing...");
    s.setup();
    progress(fmt::format("{} unknowns (order {}), solving...", s.result().unknowns, s.result().order));
    s.solve();
    progress("forces...");
    s.compute_forces();
    report::write_solve_outputs(s, args->out);
    const auto& r = s.result();
    // Written after the solve's own results (which stay if this fails).
    if (sliding) {
      progress("eddy damping of " + args->damping + "...");
      sliding->setup();
      const double h = args->damping_step_mm > 0 ? args->damping_step_mm * 1e-3 : period / 400;
      const study::EddyDamping ed = study::eddy_damping(*sliding, {{args->damping, 0.0}}, {args->damping}, h);
      nlohmann::json j = report::solve_result_json(s);
      j["damping"][args->damping] = report::body_damping_json(ed, args->damping_frequency);
      report::write_atomically(args->out + "/result.json", [&](std::ostream& o) { o << j.dump(2) << '\n'; });
      std::cout << fmt::format("eddy damping of {}: {:.6g} N s/m\n", args->damping, ed.C(0, 0));
    }
    progress.finish();
    std::cout << fmt::format("{} unknowns, order {}, {} Newton iterations, residual {:.2e}, {:.3f} s\n",
                             r.unknowns, r.order, r.newton.iterations, r.newton.residual, r.t_total);
    for (const auto& b : r.bodies)
      std::cout << fmt::format("  body {:<16} F_z = {:12.5f} N   ({})\n", b.name, b.fz,
                               std::isnan(b.fz_check) ? std::string("check skipped")
                                                      : fmt::format("check {:.5f} N", b.fz_check));
    for (const auto& w : r.warnings) std::cout << "  warning: " << w << "\n";
    std::cout << "wrote " << args->out << "/result.json, field.vtu, field.png\n";
  });
}

}  // namespace zg::cli
