// Mirror symmetry (issue 10): where a gear cell is mirror-symmetric about a plane z = z_m —
// the same material at (r, z) and (r, 2 z_m - z), magnetisation mirrored (M_r -> -M_r, M_z
// kept: M is an axial vector), or mirrored and reversed everywhere (the alternating stacks of
// a gear: reversing every magnet reverses B and leaves every force, quadratic in B with odd
// B-H laws, unchanged) — every axial force is zero exactly, whatever the nonlinearity. The FE forces carry only the mesh's own asymmetry (an unstructured mesh and
// the sliding band are not mirror images). The symmetry is checked on the expanded regions by
// sampling (gear/mirror_symmetry.hpp; not assumed: the prototype's plane is the cell's end, z = 98 mm, mirrored and
// reversed); then, measured on the prototype cell at zero shifts: input force 5.9e-5 and
// fast-stage force 2.2e-5 of each stage's force a quarter period off (coarse mesh; draft:
// 1.7e-4 / 2.4e-4); asserted within 5e-4 (the 0.1 % bias an earlier version had is caught).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "gear/gear_design.hpp"
#include "gear/mirror_symmetry.hpp"
#include "study/sliding_study.hpp"

using namespace zg;


TEST(GearSymmetry, ForcesVanishAtAMirrorSymmetricPosition) {
  gear::GearDesign d = gear::load_gear_design(std::string(ZGEAR_SOURCE_DIR) + "/designs/ztva-prototype.yaml");
  d.mesh_quality = zg::gear::MeshPreset::Coarse;
  const model::RegionsModel cell = gear::expand_gear(d, gear::Scope::Cell);
  ASSERT_EQ(cell.boundary.type, model::Boundary::Type::Periodic);
  const auto zm = gear::find_mirror_plane(cell);
  ASSERT_TRUE(zm.has_value()) << "the prototype cell at zero shifts should be mirror-symmetric";
  // A shifted cell is not: the check can fail.
  EXPECT_FALSE(gear::find_mirror_plane(gear::expand_gear(d, gear::Scope::Cell, 1.3e-3, 0)).has_value());
  study::StudyOptions o;
  o.force_check = false;
  const int i_in = cell.body_index("input"), i_fast = cell.body_index("fast");
  study::SlidingStudy in(cell, o, "input"), fast(cell, o, "fast");
  in.setup(), fast.setup();
  const auto f0 = in.solve_at(0.0);
  const double peak_in = std::abs(in.solve_at(0.25 * d.tooth_pitch())[i_in]);
  const double peak_fast = std::abs(fast.solve_at(0.25 * 2 * d.L / d.fast.poles)[i_fast]);
  std::printf("mirror plane z = %.3f mm; at zero shifts: input %.4f N (%.1e of %.1f N), fast %.4f N (%.1e of %.1f N)\n",
              zm->z * 1e3, f0[i_in], std::abs(f0[i_in]) / peak_in, peak_in, f0[i_fast], std::abs(f0[i_fast]) / peak_fast,
              peak_fast);
  EXPECT_LT(std::abs(f0[i_in]), 5e-4 * peak_in);
  EXPECT_LT(std::abs(f0[i_fast]), 5e-4 * peak_fast);
}
