#include "gear/gear_materials.hpp"

#include <cmath>

#include "model/material_library.hpp"

namespace zg::gear {

GearMaterial GearMaterialReader::definition(const YAML::Node& n, const std::string& key, const std::string& name) const {
  y_.require_map(n, key);
  GearMaterial m;
  m.name = name;
  const std::string type = y_.text(n["type"], key + ".type");
  const auto density = [&](bool required) {
    if (n["density_kg_per_m3"]) {
      m.density = y_.number(n["density_kg_per_m3"], key + ".density_kg_per_m3");
      if (m.density < 0 || m.density > 1e5) y_.fail(key + ".density_kg_per_m3", "expected 0 .. 1e5 kg/m^3");
    } else if (required) {
      y_.fail(key + ".density_kg_per_m3", "missing: masses need every material's density");
    }
  };
  // Conductivity (eddy damping): given, or the grade's; laminated parts carry no current.
  const auto electrical = [&]() {
    if (n["conductivity_S_per_m"]) {
      m.conductivity = y_.number(n["conductivity_S_per_m"], key + ".conductivity_S_per_m");
      if (m.conductivity < 0 || m.conductivity > 1e9)
        y_.fail(key + ".conductivity_S_per_m", "expected 0 .. 1e9 S/m (copper: 5.8e7)");
    }
    if (n["laminated"]) m.laminated = y_.boolean(n["laminated"], key + ".laminated");
  };
  if (type == "magnet") {
    y_.allow_keys(n, key, {"type", "grade", "Br_T", "mu_rec", "Hcj_kA_per_m", "knee_fraction_of_Hcj", "alpha_Br_pct_per_C",
                           "alpha_Hcj_pct_per_C", "T_max_C", "density_kg_per_m3", "conductivity_S_per_m", "laminated"});
    m.kind = GearMaterial::Kind::Magnet;
    if (n["grade"]) {
      const GearMaterial g = library(y_.text(n["grade"], key + ".grade"), key + ".grade");
      if (g.kind != GearMaterial::Kind::Magnet) y_.fail(key + ".grade", "'" + g.name + "' is not a magnet grade");
      m = g, m.name = name;
    } else if (!n["Br_T"]) {
      y_.fail(key + ".Br_T", "a magnet needs its remanence Br_T (or a shipped grade:)");
    }
    if (n["Br_T"]) m.Br = y_.positive(n["Br_T"], key + ".Br_T");
    if (m.Br > 2.5) y_.fail(key + ".Br_T", "above 2.5 T: not a permanent magnet");
    if (n["mu_rec"]) m.mu_rec = y_.positive(n["mu_rec"], key + ".mu_rec");
    if (n["Hcj_kA_per_m"]) m.Hcj = 1e3 * y_.positive(n["Hcj_kA_per_m"], key + ".Hcj_kA_per_m");
    if (n["knee_fraction_of_Hcj"])
      m.knee_fraction = model::parse_knee_fraction(y_, n["knee_fraction_of_Hcj"], key + ".knee_fraction_of_Hcj");
    if (n["alpha_Br_pct_per_C"]) m.alpha_Br = y_.number(n["alpha_Br_pct_per_C"], key + ".alpha_Br_pct_per_C") / 100;
    if (n["alpha_Hcj_pct_per_C"])
      m.alpha_Hcj = y_.number(n["alpha_Hcj_pct_per_C"], key + ".alpha_Hcj_pct_per_C") / 100;
    if (std::abs(m.alpha_Br) > 0.05 || std::abs(m.alpha_Hcj) > 0.05)
      y_.fail(key, "temperature coefficients beyond +-5 %/C are not plausible");
    if (n["T_max_C"]) m.T_max_C = y_.number(n["T_max_C"], key + ".T_max_C");
    density(!n["grade"]);
    electrical();
  } else if (type == "bh_table") {
    y_.allow_keys(n, key, {"type", "table", "file", "density_kg_per_m3", "conductivity_S_per_m", "laminated"});
    m.kind = GearMaterial::Kind::BHTable;
    if (n["table"]) {
      m.bh_table = y_.text(n["table"], key + ".table");
      if (!model::shipped_bh_table(m.bh_table)) y_.fail(key + ".table", "no shipped B-H table '" + m.bh_table + "' (try aisi1010)");
    } else if (n["file"]) {
      std::filesystem::path p = y_.text(n["file"], key + ".file");
      if (p.is_relative()) p = base_ / p;
      m.bh_file = std::filesystem::absolute(p).lexically_normal().string();  // stays valid wherever the expansion goes
      try {
        model::load_bh_table(m.bh_file);
      } catch (const std::exception& e) {
        y_.fail(key + ".file", e.what());
      }
    } else {
      y_.fail(key, "a bh_table material needs table: NAME or file: PATH");
    }
    density(true);
    electrical();
  } else if (type == "linear") {
    y_.allow_keys(n, key, {"type", "mu_r", "density_kg_per_m3", "conductivity_S_per_m", "laminated"});
    m.kind = GearMaterial::Kind::Linear;
    m.mu_r = y_.positive(n["mu_r"], key + ".mu_r");
    density(true);
    electrical();
  } else {
    y_.fail(key + ".type", "unknown material type '" + type + "' (magnet, bh_table, linear)");
  }
  return m;
}

GearMaterial GearMaterialReader::library(const std::string& name, const std::string& key) const {
  GearMaterial m;
  m.name = name;
  // Densities and conductivities as in data/other-materials.csv; titanium is magnetically air
  // (mu_r 1.00005).
  if (name == "AISI1010") {
    m.kind = GearMaterial::Kind::BHTable, m.bh_table = "aisi1010", m.density = 7870, m.conductivity = 6.5e6;
    if (!model::shipped_bh_table(m.bh_table)) y_.fail(key, "the shipped B-H table aisi1010 is missing from " + model::data_directory());
  } else if (name == "Ti6Al4V") {
    m.kind = GearMaterial::Kind::Linear, m.mu_r = 1, m.density = 4430, m.conductivity = 0.56e6;
  } else if (name == "copper") {
    m.kind = GearMaterial::Kind::Linear, m.mu_r = 1, m.density = 8960, m.conductivity = 58e6;
  } else if (name == "aluminium") {
    m.kind = GearMaterial::Kind::Linear, m.mu_r = 1, m.density = 2700, m.conductivity = 25e6;
  } else if (name == "air") {
    m.kind = GearMaterial::Kind::Linear, m.mu_r = 1, m.density = 0;
  } else {
    try {
      const model::MagnetGrade g = model::magnet_grade(name);
      m.kind = GearMaterial::Kind::Magnet;
      m.Br = g.Br_T, m.mu_rec = g.mu_rec, m.Hcj = 1e3 * g.Hcj_kA_per_m;
      m.alpha_Br = g.alpha_Br_per_C, m.alpha_Hcj = g.alpha_Hcj_per_C, m.T_ref_C = 20, m.T_max_C = g.T_max_C;
      m.density = g.density_kg_per_m3;
      m.conductivity = g.conductivity_S_per_m;
    } catch (const std::out_of_range&) {
      y_.fail(key, "unknown material or magnet grade '" + name +
                       "' (shipped: the NdFeB grades of data/magnets.csv such as N48H, AISI1010, Ti6Al4V, copper, aluminium, air; "
                       "or define it under materials:)");
    } catch (const std::exception& e) {
      y_.fail(key, e.what());
    }
  }
  return m;
}

// A reference by name (inline `materials:` first, then the library) or a definition in place.
GearMaterial GearMaterialReader::material(const YAML::Node& n, const std::string& key) const {
  if (!n) y_.fail(key, "missing");
  if (n.IsMap()) return definition(n, key, key);
  const std::string name = y_.text(n, key);
  const auto it = named_.find(name);
  return it != named_.end() ? it->second : library(name, key);
}

}  // namespace zg::gear
