#include "cli/progress.hpp"

#include <unistd.h>

#include <ctime>
#include <iostream>

namespace zg::cli {

bool quiet_requested(const CLI::App& command) {
  const CLI::App* root = &command;
  while (root->get_parent()) root = root->get_parent();
  const CLI::Option* q = root->get_option_no_throw("--quiet");
  return q && q->count() > 0;
}

std::string timestamp_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  localtime_r(&t, &tm);
  char b[16];
  std::strftime(b, sizeof b, "[%H:%M:%S]", &tm);
  return b;
}

Progress::Progress(const CLI::App& command)
    : Progress("zgear " + command.get_name(), quiet_requested(command), std::cerr, isatty(2) != 0) {}

Progress::Progress(std::string label, bool quiet, std::ostream& out, bool terminal, double interval_s)
    : label_(std::move(label)),
      quiet_(quiet),
      terminal_(terminal),
      out_(out),
      interval_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(interval_s))) {}

void Progress::print_line(const std::string& status) {
  out_ << timestamp_now() << " " << label_ << ": " << status << "\n" << std::flush;
  last_printed_ = Clock::now(), printed_any_ = true;
  pending_.clear();
}

void Progress::operator()(const std::string& status) {
  if (quiet_) return;
  if (terminal_) {
    out_ << "\r\033[K" << label_ << ": " << status << std::flush;
    line_drawn_ = true;
  } else if (!printed_any_ || Clock::now() - last_printed_ >= interval_) {
    print_line(status);
  } else {
    pending_ = status;
  }
}

void Progress::note(const std::string& line) {
  if (quiet_) return;
  if (terminal_) {
    out_ << "\r\033[K" << label_ << ": " << line << "\n" << std::flush;
    line_drawn_ = false;
  } else {
    const std::string held = pending_;
    print_line(line);
    pending_ = held;
  }
}

void Progress::finish() {
  if (quiet_) return;
  if (terminal_ && line_drawn_) out_ << "\r\033[K" << std::flush;
  line_drawn_ = false;
  if (!terminal_ && !pending_.empty()) print_line(pending_);
}

}  // namespace zg::cli
