// `zgear batch FILE... --jobs N --out DIR`: each input is a gear design (analysed) or a sizing
// spec (optimised), run as a child process of this same executable, N at a time. Processes, not
// threads: a crash, a Newton failure or an exit in one item cannot take the others down, and the
// solver stays single-threaded in each (main.cpp's thread policy is in the inherited environment).
// DIR/<item>/done is written last, atomically, after a finished child (a success, or a sizing
// run that ended infeasible: a result, not a failure). It holds a hash of the item's inputs
// (its file, the files that file reads, the batch's options and zgear's version): a re-run
// skips the items whose inputs are unchanged and re-runs the others, so a killed batch
// resumes where it stopped and an edited input is never answered with stale results.
#include <sys/wait.h>

#include <filesystem>
#include <iostream>
#include <map>

#include <fmt/core.h>

#include "cli/batch_items.hpp"
#include "cli/batch_mpi.hpp"
#include "cli/mpi_ranks.hpp"
#include "cli/optimize_commands.hpp"
#include "cli/output_check.hpp"
#include "cli/progress.hpp"
#include "gear/gear_design.hpp"
#include "report/atomic_file.hpp"

namespace zg::cli {
namespace {
namespace fs = std::filesystem;

// Up to `jobs` children at a time on this machine.
void run_here(std::vector<batch::Item>& items, const std::string& out, const std::vector<std::string>& extra, int jobs,
              Progress& progress) {
  std::map<pid_t, size_t> running;
  size_t next = 0;
  while (next < items.size() || !running.empty()) {
    while (next < items.size() && static_cast<int>(running.size()) < jobs) {
      batch::Item& it = items[next++];
      const fs::path dir = fs::path(out) / it.name;
      if (batch::skip_if_done(it, dir)) continue;
      const pid_t pid = batch::launch(it, dir, extra);
      if (pid < 0) {
        it.status = "failed", it.error = "fork failed";
      } else {
        running[pid] = &it - items.data();
        progress(fmt::format("{} started ({} of {})", it.name, next, items.size()));
      }
    }
    if (running.empty()) continue;
    int st = 0;
    const pid_t pid = waitpid(-1, &st, 0);
    if (pid < 0 || !running.count(pid)) continue;
    batch::Item& it = items[running[pid]];
    running.erase(pid);
    batch::finish(it, fs::path(out) / it.name, st);
    progress.note(fmt::format("{} {} ({:.0f} s)", it.name, it.status, it.time_s));
  }
}

}  // namespace

void add_batch_command(CLI::App& app) {
  struct Args {
    std::vector<std::string> files;
    std::string out, mesh;
    int jobs = 1;
    bool no_temperature = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand(
      "batch",
      "Analyse gear designs and run sizing specs, N child processes at a time. Each item's outputs\n"
      "go to DIR/<item>/ (log in DIR/<item>/log.txt); DIR/summary.csv and summary.json hold a row per\n"
      "input (ok / infeasible / failed / skipped, error, key figures, time). An item finished before\n"
      "(DIR/<item>/done) is skipped while its inputs are unchanged (its file, the files it reads, the\n"
      "options, zgear's version: hashed), re-run otherwise. A sizing run without a feasible design is\n"
      "finished (infeasible), not failed. Exit 1 if any item failed. Under `mpirun -n N` the items go to\n"
      "the ranks as they come free (one at a time each, DIR on a shared file system), rank 0 writing\n"
      "the summary.");
  c->add_option("files", a->files, "gear designs (model: tubular_gear) and specs (model: gear_spec)")->required();
  c->add_option("--out", a->out, "output directory")->required();
  c->add_option("--jobs", a->jobs, "items run at the same time (under mpirun: one per rank, --jobs 1)")->check(CLI::Range(1, 64));
  c->add_option("--mesh", a->mesh, "mesh preset for the analyses: coarse | draft | normal | fine")
      ->check(CLI::IsMember(gear::mesh_presets()));
  c->add_flag("--no-temperature", a->no_temperature, "analyses skip the stall force over temperature");
  c->callback([a, c] {
    check_output_directory(a->out);
    std::vector<std::string> extra;
    if (!a->mesh.empty()) extra = {"--mesh", a->mesh};
    if (a->no_temperature) extra.push_back("--no-temperature");
    std::vector<batch::Item> items = batch::make_items(a->files, extra);
    report::ensure_directory(a->out);
    Progress progress(*c);
    if (launched_by_mpirun()) {
      if (!batch::run_on_ranks(items, a->out, extra, a->jobs, progress)) return;  // a worker rank: rank 0 reports
    } else {
      run_here(items, a->out, extra, a->jobs, progress);
    }
    batch::write_summary(items, a->out);
    int failed = 0;
    for (const batch::Item& it : items) {
      std::cout << fmt::format("{:<24} {:<8} {:<10} {:8.1f} s  {}\n", it.name, it.kind, it.status, it.time_s, it.error);
      failed += it.status == "failed";
    }
    std::cout << "wrote " << a->out << "/summary.csv, summary.json\n";
    if (failed) throw std::runtime_error(fmt::format("{} of {} items failed (see {}/summary.csv)", failed, items.size(), a->out));
  });
}

}  // namespace zg::cli
