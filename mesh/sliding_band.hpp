// Meshes that slide past each other without re-meshing (the moving band).
//
// The domain is cut at radii inside the air gaps into annular strips, each periodic over
// the same z period and meshed once, in its own frame. A strip moves by translating its
// mesh along z: its elements, and so their matrices, do not change (the axisymmetric
// weight depends on r only). Between two strips a thin band of triangles is rebuilt for
// every set of shifts by zipping the node sequences of the two facing lines; only the
// band's connectivity changes, and it changes only when a node of one line passes a node
// of the other. The band wraps around the period: a band triangle may see a node one
// period away (`wraps`), which an anti-periodic field sees with the opposite sign.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "mesh/tri_mesh.hpp"

namespace zg::mesh {

struct StripMesh {
  TriMesh mesh;                   // in the strip's own frame
  double r_lo = 0, r_hi = 0, z0 = 0, period = 0;
  std::vector<int> bottom, top;   // vertices on r = r_lo and r = r_hi, by z, z0 .. z0 + period
  std::vector<int> master;        // per vertex on z0 + period: its image on z0; else -1
};

// Meshes one strip: spec.domain must be a periodic Box. Throws like generate_mesh.
StripMesh mesh_strip(const MeshSpec& spec);

struct SlidingMesh {
  std::vector<Point> vertices;                 // strip vertices, each strip shifted
  std::vector<std::array<int, 3>> triangles;   // strips' triangles, then the bands'
  std::vector<int> labels;                     // band triangles: band_label
  std::vector<std::array<Point, 3>> corners;   // coordinates each triangle integrates over
  std::vector<std::array<int, 3>> wraps;       // periods added to each corner's vertex
  std::vector<int> master;                     // per vertex: periodic master, or -1
  std::vector<int> first_vertex;               // per strip: index of its first vertex
  int strip_triangles = 0;                     // triangles before the bands start
  std::string topology;                        // equal strings: equal connectivity
};

// Joins strips (ordered by radius, each strip's r_hi below the next one's r_lo) shifted
// by `shifts` (m, one per strip) with bands labelled band_label.
SlidingMesh join_strips(const std::vector<StripMesh>& strips, const std::vector<double>& shifts,
                        int band_label);

// The band lattice of strip `moving` (index into `strips`): where every line facing a band
// on either side of it is uniform from the first strip's z0 (nodes z0 + k period / n_line,
// within 1e-9 of the period; mesh::Domain::uniform_bottom / uniform_top) and the coarsest
// line's count divides the others', that line's spacing S; else 0. A shift by S maps every
// such line onto itself: each band is the same, relabelled, so the sawtooth a sliding band
// adds to forces between two re-zips is the same at shifts S apart and cancels from their
// differences (to the field's change over S).
double band_lattice(const std::vector<StripMesh>& strips, int moving);

}  // namespace zg::mesh
