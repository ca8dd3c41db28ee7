#include "cli/output_check.hpp"

#include <unistd.h>

#include <filesystem>

#include "common/input_error.hpp"

namespace zg::cli {
namespace {
namespace fs = std::filesystem;

bool writable(const fs::path& dir) { return ::access(dir.c_str(), W_OK | X_OK) == 0; }

// Why a directory cannot hold our files (or be made), or "" when it can.
std::string directory_problem(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::exists(st)) {
    if (fs::is_regular_file(st)) return "is a file, not a directory";
    if (!fs::is_directory(st)) return "exists and is not a directory";
    return writable(dir) ? "" : "the directory is not writable";
  }
  fs::path p = fs::absolute(dir, ec).lexically_normal();
  while (p.has_relative_path() && !fs::exists(p, ec)) p = p.parent_path();
  if (!fs::is_directory(p, ec)) return "cannot create the directory: " + p.string() + " is a file, not a directory";
  if (!writable(p)) return "cannot create the directory: " + p.string() + " is not writable";
  return "";
}

}  // namespace

void check_output_directory(const std::string& dir, const std::string& option) {
  if (dir.empty()) throw InputError(option, "", "an output directory is needed");
  const std::string problem = directory_problem(dir);
  if (!problem.empty()) throw InputError(option + " " + dir, "", problem);
}

void check_output_file(const std::string& file, bool parent_may_be_created, const std::string& option) {
  if (file.empty()) throw InputError(option, "", "an output file name is needed");
  std::error_code ec;
  if (file.back() == '/' || fs::is_directory(file, ec)) throw InputError(option + " " + file, "", "is a directory, not a file");
  if (fs::exists(file, ec) && !fs::is_regular_file(file, ec))
    throw InputError(option + " " + file, "", "exists and is not a regular file");
  fs::path parent = fs::path(file).parent_path();
  if (parent.empty()) parent = ".";
  if (!fs::exists(parent, ec) && !parent_may_be_created)
    throw InputError(option + " " + file, "", "the directory " + parent.string() + " does not exist");
  const std::string problem = directory_problem(parent);
  if (!problem.empty()) throw InputError(option + " " + file, "", "its directory " + parent.string() + ": " + problem);
}

}  // namespace zg::cli
