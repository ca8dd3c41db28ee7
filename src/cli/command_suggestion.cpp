#include "cli/command_suggestion.hpp"

#include <algorithm>

namespace zg::cli {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string nearest_name(const std::string& typed, const std::vector<std::string>& names) {
  std::string best;
  std::size_t best_d = 0;
  for (const auto& n : names) {
    const std::size_t d = edit_distance(typed, n);
    if (best.empty() || d < best_d) best = n, best_d = d;
  }
  if (best_d > std::max<std::size_t>(2, typed.size() / 2)) return "";
  return best;
}

std::string unknown_command_message(const std::string& typed, const std::vector<std::string>& names) {
  const std::string near = nearest_name(typed, names);
  if (!near.empty()) return "unknown command '" + typed + "'; did you mean '" + near + "'?";
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return "unknown command '" + typed + "' (commands: " + list + "; zgear --help)";
}

}  // namespace zg::cli
