// Issue 12: a conducting sleeve as a damping element of a gear design (stator.sleeve in the
// bore, fast.sleeve on the fast magnets). Independent checks:
//   - its mass is the ring's closed form, on the stage it rides with;
//   - it narrows the running clearance, and one that closes it is refused naming the key;
//   - it is magnetically air, so it leaves the field alone: the stall force stays within
//     the mesh's own convergence, and every other conductor dissipates what it did without
//     the sleeve, so c_a grows by the sleeve's own share (superposition; the two meshes
//     differ, so only to their convergence).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "common/input_error.hpp"
#include "gear/gear_analysis.hpp"
#include "gear/gear_design.hpp"

using namespace zg;

namespace {
constexpr double kPi = 3.14159265358979323846;
const std::string kN4 = std::string(ZGEAR_SOURCE_DIR) + "/designs/gear-n4-compact.yaml";

YAML::Node with_sleeve(const std::string& stage, const std::string& material, double thickness_mm) {
  YAML::Node root = YAML::LoadFile(kN4);
  YAML::Node s;
  s["material"] = material;
  s["thickness_mm"] = thickness_mm;
  root[stage]["sleeve"] = s;
  return root;
}

gear::GearFigures analyse(gear::GearDesign d) {
  d.mesh_quality = zg::gear::MeshPreset::Draft;
  gear::AnalysisOptions o;
  o.temperature_sweep = false, o.displacement_ratio = false, o.fast_local_stiffness = false;
  o.input_steps = 16, o.fast_step = 5e-3, o.max_doublings = 0;
  return gear::analyze_gear(d, o);
}

const gear::GearFigures::DampingShare* share(const gear::GearFigures& g, const std::string& region) {
  for (const auto& s : g.damping_shares)
    if (s.region == region) return &s;
  return nullptr;
}
}  // namespace

TEST(GearSleeve, MassIsTheRingsAndTheClearanceNarrows) {
  const gear::GearDesign base = gear::load_gear_design(kN4);
  const gear::GearDesign d = gear::load_gear_design(with_sleeve("fast", "copper", 0.3), "fast-sleeve.yaml");
  const double r = base.fast.r_outer, t = 0.3e-3;
  const double ring = kPi * ((r + t) * (r + t) - r * r) * base.fast_stack_length() * 8960;
  EXPECT_NEAR(gear::gear_masses(d).fast - gear::gear_masses(base).fast, ring, 1e-12);
  EXPECT_EQ(gear::gear_masses(d).stator, gear::gear_masses(base).stator);
  EXPECT_NEAR(d.fast_r_running(), r + t, 1e-15);
  EXPECT_EQ(d.inner_gap(), base.inner_gap());  // the magnetic gap: the sleeve is air to the field

  // The n = 4 design has 0.8 mm between fast magnets and teeth: a 0.8 mm sleeve closes it.
  try {
    gear::load_gear_design(with_sleeve("fast", "copper", 0.8), "closed.yaml");
    FAIL() << "a sleeve that closes the clearance was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "fast.sleeve.thickness_mm");
    EXPECT_NE(std::string(e.what()).find("clearance between the fast stage's sleeve and teeth"), std::string::npos) << e.what();
  }
  // Steel is not a damping sleeve (it would carry flux), air carries no current.
  for (const char* m : {"AISI1010", "air"}) {
    try {
      gear::load_gear_design(with_sleeve("stator", m, 0.2), "bad.yaml");
      FAIL() << m << " accepted as a sleeve";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "stator.sleeve.material");
    }
  }
}

TEST(GearSleeve, ACopperBoreSleeveAddsItsOwnShareAndLeavesTheFieldAlone) {
  const gear::GearFigures a = analyse(gear::load_gear_design(kN4));
  const gear::GearFigures b = analyse(gear::load_gear_design(with_sleeve("stator", "copper", 0.3), "bore-sleeve.yaml"));
  const auto* s = share(b, "stator_sleeve");
  ASSERT_NE(s, nullptr);
  ASSERT_TRUE(a.damping_done && b.damping_done);
  std::printf("stall %.3f / %.3f N; c_a %.4f -> %.4f N s/m, sleeve share %.4f (fast) %.4f (input); C_in %.4f -> %.4f\n",
              a.stall_force, b.stall_force, a.c_a, b.c_a, s->c_fast, s->c_input, a.damping_matrix[0][0], b.damping_matrix[0][0]);
  EXPECT_EQ(s->body, "stator");
  EXPECT_EQ(s->conductivity, 58e6);
  EXPECT_GT(s->skin_depth, 30 * 0.3e-3);  // thin against its skin depth: the estimate holds
  // Measured here (draft, these options): stall forces 3.8e-5 apart (draft against normal on
  // this design: 2.5e-4), c_a less the share 1.1e-4 from the sleeveless c_a; with zgear
  // analyze's own sampling (another fast equilibrium) 1.6e-3 at draft, 6e-3 at coarse, 3e-5
  // at normal: the two meshes' convergence.
  EXPECT_NEAR(b.stall_force, a.stall_force, 3e-4 * a.stall_force);
  EXPECT_NEAR(b.c_a - s->c_fast, a.c_a, 2e-3 * a.c_a);
  EXPECT_NEAR(b.damping_matrix[0][0] - s->c_input, a.damping_matrix[0][0], 2e-3 * a.damping_matrix[0][0]);
}

// c_a over the fast stage's stroke (AnalysisOptions::damping_over_stroke): its power-weighted
// mean over a sinusoidal stroke is a weighted average of c along the stroke, so it lies between
// the least and the largest c solved, and as the amplitude shrinks it tends to c_a at the
// equilibrium (the weights sum to one; c is smooth there).
TEST(GearSleeve, DampingOverTheStrokeAveragesAndTendsToTheLocalValue) {
  gear::GearDesign d = gear::load_gear_design(with_sleeve("stator", "copper", 0.3), "bore-sleeve.yaml");
  d.mesh_quality = zg::gear::MeshPreset::Coarse;
  gear::AnalysisOptions o;
  o.temperature_sweep = false, o.displacement_ratio = false, o.fast_local_stiffness = false;
  o.input_steps = 16, o.fast_step = 5e-3, o.max_doublings = 0, o.damping_over_stroke = true;
  for (const double input_amplitude : {1e-3, 1e-5}) {
    o.input_amplitude = input_amplitude;
    const gear::GearFigures g = gear::analyze_gear(d, o);
    ASSERT_FALSE(g.c_a_stroke.empty());
    const double lo = *std::min_element(g.c_a_stroke.begin(), g.c_a_stroke.end());
    const double hi = *std::max_element(g.c_a_stroke.begin(), g.c_a_stroke.end());
    std::printf("amplitude %.3f mm: c_a %.4f, c_a effective %.4f N s/m (along the stroke %.4f .. %.4f; check %.1e)\n",
                g.working_amplitude * 1e3, g.c_a, g.c_a_effective, lo, hi, g.c_a_effective_change);
    EXPECT_GE(g.c_a_effective, lo);
    EXPECT_LE(g.c_a_effective, hi);
    // Measured at 0.04 mm: 3e-6 apart, c varying by 1.6e-5 along that stroke.
    if (input_amplitude < 1e-4) {
      EXPECT_NEAR(g.c_a_effective, g.c_a, 5e-5 * g.c_a);
    }
  }
}

// --damping-structure (GearDesign::structure_in_field): the titanium tube, spacers, shaft and
// housing become regions of their stages. Titanium is air to the field, so as for a sleeve the
// stall force stays within the two meshes' convergence and c_a grows by exactly the titanium
// parts' own shares (superposition), and the note that they are left out goes.
TEST(GearSleeve, TheTitaniumStructureAddsItsOwnSharesAndLeavesTheFieldAlone) {
  const gear::GearDesign plain = gear::load_gear_design(kN4);
  gear::GearDesign with = plain;
  with.structure_in_field = true;
  const gear::GearFigures a = analyse(plain), b = analyse(with);
  ASSERT_TRUE(a.damping_done && b.damping_done);
  double ti_fast = 0, ti_input = 0;
  int parts = 0;
  for (const auto& s : b.damping_shares)
    if (s.material == "Ti6Al4V") ti_fast += s.c_fast, ti_input += s.c_input, ++parts;
  for (const char* r : {"tube", "shaft", "housing"}) EXPECT_NE(share(b, r), nullptr) << r;
  EXPECT_EQ(share(a, "tube"), nullptr);
  std::printf("stall %.3f / %.3f N; c_a %.4f -> %.4f N s/m, titanium (%d parts) %.4f (fast) %.4f (input)\n", a.stall_force,
              b.stall_force, a.c_a, b.c_a, parts, ti_fast, ti_input);
  EXPECT_GT(ti_fast, 0);
  // Tolerances as for the copper sleeve above (the meshes' convergence on this design).
  EXPECT_NEAR(b.stall_force, a.stall_force, 3e-4 * a.stall_force);
  EXPECT_NEAR(b.c_a - ti_fast, a.c_a, 2e-3 * a.c_a);
  EXPECT_NEAR(b.damping_matrix[0][0] - ti_input, a.damping_matrix[0][0], 2e-3 * a.damping_matrix[0][0]);
  const auto left_out = [](const gear::GearFigures& g) {
    for (const auto& n : g.notes)
      if (n.find("not in the field model") != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(left_out(a));
  EXPECT_FALSE(left_out(b));
  // A concentrator the period end cuts in two is one conductor for its skin-depth check: each
  // piece carries the whole part's thickness, that of the uncut ones (it passed as two thin
  // halves before, inflating c_a of the parts within their skin depth).
  // (This design's anti-periodic half cell cuts stator_conc0 / stator_conc3 and fast_conc0 /
  // fast_conc1 at its ends; stator_conc1 is whole.)
  for (const char* piece : {"stator_conc0_a", "stator_conc3", "fast_conc0_a", "fast_conc1"}) {
    ASSERT_NE(share(a, piece), nullptr) << piece;
    EXPECT_NEAR(share(a, piece)->thickness, share(a, "stator_conc1")->thickness, 1e-12) << piece;
  }
}
