// Issue 2, "What it must show" item 7: `zgear solve` on bad input. Every bad model gives exit
// status 2 with a message naming the file and the key (or, for a file-level problem, the file
// and the problem), and writes no output (the fuzz test over mutated models: test_solve_fuzz.cpp). Also the help
// texts.
//
// The tests run the real executable (ZGEAR_EXE) through the shell under `timeout`, so a crash
// or a hang of zgear is a test failure, not a crash of the test binary.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "cli_runner.hpp"
#include "solve_runner.hpp"

namespace {

using zg::testing::TempDir;
using namespace zg::testing::bad_input;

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
