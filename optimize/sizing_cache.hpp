// The sizing run's on-disk cache (DIR/cache.jsonl): one line per analysed point, appended and
// flushed to disk as it is analysed, so that an interrupted run resumes without repeating
// analyses. NLopt asks a resumed run the same points in the same order (every start and budget
// is fixed), which the cache answers until the run passes where it stopped. The first line
// holds the key of the spec and its base design (their bytes and the zgear cache version): a
// cache of another spec or an edited one is ignored and started afresh. Also kept: the base
// design's calibration (its full analysis is the costliest step).
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "evaluation.hpp"

namespace zg::opt {

// Under mpirun (optimize/cli/optimize_ranks.cpp) rank r > 0 writes DIR/cache.rank-R.jsonl and
// also reads, never writes, DIR/cache.jsonl; rank 0's cache takes the ranks' files in
// (absorb_rank_files) before its whole run, and also when it opens and finds some left by a
// run that was stopped, so a one-rank re-run resumes from them too.
class SizingCache {
 public:
  // Opens DIR/cache.jsonl (created when missing); reads it back when its key matches.
  SizingCache(const SizingSpec& spec, const std::string& dir, int rank = 0);

  // Rank 0: every DIR/cache.rank-*.jsonl of this spec into DIR/cache.jsonl (then removed);
  // returns the number of points taken in.
  int absorb_rank_files();

  // An earlier run's evaluation of (combo, x), assessed without calibration.
  std::optional<Evaluation> find(int combo, const std::vector<double>& x) const;
  std::optional<Calibration> base_calibration() const { return calibration_; }

  void add(const Evaluation& e);
  void add_base_calibration(const Calibration& c);

  int loaded() const { return static_cast<int>(entries_.size()); }
  const std::string& note() const { return note_; }  // what was found on disk

 private:
  void append(const std::string& line);
  // Reads a cache file's lines when its key matches: points (not already held) and the base
  // calibration; returns the points taken and counts unreadable lines. False: another key.
  bool read(const std::string& path, int& taken, int& bad, std::vector<std::string>* new_lines = nullptr);
  const SizingSpec& spec_;
  std::string key_, dir_, path_;
  std::map<std::pair<int, std::vector<double>>, std::string> entries_;  // exact point -> its JSON line
  std::optional<Calibration> calibration_;
  std::string note_;
};

}  // namespace zg::opt
