// Sensitivities (gear/sensitivity.hpp, `zgear analyze --sensitivity`).
//  - A derivative with a closed form: the housing wall's mass pi (r_o^2 - r_i^2) L rho is
//    quadratic in its outer radius, so the central difference is exact: d m_total / d r_o =
//    2 pi r_o L rho (Ti-6Al-4V, 4430 kg/m^3), and no other stage's mass moves.
//  - A key the design lacks is refused before any work, naming the file and the key, exit 2,
//    nothing written.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>

#include "cli_runner.hpp"
#include "gear/sensitivity.hpp"

using namespace zg;

namespace {
const std::string kDesign = std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml";
}

TEST(Sensitivity, HousingRadiusMovesTheMassByItsClosedForm) {
  gear::AnalysisOptions o;
  o.threads = 2;
  const auto rows = gear::sensitivities(kDesign, {}, {"stator.housing.r_outer_mm"}, 0.02, gear::MeshPreset::Coarse, o);
  ASSERT_EQ(rows.size(), 1u);
  ASSERT_TRUE(rows[0].ok) << rows[0].error;
  const auto names = gear::SensitivityFigures::names();
  auto derivative = [&](const std::string& n) {
    for (size_t k = 0; k < names.size(); ++k)
      if (names[k] == n) return rows[0].derivative[k];
    ADD_FAILURE() << "no figure " << n;
    return 0.0;
  };
  // The design: housing r_o = 27 mm, length 260 mm; per mm of the key.
  const double expected = 2 * M_PI * 27e-3 * 260e-3 * 4430 * 1e-3;
  std::printf("d m_total / d r_o = %.9f kg/mm (closed form %.9f); d m_a / d r_o = %.3g\n", derivative("total_mass_kg"),
              expected, derivative("fast_mass_kg"));
  EXPECT_EQ(rows[0].value, 27);
  EXPECT_NEAR(rows[0].step, 0.54, 1e-12);
  EXPECT_NEAR(derivative("total_mass_kg"), expected, 1e-9 * expected);
  EXPECT_EQ(derivative("fast_mass_kg"), 0.0);
}

TEST(Sensitivity, UnknownKeyRefusedBeforeAnyWork) {
  zg::testing::TempDir tmp("zgear_sensitivity");
  const auto out = tmp.path / "out";
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = zg::testing::run_zgear("analyze " + kDesign + " --out " + out.string() +
                                            " --sensitivity input.tooth.length_mm input.tooth.pitch_fraction",
                                        tmp.path / "log.txt");
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string log = zg::testing::slurp(tmp.path / "log.txt");
  EXPECT_EQ(rc, 2) << log;
  EXPECT_NE(log.find("gear-n4-compact.yaml"), std::string::npos) << log;
  EXPECT_NE(log.find("input.tooth.pitch_fraction"), std::string::npos) << log;
  EXPECT_NE(log.find("no such key"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(out / "report.json"));
  EXPECT_LT(t, 3.0) << "refused after " << t << " s: after the work?";
}
