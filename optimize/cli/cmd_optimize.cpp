// `zgear optimize SPEC.yaml --out DIR`: size a gear design to the spec's targets.
#include <iostream>

#include "cli/optimize_commands.hpp"
#include "cli/output_check.hpp"
#include "cli/progress.hpp"
#include "optimizer.hpp"
#include "report/atomic_file.hpp"
#include "sizing_report.hpp"

namespace zg::cli {

void add_optimize_command(CLI::App& app) {
  struct Args {
    std::string spec, out;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand(
      "optimize",
      "Size a tubular gear to a spec (model: gear_spec): free parameters of a base design with\n"
      "bounds, count combinations realising the target ratio, targets and constraints (ratio, f_n,\n"
      "stall force at the hottest temperature, m_a, envelope, stroke, clearances, demagnetisation,\n"
      "fast cogging) and an objective. Multi-start NLopt (COBYLA or AUGLAG/BOBYQA) on the periodic\n"
      "cell, winner confirmed by a full analysis. Writes DIR/best.yaml (only if feasible),\n"
      "report.json, report.md, history.csv, history.png. Exit 1 when no design is feasible.");
  c->add_option("spec", a->spec, "sizing spec (YAML, model: gear_spec)")->required();
  c->add_option("--out", a->out, "output directory")->required();
  c->callback([a, c] {
    check_output_directory(a->out);
    const opt::SizingSpec spec = opt::load_sizing_spec(a->spec);  // InputError: exit 2, nothing written
    Progress progress(*c);
    // history.csv is kept current during the run: an interrupted run leaves its evaluations.
    bool dir_made = false;
    const opt::SizingRun run = opt::run_sizing(
        spec, [&](const std::string& s) { progress(s); },
        [&](const opt::SizingRun& r) {
          if (!dir_made) report::ensure_directory(a->out), dir_made = true;
          opt::write_history_csv(spec, r, a->out + "/history.csv");
        });
    progress.finish();
    opt::write_sizing_outputs(spec, run, a->out);
    std::cout << opt::sizing_report_markdown(spec, run);
    std::cout << "wrote " << a->out << "/report.json, report.md, history.csv, history.png" << (run.feasible() ? ", best.yaml" : "")
              << "\n";
    if (!run.feasible())
      throw std::runtime_error(run.best ? "the search's winner failed its confirmation: the unmet constraints are in " + a->out + "/report.md"
                                        : "no feasible design: the unmet constraints are in " + a->out + "/report.md");
  });
}

}  // namespace zg::cli
