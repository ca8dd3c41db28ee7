// `mpirun -n N zgear batch ...`: the items spread over the ranks, assigned one at a time as
// ranks come free (items differ in cost by 10x or more), rank 0 running items too and writing
// the one summary. Every rank runs its item as a child process, as `batch --jobs` does, and the
// ranks share DIR (one file system, as on a cluster's shared home). Built without MPI, a run
// under mpirun with more than one rank is refused (each rank would run every item).
#pragma once
#include <string>
#include <vector>

#include "cli/batch_items.hpp"
#include "cli/progress.hpp"

namespace zg::cli::batch {

// Runs the items over the ranks; true on rank 0 (which then holds every item's outcome).
bool run_on_ranks(std::vector<Item>& items, const std::string& out, const std::vector<std::string>& extra, int jobs,
                  Progress& progress);

}  // namespace zg::cli::batch
