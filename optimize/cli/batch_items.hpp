// A batch item: one input file run as a child process of this executable (`zgear analyze` or
// `zgear optimize`), its outputs in DIR/<item>/, and what decides whether a finished item is
// skipped on a re-run (the hash of its inputs in DIR/<item>/done). Shared by the local
// scheduler (cmd_batch.cpp) and the MPI ranks (batch_mpi.cpp).
#pragma once
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace zg::cli::batch {

struct Item {
  std::string file, name, kind;  // kind: analyze | optimize
  std::string status = "pending", error;
  int exit_code = 0;
  double time_s = 0;
  nlohmann::json figures = nlohmann::json::object();
  std::chrono::steady_clock::time_point started;
  std::string key;         // inputs_key(): what the done marker must match to skip the item
  std::string result;      // ok | infeasible (a skipped item: its earlier run's)
  std::string rerun_note;  // why a finished item ran again
};

// The items of the given files, named after their stems (repeated stems numbered), with their
// inputs' hashes under the options `extra` passed on to every analysis.
std::vector<Item> make_items(const std::vector<std::string>& files, const std::vector<std::string>& extra);

// True (and the item marked skipped, with its earlier figures) when DIR/<item>/done matches the
// item's inputs; otherwise a stale marker is removed and the item's directory made.
bool skip_if_done(Item& it, const std::filesystem::path& dir);

// Starts the child (stdout and stderr to DIR/<item>/log.txt; it dies with its parent).
pid_t launch(Item& it, const std::filesystem::path& dir, const std::vector<std::string>& extra);

// The child's wait status into the item: ok / infeasible (done marker written) / failed.
void finish(Item& it, const std::filesystem::path& dir, int wait_status);

// The item's outcome as JSON (sent between ranks) and back.
nlohmann::json to_json(const Item& it);
void from_json(const nlohmann::json& j, Item& it);

void write_summary(const std::vector<Item>& items, const std::string& out);

}  // namespace zg::cli::batch
