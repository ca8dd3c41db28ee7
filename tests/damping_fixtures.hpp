// The periodic model the eddy-damping command tests share: two NdFeB-like rings of opposite
// polarity (period 20 mm) and a copper tube outside them spanning z in [tube_z] (mm, e.g.
// "0, 20": the whole period).
#pragma once
#include <string>

namespace zg::testing {

inline std::string two_rings_and_copper_tube(const std::string& tube_z = "0, 20") {
  return R"(model: regions
materials:
  pm: {type: magnet, Br_T: 1.3, mu_rec: 1.0, conductivity_S_per_m: 0.67e6}
  cu: {type: linear, mu_r: 1, conductivity_S_per_m: 5.8e7}
regions:
  - {name: pm0, body: magnets, material: pm, magnetization: +z, r: [10, 20], z: [0.5, 9.5]}
  - {name: pm1, body: magnets, material: pm, magnetization: -z, r: [10, 20], z: [10.5, 19.5]}
  - {name: tube, body: tube, material: cu, r: [21, 22], z: [)" +
         tube_z + R"(]}
boundary: {type: periodic, z: [0, 20], r_max: 40}
mesh: {size: 0.5, min_size: 0.0625, order: 2}
)";
}

}  // namespace zg::testing
