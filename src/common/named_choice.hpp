// A closed choice: an enum class whose values are 0 .. n-1, named by a list in the enum's
// order. Parse by name (an error that lists the choices otherwise), print, and the list as a
// sentence for messages. The mesh presets, the scopes and the search algorithms are such
// choices; each keeps its own names and its own parse / to_string, written with these.
#pragma once
#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace zg {

// "a, b or c".
inline std::string choices_text(const std::vector<std::string>& names) {
  std::string t;
  for (size_t i = 0; i < names.size(); ++i) t += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return t;
}

// std::invalid_argument "unknown <what> '<s>' (<choices>)" when s is not one of the names.
template <class Enum>
Enum parse_choice(const std::vector<std::string>& names, const std::string& s, const std::string& what) {
  const auto it = std::find(names.begin(), names.end(), s);
  if (it == names.end()) throw std::invalid_argument("unknown " + what + " '" + s + "' (" + choices_text(names) + ")");
  return static_cast<Enum>(it - names.begin());
}

template <class Enum>
const std::string& choice_name(const std::vector<std::string>& names, Enum e) {
  return names.at(static_cast<size_t>(e));
}

}  // namespace zg
