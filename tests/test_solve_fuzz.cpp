// Issue 2, "What it must show" item 7, continued: a fuzz test feeds randomly mutated versions of
// the shipped two-rings example to `zgear solve`: every run must end normally (status 0, 1 or
// 2) — no signal, no hang — with the outputs complete on success and absent on failure. The
// runs go through the shell under `timeout` (solve_runner.hpp), so a crash or a hang of zgear
// is a test failure, not a crash of the test binary.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <random>
#include <sstream>
#include <string>

#include "cli_runner.hpp"
#include "solve_runner.hpp"

namespace {

using zg::testing::TempDir;
using namespace zg::testing::bad_input;

// Fuzz: mutated versions of the shipped example. Deterministic: std::mt19937's output is
// fixed by the standard and we map it to ranges ourselves (the distributions are not).

class Mutator {
 public:
  explicit Mutator(uint32_t seed) : rng_(seed) {}

  std::string mutate(const std::string& base) {
    std::string t = base;
    const int n = 1 + pick(2);
    for (int k = 0; (k < n || t == base) && k < 50; ++k) t = mutate_once(t);
    return t;
  }

 private:
  size_t pick(size_t n) { return n == 0 ? 0 : static_cast<size_t>(rng_() % n); }

  static std::vector<std::string> lines_of(const std::string& t) {
    std::vector<std::string> v;
    std::stringstream s(t);
    for (std::string l; std::getline(s, l);) v.push_back(l);
    return v;
  }
  static std::string unlines(const std::vector<std::string>& v) {
    std::string t;
    for (const auto& l : v) t += l + "\n";
    return t;
  }
  // [begin, end) of every numeric literal that is not part of a name (aisi1010, n48h).
  static std::vector<std::pair<size_t, size_t>> numbers_of(const std::string& t) {
    std::vector<std::pair<size_t, size_t>> v;
    auto is_digit = [](char c) { return c >= '0' && c <= '9'; };
    auto is_word = [&](char c) { return is_digit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == '.'; };
    for (size_t i = 0; i < t.size();) {
      size_t j = i;
      if ((t[j] == '-' || t[j] == '+') && j + 1 < t.size() && is_digit(t[j + 1])) ++j;
      if (!is_digit(t[j]) || (i > 0 && is_word(t[i - 1]))) {
        ++i;
        continue;
      }
      while (j < t.size() && (is_digit(t[j]) || t[j] == '.' ||
                              ((t[j] == 'e' || t[j] == 'E') && j + 1 < t.size() &&
                               (is_digit(t[j + 1]) || t[j + 1] == '-' || t[j + 1] == '+')) ||
                              ((t[j] == '-' || t[j] == '+') && (t[j - 1] == 'e' || t[j - 1] == 'E'))))
        ++j;
      if (j < t.size() && is_word(t[j])) {  // part of a name after all
        i = j;
        continue;
      }
      v.push_back({i, j});
      i = j;
    }
    return v;
  }
  std::string replace_number(const std::string& t, const std::string& with) {
    const auto nums = numbers_of(t);
    if (nums.empty()) return t + with + "\n";
    const auto [a, b] = nums[pick(nums.size())];
    return t.substr(0, a) + with + t.substr(b);
  }

  std::string mutate_once(const std::string& t) {
    static const char* const kGarbage[] = {"abc", "", "[", "}", "-", "1e", "0x", "~", "null", "?", "1.2.3", "{}", "[1, 2]", "'", "*x"};
    static const char* const kExtreme[] = {"1e300", "-1e300", "1e-300", "-1e-300", ".nan", ".inf", "-.inf",
                                           "0", "-0", "1e308", "4.9e-324", "-1", "1e9", "1e-9"};
    auto lines = lines_of(t);
    switch (pick(8)) {
      case 0:  // delete a line
        if (!lines.empty()) lines.erase(lines.begin() + static_cast<long>(pick(lines.size())));
        return unlines(lines);
      case 1:  // a number becomes garbage
        return replace_number(t, kGarbage[pick(sizeof kGarbage / sizeof *kGarbage)]);
      case 2:  // truncate
        return t.substr(0, pick(t.size()));
      case 3: {  // duplicate a line (duplicate keys, duplicate regions)
        if (lines.empty()) return t + "model: regions\n";
        const size_t i = pick(lines.size());
        lines.insert(lines.begin() + static_cast<long>(i) + 1, lines[i]);
        return unlines(lines);
      }
      case 4:  // huge, tiny, non-finite numbers
        return replace_number(t, kExtreme[pick(sizeof kExtreme / sizeof *kExtreme)]);
      case 5: {  // negate a number (negative radii, sizes, ...)
        const auto nums = numbers_of(t);
        if (nums.empty()) return t;
        const auto [a, b] = nums[pick(nums.size())];
        const std::string v = t.substr(a, b - a);
        return t.substr(0, a) + (v[0] == '-' ? v.substr(1) : "-" + v) + t.substr(b);
      }
      case 6: {  // swap two numbers
        const auto nums = numbers_of(t);
        if (nums.size() < 2) return t;
        auto x = nums[pick(nums.size())], y = nums[pick(nums.size())];
        if (x.first > y.first) std::swap(x, y);
        if (x == y) return t;
        return t.substr(0, x.first) + t.substr(y.first, y.second - y.first) + t.substr(x.second, y.first - x.second) +
               t.substr(x.first, x.second - x.first) + t.substr(y.second);
      }
      default: {  // a stray character
        static const char kChars[] = "{}[]:,-&*!|>'\"%@`\t#";
        const size_t at = pick(t.size() + 1);
        return t.substr(0, at) + kChars[pick(sizeof kChars - 1)] + t.substr(at);
      }
    }
  }

  std::mt19937 rng_;
};

// The example without its comments, so that mutations land in the data.
std::string two_rings_without_comments() {
  const std::string text = zg::testing::slurp(fs::path(ZGEAR_SOURCE_DIR) / "designs/examples/two-rings.yaml");
  std::stringstream in(text);
  std::string out;
  for (std::string l; std::getline(in, l);) {
    const size_t h = l.find('#');
    if (h != std::string::npos) l.erase(h);
    while (!l.empty() && l.back() == ' ') l.pop_back();
    if (!l.empty()) out += l + "\n";
  }
  return out;
}

void expect_outcome_consistent(const SolveRun& r, const fs::path& out, const std::string& what) {
  if (r.code == 0) {
    for (const char* f : {"result.json", "field.vtu", "field.png"})
      EXPECT_TRUE(fs::exists(out / f)) << what << ": exit 0 but no " << f << "\n" << r.describe();
  } else {
    EXPECT_TRUE(r.code == 1 || r.code == 2) << what << ": unexpected " << r.describe();
    EXPECT_FALSE(fs::exists(out / "result.json")) << what << ": failed but wrote result.json\n" << r.describe();
    EXPECT_TRUE(files_under(out).empty())
        << what << ": failed but left partial output: " << join(files_under(out)) << "\n" << r.describe();
    EXPECT_NE(r.err.find("zgear: "), std::string::npos) << what << ": failed without a message\n" << r.describe();
  }
}

TEST(SolveFuzz, MutatedTwoRingsNeverCrashOrHang) {
  const std::string base = two_rings_without_comments();
  ASSERT_NE(base.find("regions"), std::string::npos) << "could not read the example";
  TempDir d;
  {  // the unmutated model solves (so the harness itself is sound)
    const fs::path dir = d.path / "base", file = dir / "two-rings.yaml", out = dir / "out";
    write_file(file, base);
    const SolveRun r = run_solve(file, out, dir);
    ASSERT_TRUE(r.problem.empty() && r.code == 0) << r.describe();
    expect_outcome_consistent(r, out, "unmutated");
  }
  // ZGEAR_FUZZ_SEED explores other mutants by hand; ZGEAR_FUZZ_VERBOSE prints each outcome.
  const char* seed_env = std::getenv("ZGEAR_FUZZ_SEED");
  const bool verbose = std::getenv("ZGEAR_FUZZ_VERBOSE") != nullptr;
  Mutator mut(seed_env ? static_cast<uint32_t>(std::strtoul(seed_env, nullptr, 10)) : 20240611u);
  constexpr int kMutants = 40;
  int by_status[3] = {0, 0, 0};
  for (int i = 0; i < kMutants; ++i) {
    const std::string text = mut.mutate(base);
    const fs::path dir = d.path / ("m" + std::to_string(i)), file = dir / "two-rings.yaml", out = dir / "out";
    write_file(file, text);
    const SolveRun r = run_solve(file, out, dir);
    const std::string what = "mutant " + std::to_string(i) + "\n--- input ---\n" + text + "--- end of input ---";
    if (!r.problem.empty()) {
      ADD_FAILURE() << what << "\n" << r.describe();
      continue;
    }
    if (r.code >= 0 && r.code <= 2) ++by_status[r.code];
    if (verbose) {
      std::string msg = r.err.substr(r.err.rfind("zgear: ") == std::string::npos ? r.err.size() : r.err.rfind("zgear: "));
      std::cout << "[ mutant " << i << " ] status " << r.code << ": " << (r.code == 0 ? r.out.substr(0, r.out.find('\n')) : msg)
                << "\n" << text << "\n";
    }
    expect_outcome_consistent(r, out, what);
  }
  std::cout << "[ fuzz     ] " << kMutants << " mutants: " << by_status[0] << " solved, " << by_status[1]
            << " failed (status 1), " << by_status[2] << " refused (status 2)\n";
}

}  // namespace
