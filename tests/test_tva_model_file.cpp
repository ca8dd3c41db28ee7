// Issue 14: a gear design (or a sizing spec) given to `zgear tva` where a Z-TVA parameter file is
// expected says what it is and what to run, instead of "key 'temperature_range_C': expected a
// single value, got a list".
#include <gtest/gtest.h>

#include <string>

#include "cli_runner.hpp"

namespace fs = std::filesystem;
using zg::testing::run_zgear_split;
using zg::testing::TempDir;

namespace {
const std::string kSrc = ZGEAR_SOURCE_DIR;
const std::string kHost = kSrc + "/designs/host-cror-engine.yaml";
const std::string kGear = kSrc + "/designs/gear-n4-compact.yaml";
}  // namespace

TEST(TvaModelFile, GearDesignAsAbsorberSaysRunExportFirst) {
  TempDir d("zgear_hints");
  const std::string out = (d.path / "tva").string();
  auto r = run_zgear_split("tva --host " + kHost + " --absorber " + kGear + " --out " + out, d.path / "a", 60);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("zgear: error: " + kGear + ": key 'model': this is a gear design (model: tubular_gear)"),
            std::string::npos) << r.err;
  EXPECT_NE(r.err.find("zgear export " + kGear + " --out ztva.yaml"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("temperature_range_C"), std::string::npos) << "the old, confusing message: " << r.err;
  // A sizing spec: optimise, then export the winner.
  const std::string spec = kSrc + "/designs/ztva-prototype-spec.yaml";
  r = run_zgear_split("tva --host " + kHost + " --absorber " + spec + " --out " + out, d.path / "b", 60);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("sizing spec"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("zgear optimize"), std::string::npos) << r.err;
  // A gear design as the host is not sent to export.
  r = run_zgear_split("tva --host " + kGear + " --absorber " + kSrc + "/designs/ztva-prototype-absorber.yaml --out " + out,
                      d.path / "c", 60);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(kGear + ": key 'model': a zgear model file, not a host file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}
