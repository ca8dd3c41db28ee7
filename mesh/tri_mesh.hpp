// Plain value types of the mesh module: what a mesher needs and what it produces.
// The mesh module knows rectangles with integer labels and sizes; it knows nothing of
// magnets, materials or gears. Lengths are in metres (SI inside).
#pragma once
#include <array>
#include <vector>

namespace zg::mesh {

struct Point {
  double r = 0, z = 0;
};

// An axis-aligned labelled rectangle in the r-z half plane.
struct Rect {
  double r0 = 0, r1 = 0, z0 = 0, z1 = 0;
  int label = 0;      // >= 0; triangles inside carry it
  double size = 0;    // target element size inside (0: use the global size)
  double corner_size = 0;  // size at its corners (0: the spec's corner_factor times its size)
};

// The outer boundary of the meshed domain.
struct Domain {
  enum class Kind { HalfDisk, Box };
  Kind kind = Kind::Box;
  // HalfDisk: centre (0, z_centre), radius; the straight side is the axis r = 0.
  double z_centre = 0, radius = 0;
  // Box: r in [r_min, r_max], z in [z_min, z_max].
  double r_min = 0, r_max = 0, z_min = 0, z_max = 0;
  bool periodic_z = false;  // Box only: node positions on z_min and z_max made identical
  // Box only: the line r = r_min (r = r_max) gets uniformly spaced nodes, z_min + k (z_max -
  // z_min) / 2^m, m the least that the mesher's refinement asks for anywhere along it: a
  // sliding band's line, whose band is then the same, relabelled, every 2^-m of the length.
  bool uniform_bottom = false, uniform_top = false;
  int boundary_segments = 96;  // HalfDisk: polygon segments of the arc
};

struct MeshSpec {
  Domain domain;
  std::vector<Rect> rects;      // non-overlapping; the rest of the domain gets label -1
  std::vector<Rect> size_boxes; // extra size features (label unused): e.g. a sliding line
  double size = 2e-3;           // target size in and near the rectangles (m)
  double max_size = 0;          // cap far from them (m); 0: a tenth of the domain extent
  double min_size = 2e-4;       // the size field never asks for less
  double grading = 0.3;         // growth of the size away from a feature, per unit distance
  double corner_factor = 0.25;  // size at rectangle corners, relative to the rectangle's
  double gap_layers = 3.5;      // element layers asked for across a thin gap between rectangles
  double min_angle_deg = 25.0;  // Delaunay refinement quality bound (<= 28 terminates)
};

struct TriMesh {
  std::vector<Point> nodes;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise in (r, z)
  std::vector<int> labels;                    // per triangle: rectangle label, or -1
};

// Meshes the domain: constrained Delaunay triangulation of every rectangle edge, refined
// to the size field and the angle bound. Deterministic for a given spec.
// Throws std::invalid_argument for a spec it cannot mesh (overlaps, outside the domain).
TriMesh generate_mesh(const MeshSpec& spec);

// The size (m) the mesher aims for at a point: the smallest of the far-field cap and
// each feature's size (a rectangle, a thin gap) grown with the distance from it.
class SizeField {
 public:
  explicit SizeField(const MeshSpec& spec);
  double operator()(double r, double z) const;

 private:
  struct Box {
    double r0, r1, z0, z1, h;
  };
  std::vector<Box> boxes_;
  double global_, floor_, grading_;
};

}  // namespace zg::mesh
