#include "gear/mirror_symmetry.hpp"

#include <cmath>

namespace zg::gear {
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

bool symmetric_about(const model::RegionsModel& m, double zm, double sign) {
  const double p = m.boundary.z1 - m.boundary.z0, R = m.boundary.r_max;
  constexpr int kNr = 157, kNz = 401;
  for (int i = 0; i < kNr; ++i)
    for (int k = 0; k < kNz; ++k) {
      const double r = R * (i + 0.3183) / kNr, z = m.boundary.z0 + p * (k + 0.4142) / kNz;
      const int a = region_at(m, r, z), b = region_at(m, r, 2 * zm - z);
      if ((a < 0) != (b < 0)) return false;
      if (a < 0) continue;
      const auto &qa = m.regions[a], &qb = m.regions[b];
      if (qa.material != qb.material || qa.body != qb.body || qa.has_magnetization != qb.has_magnetization)
        return false;
      if (qa.has_magnetization &&
          (std::abs(-sign * std::cos(qa.magnetization_angle) - std::cos(qb.magnetization_angle)) > 1e-9 ||
           std::abs(sign * std::sin(qa.magnetization_angle) - std::sin(qb.magnetization_angle)) > 1e-9))
        return false;
    }
  return true;
}

}  // namespace

std::optional<MirrorPlane> find_mirror_plane(const model::RegionsModel& m) {
  if (m.boundary.type != model::Boundary::Type::Periodic || m.regions.empty()) return std::nullopt;
  for (const auto& q : m.regions)
    for (double z : {q.z0, q.z1, 0.5 * (q.z0 + q.z1)})
      for (double sign : {1.0, -1.0})
        if (symmetric_about(m, z, sign)) return MirrorPlane{z, sign < 0};
  return std::nullopt;
}

}  // namespace zg::gear
