// `zgear optimize SPEC.yaml --out DIR`: size a gear design to the spec's targets.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "cli/optimize_commands.hpp"
#include "common/input_error.hpp"
#include "cli/mpi_ranks.hpp"
#include "cli/optimize_ranks.hpp"
#include "cli/output_check.hpp"
#include "cli/progress.hpp"
#include "optimizer.hpp"
#include "pareto.hpp"
#include "tolerance.hpp"
#include "report/atomic_file.hpp"
#include "sizing_report.hpp"

namespace zg::cli {

void add_optimize_command(CLI::App& app) {
  struct Args {
    std::string spec, out, pareto, pareto_of = "stall_force", spread_design;
    int pareto_evaluations = 30, spread = 0;
    unsigned spread_seed = 1;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand(
      "optimize",
      "Size a tubular gear to a spec (model: gear_spec): free parameters of a base design with\n"
      "bounds, count combinations realising the target ratio, targets and constraints (ratio, f_n,\n"
      "stall force at the hottest temperature, m_a, envelope, stroke, clearances, demagnetisation,\n"
      "fast cogging) and an objective. Multi-start NLopt (COBYLA or AUGLAG/BOBYQA) on the periodic\n"
      "cell, calibrated at the base design to the full analysis (the device's stall force), the winner\n"
      "confirmed by it (recalibrated and searched on when that fails). Writes DIR/best.yaml (only if\n"
      "feasible and confirmed), report.json, report.md, history.csv, history.png, cache.jsonl (a re-run\n"
      "resumes from it). Exit 1 when no design is feasible or the winner fails its confirmation.\n"
      "--pareto: the mass-vs-stall-force (or vs effective-mass) front instead; --spread: the tolerance spread of one design.\n"
      "Under mpirun -n N: the first round's starts run one per rank (DIR on a file system all ranks share), then\n"
      "rank 0 runs the whole search from their caches: the one-rank result; with --spread, point i of the\n"
      "spread's analyses runs on rank i mod N and rank 0 writes the one-rank outputs.");
  c->add_option("spec", a->spec, "sizing spec (YAML, model: gear_spec)")->required();
  c->add_option("--out", a->out, "output directory")->required();
  c->add_option("--pareto", a->pareto,
                "FROM:TO:LEVELS: instead of one search, the lightest design at each stall-force minimum from FROM\n"
                "to TO N (every other constraint kept; epsilon-constraint, warm-started level to level);\n"
                "DIR/pareto.csv, pareto.png, pareto.md");
  c->add_option("--pareto-of", a->pareto_of,
                "the front's axis: stall_force (FROM:TO in N, default) or effective_mass (FROM:TO in kg: the\n"
                "lightest design giving at least n^2 m_a, the fast-stage mass target dropped)")
      ->check(CLI::IsMember({"stall_force", "effective_mass"}));
  c->add_option("--pareto-evaluations", a->pareto_evaluations, "analyses per --pareto level (default 30)")
      ->check(CLI::Range(1, 100000));
  c->add_option("--spread", a->spread,
                "N: instead of a search, the spread of the stall force, k_a and f_n under the spec's tolerances:\n"
                "first order (one analysis per tolerance) and N seeded Monte-Carlo draws; DIR/tolerance.json, .csv, .md")
      ->check(CLI::Range(2, 100000));
  c->add_option("--spread-design", a->spread_design, "gear design assessed by --spread (default: the spec's base design)");
  c->add_option("--spread-seed", a->spread_seed, "seed of --spread's draws (default 1)");
  c->callback([a, c] {
    check_output_directory(a->out);
    if (!a->pareto.empty() && a->spread > 0) throw CLI::ValidationError("--spread", "one of --pareto and --spread at a time");
    double p_from = 0, p_to = 0;
    int p_levels = 0;
    if (!a->pareto.empty()) {
      char tail = 0;
      if (std::sscanf(a->pareto.c_str(), "%lf:%lf:%d%c", &p_from, &p_to, &p_levels, &tail) != 3 || !(p_from > 0) ||
          !(p_to > p_from) || p_levels < 2)
        throw CLI::ValidationError("--pareto", "expected FROM:TO:LEVELS with 0 < FROM < TO (N or kg) and LEVELS >= 2, got '" + a->pareto + "'");
    }
    const bool ranks = launched_by_mpirun();
    if (ranks && !a->pareto.empty())
      throw CLI::ValidationError("--pareto", "under mpirun optimize spreads one search's starts or --spread's analyses "
                                             "over the ranks; run --pareto without mpirun");
    const opt::SizingSpec spec = opt::load_sizing_spec(a->spec);  // InputError: exit 2, nothing written
    Progress progress(*c);
    if (a->spread > 0) {
      if (spec.tolerances.empty()) throw zg::InputError(a->spec, "tolerances", "missing: --spread varies them");
      YAML::Node doc = YAML::Clone(spec.base);
      std::string name = spec.base_file;
      if (!a->spread_design.empty()) {
        gear::load_gear_design(a->spread_design);  // InputError naming the file and key
        doc = YAML::LoadFile(a->spread_design);
        opt::absolutise_files(doc, std::filesystem::absolute(a->spread_design).parent_path());
        name = a->spread_design;
      }
      std::optional<opt::ToleranceSpread> spread;
      if (ranks) {
        spread = tolerance_spread_on_ranks(spec, doc, name, a->spread, a->spread_seed, progress);
        if (!spread) return;  // a rank > 0: its points are in rank 0's spread
      } else {
        spread = opt::tolerance_spread(spec, doc, name, a->spread, a->spread_seed, [&](const std::string& s) { progress(s); });
      }
      const opt::ToleranceSpread& t = *spread;
      progress.finish();
      opt::write_tolerance_outputs(t, a->out);
      std::cout << "wrote " << a->out << "/tolerance.json, tolerance.csv, tolerance.md\n";
      return;
    }
    if (p_levels > 0) {
      const opt::ParetoAxis axis = a->pareto_of == "stall_force" ? opt::ParetoAxis::StallForce : opt::ParetoAxis::EffectiveMass;
      if (axis == opt::ParetoAxis::StallForce && !spec.stall_min)
        throw zg::InputError(a->spec, "targets.stall_force_N", "missing: --pareto varies its minimum (its temperature is kept)");
      if (axis == opt::ParetoAxis::EffectiveMass && spec.m_eff)
        throw zg::InputError(a->spec, "targets.effective_mass_kg", "--pareto-of effective_mass sets it level by level: remove it");
      const opt::ParetoFront f = opt::pareto_front(spec, p_from, p_to, p_levels, a->pareto_evaluations,
                                                   [&](const std::string& s) { progress(s); }, axis);
      progress.finish();
      opt::write_pareto_outputs(spec, f, a->out);
      std::cout << "wrote " << a->out << "/pareto.csv, pareto.png, pareto.md\n";
      return;
    }
    // history.csv is kept current during the run, and DIR/cache.jsonl holds every analysed
    // point: an interrupted run leaves its evaluations, and the next run resumes from them.
    const auto keep_history = [&](const opt::SizingRun& r) { opt::write_history_csv(spec, r, a->out + "/history.csv"); };
    std::optional<opt::SizingRun> result;
    if (ranks) {
      result = run_sizing_on_ranks(spec, a->out, progress, keep_history);
      if (!result) return;  // a rank > 0: its part is in rank 0's run
    } else {
      opt::SizingCache cache(spec, a->out);
      result = opt::run_sizing(spec, [&](const std::string& s) { progress(s); }, keep_history, {}, &cache);
    }
    const opt::SizingRun& run = *result;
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
