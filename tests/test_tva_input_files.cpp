// Issue 4, test 6: bad host or absorber files give a clear zg::InputError naming the file and the
// key; good files read the same from YAML and JSON, and written parameters read back unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/input_error.hpp"
#include "tva/host.hpp"
#include "tva/ztva_parameters.hpp"

using namespace zg::tva;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "zgear_tva_files_XXXXXX").string();
    path = ::mkdtemp(t.data());
  }
  ~TempDir() { fs::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return (path / name).string();
  }
};

const char* const kGoodAbsorber =
    "n: 7\nk_a_N_per_mm: 45\nm_a_kg: 3.3\nzeta: 0.18\nstructural_mass_kg: 6\n";

// Expects read() to throw an InputError whose key is `key` and whose message names file and key.
template <class Read>
void expect_input_error(Read read, const std::string& file, const std::string& key) {
  try {
    read(file);
    FAIL() << "no error for key " << key;
  } catch (const zg::InputError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_EQ(e.file(), file);
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'" + key + "'"), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(TvaInputFiles, BadAbsorberFiles) {
  TempDir d;
  auto read = [](const std::string& f) { return read_ztva_parameters(f); };
  expect_input_error(read, d.write("neg_mass.yaml", "n: 7\nk_a_N_per_mm: 45\nm_a_kg: -3.3\nzeta: 0.18\n"), "m_a_kg");
  expect_input_error(read, d.write("no_n.yaml", "k_a_N_per_mm: 45\nm_a_kg: 3.3\nzeta: 0.18\n"), "n");
  expect_input_error(read, d.write("zeta1.yaml", "n: 7\nk_a_N_per_mm: 45\nm_a_kg: 3.3\nzeta: 1.0\n"), "zeta");
  expect_input_error(read, d.write("zeta_neg.yaml", "n: 7\nk_a_N_per_mm: 45\nm_a_kg: 3.3\nzeta: -0.1\n"), "zeta");
  expect_input_error(read, d.write("no_damping.yaml", "n: 7\nk_a_N_per_mm: 45\nm_a_kg: 3.3\n"), "zeta");
  expect_input_error(read, d.write("n_small.yaml", "n: 0.5\nk_a_N_per_mm: 45\nm_a_kg: 3.3\nzeta: 0.1\n"), "n");
  expect_input_error(read, d.write("text.yaml", "n: seven\nk_a_N_per_mm: 45\nm_a_kg: 3.3\nzeta: 0.1\n"), "n");
  expect_input_error(read, d.write("nan.yaml", "n: .nan\nk_a_N_per_mm: 45\nm_a_kg: 3.3\nzeta: 0.1\n"), "n");
  expect_input_error(read, d.write("typo.yaml", std::string(kGoodAbsorber) + "m_a_kgs: 3\n"), "m_a_kgs");
  expect_input_error(read, d.write("list.yaml", std::string(kGoodAbsorber) + "friction_N: [1, 2]\n"), "friction_N");
  expect_input_error(read, d.write("friction.yaml", std::string(kGoodAbsorber) + "friction_N: -5\n"), "friction_N");
  expect_input_error(read, d.write("total.yaml", std::string(kGoodAbsorber) + "total_mass_kg: 12\n"), "total_mass_kg");
  expect_input_error(read, d.write("c_a.yaml", std::string(kGoodAbsorber) + "c_a_N_s_per_m: 1000\n"), "c_a_N_s_per_m");
  expect_input_error(read, d.write("stroke.yaml", std::string(kGoodAbsorber) + "envelope:\n  length_mm: 0\n"),
                     "envelope.length_mm");
  expect_input_error(read, d.write("json_string.json", R"({"n": "7", "k_a_N_per_mm": 45, "m_a_kg": 3.3, "zeta": 0.1})"), "n");
  expect_input_error(read, d.write("json_neg.json", R"({"n": 7, "k_a_N_per_mm": -45, "m_a_kg": 3.3, "zeta": 0.1})"),
                     "k_a_N_per_mm");
  // Whole-file problems have no key but still name the file.
  for (const std::string& f : {d.write("syntax.yaml", "n: [7\n"), d.write("syntax.json", "{\"n\": 7,"),
                               d.write("scalar.yaml", "7\n"), d.write("wrong.txt", "n: 7\n"),
                               (d.path / "missing.yaml").string()}) {
    try {
      read_ztva_parameters(f);
      FAIL() << f;
    } catch (const zg::InputError& e) {
      EXPECT_EQ(e.file(), f);
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos);
    }
  }
}

TEST(TvaInputFiles, BadHostFiles) {
  TempDir d;
  auto read = [](const std::string& f) { return read_host(f); };
  expect_input_error(read, d.write("neg.yaml", "m_kg: -5000\nk_N_per_m: 4.8e7\nzeta: 0.01\n"), "m_kg");
  expect_input_error(read, d.write("k0.yaml", "m_kg: 5000\nk_N_per_m: 0\nzeta: 0.01\n"), "k_N_per_m");
  expect_input_error(read, d.write("zeta.yaml", "m_kg: 5000\nk_N_per_m: 4.8e7\nzeta: 1\n"), "zeta");
  expect_input_error(read, d.write("nozeta.yaml", "m_kg: 5000\nk_N_per_m: 4.8e7\n"), "zeta");
  expect_input_error(read, d.write("nom.json", R"({"k_N_per_m": 4.8e7, "zeta": 0.01})"), "m_kg");
  expect_input_error(read, d.write("force.yaml", "m_kg: 5000\nk_N_per_m: 4.8e7\nzeta: 0.01\nexcitation_force_N: -1\n"),
                     "excitation_force_N");
}

TEST(TvaInputFiles, ShippedHostAndFormats) {
  const HostStructure h = read_host(std::string(ZGEAR_SOURCE_DIR) + "/designs/host-cror-engine.yaml");
  EXPECT_DOUBLE_EQ(h.m, 5000);
  EXPECT_DOUBLE_EQ(h.k, 4.8e7);
  EXPECT_DOUBLE_EQ(h.zeta, 0.01);
  // sqrt(4.8e7 / 5000) / 2 pi = 97.980 / 6.2832 = 15.594 Hz (the paper's text says 18 Hz).
  EXPECT_NEAR(h.natural_frequency_Hz(), 15.594, 1e-3);
  TempDir d;
  const HostStructure j = read_host(d.write("h.json", R"({"m_kg": 5000, "k_N_per_m": 4.8e7, "zeta": 0.01})"));
  EXPECT_DOUBLE_EQ(j.k, h.k);
}

TEST(TvaInputFiles, ParametersRoundTripThroughYamlAndJson) {
  const ZtvaParameters p = read_ztva_parameters(std::string(ZGEAR_SOURCE_DIR) + "/designs/ztva-prototype-absorber.yaml");
  TempDir d;
  for (const char* name : {"out.yaml", "out.json"}) {
    const std::string f = (d.path / name).string();
    write_ztva_parameters(p, f);
    const ZtvaParameters q = read_ztva_parameters(f);
    EXPECT_EQ(q.name, p.name);
    EXPECT_EQ(q.source, p.source);
    for (auto [a, b] : {std::pair{q.n, p.n}, {q.k_a, p.k_a}, {q.m_a, p.m_a}, {q.zeta, p.zeta},
                        {*q.k_in, *p.k_in}, {*q.f_n, *p.f_n}, {*q.stall_force, *p.stall_force},
                        {q.stall_force_slope, p.stall_force_slope}, {*q.temperature, *p.temperature},
                        {q.structural_mass, p.structural_mass}, {*q.envelope.outer_diameter, *p.envelope.outer_diameter},
                        {*q.envelope.length, *p.envelope.length}, {*q.input_stroke, *p.input_stroke},
                        {q.friction_force, p.friction_force}})
      EXPECT_NEAR(a, b, 1e-12 * std::abs(b)) << name;
    EXPECT_FALSE(q.fast_stroke.has_value());
  }
  // No temporary file is left beside the outputs.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(d.path)) { (void)e; ++entries; }
  EXPECT_EQ(entries, 2);
}
