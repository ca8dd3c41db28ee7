// Running the zgear executable from tests: exit status (128 + signal when killed), output to a log.
#pragma once
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <system_error>

namespace zg::testing {

inline int run_zgear(const std::string& args, const std::filesystem::path& log) {
  const std::string cmd = "timeout 300 " + std::string(ZGEAR_EXE) + " " + args + " > " + log.string() + " 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A fresh directory of its own (mkdtemp) for a test's files, removed with everything in it.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& prefix = "zgear_test") {
    std::string t = (std::filesystem::temp_directory_path() / (prefix + "_XXXXXX")).string();
    if (!::mkdtemp(t.data())) throw std::runtime_error("mkdtemp failed for " + t);
    path = t;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

// One run with stdout and stderr kept apart (files beside `log_stem`), under `timeout`.
struct Run {
  int code = -1;  // exit status; 124 when it timed out, 128 + signal when killed
  std::string out, err;
};

inline Run run_zgear_split(const std::string& args, const std::filesystem::path& log_stem, int timeout_s = 300) {
  const std::string so = log_stem.string() + ".out", se = log_stem.string() + ".err";
  const std::string cmd = "timeout -k 5 " + std::to_string(timeout_s) + " " + std::string(ZGEAR_EXE) + " " + args +
                          " > " + so + " 2> " + se + " < /dev/null";
  const int st = std::system(cmd.c_str());
  Run r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  r.out = slurp(so), r.err = slurp(se);
  return r;
}

#ifdef ZGEAR_MPIEXEC
// `mpirun -n ranks zgear args` (exit status as run_zgear). As root (CI) OpenMPI wants both
// variables; more ranks than cores need --oversubscribe. Under AddressSanitizer (.ci/sanitize)
// the ranks' leak check is off: OpenMPI's own allocations (its dlopen'd components, unnamed in
// the stacks, so no suppression can name them) are reported at finalize; the tests' one-process
// runs keep the check.
inline int mpirun_zgear(int ranks, const std::string& args, const std::filesystem::path& log) {
  const std::string cmd = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ASAN_OPTIONS=\"$ASAN_OPTIONS:detect_leaks=0\" "
                          "timeout 600 " + std::string(ZGEAR_MPIEXEC) + " --oversubscribe -n " + std::to_string(ranks) + " " +
                          std::string(ZGEAR_EXE) + " " + args + " > " + log.string() + " 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}
#endif

}  // namespace zg::testing
