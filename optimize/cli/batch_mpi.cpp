#include "cli/batch_mpi.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#ifdef ZGEAR_HAVE_MPI
#include <mpi.h>
#endif

namespace zg::cli::batch {
namespace fs = std::filesystem;

// mpirun sets OMPI_COMM_WORLD_SIZE, srun SLURM_STEP_NUM_TASKS for its step (not SLURM_NTASKS,
// which a batch script's own shell has too: `zgear batch --jobs N` there runs locally).
bool launched_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_STEP_NUM_TASKS"}) {
    const char* s = std::getenv(v);
    if (s && std::atoi(s) > 1) return true;
  }
  return false;
}

#ifndef ZGEAR_HAVE_MPI

bool run_on_ranks(std::vector<Item>&, const std::string&, const std::vector<std::string>&, int, Progress&) {
  throw std::runtime_error("this zgear was built without MPI (CMake found no MPI): under mpirun every rank would run "
                           "every item; run `zgear batch --jobs N` instead, or rebuild with libopenmpi-dev installed");
}

#else

namespace {
constexpr int kAsk = 1;   // worker -> rank 0: {"done": index or -1, "item": outcome}; asks for the next
constexpr int kGive = 2;  // rank 0 -> worker: the index of the next item, -1: no more

struct Session {  // MPI_Init / MPI_Finalize around the run, also when it throws
  Session() { MPI_Init(nullptr, nullptr); }
  ~Session() { MPI_Finalize(); }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

void send_text(const std::string& s, int to, int tag) {
  MPI_Send(s.data(), static_cast<int>(s.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

std::string receive_text(int from, int tag, int* source) {
  MPI_Status st;
  MPI_Probe(from, tag, MPI_COMM_WORLD, &st);
  int n = 0;
  MPI_Get_count(&st, MPI_CHAR, &n);
  std::string s(static_cast<size_t>(n), '\0');
  MPI_Recv(s.data(), n, MPI_CHAR, st.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  if (source) *source = st.MPI_SOURCE;
  return s;
}

// Worker ranks: ask, run the item given, report it, until told there is none left.
void serve(std::vector<Item>& items, const std::string& out, const std::vector<std::string>& extra) {
  nlohmann::json msg{{"done", -1}};
  for (;;) {
    send_text(msg.dump(), 0, kAsk);
    int index = -1;
    MPI_Recv(&index, 1, MPI_INT, 0, kGive, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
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
  Session mpi;
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (rank != 0) {
    serve(items, out, extra);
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
  int workers = size - 1, local = -1;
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
    int waiting = 0;
    MPI_Iprobe(MPI_ANY_SOURCE, kAsk, MPI_COMM_WORLD, &waiting, MPI_STATUS_IGNORE);
    if (waiting && workers > 0) {
      int from = 0;
      const nlohmann::json m = nlohmann::json::parse(receive_text(MPI_ANY_SOURCE, kAsk, &from));
      if (const int done = m.value("done", -1); done >= 0) {
        Item& it = items[static_cast<size_t>(done)];
        from_json(m.at("item"), it);
        progress.note(fmt::format("{} {} on rank {} ({:.0f} s)", it.name, it.status, from, it.time_s));
      }
      int give = take();
      if (give < 0) --workers;
      else progress(fmt::format("{} started on rank {} ({} of {})", items[static_cast<size_t>(give)].name, from, next, items.size()));
      MPI_Send(&give, 1, MPI_INT, from, kGive, MPI_COMM_WORLD);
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

#endif

}  // namespace zg::cli::batch
