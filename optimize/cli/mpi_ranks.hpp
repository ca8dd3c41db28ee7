// What `batch` and `optimize` share under mpirun: whether this process is one of several
// ranks, and an MPI session (init / finalize, also when the run throws) with the few
// collective steps they use. Built without MPI, a session cannot be opened: a multi-rank
// launch of such a build is refused rather than having every rank run everything.
#pragma once
#include <memory>
#include <string>
#include <vector>

namespace zg::cli {

// True when started by mpirun/srun with more than one rank (from the launcher's environment).
bool launched_by_mpirun();

// This process's environment without the launcher's variables (OMPI_*, PMIX_*, PMI_*,
// SLURM_STEP_*), for a child that must run as a plain process: a batch item run by a rank is
// one zgear on its own, not another rank.
std::vector<std::string> environment_without_launcher();

class MpiSession {
 public:
  MpiSession();  // throws std::runtime_error when built without MPI
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  void barrier() const;
  // Rank 0's text, on every rank (collective: every rank calls it at the same point).
  std::string broadcast(const std::string& from_rank0) const;
  // Point to point, for rank 0 handing out work (tags: the caller's).
  void send(const std::string& text, int to, int tag) const;
  std::string receive(int from, int tag, int* source) const;  // from < 0: any rank
  bool waiting(int tag) const;                                // a message with `tag` has arrived
  // Ends every rank of the job at once (a rank that failed while the others wait for it in a
  // collective: finalizing would wait for them forever).
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace zg::cli
