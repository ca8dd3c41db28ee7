#include "cli/mpi_ranks.hpp"

#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

#ifdef ZGEAR_HAVE_MPI
#include <mpi.h>
#include <unistd.h>
#endif

namespace zg::cli {

// mpirun sets OMPI_COMM_WORLD_SIZE, srun SLURM_STEP_NUM_TASKS for its step (not SLURM_NTASKS,
// which a batch script's own shell has too: a plain zgear there runs locally).
bool launched_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_STEP_NUM_TASKS"}) {
    const char* s = std::getenv(v);
    if (s && std::atoi(s) > 1) return true;
  }
  return false;
}

std::vector<std::string> environment_without_launcher() {
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e) {
    const std::string v = *e;
    bool launcher = false;
    for (const char* p : {"OMPI_", "PMIX_", "PMI_", "SLURM_STEP_"}) launcher = launcher || v.rfind(p, 0) == 0;
    if (!launcher) env.push_back(v);
  }
  return env;
}

#ifndef ZGEAR_HAVE_MPI

MpiSession::MpiSession() {
  throw std::runtime_error("this zgear was built without MPI (CMake found no MPI): under mpirun every rank would run "
                           "everything; run it without mpirun, or rebuild with libopenmpi-dev installed");
}
MpiSession::~MpiSession() = default;
void MpiSession::barrier() const {}
std::string MpiSession::broadcast(const std::string& s) const { return s; }
void MpiSession::send(const std::string&, int, int) const {}
std::string MpiSession::receive(int, int, int*) const { return {}; }
bool MpiSession::waiting(int) const { return false; }
void MpiSession::abort(int code) const { std::exit(code); }

#else

MpiSession::MpiSession() {
  MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

namespace {
// Waits for a non-blocking collective by polling with short sleeps: a rank that finished its
// part may wait minutes for rank 0, and MPI's blocking calls spin on a core all that time
// (which, on a machine with as many ranks as cores, is a core taken from rank 0's analyses).
void wait_sleeping(MPI_Request& r) {
  for (int done = 0;;) {
    MPI_Test(&r, &done, MPI_STATUS_IGNORE);
    if (done) return;
    usleep(20000);
  }
}
}  // namespace

void MpiSession::barrier() const {
  MPI_Request r;
  MPI_Ibarrier(MPI_COMM_WORLD, &r);
  wait_sleeping(r);
}

std::string MpiSession::broadcast(const std::string& from_rank0) const {
  int n = rank_ == 0 ? static_cast<int>(from_rank0.size()) : 0;
  MPI_Request r;
  MPI_Ibcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD, &r);
  wait_sleeping(r);
  std::string s = rank_ == 0 ? from_rank0 : std::string(static_cast<size_t>(n), '\0');
  MPI_Ibcast(s.data(), n, MPI_CHAR, 0, MPI_COMM_WORLD, &r);
  wait_sleeping(r);
  return s;
}

void MpiSession::send(const std::string& s, int to, int tag) const {
  MPI_Send(s.data(), static_cast<int>(s.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

std::string MpiSession::receive(int from, int tag, int* source) const {
  MPI_Status st;
  MPI_Probe(from < 0 ? MPI_ANY_SOURCE : from, tag, MPI_COMM_WORLD, &st);
  int n = 0;
  MPI_Get_count(&st, MPI_CHAR, &n);
  std::string s(static_cast<size_t>(n), '\0');
  MPI_Recv(s.data(), n, MPI_CHAR, st.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  if (source) *source = st.MPI_SOURCE;
  return s;
}

void MpiSession::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);  // MPI_Abort does not return; this keeps [[noreturn]] honest
}

bool MpiSession::waiting(int tag) const {
  int flag = 0;
  MPI_Iprobe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
  return flag != 0;
}

#endif

}  // namespace zg::cli
