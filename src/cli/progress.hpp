// The progress display shared by the commands. On a terminal: one line redrawn in place
// ("\r") and erased at the end, as before. Otherwise (a log file, a batch item's log.txt, a
// pipe): plain timestamped lines "[HH:MM:SS] zgear CMD: status", at most one per interval
// (2 s) plus the last status, so a log shows how far a run got. `zgear --quiet` silences it.
#pragma once
#include <CLI/CLI.hpp>

#include <chrono>
#include <iosfwd>
#include <string>

namespace zg::cli {

// The global --quiet flag (registered on the root app by main.cpp) as seen from a subcommand.
bool quiet_requested(const CLI::App& command);

class Progress {
 public:
  // For a subcommand: labelled "zgear NAME", on stderr, quiet as the command line says.
  explicit Progress(const CLI::App& command);
  // The general form: `terminal` chooses the in-place line; `interval_s` the log lines' rate.
  Progress(std::string label, bool quiet, std::ostream& out, bool terminal, double interval_s = 2.0);
  ~Progress() { finish(); }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void operator()(const std::string& status);  // the current status (may be rate-limited)
  void note(const std::string& line);          // a line that stays (never rate-limited)
  void finish();                               // erase the terminal line / print the last status

 private:
  using Clock = std::chrono::steady_clock;
  void print_line(const std::string& status);

  std::string label_;
  bool quiet_, terminal_;
  std::ostream& out_;
  Clock::duration interval_;
  Clock::time_point last_printed_{};
  bool printed_any_ = false, line_drawn_ = false;
  std::string pending_;  // a status held back by the rate limit
};

// "[HH:MM:SS]" of the local wall-clock time.
std::string timestamp_now();

}  // namespace zg::cli
