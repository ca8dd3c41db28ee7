// FEM engine, test 6: a periodic cell gives the force per period of the middle of a long
// finite stack, and an anti-periodic half cell gives the periodic full cell.
//
// The device: axially magnetised rings alternating +z/-z (pitch 10 mm, 8 mm magnets) at
// r = 10..20 mm, and a steel ring (linear, mu_r 1000) per magnet at r = 21..25 mm, shifted
// by 2.5 mm so that each feels an axial (cogging) force. End effects of a finite stack
// decay like exp(-2 pi d / 20 mm), so five periods from the ends they are negligible.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "fem_fixtures.hpp"

using namespace zg;

namespace {
constexpr double mm = 1e-3;

// Magnets k = k0..k1-1, with their steel rings; body of steel ring k is "steel<k>".
void add_units(model::RegionsModel& m, int k0, int k1) {
  for (int k = k0; k < k1; ++k) {
    const double z = 10 * mm * k;
    m.regions.push_back(zg::testing::magnet("pm" + std::to_string(k), "stator", "pm", 10 * mm, 20 * mm, z + 1 * mm,
                                            z + 9 * mm, k % 2 == 0 ? 90 : -90));
    m.regions.push_back(zg::testing::rect("fe" + std::to_string(k), "steel" + std::to_string(k), "iron", 21 * mm,
                                          25 * mm, z + 3.5 * mm, z + 8.5 * mm));
  }
}

model::RegionsModel base() {
  model::RegionsModel m;
  m.materials.push_back(zg::testing::magnet_material("pm", 1.3, 1.05));
  m.materials.push_back(zg::testing::linear_material("iron", 1000));
  return m;
}

double force(const study::MagnetostaticStudy& s, const std::string& body) {
  for (const auto& b : s.result().bodies)
    if (b.name == body) return b.fz;
  throw std::logic_error("no body " + body);
}

study::StudyOptions fast() {
  study::StudyOptions o;
  o.force_check = false;
  return o;
}
}  // namespace

// The force per period of the cell against the force on the middle period of a long stack
// (the two middle steel rings together). Why 42 units and the sum over a period: a finite
// stack of alternating magnets carries a slowly decaying (not exponentially decaying) end
// field that pushes +z and -z units in opposite directions (measured with 22 units: 5.91 and
// 5.71 N on the two middle rings against 5.76 / 5.75 N in the cell); it cancels over a period
// and fades with the stack length (42 units, 0.5 mm mesh: period force within 0.1 %).
TEST(Periodic, CellMatchesMiddleOfLongStack) {
  const double h = 0.5e-3;
  model::RegionsModel cell = base();
  add_units(cell, 0, 2);
  cell.boundary.type = model::Boundary::Type::Periodic;
  cell.boundary.z0 = 0, cell.boundary.z1 = 20 * mm, cell.boundary.r_max = 60 * mm;
  cell = zg::testing::finish(cell, 0, h, h / 8);
  study::MagnetostaticStudy sc(cell, fast());
  sc.run();
  const double f_cell = force(sc, "steel0") + force(sc, "steel1");

  const int units = 42, mid = units / 2 - 1;
  model::RegionsModel stack = base();
  add_units(stack, 0, units);
  for (auto& r : stack.regions)  // one body for all rings but the middle period's two
    if (r.body.rfind("steel", 0) == 0 && r.body != "steel" + std::to_string(mid) &&
        r.body != "steel" + std::to_string(mid + 1))
      r.body = "other_steel";
  stack.boundary.type = model::Boundary::Type::Open;
  stack = zg::testing::finish(stack, 0.9, h, h / 8);
  study::MagnetostaticStudy ss(stack, fast());
  ss.run();
  const double f_mid = force(ss, "steel" + std::to_string(mid)) + force(ss, "steel" + std::to_string(mid + 1));
  std::printf("force per period: periodic cell %.4f N, middle of %d-unit stack %.4f N (%+.2e)\n", f_cell, units,
              f_mid, f_mid / f_cell - 1);
  EXPECT_NEAR(f_mid, f_cell, 5e-3 * std::abs(f_cell));
}

TEST(Periodic, AntiPeriodicHalfCellEqualsPeriodicFullCell) {
  model::RegionsModel full = base();
  add_units(full, 0, 2);
  full.boundary.type = model::Boundary::Type::Periodic;
  full.boundary.z0 = 0, full.boundary.z1 = 20 * mm, full.boundary.r_max = 60 * mm;
  full = zg::testing::finish(full, 0, 0.5e-3, 0.5e-3 / 8);
  study::MagnetostaticStudy sf(full, fast());
  sf.run();

  model::RegionsModel half = base();
  add_units(half, 0, 1);
  half.boundary.type = model::Boundary::Type::AntiPeriodic;
  half.boundary.z0 = 0, half.boundary.z1 = 10 * mm, half.boundary.r_max = 60 * mm;
  half = zg::testing::finish(half, 0, 0.5e-3, 0.5e-3 / 8);
  study::MagnetostaticStudy sh(half, fast());
  sh.run();
  const double f_full = force(sf, "steel0"), f_half = force(sh, "steel0");
  std::printf("periodic full cell %.5f N, anti-periodic half cell %.5f N (%+.2e)\n", f_full, f_half,
              f_half / f_full - 1);
  EXPECT_NEAR(f_half, f_full, 2e-3 * std::abs(f_full));
}
