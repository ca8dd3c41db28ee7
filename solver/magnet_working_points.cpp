#include "solver/magnet_working_points.hpp"

#include <cmath>
#include <limits>

#include "solver/reference_element.hpp"

namespace zg::solver {

std::vector<double> magnet_field_along_magnetisation(const MagnetostaticSystem& sys, const Eigen::VectorXd& x) {
  const int ne = static_cast<int>(sys.labels().size());
  std::vector<double> out(ne, std::numeric_limits<double>::infinity());
  const std::vector<double> A = sys.field_values(x);
  for (int e = 0; e < ne; ++e) {
    const MaterialLaw& law = sys.physics_of_element(e).law;
    if (law.kind != MaterialLaw::Kind::Magnet) continue;
    const double br = std::hypot(law.br_r, law.br_z);
    if (br <= 0) continue;
    double sum = 0, wsum = 0;
    for (const QuadPoint& q : triangle_rule()) {
      double Br, Bz, r, z;
      sys.flux_density(e, A, q.xi, q.eta, Br, Bz, r, z);
      const MaterialPoint p = evaluate(law, Br, Bz);
      sum += q.weight * r * (p.Hr * law.br_r + p.Hz * law.br_z) / br;  // the ring's volume weight r
      wsum += q.weight * r;
    }
    out[e] = sum / wsum;
  }
  return out;
}

}  // namespace zg::solver
