// The fuzzer's corpus, mutations and targets (tests/fuzz/fuzz_readers.cpp, test_fuzz_readers.cpp).
#pragma once
#include <filesystem>
#include <functional>
#include <map>
#include <string>

namespace zg::fuzz {

struct Campaign {
  long rounds = 0;
  double seconds = 0;
  std::map<std::string, long> read_per_reader, refused_per_reader;  // accepted = read - refused
  std::string summary() const;
};

// Mutated copies of the shipped inputs to every reader, in `dir` (next to copies of the files
// they refer to), `rounds` of them or for `seconds`. A crash or hang ends the process (the
// input is in dir/current.*); refusals are counted.
Campaign run_campaign(const std::filesystem::path& source, const std::filesystem::path& dir, unsigned seed, long rounds,
                      double seconds, const std::function<void(const std::string&)>& progress = {});

// The reader's message when it refuses the file ("" when it reads it).
std::string refusal(const std::string& reader, const std::string& path);

}  // namespace zg::fuzz
