// The function space: Lagrange P1 or P2 nodes on the triangle mesh, and the constraints
// that turn nodes into unknowns (GetDP would call these the function space and the
// constraints). A node is either free, fixed to A = 0 (the axis, a far boundary), or the
// periodic image of a node on the other z end (anti-periodic: with a sign of -1).
#pragma once
#include <array>
#include <vector>

#include "mesh/tri_mesh.hpp"

namespace zg::solver {

struct BoundarySpec {
  // What happens on the outer boundary (the arc of a half disk; r_max of a box, and the
  // z ends of a box that is not periodic).
  enum class Outer { Dirichlet, Asymptotic };  // A = 0, or the dipole-order open condition
  enum class Axial { None, Periodic, AntiPeriodic };
  Outer outer = Outer::Dirichlet;
  Axial axial = Axial::None;
};

struct BoundaryEdge {
  int a, b, mid;  // end nodes and (order 2) the mid node, else -1
};

struct FeSpace {
  int order = 1;
  std::vector<mesh::Point> nodes;              // vertices first, then (order 2) mid-edge nodes
  int num_vertices = 0;
  std::vector<std::array<int, 6>> elements;    // nodes_per_triangle(order) used
  // Per element: the corner coordinates its integrals use, and a sign per local node.
  // They differ from `nodes` only for elements that wrap across a periodic end (a sliding
  // band): such an element sees a node one period away, and with an anti-periodic field
  // its value with the opposite sign.
  std::vector<std::array<mesh::Point, 3>> corners;
  std::vector<std::array<signed char, 6>> local_sign;
  std::vector<int> dof;                        // per node: unknown index, or -1 for A = 0
  std::vector<double> sign;                    // per node: +1, or -1 for anti-periodic images
  int num_dofs = 0;
  std::vector<BoundaryEdge> outer_edges;       // where the outer condition applies
  std::vector<char> on_outer;                  // per node: lies on the outer boundary
  std::vector<int> periodic_image;             // per node on z_max: its z_min partner, else -1
};

// Builds nodes and constraints. Throws std::runtime_error if periodic edges do not match.
FeSpace build_fe_space(const mesh::TriMesh& mesh, const mesh::Domain& domain,
                       const BoundarySpec& bc, int order);

// The general form: constraints given explicitly. Per vertex: fixed (A = 0), periodic
// master (or -1; the vertex lies one period above its master), on the outer boundary.
// Per element corner: `wraps` periods added to the vertex's own position (band elements).
struct ExplicitConstraints {
  std::vector<char> fixed, outer;
  std::vector<int> master;
  bool antiperiodic = false;
};
FeSpace build_fe_space(const std::vector<mesh::Point>& vertices,
                       const std::vector<std::array<int, 3>>& triangles,
                       const std::vector<std::array<mesh::Point, 3>>& corners,
                       const std::vector<std::array<int, 3>>& wraps, const ExplicitConstraints& c,
                       int order);

// Recomputes node positions after the mesh vertices moved (same topology); elements
// take the new vertex positions as corners (unwrapped elements only).
void move_fe_nodes(FeSpace& space, const std::vector<mesh::Point>& vertices);

}  // namespace zg::solver
