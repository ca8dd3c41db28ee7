// Mirror symmetry (issue 10): where a gear cell is mirror-symmetric about a plane z = z_m —
// the same material at (r, z) and (r, 2 z_m - z), magnetisation mirrored (M_r -> -M_r, M_z
// kept: M is an axial vector), or mirrored and reversed everywhere (the alternating stacks of
// a gear: reversing every magnet reverses B and leaves every force, quadratic in B with odd
// B-H laws, unchanged) — every axial force is zero exactly, whatever the nonlinearity. The FE forces carry only the mesh's own asymmetry (an unstructured mesh and
// the sliding band are not mirror images). The symmetry is checked on the expanded regions by
// sampling (not assumed: the prototype's plane is the cell's end, z = 98 mm, mirrored and
// reversed); then, measured on the prototype cell at zero shifts: input force 5.9e-5 and
// fast-stage force 2.2e-5 of each stage's force a quarter period off (coarse mesh; draft:
// 1.7e-4 / 2.4e-4); asserted within 5e-4 (the 0.1 % bias an earlier version had is caught).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "gear/gear_design.hpp"
#include "study/sliding_study.hpp"

using namespace zg;

namespace {

// The region at (r, z) (-1: background air), z wrapped into the period.
int region_at(const model::RegionsModel& m, double r, double z) {
  const double p = m.boundary.z1 - m.boundary.z0;
  z = m.boundary.z0 + std::fmod(std::fmod(z - m.boundary.z0, p) + p, p);
  for (size_t i = 0; i < m.regions.size(); ++i) {
    const auto& q = m.regions[i];
    if (r > q.r0 && r < q.r1 && z > q.z0 && z < q.z1) return static_cast<int>(i);
  }
  return -1;
}

// sign +1: magnetisation mirrored; -1: mirrored and reversed.
bool mirror_symmetric(const model::RegionsModel& m, double zm, double sign) {
  const double p = m.boundary.z1 - m.boundary.z0, R = m.boundary.r_max;
  for (int i = 0; i < 157; ++i)
    for (int k = 0; k < 401; ++k) {
      // An irrational-offset grid keeps the samples off the regions' edges.
      const double r = R * (i + 0.3183) / 157, z = m.boundary.z0 + p * (k + 0.4142) / 401;
      const int a = region_at(m, r, z), b = region_at(m, r, 2 * zm - z);
      if ((a < 0) != (b < 0)) return false;
      if (a < 0) continue;
      const auto &qa = m.regions[a], &qb = m.regions[b];
      if (qa.material != qb.material || qa.body != qb.body || qa.has_magnetization != qb.has_magnetization) return false;
      if (qa.has_magnetization &&
          (std::abs(-sign * std::cos(qa.magnetization_angle) - std::cos(qb.magnetization_angle)) > 1e-9 ||
           std::abs(sign * std::sin(qa.magnetization_angle) - std::sin(qb.magnetization_angle)) > 1e-9))
        return false;
    }
  return true;
}

std::optional<double> mirror_plane(const model::RegionsModel& m) {
  for (const auto& q : m.regions)
    for (double z : {q.z0, q.z1, 0.5 * (q.z0 + q.z1)})
      for (double sign : {1.0, -1.0})
        if (mirror_symmetric(m, z, sign)) return z;
  return std::nullopt;
}

}  // namespace

TEST(GearSymmetry, ForcesVanishAtAMirrorSymmetricPosition) {
  gear::GearDesign d = gear::load_gear_design(std::string(ZGEAR_SOURCE_DIR) + "/designs/ztva-prototype.yaml");
  d.mesh_quality = "coarse";
  const model::RegionsModel cell = gear::expand_gear(d, gear::Scope::Cell);
  ASSERT_EQ(cell.boundary.type, model::Boundary::Type::Periodic);
  const auto zm = mirror_plane(cell);
  ASSERT_TRUE(zm.has_value()) << "the prototype cell at zero shifts should be mirror-symmetric";
  // A shifted cell is not: the check can fail.
  EXPECT_FALSE(mirror_plane(gear::expand_gear(d, gear::Scope::Cell, 1.3e-3, 0)).has_value());
  study::StudyOptions o;
  o.force_check = false;
  const int i_in = cell.body_index("input"), i_fast = cell.body_index("fast");
  study::SlidingStudy in(cell, o, "input"), fast(cell, o, "fast");
  in.setup(), fast.setup();
  const auto f0 = in.solve_at(0.0);
  const double peak_in = std::abs(in.solve_at(0.25 * d.tooth_pitch())[i_in]);
  const double peak_fast = std::abs(fast.solve_at(0.25 * 2 * d.L / d.fast.poles)[i_fast]);
  std::printf("mirror plane z = %.3f mm; at zero shifts: input %.4f N (%.1e of %.1f N), fast %.4f N (%.1e of %.1f N)\n",
              *zm * 1e3, f0[i_in], std::abs(f0[i_in]) / peak_in, peak_in, f0[i_fast], std::abs(f0[i_fast]) / peak_fast,
              peak_fast);
  EXPECT_LT(std::abs(f0[i_in]), 5e-4 * peak_in);
  EXPECT_LT(std::abs(f0[i_fast]), 5e-4 * peak_fast);
}
