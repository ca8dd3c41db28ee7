// Which triangle of a mesh holds a point, and where in it (barycentric coordinates): for
// evaluating a finite element field at points of another mesh (a solution carried from one
// mesh to another as a Newton start, study/solution_transfer.cpp).
//
// A uniform grid of buckets over the triangles' bounding box, each bucket listing the
// triangles whose bounding boxes overlap it: a query tests the triangles of its bucket.
// A point just outside every triangle (round-off on a boundary, a curved boundary's chord)
// is given the nearest triangle of its bucket and the ones around it, its barycentric
// coordinates clamped into the triangle.
#pragma once
#include <array>
#include <vector>

#include "mesh/tri_mesh.hpp"

namespace zg::solver {

class TriangleLocator {
 public:
  explicit TriangleLocator(std::vector<std::array<mesh::Point, 3>> triangles);
  // The triangle holding p (index into the constructor's list) and p's barycentric
  // coordinates in it; -1 when no triangle lies in p's bucket or the ones around it.
  int locate(const mesh::Point& p, std::array<double, 3>& barycentric) const;

 private:
  std::vector<std::array<mesh::Point, 3>> tri_;
  double r0_ = 0, z0_ = 0, cell_ = 1;
  int nr_ = 0, nz_ = 0;
  std::vector<int> start_, items_;  // bucket b holds items_[start_[b] .. start_[b + 1])
  int bucket(double r, double z, int& ir, int& iz) const;
};

}  // namespace zg::solver
