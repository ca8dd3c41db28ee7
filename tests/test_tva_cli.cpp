// `zgear tva` end to end: the shipped case-study files give the schema of issue 4 with the
// expected figures; bad files exit with code 2, name the file and the key, and write nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "zgear_tva_cli_XXXXXX").string();
    path = ::mkdtemp(t.data());
  }
  ~TempDir() { fs::remove_all(path); }
};

struct RunResult {
  int exit_code;
  std::string output;  // stdout and stderr
};

RunResult run_zgear(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(ZGEAR_EXE) + " " + args + " > '" + log.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, s.str()};
}

const std::string kDesigns = std::string(ZGEAR_SOURCE_DIR) + "/designs/";

}  // namespace

TEST(TvaCli, CaseStudyOnShippedFiles) {
  TempDir d;
  const fs::path out = d.path / "out";
  const RunResult r = run_zgear("tva --host " + kDesigns + "host-cror-engine.yaml --absorber " + kDesigns +
                              "ztva-prototype-absorber.yaml --out " + out.string() + " --points 801",
                          d.path / "log.txt");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("15.59 Hz"), std::string::npos) << r.output;
  for (const char* f : {"tva.json", "host_response.csv", "ztva_forced_input.csv", "host_displacement.png",
                        "transmissibility.png", "ztva_fast_stage_displacement.png", "ztva_input_force.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;

  std::ifstream in(out / "tva.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["absorber"]["n"].get<double>(), 7);
  EXPECT_NEAR(j["absorber"]["m_a_kg"].get<double>(), 3.3, 1e-12);
  EXPECT_NEAR(j["absorber"]["k_a_N_per_mm"].get<double>(), 45, 1e-9);
  EXPECT_EQ(j["host"]["m_kg"].get<double>(), 5000);
  EXPECT_EQ(j["host"]["k_N_per_m"].get<double>(), 4.8e7);
  EXPECT_EQ(j["host"]["zeta"].get<double>(), 0.01);
  EXPECT_NEAR(j["optimum"]["classic"]["closed_form"]["frequency_ratio"].get<double>(), 0.969, 5e-4);
  EXPECT_NEAR(j["optimum"]["ztva"]["closed_form"]["damping_ratio"].get<double>(), 0.111, 5e-4);
  EXPECT_TRUE(j["optimum"]["classic"]["numeric"].contains("frequency_ratio"));
  EXPECT_TRUE(j["optimum"]["ztva"]["numeric"].contains("damping_ratio"));
  // No absorber: 1 / (2 zeta sqrt(1 - zeta^2)) = 50.0025 at 1 % damping.
  EXPECT_NEAR(j["peak_host_displacement"]["none"].get<double>(), 50.0025, 1e-3);
  EXPECT_NEAR(j["peak_host_displacement"]["classic"].get<double>(), 6.9861, 1e-3);
  EXPECT_NEAR(j["peak_host_displacement"]["ztva"].get<double>(), 6.7498, 1e-3);
  for (const char* k : {"none", "classic", "ztva"}) EXPECT_GT(j["peak_transmissibility"][k].get<double>(), 1.0);
  EXPECT_NEAR(j["mass_kg"]["classic"].get<double>(), 161.7, 1e-9);
  EXPECT_NEAR(j["mass_kg"]["ztva"].get<double>(), 9.3, 1e-12);

  std::ifstream csv(out / "host_response.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("frequency_Hz,frequency_ratio_to_host_fn_nondim,", 0), 0u) << header;
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 801);
}

TEST(TvaCli, BadFilesExitWithCode2AndWriteNothing) {
  TempDir d;
  const fs::path bad_host = d.path / "bad-host.yaml", bad_absorber = d.path / "bad-absorber.yaml";
  std::ofstream(bad_host) << "m_kg: -5000\nk_N_per_m: 4.8e7\nzeta: 0.01\n";
  std::ofstream(bad_absorber) << "k_a_N_per_mm: 45\nm_a_kg: 3.3\nzeta: 0.18\n";  // no n
  struct Case { std::string args, file, key; };
  const fs::path out = d.path / "out";
  const std::string o = " --out " + out.string();
  for (const Case& c : {Case{"--host " + bad_host.string() + " --absorber " + kDesigns + "ztva-prototype-absorber.yaml" + o,
                             bad_host.string(), "m_kg"},
                        Case{"--host " + kDesigns + "host-cror-engine.yaml --absorber " + bad_absorber.string() + o,
                             bad_absorber.string(), "n"},
                        Case{"--host " + kDesigns + "host-cror-engine.yaml --absorber " + kDesigns +
                                 "ztva-prototype-absorber.yaml --zeta 1.5" + o,
                             "command line", "--zeta"}}) {
    const RunResult r = run_zgear("tva " + c.args, d.path / "log.txt");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(c.file), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("'" + c.key + "'"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << "no output may be written for bad input";
  }
}

TEST(TvaCli, HelpSaysWhatItDoes) {
  TempDir d;
  const RunResult r = run_zgear("tva --help", d.path / "log.txt");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("--absorber"), std::string::npos);
  EXPECT_NE(r.output.find("transmitted to the ground"), std::string::npos) << r.output;
}
