// Lagrange triangles of order 1 and 2 on the reference triangle (xi, eta), and the
// quadrature rule used for every element integral.
//
// Why a degree-6 rule for both orders: the axisymmetric integrands carry the weight r and,
// through B_z = dA/dr + A/r, terms like A^2/r that are not polynomials. Twelve points keep
// the quadrature error well below the discretisation error next to the axis.
#pragma once
#include <array>
#include <vector>

namespace zg::solver {

struct QuadPoint {
  double xi, eta, weight;  // weights sum to 1/2 (the reference area)
};

const std::vector<QuadPoint>& triangle_rule();

// Local node order: vertices 0, 1, 2; then (order 2) mid-edges 01, 12, 20.
constexpr int nodes_per_triangle(int order) { return order == 1 ? 3 : 6; }

// Values and reference gradients of the shape functions at (xi, eta).
void shape_functions(int order, double xi, double eta, double* N, double* dN_dxi, double* dN_deta);

}  // namespace zg::solver
