#include "model/material_library.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace zg::model {

std::string data_directory() {
  if (const char* d = std::getenv("ZGEAR_DATA")) return d;
  return ZGEAR_DATA_DIR;
}

namespace {
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}
}  // namespace

std::vector<std::string> magnet_grade_names() {
  const std::string path = data_directory() + "/magnets.csv";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the magnet library " + path);
  std::vector<std::string> names;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    names.push_back(split_csv(line).at(0));
  }
  return names;
}

MagnetGrade magnet_grade(const std::string& name) {
  const std::string path = data_directory() + "/magnets.csv";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the magnet library " + path);
  std::string line;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    auto cells = split_csv(line);
    if (header.empty()) {
      header = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < cells.size() && i < header.size(); ++i) row[header[i]] = cells[i];
    if (row["grade"] != name) continue;
    MagnetGrade g;
    g.name = name;
    g.Br_T = std::stod(row.at("Br_typ_T"));
    g.Br_min_T = std::stod(row.at("Br_min_T"));
    g.Br_max_T = std::stod(row.at("Br_max_T"));
    g.BHmax_min_kJ_per_m3 = std::stod(row.at("BHmax_min_kJ_per_m3"));
    g.Hcb_kA_per_m = std::stod(row.at("Hcb_min_kA_per_m"));
    g.Hcj_kA_per_m = std::stod(row.at("Hcj_min_kA_per_m"));
    g.mu_rec = std::stod(row.at("mu_rec"));
    g.alpha_Br_per_C = std::stod(row.at("alpha_Br_pct_per_C")) / 100;
    g.alpha_Hcj_per_C = std::stod(row.at("alpha_Hcj_pct_per_C")) / 100;
    g.T_max_C = std::stod(row.at("T_max_C"));
    g.density_kg_per_m3 = std::stod(row.at("density_kg_per_m3"));
    if (row.count("conductivity_MS_per_m")) g.conductivity_S_per_m = 1e6 * std::stod(row.at("conductivity_MS_per_m"));
    return g;
  }
  throw std::out_of_range("unknown magnet grade '" + name + "'");
}

std::shared_ptr<const solver::BHCurve> load_bh_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read B-H table " + path);
  std::vector<double> B, H;
  std::string line;
  int lineno = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    auto cells = split_csv(line);
    if (cells.size() < 2) throw std::invalid_argument("line " + std::to_string(lineno) + ": expected B,H");
    try {
      size_t p1, p2;
      const double b = std::stod(cells[0], &p1), h = std::stod(cells[1], &p2);
      B.push_back(b);
      H.push_back(h);
    } catch (const std::logic_error&) {
      if (header_seen || !B.empty())
        throw std::invalid_argument("line " + std::to_string(lineno) + ": not a number");
      header_seen = true;  // the column header
    }
  }
  return std::make_shared<const solver::BHCurve>(B, H);
}

std::shared_ptr<const solver::BHCurve> shipped_bh_table(const std::string& name) {
  const std::string path = data_directory() + "/bh/" + name + ".csv";
  if (!std::filesystem::exists(path)) return nullptr;
  return load_bh_table(path);
}

}  // namespace zg::model
