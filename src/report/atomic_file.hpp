// Output files appear whole or not at all: write to a temporary name beside the target,
// flush it to the disk (fsync), then rename (atomic on POSIX within one file system) and
// fsync the directory, so that a crash or a power cut leaves the old file or the new one.
#pragma once
#include <functional>
#include <ostream>
#include <string>

namespace zg::report {

// Calls write(stream) on a temporary file next to `path`, syncs it, then renames it to `path`.
// Throws std::runtime_error (and leaves nothing behind) when writing fails.
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// Same, for producers that write a file by name themselves (e.g. cairo's PNG writer).
void write_atomically_by_name(const std::string& path,
                              const std::function<void(const std::string& tmp_path)>& write);

// Creates the directory (and parents) if missing; throws naming the path on failure.
void ensure_directory(const std::string& dir);

}  // namespace zg::report
