// Issue 14: docs/gear-design.md lists every key of a gear design, section by section; this
// test holds it to the reader. For each section of the document, a key the reader does not
// know is put into that section of a complete design (every optional section present); the
// reader's refusal lists the keys it accepts there, which must be exactly the document's.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

#include "common/input_error.hpp"
#include "gear/gear_design.hpp"

using namespace zg;

namespace {
using Sections = std::map<std::string, std::set<std::string>>;

// "### `stator.housing`" or "### `materials.NAME` — type: magnet" or "### top level", then
// table rows "| `key` | ...".
Sections document_sections() {
  std::ifstream in(std::string(ZGEAR_SOURCE_DIR) + "/docs/gear-design.md");
  EXPECT_TRUE(in.good());
  Sections s;
  std::string section, line;
  const std::regex heading(R"(^### (?:`([^`]+)`(?: — type: (\w+))?|top level)\s*$)"), row(R"(^\| `([^`]+)` \|)");
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_match(line, m, heading)) section = m[1].str() + (m[2].matched ? ":" + m[2].str() : "");
    else if (line.rfind("### ", 0) == 0) ADD_FAILURE() << "a heading the test cannot read: " << line;
    else if (std::regex_search(line, m, row)) s[section].insert(m[1].str());
  }
  return s;
}

// A design with every optional section: the prototype, sleeves, an operating case and one
// inline material of each type.
YAML::Node complete_design() {
  YAML::Node d = YAML::LoadFile(std::string(ZGEAR_SOURCE_DIR) + "/designs/ztva-prototype.yaml");
  d["stator"]["sleeve"] = YAML::Load("{material: copper, thickness_mm: 0.2}");
  d["fast"]["sleeve"] = YAML::Load("{material: copper, thickness_mm: 0.2}");
  d["operating_case"] = YAML::Load("{input_amplitude_mm: 1, source: a test}");
  d["materials"]["M_magnet"] = YAML::Load("{type: magnet, grade: N48H}");
  d["materials"]["M_bh_table"] = YAML::Load("{type: bh_table, table: aisi1010, density_kg_per_m3: 7870}");
  d["materials"]["M_linear"] = YAML::Load("{type: linear, mu_r: 1, density_kg_per_m3: 1}");
  return d;
}

// The node a section names ("" the top level, "materials.NAME:magnet" the inline magnet).
YAML::Node section_node(YAML::Node root, const std::string& section) {
  if (section.empty()) return root;
  if (section.rfind("materials.NAME:", 0) == 0) return root["materials"]["M_" + section.substr(15)];
  YAML::Node n = root;
  size_t a = 0;
  for (size_t b; (b = section.find('.', a)) != std::string::npos; a = b + 1) n.reset(n[section.substr(a, b - a)]);
  n.reset(n[section.substr(a)]);
  return n;
}

std::set<std::string> accepted_by_reader(const std::string& section) {
  YAML::Node d = complete_design();
  YAML::Node n = section_node(d, section);
  EXPECT_TRUE(n.IsMap()) << section;
  n["zz_not_a_key"] = 1;
  try {
    gear::load_gear_design(d, "reference.yaml");
  } catch (const InputError& e) {
    const std::string w = e.what(), tag = "expected one of: ";
    const size_t at = w.find(tag);
    EXPECT_NE(w.find("zz_not_a_key"), std::string::npos) << w;
    if (at == std::string::npos) return {};
    std::set<std::string> keys;
    std::string list = w.substr(at + tag.size());
    list = list.substr(0, list.find(')'));
    for (size_t a = 0, b; a < list.size(); a = b + 2) {
      b = list.find(", ", a);
      if (b == std::string::npos) b = list.size();
      keys.insert(list.substr(a, b - a));
    }
    return keys;
  }
  ADD_FAILURE() << "an unknown key in section '" << section << "' was accepted";
  return {};
}
}  // namespace

TEST(GearKeyReference, TheCompleteDesignIsValid) { EXPECT_NO_THROW(gear::load_gear_design(complete_design(), "reference.yaml")); }

TEST(GearKeyReference, EverySectionListsExactlyTheKeysTheReaderAccepts) {
  const Sections doc = document_sections();
  EXPECT_EQ(doc.size(), 17u);  // the sections of gear_design.cpp's reader: none may go missing
  for (const auto& [section, keys] : doc) EXPECT_EQ(keys, accepted_by_reader(section)) << "section '" << section << "'";
}
