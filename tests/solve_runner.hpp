// Running `zgear solve` from the bad-input tests: the exit status told apart from a crash or a
// hang (the run is under `timeout`), stdout and stderr kept, and the files a run left behind.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "cli_runner.hpp"

namespace zg::testing::bad_input {

namespace fs = std::filesystem;

inline void write_file(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// Single-quoted for the shell (our temporary paths never contain a quote, but be safe).
inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct SolveRun {
  int code = -1;            // exit status of zgear, when it exited normally
  std::string problem;      // non-empty: it did not exit normally (signal, hang, no shell)
  std::string out, err;     // stdout, stderr
  std::string describe() const {
    std::string s = problem.empty() ? "exit status " + std::to_string(code) : problem;
    return s + "\n--- stderr ---\n" + err + "\n--- stdout ---\n" + out;
  }
};

// Runs `ZGEAR_EXE args` under `timeout` (SIGTERM after timeout_s, SIGKILL 5 s later), logs
// in `log_dir`. `timeout` passes the child's exit status through, exits 124 when it timed
// out (137 after the SIGKILL), and re-raises a signal that killed the child, which the shell
// reports as 128 + signal.
inline SolveRun run_zgear(const std::string& args, const fs::path& log_dir, int timeout_s = 60) {
  const fs::path so = log_dir / "stdout.txt", se = log_dir / "stderr.txt";
  const std::string cmd = "timeout -k 5 " + std::to_string(timeout_s) + " " + quote(ZGEAR_EXE) + " " + args +
                          " >" + quote(so.string()) + " 2>" + quote(se.string()) + " </dev/null";
  const int status = std::system(cmd.c_str());
  SolveRun r;
  r.out = slurp(so);
  r.err = slurp(se);
  if (status == -1) {
    r.problem = "could not run the shell";
  } else if (WIFSIGNALED(status)) {
    r.problem = "the shell was killed by signal " + std::to_string(WTERMSIG(status));
  } else if (!WIFEXITED(status)) {
    r.problem = "abnormal end (raw status " + std::to_string(status) + ")";
  } else {
    const int c = WEXITSTATUS(status);
    if (c == 124 || c == 137)
      r.problem = "HANG: no result within " + std::to_string(timeout_s) + " s (timeout status " +
                  std::to_string(c) + ")";
    else if (c == 127 || c == 126)
      r.problem = "could not execute " + std::string(ZGEAR_EXE) + " (status " + std::to_string(c) + ")";
    else if (c > 128)
      r.problem = "CRASH: killed by signal " + std::to_string(c - 128) + " (" +
                  std::string(::strsignal(c - 128)) + ")";
    else
      r.code = c;
  }
  return r;
}

inline SolveRun run_solve(const fs::path& model, const fs::path& out, const fs::path& log_dir, int timeout_s = 60) {
  return run_zgear("solve " + quote(model.string()) + " --out " + quote(out.string()), log_dir, timeout_s);
}

// Regular files under `dir` (recursively); empty when `dir` does not exist.
inline std::vector<std::string> files_under(const fs::path& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return files;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    if (!it->is_directory()) files.push_back(fs::relative(it->path(), dir).string());
  return files;
}

inline std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace zg::testing::bad_input
