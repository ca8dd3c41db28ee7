// Issue 2, "What it must show" item 7: `zgear solve` on bad input. Every bad model gives exit
// status 2 with a message naming the file and the key (or, for a file-level problem, the file
// and the problem), and writes no output. A fuzz test feeds randomly mutated versions of the
// shipped two-rings example: every run must end normally (status 0, 1 or 2) — no signal, no
// hang — with the outputs complete on success and absent on failure. Also the help texts.
//
// The tests run the real executable (ZGEAR_EXE) through the shell under `timeout`, so a crash
// or a hang of zgear is a test failure, not a crash of the test binary.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "zgear_bad_input_XXXXXX").string();
    const char* p = ::mkdtemp(t.data());
    if (!p) throw std::runtime_error("mkdtemp failed");
    path = p;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

void write_file(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Single-quoted for the shell (our temporary paths never contain a quote, but be safe).
std::string quote(const std::string& s) {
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
SolveRun run_zgear(const std::string& args, const fs::path& log_dir, int timeout_s = 60) {
  const fs::path so = log_dir / "stdout.txt", se = log_dir / "stderr.txt";
  const std::string cmd = "timeout -k 5 " + std::to_string(timeout_s) + " " + quote(ZGEAR_EXE) + " " + args +
                          " >" + quote(so.string()) + " 2>" + quote(se.string()) + " </dev/null";
  const int status = std::system(cmd.c_str());
  SolveRun r;
  r.out = read_file(so);
  r.err = read_file(se);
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

SolveRun run_solve(const fs::path& model, const fs::path& out, const fs::path& log_dir, int timeout_s = 60) {
  return run_zgear("solve " + quote(model.string()) + " --out " + quote(out.string()), log_dir, timeout_s);
}

// Regular files under `dir` (recursively); empty when `dir` does not exist.
std::vector<std::string> files_under(const fs::path& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return files;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    if (!it->is_directory()) files.push_back(fs::relative(it->path(), dir).string());
  return files;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// ---------------------------------------------------------------------------------------
// Bad models, one per case. A small valid model is assembled from parts so each case
// changes one thing.

const char* const kMaterials =
    "materials:\n"
    "  n48h: {type: magnet, Br_T: 1.39, mu_rec: 1.05}\n"
    "  iron: {type: linear, mu_r: 1000}\n";
const char* const kRegions =
    "regions:\n"
    "  - {name: ringA, body: A, material: n48h, magnetization: +z, r: [10, 20], z: [0, 10]}\n"
    "  - {name: ringB, body: B, material: n48h, magnetization: -z, r: [10, 20], z: [12, 22]}\n";
const char* const kBoundary = "boundary: {type: open, radius: 150}\n";
const char* const kMesh = "mesh: {size: 2.0, min_size: 0.2}\n";

std::string model(const std::string& materials = kMaterials, const std::string& regions = kRegions,
                  const std::string& boundary = kBoundary, const std::string& mesh = kMesh) {
  return "model: regions\n" + materials + regions + boundary + mesh;
}

struct BadCase {
  std::string name;
  std::string yaml;                                         // empty: no model file at all
  std::vector<std::pair<std::string, std::string>> extra;   // other files next to the model
  std::string key;                                          // the key the message must name ("" = file level)
  std::vector<std::string> words;                           // further words the message must contain
};

std::vector<BadCase> bad_cases() {
  const std::string M = kMaterials;
  const std::string ringA = "  - {name: ringA, body: A, material: n48h, magnetization: +z, r: [10, 20], z: [0, 10]}\n";
  std::vector<BadCase> c;
  c.push_back({"MissingFile", "", {}, "", {"not found"}});
  c.push_back({"YamlSyntaxError",
               "model: regions\nmaterials: {n48h: {type: magnet, Br_T: 1.39\nregions: [\n", {}, "",
               {"syntax error", "line"}});
  c.push_back({"UnknownTopLevelKey", model() + "colour: red\n", {}, "colour", {"unknown key"}});
  c.push_back({"UnknownKeyInRegion",
               model(M, "regions:\n  - {name: ringA, body: A, material: n48h, magnetization: +z, r: [10, 20], "
                        "z: [0, 10], colour: red}\n"),
               {}, "regions[0].colour", {"unknown key"}});
  c.push_back({"UnknownKeyInMaterial", model(M + "  glass: {type: linear, mu_r: 1, colour: red}\n"), {},
               "materials.glass.colour", {"unknown key"}});
  c.push_back({"UnknownMaterial",
               model(M, "regions:\n  - {name: ringA, body: A, material: unobtainium, magnetization: +z, "
                        "r: [10, 20], z: [0, 10]}\n"),
               {}, "regions[0].material", {"unobtainium"}});
  c.push_back({"NegativeMeshSize", model(M, kRegions, kBoundary, "mesh: {size: -2.0}\n"), {}, "mesh.size", {"> 0"}});
  c.push_back({"ZeroMeshSize", model(M, kRegions, kBoundary, "mesh: {size: 0}\n"), {}, "mesh.size", {"> 0"}});
  c.push_back({"ReversedRadialInterval",
               model(M, "regions:\n  - {name: ringA, body: A, material: n48h, magnetization: +z, r: [20, 10], "
                        "z: [0, 10]}\n"),
               {}, "regions[0].r", {}});
  c.push_back({"ZeroHeightRegion",
               model(M, "regions:\n  - {name: ringA, body: A, material: n48h, magnetization: +z, r: [10, 20], "
                        "z: [5, 5]}\n"),
               {}, "regions[0].z", {}});
  c.push_back({"OverlappingRegions",
               model(M, "regions:\n" + ringA +
                            "  - {name: ringB, body: B, material: n48h, magnetization: -z, r: [15, 25], "
                            "z: [5, 15]}\n"),
               {}, "regions[1]", {"overlap", "ringA", "ringB"}});
  c.push_back({"RegionOutsideOpenBoundary", model(M, kRegions, "boundary: {type: open, radius: 15}\n"), {},
               "regions[0]", {"outside"}});
  c.push_back({"RegionBeyondPeriodicRmax",
               model(M, "regions:\n" + ringA, "boundary: {type: periodic, z: [0, 20], r_max: 15}\n"), {},
               "regions[0].r", {"r_max"}});
  c.push_back({"MagnetWithoutBr",
               model("materials:\n  n48h: {type: magnet, mu_rec: 1.05}\n", "regions:\n" + ringA), {},
               "materials.n48h.Br_T", {}});
  c.push_back({"KneeBeyondHcj",
               model("materials:\n  n48h: {type: magnet, Br_T: 1.39, Hcj_kA_per_m: 1353, knee_fraction_of_Hcj: 1.2}\n",
                     "regions:\n" + ringA),
               {}, "materials.n48h.knee_fraction_of_Hcj", {"0.5 .. 1"}});
  c.push_back({"MagnetWithoutMagnetization",
               model(M, "regions:\n  - {name: ringA, body: A, material: n48h, r: [10, 20], z: [0, 10]}\n"), {},
               "regions[0].magnetization", {}});
  c.push_back({"BHTableNotMonotone",
               model(M + "  steel: {type: bh_table, file: bad-bh.csv}\n",
                     "regions:\n" + ringA + "  - {name: core, body: C, material: steel, r: [0, 5], z: [0, 10]}\n"),
               {{"bad-bh.csv", "B_T,H_A_per_m\n0,0\n1.0,100\n0.8,200\n1.5,5000\n"}},
               "materials.steel.file",
               {"increasing"}});
  c.push_back({"BHFileMissing",
               model(M + "  steel: {type: bh_table, file: no-such-table.csv}\n",
                     "regions:\n" + ringA + "  - {name: core, body: C, material: steel, r: [0, 5], z: [0, 10]}\n"),
               {}, "materials.steel.file", {"no-such-table.csv"}});
  c.push_back({"PeriodicBoundaryCutsRegion",
               model(M, "regions:\n" + ringA, "boundary: {type: periodic, z: [5, 25], r_max: 60}\n"), {},
               "regions[0].z", {"periodic"}});
  c.push_back({"UnknownBoundaryType", model(M, kRegions, "boundary: {type: spherical, radius: 150}\n"), {},
               "boundary.type", {"spherical"}});
  c.push_back({"NonNumericValue",
               model(M, "regions:\n  - {name: ringA, body: A, material: n48h, magnetization: +z, r: [10, twenty], "
                        "z: [0, 10]}\n"),
               {}, "regions[0].r[1]", {"twenty"}});
  c.push_back({"TopLevelIsAList", "- model: regions\n- materials: {}\n", {}, "", {"map"}});
  c.push_back({"MeshOrder3", model(M, kRegions, kBoundary, "mesh: {size: 2.0, order: 3}\n"), {}, "mesh.order", {}});
  // Issue 10: two regions of one name were accepted (forces and messages name regions).
  c.push_back({"DuplicateRegionName",
               model(M, "regions:\n" + ringA +
                            "  - {name: ringA, body: B, material: n48h, magnetization: -z, r: [10, 20], "
                            "z: [12, 22]}\n"),
               {}, "regions", {"duplicate region name 'ringA'"}});
  c.push_back({"NonMagnetWithMagnetization",
               model(M, "regions:\n" + ringA +
                            "  - {name: core, body: C, material: iron, magnetization: +z, r: [0, 5], z: [0, 10]}\n"),
               {}, "regions[1].magnetization", {"magnet"}});
  return c;
}

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class SolveBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(SolveBadInput, ExitsWith2NamesFileAndKeyAndWritesNothing) {
  const BadCase& c = GetParam();
  TempDir d;
  const fs::path file = d.path / "model" / (c.name + ".yaml");
  fs::create_directories(file.parent_path());
  if (!c.yaml.empty()) write_file(file, c.yaml);
  for (const auto& [name, text] : c.extra) write_file(file.parent_path() / name, text);
  const fs::path out = d.path / "out";
  const SolveRun r = run_solve(file, out, d.path);
  ASSERT_TRUE(r.problem.empty()) << c.name << ": " << r.describe();
  EXPECT_EQ(r.code, 2) << c.name << ": " << r.describe();
  EXPECT_NE(r.err.find("zgear: error: "), std::string::npos) << r.describe();
  EXPECT_NE(r.err.find(file.string()), std::string::npos) << "the message must name the file\n" << r.describe();
  if (!c.key.empty()) {
    EXPECT_NE(r.err.find("key '" + c.key + "'"), std::string::npos)
        << "the message must name the key '" << c.key << "'\n" << r.describe();
  }
  for (const auto& w : c.words) EXPECT_NE(r.err.find(w), std::string::npos) << "expected '" << w << "'\n" << r.describe();
  EXPECT_TRUE(files_under(out).empty()) << "output written for bad input: " << join(files_under(out));
  EXPECT_FALSE(fs::exists(out)) << "the output directory was created for bad input";
}

INSTANTIATE_TEST_SUITE_P(Cases, SolveBadInput, ::testing::ValuesIn(bad_cases()),
                         [](const ::testing::TestParamInfo<BadCase>& i) { return i.param.name; });

// ---------------------------------------------------------------------------------------
// Bad input that was found to slip through, crash or hang (see the notes beside each case).
// Each must be refused up front — exit 2 naming the file (and a key) — so the timeout is
// short: a refusal takes well under a second.

struct GuardCase {
  std::string name, yaml, key_prefix;  // the message must contain "key '" + key_prefix
};

std::vector<GuardCase> guard_cases() {
  const std::string M = kMaterials;
  const std::string ringA = "  - {name: ringA, body: A, material: n48h, magnetization: +z, r: [10, 20], z: [0, 10]}\n";
  std::vector<GuardCase> c;
  // yaml-cpp keeps both entries of a duplicated key and operator[] returns the first: the
  // second is silently ignored (exit 0).
  c.push_back({"DuplicateTopLevelKey", model() + "boundary: {type: open, radius: 100}\n", "boundary"});
  c.push_back({"DuplicateKeyInRegion",
               model(M, "regions:\n  - {name: ringA, body: A, material: n48h, magnetization: +z, r: [10, 20], "
                        "z: [0, 10], r: [30, 40]}\n"),
               "regions[0].r"});
  c.push_back({"DuplicateMaterialName", model(M + "  n48h: {type: linear, mu_r: 1}\n"), "materials.n48h"});
  // A key that is not a scalar: kv.first.as<std::string>() throws YAML::BadConversion (exit 1,
  // "yaml-cpp: error at line 4, column 5: bad conversion", no file, no key).
  c.push_back({"NonScalarMaterialName", model(M + "  ? [a, b]\n  : {type: linear, mu_r: 2}\n"), "materials"});
  // Sizes the mesher cannot honour: CGAL refinement runs for ever (or exhausts memory).
  c.push_back({"TinyMeshSize", model(M, kRegions, kBoundary, "mesh: {size: 1e-300, min_size: 1e-300}\n"), "mesh."});
  c.push_back({"TinyGrading", model(M, kRegions, kBoundary, "mesh: {grading: 1e-300}\n"), "mesh.grading"});
  c.push_back({"HugeOpenRadius", model(M, kRegions, "boundary: {type: open, radius: 1e300}\n"), "boundary.radius"});
  c.push_back({"SliverRegion",
               model(M, "regions:\n  - {name: ringA, body: A, material: n48h, magnetization: +z, "
                        "r: [10, 10.000000001], z: [0, 10]}\n"),
               "regions[0]"});
  c.push_back({"SliverGapBetweenRegions",
               model(M, "regions:\n" + ringA +
                            "  - {name: ringB, body: B, material: n48h, magnetization: -z, r: [20.000000001, 30], "
                            "z: [0, 10]}\n"),
               "regions["});
  c.push_back({"SliverGapToAxis",
               model(M, "regions:\n  - {name: ringA, body: A, material: n48h, magnetization: +z, "
                        "r: [0.000000001, 20], z: [0, 10]}\n"),
               "regions[0]"});
  // Coordinates so large that the mesher's arithmetic overflows: GMP raises SIGFPE on an
  // infinite coordinate (mpq_set_d) inside CGAL's exact predicates.
  c.push_back({"HugeCoordinates",
               model(M, "regions:\n  - {name: ringA, body: A, material: n48h, magnetization: +z, r: [10, 1e200], "
                        "z: [0, 10]}\n",
                     "boundary: {type: open, radius: 1e300}\n"),
               ""});
  return c;
}

void PrintTo(const GuardCase& c, std::ostream* os) { *os << c.name; }

class SolveInputGuards : public ::testing::TestWithParam<GuardCase> {};

TEST_P(SolveInputGuards, RefusedUpFront) {
  const GuardCase& c = GetParam();
  TempDir d;
  const fs::path file = d.path / (c.name + ".yaml"), out = d.path / "out";
  write_file(file, c.yaml);
  const SolveRun r = run_solve(file, out, d.path, 10);
  ASSERT_TRUE(r.problem.empty()) << c.name << ": " << r.describe() << "\n--- input ---\n" << c.yaml;
  ASSERT_EQ(r.code, 2) << c.name << ": " << r.describe() << "\n--- input ---\n" << c.yaml;
  EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("key '" + c.key_prefix), std::string::npos)
      << "expected a key starting '" << c.key_prefix << "'\n" << r.err;
  EXPECT_TRUE(files_under(out).empty()) << join(files_under(out));
}

INSTANTIATE_TEST_SUITE_P(Cases, SolveInputGuards, ::testing::ValuesIn(guard_cases()),
                         [](const ::testing::TestParamInfo<GuardCase>& i) { return i.param.name; });

// A directory given as the model: libstdc++ throws std::ios_base::failure ("basic_filebuf::
// underflow error reading the file: Is a directory") out of YAML::LoadFile: exit 1, no file name.
TEST(SolveInputGuardsFile, ModelPathIsADirectory) {
  TempDir d;
  const fs::path file = d.path / "model.yaml", out = d.path / "out";
  fs::create_directories(file);
  const SolveRun r = run_solve(file, out, d.path, 10);
  ASSERT_TRUE(r.problem.empty()) << r.describe();
  ASSERT_EQ(r.code, 2) << r.describe();
  EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
  EXPECT_TRUE(files_under(out).empty());
}

// ---------------------------------------------------------------------------------------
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
  const std::string text = read_file(fs::path(ZGEAR_SOURCE_DIR) / "designs/examples/two-rings.yaml");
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

// ---------------------------------------------------------------------------------------
// Help and usage.

TEST(SolveCli, HelpTextsExitZeroAndShowUsage) {
  TempDir d;
  struct H {
    const char* args;
    const char* must_contain;
  };
  for (const H& h : {H{"--help", "solve"}, H{"solve --help", "--out"}, H{"tva --help", "--absorber"}}) {
    const SolveRun r = run_zgear(h.args, d.path, 60);
    ASSERT_TRUE(r.problem.empty()) << h.args << ": " << r.describe();
    EXPECT_EQ(r.code, 0) << h.args << ": " << r.describe();
    const std::string all = r.out + r.err;
    EXPECT_NE(all.find("Usage"), std::string::npos) << h.args << ": " << all;
    EXPECT_NE(all.find(h.must_contain), std::string::npos) << h.args << ": " << all;
  }
}

TEST(SolveCli, UnknownSubcommandAndMissingArgumentsFail) {
  TempDir d;
  const std::string out = quote((d.path / "x").string());
  for (const std::string& args : {std::string("frobnicate"), std::string(""), std::string("solve"), "solve --out " + out}) {
    const SolveRun r = run_zgear(args, d.path, 60);
    ASSERT_TRUE(r.problem.empty()) << "'" << args << "': " << r.describe();
    EXPECT_NE(r.code, 0) << "'" << args << "': " << r.describe();
    EXPECT_FALSE((r.out + r.err).empty()) << "'" << args << "': no message";
  }
  EXPECT_FALSE(fs::exists(d.path / "x"));
}

}  // namespace
