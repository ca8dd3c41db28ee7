#include "solver/reference_element.hpp"

namespace zg::solver {

const std::vector<QuadPoint>& triangle_rule() {
  // Dunavant's degree-6 rule, 12 points (barycentric orbits), weights for area 1/2.
  static const std::vector<QuadPoint> rule = [] {
    std::vector<QuadPoint> q;
    auto orbit3 = [&](double a, double w) {
      const double b = 1 - 2 * a;
      q.push_back({a, a, w / 2});
      q.push_back({a, b, w / 2});
      q.push_back({b, a, w / 2});
    };
    auto orbit6 = [&](double a, double b, double w) {
      const double c = 1 - a - b;
      const double p[6][2] = {{a, b}, {b, a}, {a, c}, {c, a}, {b, c}, {c, b}};
      for (auto& x : p) q.push_back({x[0], x[1], w / 2});
    };
    orbit3(0.249286745170910, 0.116786275726379);
    orbit3(0.063089014491502, 0.050844906370207);
    orbit6(0.053145049844817, 0.310352451033784, 0.082851075618374);
    return q;
  }();
  return rule;
}

void shape_functions(int order, double xi, double eta, double* N, double* dx, double* de) {
  const double l0 = 1 - xi - eta, l1 = xi, l2 = eta;
  if (order == 1) {
    N[0] = l0, N[1] = l1, N[2] = l2;
    dx[0] = -1, dx[1] = 1, dx[2] = 0;
    de[0] = -1, de[1] = 0, de[2] = 1;
    return;
  }
  N[0] = l0 * (2 * l0 - 1);
  N[1] = l1 * (2 * l1 - 1);
  N[2] = l2 * (2 * l2 - 1);
  N[3] = 4 * l0 * l1;
  N[4] = 4 * l1 * l2;
  N[5] = 4 * l2 * l0;
  // d/dxi: dl0 = -1, dl1 = 1, dl2 = 0;  d/deta: dl0 = -1, dl1 = 0, dl2 = 1
  dx[0] = -(4 * l0 - 1), dx[1] = 4 * l1 - 1, dx[2] = 0;
  dx[3] = 4 * (l0 - l1), dx[4] = 4 * l2, dx[5] = -4 * l2;
  de[0] = -(4 * l0 - 1), de[1] = 0, de[2] = 4 * l2 - 1;
  de[3] = -4 * l1, de[4] = 4 * l1, de[5] = 4 * (l0 - l2);
}

}  // namespace zg::solver
