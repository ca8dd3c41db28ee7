// Mirror symmetry of a periodic gear cell: a plane z = z_m with the same material at (r, z)
// and (r, 2 z_m - z), and the magnetisation mirrored (M_r -> -M_r, M_z kept: M is an axial
// vector) or mirrored and reversed everywhere (a gear's alternating stacks; reversing every
// magnet reverses B and keeps every force, quadratic in B with odd B-H laws). Where the cell at
// zero shifts has one, the configuration at shifts -x is the mirror image of the one at +x, so
// every axial force is odd, F(-x) = -F(x), and half of each curve follows from the other half.
// Checked by sampling the regions (an irrational-offset grid keeps samples off the edges),
// never assumed.
#pragma once
#include <optional>

#include "model/regions_model.hpp"

namespace zg::gear {

struct MirrorPlane {
  double z = 0;        // m
  bool reversed = false;  // magnetisation mirrored and reversed
};

// The first mirror plane found among the regions' edges and centres (periodic cells only).
std::optional<MirrorPlane> find_mirror_plane(const model::RegionsModel& cell);

}  // namespace zg::gear
