#include "gear/regions_yaml.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "gear/gear_design.hpp"
#include "solver/constants.hpp"

namespace zg::gear {
namespace {
// 12 significant digits: a double written and read back moves by < 1e-12 relative, and the
// same double is always written the same way, so regions that abut keep abutting.
std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.12g", v == 0 ? 0.0 : v);  // no "-0"
  return b;
}
std::string mm(double metres) { return num(metres * 1e3); }

// A YAML plain scalar is unsafe for arbitrary names: quote everything that is not [A-Za-z0-9_.-].
std::string key(const std::string& s) {
  bool plain = !s.empty() && s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-") ==
                                 std::string::npos && s[0] != '-' && s[0] != '.';
  if (plain) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return q + "\"";
}

std::string magnetization(double angle) {
  const double deg = angle * 180 / solver::kPi;
  if (std::abs(deg - 90) < 1e-9) return "+z";
  if (std::abs(deg + 90) < 1e-9) return "-z";
  if (std::abs(deg) < 1e-9) return "+r";
  return num(deg);
}
}  // namespace

void write_regions_yaml(std::ostream& out, const model::RegionsModel& m,
                        const std::map<std::string, std::string>& bh_source, const std::string& header,
                        const std::string& description) {
  std::istringstream h(header);
  for (std::string line; std::getline(h, line);) out << "# " << line << "\n";
  out << "model: regions\n";
  if (!description.empty()) out << "description: " << key(description) << "\n";
  out << "materials:\n";
  for (const auto& x : m.materials) {
    out << "  " << key(x.name) << ": {";
    switch (x.type) {
      case model::Material::Type::Magnet:
        out << "type: magnet, Br_T: " << num(x.Br) << ", mu_rec: " << num(x.mu_rec);
        if (x.Hcj > 0) out << ", Hcj_kA_per_m: " << num(x.Hcj / 1e3);
        if (x.Hcj > 0 && x.knee_fraction != model::Material::kDefaultKneeFraction)
          out << ", knee_fraction_of_Hcj: " << num(x.knee_fraction);
        break;
      case model::Material::Type::Linear: out << "type: linear, mu_r: " << num(x.mu_r); break;
      case model::Material::Type::BHTable: {
        const auto it = bh_source.find(x.name);
        if (it == bh_source.end()) throw std::logic_error("write_regions_yaml: no table source for '" + x.name + "'");
        out << "type: bh_table, " << it->second;
        break;
      }
    }
    if (x.density > 0) out << ", density_kg_per_m3: " << num(x.density);
    out << "}\n";
  }
  out << "regions:\n";
  for (const auto& r : m.regions) {
    out << "  - {name: " << key(r.name);
    if (!r.body.empty()) out << ", body: " << key(r.body);
    out << ", material: " << key(r.material);
    if (r.has_magnetization) out << ", magnetization: " << magnetization(r.magnetization_angle);
    out << ", r: [" << mm(r.r0) << ", " << mm(r.r1) << "], z: [" << mm(r.z0) << ", " << mm(r.z1) << "]";
    if (r.current_density != 0) out << ", current_density_A_per_mm2: " << num(r.current_density / 1e6);
    if (r.mesh_size > 0) out << ", mesh_size: " << mm(r.mesh_size);
    out << "}\n";
  }
  const auto& b = m.boundary;
  switch (b.type) {
    case model::Boundary::Type::Open:
    case model::Boundary::Type::Dirichlet:
      out << "boundary: {type: " << (b.type == model::Boundary::Type::Open ? "open" : "dirichlet") << ", radius: " << mm(b.radius)
          << ", z_centre: " << mm(b.z_centre) << "}\n";
      break;
    case model::Boundary::Type::Periodic:
    case model::Boundary::Type::AntiPeriodic:
      out << "boundary: {type: " << (b.type == model::Boundary::Type::Periodic ? "periodic" : "antiperiodic") << ", z: ["
          << mm(b.z0) << ", " << mm(b.z1) << "], r_max: " << mm(b.r_max) << "}\n";
      break;
  }
  out << "mesh: {size: " << mm(m.mesh.size) << ", min_size: " << mm(m.mesh.min_size) << ", order: " << m.mesh.order
      << ", min_angle_deg: " << num(m.mesh.min_angle_deg);
  if (m.mesh.grading > 0) out << ", grading: " << num(m.mesh.grading);
  out << "}\n";
}

void write_expanded_gear(std::ostream& out, const GearDesign& d, const model::RegionsModel& m,
                         const std::string& header) {
  std::map<std::string, std::string> src;
  for (const GearMaterial* x : {&d.stator.magnet, &d.stator.concentrator, &d.housing, &d.tooth, &d.spacer, &d.tube,
                                &d.fast.magnet, &d.fast.concentrator, &d.shaft})
    if (x->kind == GearMaterial::Kind::BHTable)
      src[x->name] = x->bh_file.empty() ? "table: " + x->bh_table : "file: " + key(x->bh_file);
  write_regions_yaml(out, m, src, header, d.description);
}

}  // namespace zg::gear
