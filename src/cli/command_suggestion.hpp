// A mistyped command names the nearest real one: "unknown command 'analyse'; did you mean
// 'analyze'?".
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace zg::cli {

// Levenshtein distance: insertions, deletions and substitutions of one character.
std::size_t edit_distance(const std::string& a, const std::string& b);

// The name nearest to `typed` (the first of equals), or "" when even that one is so far
// (more than half of the typed word changed, at least 3 edits) that it was not what was meant.
std::string nearest_name(const std::string& typed, const std::vector<std::string>& names);

// The full message, without the "zgear: error: " prefix.
std::string unknown_command_message(const std::string& typed, const std::vector<std::string>& names);

}  // namespace zg::cli
