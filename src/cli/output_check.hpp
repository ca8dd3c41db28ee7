// A command checks where it will write before it computes anything: a bad --out is refused
// at once (zg::InputError "--out PATH: what is wrong", exit 2), not after minutes of work.
// The checks create nothing: a refused or failed run leaves no files or directories behind.
#pragma once
#include <string>

namespace zg::cli {

// `dir` exists as a writable directory, or can be created (its nearest existing ancestor is
// a writable directory).
void check_output_directory(const std::string& dir, const std::string& option = "--out");

// `file` is not a directory; its directory exists and is writable (the file is written to a
// temporary name there and renamed) or, when `parent_may_be_created`, can be created.
void check_output_file(const std::string& file, bool parent_may_be_created, const std::string& option = "--out");

}  // namespace zg::cli
