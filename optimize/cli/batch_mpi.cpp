#include "cli/batch_mpi.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "cli/mpi_ranks.hpp"

namespace zg::cli::batch {
namespace fs = std::filesystem;

namespace {
constexpr int kAsk = 1;   // worker -> rank 0: {"done": index or -1, "item": outcome}; asks for the next
constexpr int kGive = 2;  // rank 0 -> worker: the index of the next item, -1: no more

// Worker ranks: ask, run the item given, report it, until told there is none left.
void serve(const MpiSession& mpi, std::vector<Item>& items, const std::string& out, const std::vector<std::string>& extra) {
  nlohmann::json msg{{"done", -1}};
  for (;;) {
    mpi.send(msg.dump(), 0, kAsk);
    const int index = std::stoi(mpi.receive(0, kGive, nullptr));
    if (index < 0) return;
    Item& it = items[static_cast<size_t>(index)];
    const fs::path dir = fs::path(out) / it.name;
    if (!skip_if_done(it, dir)) {  // rank 0 checked it; a marker now means another run finished it
      const pid_t pid = launch(it, dir, extra);
      int st = 0;
      if (pid < 0 || waitpid(pid, &st, 0) < 0) it.status = "failed", it.error = "fork failed";
      else finish(it, dir, st);
    }
    msg = {{"done", index}, {"item", to_json(it)}};
  }
}

}  // namespace

bool run_on_ranks(std::vector<Item>& items, const std::string& out, const std::vector<std::string>& extra, int jobs,
                  Progress& progress) {
  if (jobs != 1) throw CLI::ValidationError("--jobs", "under mpirun each rank runs one item at a time: give ranks (-n), not --jobs");
  MpiSession mpi;  // throws when built without MPI
  if (mpi.rank() != 0) {
    serve(mpi, items, out, extra);
    return false;
  }
  // Rank 0: runs items itself between answering the others, in the items' order.
  size_t next = 0;
  auto take = [&]() -> int {  // the next item to run, skipping the finished ones
    while (next < items.size()) {
      Item& it = items[next++];
      if (!skip_if_done(it, fs::path(out) / it.name)) return static_cast<int>(next - 1);
    }
    return -1;
  };
  int workers = mpi.size() - 1, local = -1;
  pid_t local_pid = -1;
  while (workers > 0 || local >= 0 || next < items.size()) {
    bool busy = false;
    if (local < 0 && next < items.size() && (local = take()) >= 0) {
      Item& it = items[static_cast<size_t>(local)];
      local_pid = launch(it, fs::path(out) / it.name, extra);
      if (local_pid < 0) it.status = "failed", it.error = "fork failed", local = -1;
      else progress(fmt::format("{} started on rank 0 ({} of {})", it.name, next, items.size()));
      busy = true;
    }
    if (workers > 0 && mpi.waiting(kAsk)) {
      int from = 0;
      const nlohmann::json m = nlohmann::json::parse(mpi.receive(-1, kAsk, &from));
      if (const int done = m.value("done", -1); done >= 0) {
        Item& it = items[static_cast<size_t>(done)];
        from_json(m.at("item"), it);
        progress.note(fmt::format("{} {} on rank {} ({:.0f} s)", it.name, it.status, from, it.time_s));
      }
      int give = take();
      if (give < 0) --workers;
      else progress(fmt::format("{} started on rank {} ({} of {})", items[static_cast<size_t>(give)].name, from, next, items.size()));
      mpi.send(std::to_string(give), from, kGive);
      busy = true;
    }
    if (local >= 0) {
      int st = 0;
      if (waitpid(local_pid, &st, WNOHANG) == local_pid) {
        Item& it = items[static_cast<size_t>(local)];
        finish(it, fs::path(out) / it.name, st);
        progress.note(fmt::format("{} {} on rank 0 ({:.0f} s)", it.name, it.status, it.time_s));
        local = -1, busy = true;
      }
    }
    if (!busy) usleep(20000);
  }
  return true;
}

}  // namespace zg::cli::batch
