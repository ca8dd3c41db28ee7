// A seeded mutation fuzzer over every input reader zgear has: regions models, gear designs,
// sizing specs, host and absorber files, B-H tables. Each round takes a shipped file, applies
// 1-4 mutations (byte flips, deleted / duplicated / swapped lines, numbers replaced by extreme
// or malformed values, stray YAML syntax, truncation, re-indentation) and hands the result to
// the reader: a reader may refuse it (an exception naming file and key), never crash or hang.
// Before each input is read it is written to DIR/current.*, so a crash, a sanitizer report or
// the 10 s alarm leaves its reproducer behind (keep it in tests/fuzz/corpus/ as a regression).
//   fuzz_readers [--seconds S | --rounds N] [--seed K] [--dir DIR]
// The test suite runs a short, fixed-seed campaign (test_fuzz_readers.cpp); .ci/fuzz a long one.
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_targets.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  double seconds = 0;
  long rounds = 0;
  unsigned seed = 1;
  fs::path dir = fs::temp_directory_path() / ("zgear_fuzz_" + std::to_string(::getpid()));
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--seconds") seconds = std::stod(v);
    else if (k == "--rounds") rounds = std::stol(v);
    else if (k == "--seed") seed = static_cast<unsigned>(std::stoul(v));
    else if (k == "--dir") dir = v;
    else {
      std::cerr << "usage: fuzz_readers [--seconds S | --rounds N] [--seed K] [--dir DIR]\n";
      return 2;
    }
  }
  if (seconds <= 0 && rounds <= 0) rounds = 1000;
  const zg::fuzz::Campaign c = zg::fuzz::run_campaign(ZGEAR_SOURCE_DIR, dir, seed, rounds, seconds, [](const std::string& s) {
    std::cerr << s << "\n";
  });
  std::cout << c.summary() << "\n";
  return 0;
}
