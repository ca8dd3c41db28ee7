// Issue 3, test 4: a periodic cell and the middle of a long finite device give the same
// force per period. The compact n = 4 gear is built 12 common lengths long in an open
// boundary; the teeth of the middle two periods form their own body, and their axial force
// per period must match the periodic (here anti-periodic half) cell's within 0.5 %. The end
// field decays slowly along a long stack (it pushes the +z and -z halves oppositely), so the
// middle must be far from the ends: 5 periods each side.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "gear/gear_design.hpp"
#include "study/magnetostatic_study.hpp"

using namespace zg;

TEST(GearCellVsDevice, MiddleOfALongDeviceMatchesThePeriodicCell) {
  gear::GearDesign d = gear::load_gear_design(std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml");
  d.mesh_quality = zg::gear::MeshPreset::Draft;
  d.periods = 12;
  const double shift = 0.25 * d.tooth_pitch();           // near the stall: the largest force
  study::StudyOptions o;
  o.force_check = false;

  // Cell: force per common length L.
  const model::RegionsModel cell = gear::expand_gear(d, gear::Scope::Cell, shift, 0);
  study::MagnetostaticStudy c(cell, o);
  c.run();
  const double per_L = d.L / (cell.boundary.z1 - cell.boundary.z0);
  double f_cell = 0;
  for (const auto& b : c.result().bodies)
    if (b.name == "input") f_cell = b.fz * per_L;

  // Device: the teeth whose centres lie in the middle two periods become body "middle".
  model::RegionsModel dev = gear::expand_gear(d, gear::Scope::Device, shift, 0);
  double zlo = 1e300, zhi = -1e300;
  for (const auto& r : dev.regions)
    if (r.body == "input") zlo = std::min(zlo, r.z0), zhi = std::max(zhi, r.z1);
  const double zmid = 0.5 * (zlo + zhi);
  int moved = 0;
  for (auto& r : dev.regions) {
    const double zc = 0.5 * (r.z0 + r.z1);
    if (r.body == "input" && std::abs(zc - zmid) < d.L) r.body = "middle", ++moved;
  }
  dev.bodies.push_back("middle");
  ASSERT_EQ(moved, 2 * d.teeth);
  study::MagnetostaticStudy s(dev, o);
  s.run();
  double f_mid = 0;
  for (const auto& b : s.result().bodies)
    if (b.name == "middle") f_mid = b.fz / 2;
  std::printf("input force per period: cell %.4f N, middle of a 12-period device %.4f N (%.2e); %d unknowns\n",
              f_cell, f_mid, std::abs(f_mid - f_cell) / std::abs(f_cell), s.result().unknowns);
  EXPECT_NEAR(f_mid, f_cell, 5e-3 * std::abs(f_cell));
}
