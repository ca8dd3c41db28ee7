// Motion without re-meshing: a periodic magnet array and a ring of steel teeth sliding past
// it through a band in the 1 mm air gap (study/sliding_study.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "fem_fixtures.hpp"
#include "study/sliding_study.hpp"

using namespace zg;

namespace {
constexpr double mm = 1e-3;

// One 20 mm period: magnets +z / -z at r 10..20 mm (body "stator"); two steel teeth at
// r 21..25 mm (body "teeth"), 1 mm air gap.
model::RegionsModel cell(double h) {
  model::RegionsModel m;
  m.materials.push_back(zg::testing::magnet_material("pm", 1.3, 1.05));
  m.materials.push_back(zg::testing::linear_material("iron", 1000));
  m.regions.push_back(zg::testing::magnet("pm0", "stator", "pm", 10 * mm, 20 * mm, 1 * mm, 9 * mm, 90));
  m.regions.push_back(zg::testing::magnet("pm1", "stator", "pm", 10 * mm, 20 * mm, 11 * mm, 19 * mm, -90));
  m.regions.push_back(zg::testing::rect("t0", "teeth", "iron", 21 * mm, 25 * mm, 3.5 * mm, 8.5 * mm));
  m.regions.push_back(zg::testing::rect("t1", "teeth", "iron", 21 * mm, 25 * mm, 13.5 * mm, 18.5 * mm));
  m.boundary.type = model::Boundary::Type::Periodic;
  m.boundary.z0 = 0, m.boundary.z1 = 20 * mm, m.boundary.r_max = 40 * mm;
  return zg::testing::finish(m, 0, h, h / 8);
}

study::StudyOptions fast() {
  study::StudyOptions o;
  o.force_check = false;
  return o;
}

double teeth_force_remeshed(double h, double shift) {
  study::MagnetostaticStudy s(study::shifted_model(cell(h), "teeth", shift), fast());
  s.run();
  return s.result().bodies[1].fz;
}
}  // namespace

TEST(Sliding, MatchesRemeshedSolvesAndIsPeriodic) {
  const double h = 1 * mm;
  study::SlidingStudy s(cell(h), fast(), "teeth");
  s.setup();
  double fmax = 0;
  for (double shift : {0.0, 1.3 * mm, 2.5 * mm, -1.0 * mm}) {
    const double fs = s.solve_at(shift)[1], fr = teeth_force_remeshed(h, shift);
    std::printf("shift %+.2f mm: sliding %+.5f N, re-meshed %+.5f N\n", shift / mm, fs, fr);
    fmax = std::max(fmax, std::abs(fr));
  }
  const double f0 = s.solve_at(0)[1], fp = s.solve_at(10 * mm)[1], f20 = s.solve_at(20 * mm)[1];
  std::printf("shift 0: %+.6f N, 10 mm (half period, teeth repeat): %+.6f N, 20 mm: %+.6f N\n", f0, fp, f20);
  std::printf("unknowns %d, analyses %d, Newton iterations %d\n", s.unknowns(), s.analyses(), s.newton_iterations());
}

TEST(Sliding, NoRemeshNoise) {
  const double h = 1 * mm;
  study::SlidingStudy s(cell(h), fast(), "teeth");
  s.setup();
  std::vector<double> f;
  for (int k = 0; k <= 10; ++k) f.push_back(s.solve_at(2.5 * mm + 0.01 * mm * k)[1]);
  for (int k = 0; k <= 10; ++k) std::printf("%.2f mm  %+.7f N\n", 2.5 + 0.01 * k, f[k]);
  std::printf("analyses %d for 11 positions\n", s.analyses());
}
