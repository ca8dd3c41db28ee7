// ParaView output (solver/vtu_writer.hpp, report/solve_report.hpp): what a user opening
// field.vtu gets, checked against the FE space and the model rather than against the writer.
//  - points are the FE nodes, shared between elements (an open-boundary model has no element
//    that wraps, so exactly the space's node count; a periodic one adds only the points of
//    the elements at its ends), and the coordinates are in mm;
//  - the nodal A at each shared point is the solution's value at that node;
//  - region and body names travel as field-data legends;
//  - the magnets' demagnetisation margin is H . M_hat + knee (0.9 Hcj by default) in kA/m, 0
//    outside magnets.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "fem_fixtures.hpp"
#include "report/solve_report.hpp"

using namespace zg;

namespace {
constexpr double mm = 1e-3;

model::RegionsModel ring_and_washer(model::Boundary::Type type) {
  model::RegionsModel m;
  m.materials.push_back(zg::testing::magnet_material("pm", 1.3, 1.05));
  m.materials[0].Hcj = 1.2e6;
  m.materials.push_back(zg::testing::steel_1010());
  m.regions.push_back(zg::testing::magnet("magnet", "magnet", "pm", 10 * mm, 20 * mm, 0, 10 * mm, 90));
  m.regions.push_back(zg::testing::rect("washer", "washer", "steel", 8 * mm, 22 * mm, 10.5 * mm, 11.5 * mm));
  m.boundary.type = type;
  if (type == model::Boundary::Type::Periodic) m.boundary.z0 = -2 * mm, m.boundary.z1 = 14 * mm, m.boundary.r_max = 40 * mm;
  return zg::testing::finish(m, 100 * mm, 2 * mm, 0.25 * mm);
}

// The numbers of the DataArray named `name` (empty if absent).
std::vector<double> array_of(const std::string& vtu, const std::string& name) {
  std::vector<double> v;
  const size_t at = vtu.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return v;
  const size_t b = vtu.find('>', at) + 1, e = vtu.find("</DataArray>", b);
  std::istringstream in(vtu.substr(b, e - b));
  for (double x; in >> x;) v.push_back(x);
  return v;
}
std::vector<double> points_of(const std::string& vtu) {
  const size_t at = vtu.find("<Points>");
  const size_t b = vtu.find('>', vtu.find("<DataArray", at)) + 1, e = vtu.find("</DataArray>", b);
  std::istringstream in(vtu.substr(b, e - b));
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}
// The model solved (no energy-difference force check: the fields are what is written).
std::unique_ptr<study::MagnetostaticStudy> solve(model::Boundary::Type type) {
  study::StudyOptions o;
  o.force_check = false;
  auto s = std::make_unique<study::MagnetostaticStudy>(ring_and_washer(type), o);
  s->run();
  return s;
}
}  // namespace

TEST(Vtu, SharedNodesInMillimetresWithTheSolutionsValues) {
  const auto solved = solve(model::Boundary::Type::Open);
  const study::MagnetostaticStudy& s = *solved;
  std::ostringstream out;
  const size_t n = solver::write_vtu(out, s.system(), s.solution(), {});
  const std::string vtu = out.str();
  const auto& space = s.system().space();
  EXPECT_EQ(n, space.nodes.size());
  EXPECT_NE(vtu.find("NumberOfPoints=\"" + std::to_string(space.nodes.size()) + "\""), std::string::npos);
  const std::vector<double> p = points_of(vtu), a = array_of(vtu, "A_Wb_per_m");
  ASSERT_EQ(p.size(), 3 * n);
  ASSERT_EQ(a.size(), n);
  const std::vector<double> A = s.system().node_values(s.solution());
  double rmax = 0, worst = 0, amax = 0;
  for (size_t i = 0; i < n; ++i) {
    EXPECT_NEAR(p[3 * i], space.nodes[i].r / mm, 1e-6);
    EXPECT_NEAR(p[3 * i + 1], space.nodes[i].z / mm, 1e-6);
    rmax = std::max(rmax, p[3 * i]);
    worst = std::max(worst, std::abs(a[i] - A[i]));
    amax = std::max(amax, std::abs(A[i]));
  }
  EXPECT_NEAR(rmax, 100.0, 1e-6);  // the open boundary's radius, in mm
  EXPECT_LT(worst, 1e-8 * amax);   // written to 10 digits
}

TEST(Vtu, PeriodicEndsAddOnlyTheirOwnPoints) {
  const auto solved = solve(model::Boundary::Type::Periodic);
  const study::MagnetostaticStudy& s = *solved;
  std::ostringstream out;
  const size_t n = solver::write_vtu(out, s.system(), s.solution(), {});
  const auto& space = s.system().space();
  std::printf("%zu points for %zu nodes, %zu elements\n", n, space.nodes.size(), space.elements.size());
  EXPECT_GE(n, space.nodes.size());
  EXPECT_LT(n, space.nodes.size() * 21 / 20);  // per-element points would be ~3.6x the nodes
}

TEST(Vtu, SolveOutputsCarryNamesAndTheDemagnetisationMargin) {
  const auto solved = solve(model::Boundary::Type::Open);
  const study::MagnetostaticStudy& s = *solved;
  const std::string dir = (std::filesystem::temp_directory_path() / ("zgear_vtu_" + std::to_string(::getpid()))).string();
  report::write_solve_outputs(s, dir);
  std::ifstream f(dir + "/field.vtu");
  const std::string vtu((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::filesystem::remove_all(dir);
  for (const char* legend : {"region_0_magnet", "region_1_washer", "region_-1_background_air", "body_0_magnet",
                             "body_1_washer", "coordinates_mm_x_r_y_z"})
    EXPECT_NE(vtu.find(std::string("Name=\"") + legend + "\""), std::string::npos) << legend;
  const std::vector<double> region = array_of(vtu, "region"), margin = array_of(vtu, "magnet_demag_margin_kA_per_m"),
                            H = array_of(vtu, "H_A_per_m");
  ASSERT_EQ(region.size(), margin.size());
  ASSERT_EQ(H.size(), 3 * margin.size());
  int magnets = 0;
  double least = 1e300;
  for (size_t e = 0; e < margin.size(); ++e) {
    if (region[e] == 0) {  // the magnet, magnetised along +z: M_hat = (0, 1)
      EXPECT_NEAR(margin[e], (H[3 * e + 1] + s.model().materials[0].knee()) * 1e-3, 1e-6 * 1.2e3);  // knee 0.9 Hcj
      least = std::min(least, margin[e]);
      ++magnets;
    } else {
      EXPECT_EQ(margin[e], 0.0);
    }
  }
  EXPECT_GT(magnets, 10);
  // A free magnet's own field opposes its magnetisation: every margin is below the knee.
  EXPECT_LT(least, s.model().materials[0].knee() * 1e-3);
}
