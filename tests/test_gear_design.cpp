// Issue 3, the gear design file: masses from volumes (test 6), the kinematic ratio, bad gear
// files (test 7), and the expansion into the generic engine: the shipped designs are accepted
// by `zgear solve`, the prototype's cell balances its forces, and shifts that are symmetries
// of the gear leave the forces unchanged.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "gear/gear_design.hpp"
#include "gear/regions_yaml.hpp"
#include "study/magnetostatic_study.hpp"

namespace fs = std::filesystem;
using namespace zg;

namespace {
constexpr double kPi = 3.14159265358979323846;
const std::string kDesigns = std::string(ZGEAR_SOURCE_DIR) + "/designs/";

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "zgear_gear_XXXXXX").string();
    if (!::mkdtemp(t.data())) throw std::runtime_error("mkdtemp failed");
    path = t;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
fs::path write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p;
}
std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto i = s.find(from);
  if (i == std::string::npos) throw std::logic_error("test setup: '" + from + "' not in the base design");
  return s.replace(i, from.size(), to);
}

struct CliRun {
  int code = -1;
  std::string out, err;
};
// The real executable under `timeout`, so that a crash or hang fails the test, not the binary.
CliRun zgear(const std::string& args, const fs::path& dir, int timeout_s = 120) {
  const fs::path so = dir / "stdout.txt", se = dir / "stderr.txt";
  const std::string cmd = "timeout -k 5 " + std::to_string(timeout_s) + " '" + std::string(ZGEAR_EXE) + "' " + args +
                          " >'" + so.string() + "' 2>'" + se.string() + "' </dev/null";
  const int st = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = slurp(so), r.err = slurp(se);
  return r;
}

double ring(double ri_mm, double ro_mm, double h_mm) { return kPi * (ro_mm * ro_mm - ri_mm * ri_mm) * h_mm * 1e-9; }

// A small design with every mass-bearing part, concentrators on both stacks, an inner tube,
// fins and inline materials; its masses are worked out by hand below.
const char* const kMassDesign = R"(model: tubular_gear
common_length_mm: 60
periods: 2
structural_mass_kg: 0.5
materials:
  ironish: {type: linear, mu_r: 500, density_kg_per_m3: 7000}
  alu: {type: linear, mu_r: 1, density_kg_per_m3: 2700}
stator:
  poles: 10
  magnet: N48H
  concentrator: {material: AISI1010, length_mm: 1.5}
  r_inner_mm: 30
  r_outer_mm: 35
  housing: {material: alu, r_outer_mm: 38, length_mm: 200, fins: {r_outer_mm: 42, fill_fraction: 0.25}}
input:
  teeth: 6
  tooth: {material: ironish, length_mm: 6, r_inner_mm: 24, r_outer_mm: 28}
  spacer: Ti6Al4V
  tube: {material: alu, thickness_mm: 0.6, side: inner, length_mm: 150}
fast:
  poles: 2
  magnet: N48H
  concentrator: {material: AISI1010, length_mm: 2}
  r_inner_mm: 8
  r_outer_mm: 22.5
  shaft: {material: Ti6Al4V, r_outer_mm: 8, length_mm: 180}
)";

double force(const study::MagnetostaticStudy& s, const std::string& body) {
  for (const auto& b : s.result().bodies)
    if (b.name == body) return b.fz;
  throw std::logic_error("no body " + body);
}

struct Forces {
  double stator, input, fast;
  int unknowns;
  double seconds;
};
Forces solve(const gear::GearDesign& d, gear::Scope scope, double input_shift, double fast_shift) {
  const auto t0 = std::chrono::steady_clock::now();
  study::StudyOptions o;
  o.force_check = false;
  study::MagnetostaticStudy s(gear::expand_gear(d, scope, input_shift, fast_shift), o);
  s.run();
  EXPECT_TRUE(s.result().newton.converged);
  EXPECT_TRUE(s.result().warnings.empty()) << s.result().warnings.front();
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return {force(s, "stator"), force(s, "input"), force(s, "fast"), s.result().unknowns, t};
}
void expect_same(const Forces& a, const Forces& b, double tol, const char* what) {
  const double big = std::max({std::abs(a.stator), std::abs(a.input), std::abs(a.fast)});
  EXPECT_NEAR(a.stator, b.stator, tol * big) << what;
  EXPECT_NEAR(a.input, b.input, tol * big) << what;
  EXPECT_NEAR(a.fast, b.fast, tol * std::abs(a.fast)) << what;
}
}  // namespace

// Issue 3 test 6: every stage's mass from ring volumes and densities, by hand.
TEST(GearDesign, MassesAreVolumesTimesDensities) {
  TempDir d;
  const auto g = gear::load_gear_design(write(d.path / "m.yaml", kMassDesign).string());
  const auto m = gear::gear_masses(g);
  // 2 periods x 10 stator poles of 6 mm: 20 magnets of 4.5 mm, 21 concentrators (both ends).
  const double stator = ring(30, 35, 20 * 4.5) * 7500 + ring(30, 35, 21 * 1.5) * 7870;
  const double housing = ring(35, 38, 200) * 2700 + 0.25 * ring(38, 42, 200) * 2700;
  // 12 teeth of 6 mm at a 10 mm pitch, 11 titanium spacers of 4 mm, a 0.6 mm tube inside them.
  const double input = ring(24, 28, 12 * 6) * 7000 + ring(24, 28, 11 * 4) * 4430 + ring(23.4, 24, 150) * 2700;
  // 4 fast magnets of 28 mm, 5 concentrators of 2 mm, a solid 16 mm shaft of 180 mm.
  const double fast = ring(8, 22.5, 4 * 28) * 7500 + ring(8, 22.5, 5 * 2) * 7870 + ring(0, 8, 180) * 4430;
  EXPECT_NEAR(m.stator, stator, 1e-12 * stator);
  EXPECT_NEAR(m.housing, housing, 1e-12 * housing);
  EXPECT_NEAR(m.input, input, 1e-12 * input);
  EXPECT_NEAR(m.fast, fast, 1e-12 * fast);
  EXPECT_EQ(m.structural, 0.5);
  EXPECT_NEAR(m.total, stator + housing + input + fast + 0.5, 1e-12 * m.total);
  // The magnets alone (the report's magnet block): the 20 stator and 4 fast magnets above.
  EXPECT_NEAR(m.stator_magnet_volume, ring(30, 35, 20 * 4.5), 1e-12 * m.stator_magnet_volume);
  EXPECT_NEAR(m.fast_magnet_volume, ring(8, 22.5, 4 * 28), 1e-12 * m.fast_magnet_volume);
  EXPECT_NEAR(m.stator_magnet_mass, ring(30, 35, 20 * 4.5) * 7500, 1e-12 * m.stator_magnet_mass);
  EXPECT_NEAR(m.fast_magnet_mass, ring(8, 22.5, 4 * 28) * 7500, 1e-12 * m.fast_magnet_mass);
  std::printf("masses: fast %.4f, input %.4f, stator %.4f, housing %.4f, total %.4f kg\n", m.fast, m.input, m.stator,
              m.housing, m.total);
}

// The prototype honours the published masses: m_a = 3.3 kg, total 9.3 kg (BRIEF §2).
TEST(GearDesign, PrototypeMassesAndEnvelope) {
  const auto g = gear::load_gear_design(kDesigns + "ztva-prototype.yaml");
  const auto m = gear::gear_masses(g);
  std::printf("prototype: fast %.4f, input %.4f, stator %.4f, housing %.4f, structural %.4f, total %.4f kg\n", m.fast,
              m.input, m.stator, m.housing, m.structural, m.total);
  EXPECT_NEAR(m.fast, 3.3, 0.005);
  EXPECT_NEAR(m.total, 9.3, 0.005);
  EXPECT_NEAR(2 * g.envelope_radius(), 82e-3, 1e-9);
  EXPECT_NEAR(g.housing_length, 493e-3, 1e-9);
  EXPECT_DOUBLE_EQ(gear::kinematic_ratio(g), 7.0);
  EXPECT_NEAR(g.tooth_pitch(), 14e-3, 1e-12);
  EXPECT_GT(g.stroke, 5e-3);
}

// n = N_s / (N_s - p_0), worked by hand for each count combination.
TEST(GearDesign, KinematicRatio) {
  EXPECT_DOUBLE_EQ(gear::kinematic_ratio(7, 12), 7.0);     // 7 teeth, 6 pole pairs: 7 / 1
  EXPECT_DOUBLE_EQ(gear::kinematic_ratio(4, 6), 4.0);      // 4 / (4 - 3)
  EXPECT_DOUBLE_EQ(gear::kinematic_ratio(11, 20), 11.0);   // 11 / (11 - 10)
  EXPECT_DOUBLE_EQ(gear::kinematic_ratio(10, 16), 5.0);    // 10 / (10 - 8): 2 fast pole pairs
  EXPECT_DOUBLE_EQ(gear::kinematic_ratio(5, 12), -5.0);    // 5 / (5 - 6): the fast stage runs backwards
  EXPECT_DOUBLE_EQ(gear::kinematic_ratio(gear::load_gear_design(kDesigns + "gear-n4-compact.yaml")), 4.0);
  EXPECT_DOUBLE_EQ(gear::kinematic_ratio(gear::load_gear_design(kDesigns + "gear-n11-high-ratio.yaml")), 11.0);
  // n is also lambda_f / lambda_s: the fast pole-pair pitch over the tooth pitch.
  const auto g = gear::load_gear_design(kDesigns + "ztva-prototype.yaml");
  EXPECT_NEAR(2 * g.fast_pole_pitch() / g.tooth_pitch(), gear::kinematic_ratio(g), 1e-12);
}

// The cell covers each stage's material exactly once per period, whatever the shifts; every
// expansion reads back through the regions loader (snapping slivers at the period ends).
TEST(GearDesign, CellExpansionConservesMaterialUnderShifts) {
  TempDir d;
  for (const char* name : {"ztva-prototype.yaml", "gear-n4-compact.yaml", "gear-n11-high-ratio.yaml"}) {
    const auto g = gear::load_gear_design(kDesigns + name);
    const auto base = gear::expand_gear(g, gear::Scope::Cell);
    const double P = base.boundary.z1 - base.boundary.z0;
    const double tiny = 1e-10;  // lands an edge a hair away from the period end
    for (double s : {0.0, 1e-3, 3.3e-3, g.L / 2 - tiny, -tiny, tiny, 0.0312345, -0.2})
      for (double f : {0.0, tiny, 0.0177, -g.L - 0.001}) {
        const auto m = gear::expand_gear(g, gear::Scope::Cell, s, f);
        ASSERT_EQ(m.bodies, (std::vector<std::string>{"stator", "input", "fast"}));
        double vol[3] = {0, 0, 0}, steel_in = 0;
        for (const auto& r : m.regions) {
          ASSERT_GE(r.z0, 0);
          ASSERT_LE(r.z1, P);
          const double v = kPi * (r.r1 * r.r1 - r.r0 * r.r0) * (r.z1 - r.z0);
          if (r.body == "fast" && r.has_magnetization) vol[0] += v;
          if (r.body == "stator" && r.has_magnetization) vol[1] += v;
          if (r.body == "input") steel_in += v;
        }
        // No two interfaces a hair apart (the mesher would chase a 1e-17 m sliver).
        std::vector<double> zs;
        for (const auto& r : m.regions) zs.push_back(r.z0), zs.push_back(r.z1);
        std::sort(zs.begin(), zs.end());
        for (size_t i = 1; i < zs.size(); ++i)
          if (zs[i] != zs[i - 1]) {
            ASSERT_GT(zs[i] - zs[i - 1], 1e-7) << name << " near z = " << zs[i];
          }
        const double per = P / g.L;  // 1, or 1/2 for an anti-periodic half cell
        const double c_f = g.fast.has_concentrator ? g.fast.concentrator_length : 0;
        const double c_s = g.stator.has_concentrator ? g.stator.concentrator_length : 0;
        EXPECT_NEAR(vol[0], per * kPi * (std::pow(g.fast.r_outer, 2) - std::pow(g.fast.r_inner, 2)) * (g.L - g.fast.poles * c_f), 1e-9 * vol[0]);
        EXPECT_NEAR(vol[1], per * kPi * (std::pow(g.stator.r_outer, 2) - std::pow(g.stator.r_inner, 2)) * (g.L - g.stator.poles * c_s), 1e-9 * vol[1]);
        EXPECT_NEAR(steel_in, per * kPi * (std::pow(g.tooth_r_outer, 2) - std::pow(g.tooth_r_inner, 2)) * g.teeth * g.tooth_length,
                    1e-6 * steel_in);  // snapping may move an edge by < 0.11 min_size
        const fs::path f_out = d.path / "x.yaml";
        std::ofstream out(f_out);
        gear::write_expanded_gear(out, g, m, "test");
        out.close();
        ASSERT_NO_THROW(model::load_regions_model(f_out.string())) << name << " shifts " << s << ", " << f;
      }
  }
}

// Issue 3 test 7: bad gear files give exit 2, name the key, and write nothing.
struct BadGear {
  std::string name, from, to, key, word;
};
class ExpandBadGear : public ::testing::TestWithParam<BadGear> {};
void PrintTo(const BadGear& c, std::ostream* os) { *os << c.name; }

TEST_P(ExpandBadGear, ExitsWith2NamingTheKeyAndWritesNothing) {
  const BadGear& c = GetParam();
  TempDir d;
  const std::string base = slurp(kDesigns + "ztva-prototype.yaml");
  const fs::path file = write(d.path / (c.name + ".yaml"), c.from.empty() ? base + c.to : replaced(base, c.from, c.to));
  const fs::path out = d.path / "out.yaml";
  const CliRun r = zgear("expand '" + file.string() + "' --out '" + out.string() + "'", d.path);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("zgear: error: " + file.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("key '" + c.key + "'"), std::string::npos) << "expected key " << c.key << ":\n" << r.err;
  EXPECT_NE(r.err.find(c.word), std::string::npos) << "expected '" << c.word << "':\n" << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(fs::exists(out));
  std::printf("%s\n", r.err.c_str());
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ExpandBadGear,
    ::testing::Values(
        BadGear{"OverlappingStages", "r_inner_mm: 23 ", "r_inner_mm: 21.5 ", "input.tooth.r_inner_mm", "overlap"},
        BadGear{"ZeroGap", "r_inner_mm: 28.5", "r_inner_mm: 26.85", "stator.r_inner_mm", "gap is 0"},
        BadGear{"TubeFillsTheGap", "thickness_mm: 0.5", "thickness_mm: 1.65", "input.tube.thickness_mm", "gap"},
        BadGear{"ToothLongerThanPitch", "length_mm: 9 ", "length_mm: 15 ", "input.tooth.length_mm", "pitch"},
        BadGear{"ConcentratorLongerThanPole", "length_mm: 1}", "length_mm: 8.5}", "stator.concentrator.length_mm", "pole pitch"},
        BadGear{"NoGearing", "poles: 2 ", "poles: 4 ", "fast.poles", "gearing"},
        BadGear{"TeethEqualStatorPolePairs", "teeth: 7 ", "teeth: 6 ", "input.teeth", "pole pairs"},
        BadGear{"OddStatorPoles", "poles: 12", "poles: 11", "stator.poles", "even"},
        BadGear{"UnknownGrade", "magnet: N48H\n  concentrator", "magnet: N99X\n  concentrator", "stator.magnet", "N99X"},
        BadGear{"ReversedTemperatureRange", "[15, 95]", "[95, 15]", "temperature_range_C", "reversed"},
        BadGear{"TemperatureRangeBelowAbsoluteZero", "[15, 95]", "[-300, 95]", "temperature_range_C", "absolute zero"},
        BadGear{"TemperatureAboveMagnetLimit", "[15, 95]", "[15, 150]", "temperature_range_C", "maximum working temperature"},
        BadGear{"UnknownKey", "poles: 12", "poles: 12\n  colour: red", "stator.colour", "unknown key"},
        BadGear{"LengthWithoutUnit", "r_inner_mm: 9.4\n", "r_inner: 9.4\n", "fast.r_inner", "unknown key"},
        BadGear{"NegativeRadius", "r_inner_mm: 9.4\n", "r_inner_mm: -9.4\n", "fast.r_inner_mm", ">= 0"},
        BadGear{"ShaftIntoTheMagnets", "r_outer_mm: 9.4\n", "r_outer_mm: 11\n", "fast.shaft.r_outer_mm", "overlaps"},
        BadGear{"StrokeBeyondHousing", "stroke_mm: 6", "stroke_mm: 9", "input.stroke_mm", "housing"},
        BadGear{"ConflictingPitch", "teeth: 7 ", "teeth: 7\n  tooth_pitch_mm: 15 ", "input.tooth_pitch_mm", "98"},
        BadGear{"ToothNotMagnetic", "material: AISI1010_laminated  # published: laminated", "material: Ti6Al4V #", "input.tooth.material", "soft magnetic"},
        BadGear{"MissingPeriods", "periods: 3", "", "periods", "missing"},
        BadGear{"WrongModel", "model: tubular_gear", "model: regions", "model", "tubular_gear"},
        BadGear{"ShortHousing", "length_mm: 493", "length_mm: 250", "stator.housing.length_mm", "stator stack"}),
    [](const ::testing::TestParamInfo<BadGear>& i) { return i.param.name; });

// Each shipped design expands, in both scopes, into a file `zgear solve` accepts as it is;
// the device solves use first-order elements to stay quick.
class ShippedDesign : public ::testing::TestWithParam<std::pair<std::string, std::string>> {};
TEST_P(ShippedDesign, ExpansionIsSolvedByZgearSolve) {
  const auto& [name, scope] = GetParam();
  TempDir d;
  const fs::path model = d.path / "regions.yaml", out = d.path / "out";
  CliRun r = zgear("expand '" + kDesigns + name + ".yaml' --scope " + scope + " --fast-shift 5 --out '" + model.string() + "'", d.path);
  ASSERT_EQ(r.code, 0) << r.err;
  r = zgear("solve '" + model.string() + "' --out '" + out.string() + "' --no-force-check" + (scope == "device" ? " --order 1" : ""),
            d.path, 300);
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(slurp(out / "result.json"));
  double sum = 0, big = 0;
  std::vector<std::string> names;
  for (const auto& [body, b] : j.at("bodies").items()) {
    names.push_back(body);
    const double f = b.at("force_z_N");
    sum += f, big = std::max(big, std::abs(f));
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"fast", "input", "stator"}));
  EXPECT_GT(big, 1.0);
  EXPECT_LT(std::abs(sum), 0.01 * big) << r.out;
  std::printf("%s %s: %s", name.c_str(), scope.c_str(), r.out.c_str());
}
INSTANTIATE_TEST_SUITE_P(Designs, ShippedDesign,
                         ::testing::Values(std::pair{"ztva-prototype", "cell"}, std::pair{"ztva-prototype", "device"},
                                           std::pair{"gear-n4-compact", "cell"}, std::pair{"gear-n4-compact", "device"},
                                           std::pair{"gear-n11-high-ratio", "cell"}, std::pair{"gear-n11-high-ratio", "device"}),
                         [](const auto& i) {
                           std::string s = i.param.first + "_" + i.param.second;
                           for (char& c : s) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return s;
                         });

// One draft cell solve of the prototype (fast stage 10 mm off its equilibrium): Newton
// converges and the three stages' forces sum to zero (Newton's third law across the gaps).
// Shifting the input by one tooth pitch, or every moving stage by one stator pole pair
// (equivalent to moving the stator: a different split of the regions at the period ends,
// hence a different mesh), must not change the forces.
TEST(GearDesign, PrototypeCellForcesBalanceAndRespectPeriodicity) {
  auto g = gear::load_gear_design(kDesigns + "ztva-prototype.yaml");
  g.mesh_quality = zg::gear::MeshPreset::Draft;
  const double x = 10e-3;
  const Forces a = solve(g, gear::Scope::Cell, 0, x);
  std::printf("prototype cell (draft, fast +10 mm): stator %.3f N, input %.3f N, fast %.3f N; %d unknowns, %.2f s\n",
              a.stator, a.input, a.fast, a.unknowns, a.seconds);
  const double big = std::max({std::abs(a.stator), std::abs(a.input), std::abs(a.fast)});
  EXPECT_GT(std::abs(a.fast), 10.0);
  EXPECT_LT(std::abs(a.stator + a.input + a.fast), 0.01 * big);

  const Forces b = solve(g, gear::Scope::Cell, g.tooth_pitch(), x);
  std::printf("input + one tooth pitch: stator %.3f N, input %.3f N, fast %.3f N\n", b.stator, b.input, b.fast);
  expect_same(a, b, 0.01, "input shifted by one tooth pitch");

  const double pair = 2 * g.stator_pole_pitch();
  const Forces c = solve(g, gear::Scope::Cell, -pair, x - pair);
  std::printf("input and fast - one stator pole pair: stator %.3f N, input %.3f N, fast %.3f N\n", c.stator, c.input, c.fast);
  expect_same(a, c, 0.01, "input and fast shifted by one stator pole pair");
}

// The anti-periodic half cell (n = 4: 4 teeth, 3 stator pole pairs) against the same gear
// described over twice the common length (8 teeth, 6 pole pairs: periodic, no half-cell
// symmetry used): four half cells in one doubled cell.
TEST(GearDesign, AntiPeriodicHalfCellMatchesPeriodicCell) {
  auto g = gear::load_gear_design(kDesigns + "gear-n4-compact.yaml");
  g.mesh_quality = zg::gear::MeshPreset::Draft;
  ASSERT_TRUE(g.antiperiodic_half_cell());
  gear::GearDesign g2 = g;
  g2.L *= 2, g2.teeth *= 2, g2.stator.poles *= 2, g2.fast.poles *= 2;
  ASSERT_FALSE(g2.antiperiodic_half_cell());
  const Forces h = solve(g, gear::Scope::Cell, 1e-3, 5e-3);
  Forces f = solve(g2, gear::Scope::Cell, 1e-3, 5e-3);
  std::printf("half cell x 4: %.3f / %.3f / %.3f N; periodic 2L cell: %.3f / %.3f / %.3f N\n", 4 * h.stator, 4 * h.input,
              4 * h.fast, f.stator, f.input, f.fast);
  f.stator /= 4, f.input /= 4, f.fast /= 4;
  expect_same(h, f, 0.01, "anti-periodic half cell vs periodic cell");
}

// The closed choices are enums, by name only at the edges: every name parses to the choice
// that prints as it (in the documented order, coarsest preset first), and any other name is
// refused with the choices named.
TEST(GearDesign, MeshPresetsAndScopesParseByNameAndRefuseOthers) {
  const std::vector<std::string> names{"coarse", "draft", "normal", "fine"};
  ASSERT_EQ(gear::mesh_presets(), names);
  for (size_t k = 0; k < names.size(); ++k) {
    EXPECT_EQ(static_cast<size_t>(gear::parse_mesh_preset(names[k])), k);
    EXPECT_EQ(gear::to_string(gear::parse_mesh_preset(names[k])), names[k]);
  }
  for (const char* bad : {"Draft", "", "medium"}) {
    try {
      gear::parse_mesh_preset(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("coarse, draft, normal or fine"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(gear::parse_scope("cell"), gear::Scope::Cell);
  EXPECT_EQ(gear::to_string(gear::parse_scope("device")), "device");
  EXPECT_THROW(gear::parse_scope("Device"), std::invalid_argument);
  // A design names its preset in YAML; the struct holds the enum.
  EXPECT_EQ(gear::load_gear_design(std::string(ZGEAR_SOURCE_DIR) + "/designs/ztva-prototype.yaml").mesh_quality,
            gear::MeshPreset::Draft);
}

// The analysis's local-k_a study meshes the inner gap finer than the preset (gear_analysis.cpp):
// inner_gap_layers sets that gap's element size to its width over the layers and leaves the
// outer gap at the preset's gap_layers.
TEST(GearDesign, InnerGapLayersRefineTheInnerGapOnly) {
  gear::GearDesign d = gear::load_gear_design(kDesigns + "ztva-prototype.yaml");
  auto gap = [](const model::RegionsModel& m, const std::string& name) {
    const auto it = std::find_if(m.regions.begin(), m.regions.end(), [&](const auto& g) { return g.name == name; });
    EXPECT_NE(it, m.regions.end()) << name;
    return *it;
  };
  const auto base = gear::expand_gear(d, gear::Scope::Cell);
  d.inner_gap_layers = 6;
  const auto fine = gear::expand_gear(d, gear::Scope::Cell);
  const int preset = gear::gap_layers(d.mesh_quality);
  for (const auto* m : {&base, &fine}) {
    const auto outer = gap(*m, "gap_outer");
    EXPECT_NEAR(outer.mesh_size, (outer.r1 - outer.r0) / preset, 1e-12);
  }
  const auto inner0 = gap(base, "gap_inner"), inner1 = gap(fine, "gap_inner");
  EXPECT_NEAR(inner0.mesh_size, (inner0.r1 - inner0.r0) / preset, 1e-12);
  EXPECT_NEAR(inner1.mesh_size, (inner1.r1 - inner1.r0) / 6, 1e-12);
  EXPECT_EQ(inner1.r0, inner0.r0);
  EXPECT_EQ(inner1.r1, inner0.r1);
}
