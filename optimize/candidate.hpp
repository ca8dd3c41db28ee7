// A candidate design: the base design's YAML document with the free parameters and the counts
// written in at their key paths, then parsed by the ordinary gear-design parser (so every
// candidate is checked exactly as a user's file would be).
#pragma once
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "sizing_spec.hpp"

namespace zg::opt {

// The node at a dotted key path ("stator.housing.r_outer_mm"), or a null node.
YAML::Node node_at(const YAML::Node& root, const std::string& dotted);

// The base document states its common length directly (common_length_mm) and no pitch keys,
// so that changing the counts keeps L and changes the pitches.
void normalise_common_length(YAML::Node& root, const gear::GearDesign& parsed);

// Parameter values in their keys' units (mm, or a fraction, or a count) from normalised x in [0, 1].
std::vector<double> parameter_values(const SizingSpec& s, const std::vector<double>& x);
// And back (clamped to [0, 1]).
std::vector<double> normalised(const SizingSpec& s, const std::vector<double>& values);

// The candidate's document. Without a pitch_fraction parameter the teeth keep the base design's
// tooth fraction of the pitch when the counts change.
YAML::Node candidate_document(const SizingSpec& s, const CountCombination& c, const std::vector<double>& values);

// The shaft, tube and housing lengths that follow the candidate's stacks (SizingSpec::
// derive_lengths): each keeps the base design's margin over what it must hold.
void derive_lengths(const SizingSpec& s, YAML::Node& doc);

// Parses a candidate; InputError when the geometry is invalid.
gear::GearDesign parse_candidate(const SizingSpec& s, const YAML::Node& doc);

}  // namespace zg::opt
