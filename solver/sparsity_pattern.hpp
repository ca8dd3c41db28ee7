// The lower triangle's sparsity pattern of an FE space's element matrices, and where each
// element's local (i, j) lands in it (the scatter map assembly adds through).
//
// A sliding mesh keeps its strips' elements, and their unknowns, at every position: only
// the band's elements are new. LeadingPattern is the pattern of a space's first elements,
// built once; the pattern of a later space that starts with the same elements on the same
// unknowns is then that one with the new elements' entries merged in, most columns copied
// and their scatter offset, instead of every entry bucketed, sorted and searched again.
#pragma once
#include <Eigen/Sparse>
#include <cstdint>
#include <vector>

#include "solver/fe_space.hpp"

namespace zg::solver {

struct ElementPattern {
  Eigen::SparseMatrix<double> pattern;  // lower triangle, values zero
  std::vector<int> scatter;             // per element, npe * npe slots: index into the values, or -1
};

struct LeadingPattern {
  int elements = 0;         // the space's first elements it covers
  std::uint64_t signature = 0;  // of their unknowns (leading_signature)
  ElementPattern part;      // their pattern (over the space's unknowns) and scatter map
};

// Every element's entries, and the outer boundary's edges' (an open boundary's terms).
ElementPattern element_pattern(const FeSpace& space);
// The first `elements` elements' entries (no edges), kept for later spaces that start with them.
LeadingPattern leading_pattern(const FeSpace& space, int elements);
// The pattern of every element of `space`, the leading ones' taken from `leading`; equal to
// element_pattern(space). Falls back to element_pattern where the space's first elements
// are not leading's (another signature, too few unknowns).
ElementPattern element_pattern(const FeSpace& space, const LeadingPattern& leading);
// A signature of the first `elements` elements' unknowns (equal signatures: equal unknowns,
// but for a hash collision).
std::uint64_t leading_signature(const FeSpace& space, int elements);

}  // namespace zg::solver
