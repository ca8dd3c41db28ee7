#include "model/regions_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "model/material_library.hpp"
#include "model/yaml_access.hpp"
#include "solver/constants.hpp"

namespace zg::model {

double parse_knee_fraction(const YamlAccess& y, const YAML::Node& n, const std::string& key) {
  const double f = y.number(n, key);
  // Hk/Hcj of a real sintered magnet lies between about 0.5 (a poor loop) and 1 (square);
  // the knee cannot lie beyond Hcj.
  if (!(f >= 0.5 && f <= 1)) y.fail(key, fmt::format("expected 0.5 .. 1 (the knee Hk as a fraction of Hcj), got {}", f));
  return f;
}

namespace {
std::string fmt_mm(double metres) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", metres * 1e3);
  return b;
}
constexpr double kMm = 1e-3;
// Plausibility bounds that keep the mesher's arithmetic finite and its work bounded.
constexpr double kMaxLength = 1e3;       // m (1e6 mm): any coordinate, radius or period
constexpr double kMinMeshSize = 1e-6;    // m (1e-3 mm): mesh.size, mesh.min_size, regions' mesh_size
constexpr double kMinGrading = 0.05;     // below it the graded mesh is nearly uniform: millions of elements
constexpr double kFeatureFraction = 0.1; // regions and gaps thinner than mesh.min_size * this are refused

Material parse_material(const YamlAccess& y, const std::string& name, const YAML::Node& n,
                        const std::string& base_dir) {
  const std::string key = "materials." + name;
  y.require_map(n, key);
  Material m;
  m.name = name;
  const std::string type = y.text(n["type"], key + ".type");
  m.density = y.number_or(n, "density_kg_per_m3", key + ".density_kg_per_m3", 0);
  m.conductivity = y.number_or(n, "conductivity_S_per_m", key + ".conductivity_S_per_m", 0);
  if (m.conductivity < 0 || m.conductivity > 1e9)
    y.fail(key + ".conductivity_S_per_m", "expected 0 .. 1e9 S/m (copper: 5.8e7)");
  if (n["laminated"]) m.laminated = y.boolean(n["laminated"], key + ".laminated");
  if (type == "magnet") {
    y.allow_keys(n, key, {"type", "Br_T", "mu_rec", "grade", "Hcj_kA_per_m", "knee_fraction_of_Hcj", "density_kg_per_m3",
                          "conductivity_S_per_m", "laminated"});
    m.type = Material::Type::Magnet;
    if (n["grade"]) {
      try {
        const MagnetGrade g = magnet_grade(y.text(n["grade"], key + ".grade"));
        m.Br = g.Br_T, m.mu_rec = g.mu_rec, m.Hcj = g.Hcj_kA_per_m * 1e3;
        if (m.density == 0) m.density = g.density_kg_per_m3;
        if (!n["conductivity_S_per_m"]) m.conductivity = g.conductivity_S_per_m;
      } catch (const std::out_of_range& e) {
        y.fail(key + ".grade", e.what());
      }
    } else if (!n["Br_T"]) {
      y.fail(key + ".Br_T", "a magnet needs its remanence Br_T (or a shipped grade:)");
    }
    if (n["Br_T"]) m.Br = y.positive(n["Br_T"], key + ".Br_T");
    if (n["mu_rec"]) m.mu_rec = y.positive(n["mu_rec"], key + ".mu_rec");
    if (n["Hcj_kA_per_m"]) m.Hcj = 1e3 * y.positive(n["Hcj_kA_per_m"], key + ".Hcj_kA_per_m");
    if (n["knee_fraction_of_Hcj"]) m.knee_fraction = parse_knee_fraction(y, n["knee_fraction_of_Hcj"], key + ".knee_fraction_of_Hcj");
  } else if (type == "linear") {
    y.allow_keys(n, key, {"type", "mu_r", "density_kg_per_m3", "conductivity_S_per_m", "laminated"});
    m.type = Material::Type::Linear;
    m.mu_r = y.positive(n["mu_r"], key + ".mu_r");
  } else if (type == "bh_table") {
    y.allow_keys(n, key, {"type", "table", "file", "density_kg_per_m3", "conductivity_S_per_m", "laminated"});
    m.type = Material::Type::BHTable;
    try {
      if (n["table"]) {
        const std::string t = y.text(n["table"], key + ".table");
        m.curve = shipped_bh_table(t);
        if (!m.curve) y.fail(key + ".table", "no shipped B-H table named '" + t + "' (try aisi1010)");
      } else if (n["file"]) {
        std::filesystem::path p = y.text(n["file"], key + ".file");
        if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
        m.curve = load_bh_table(p.string());
      } else {
        y.fail(key, "a bh_table material needs table: NAME or file: PATH");
      }
    } catch (const std::exception& e) {
      if (dynamic_cast<const InputError*>(&e)) throw;
      y.fail(key + (n["table"] ? ".table" : ".file"), e.what());
    }
  } else {
    y.fail(key + ".type", "unknown material type '" + type + "' (magnet, linear, bh_table)");
  }
  return m;
}

double parse_magnetization(const YamlAccess& y, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) y.fail(key, "expected +z, -z, +r, -r or an angle in degrees");
  const std::string s = n.Scalar();
  if (s == "+z" || s == "z") return solver::kPi / 2;
  if (s == "-z") return -solver::kPi / 2;
  if (s == "+r" || s == "r") return 0;
  if (s == "-r") return solver::kPi;
  return y.number(n, key) * solver::kPi / 180;
}

Region parse_region(const YamlAccess& y, const RegionsModel& m, const YAML::Node& n, int i) {
  const std::string key = "regions[" + std::to_string(i) + "]";
  y.require_map(n, key);
  y.allow_keys(n, key, {"name", "body", "material", "magnetization", "r", "z",
                        "current_density_A_per_mm2", "mesh_size"});
  Region r;
  r.name = n["name"] ? y.text(n["name"], key + ".name") : "region" + std::to_string(i);
  r.material = y.text(n["material"], key + ".material");
  const auto it = std::find_if(m.materials.begin(), m.materials.end(),
                               [&](const Material& x) { return x.name == r.material; });
  if (it == m.materials.end()) y.fail(key + ".material", "unknown material '" + r.material + "'");
  const auto [r0, r1] = y.interval(n["r"], key + ".r");
  const auto [z0, z1] = y.interval(n["z"], key + ".z");
  if (r0 < 0) y.fail(key + ".r", "radii must be >= 0");
  r.r0 = r0 * kMm, r.r1 = r1 * kMm, r.z0 = z0 * kMm, r.z1 = z1 * kMm;
  if (n["magnetization"]) {
    if (it->type != Material::Type::Magnet) y.fail(key + ".magnetization", "only magnets have a magnetization");
    r.magnetization_angle = parse_magnetization(y, n["magnetization"], key + ".magnetization");
    r.has_magnetization = true;
  } else if (it->type == Material::Type::Magnet) {
    y.fail(key + ".magnetization", "a magnet region needs its magnetization (+z, -z, +r, -r, degrees)");
  }
  if (n["current_density_A_per_mm2"])
    r.current_density = 1e6 * y.number(n["current_density_A_per_mm2"], key + ".current_density_A_per_mm2");
  if (n["mesh_size"]) {
    r.mesh_size = kMm * y.positive(n["mesh_size"], key + ".mesh_size");
    if (r.mesh_size < kMinMeshSize) y.fail(key + ".mesh_size", "must be at least 0.001 mm");
  }
  const bool passive = it->is_vacuum() && r.current_density == 0;
  r.body = n["body"] ? y.text(n["body"], key + ".body") : (passive ? "" : r.name);
  return r;
}

void parse_boundary(const YamlAccess& y, RegionsModel& m, const YAML::Node& n) {
  y.require_map(n, "boundary");
  const std::string type = y.text(n["type"], "boundary.type");
  auto& b = m.boundary;
  if (type == "open" || type == "dirichlet") {
    y.allow_keys(n, "boundary", {"type", "radius", "z_centre"});
    b.type = type == "open" ? Boundary::Type::Open : Boundary::Type::Dirichlet;
    b.radius = kMm * y.positive(n["radius"], "boundary.radius");
    if (b.radius > kMaxLength) y.fail("boundary.radius", "must be at most 1e6 mm");
    double zlo = 1e300, zhi = -1e300;
    for (const auto& r : m.regions) zlo = std::min(zlo, r.z0), zhi = std::max(zhi, r.z1);
    b.z_centre = n["z_centre"] ? kMm * y.number(n["z_centre"], "boundary.z_centre")
                               : (m.regions.empty() ? 0 : 0.5 * (zlo + zhi));
    if (std::abs(b.z_centre) > kMaxLength) y.fail("boundary.z_centre", "must lie within +-1e6 mm");
  } else if (type == "periodic" || type == "antiperiodic") {
    y.allow_keys(n, "boundary", {"type", "z", "r_max"});
    b.type = type == "periodic" ? Boundary::Type::Periodic : Boundary::Type::AntiPeriodic;
    const auto [z0, z1] = y.interval(n["z"], "boundary.z");
    b.z0 = kMm * z0, b.z1 = kMm * z1;
    if (std::max(std::abs(b.z0), std::abs(b.z1)) > kMaxLength) y.fail("boundary.z", "must lie within +-1e6 mm");
    b.r_max = kMm * y.positive(n["r_max"], "boundary.r_max");
    if (b.r_max > kMaxLength) y.fail("boundary.r_max", "must be at most 1e6 mm");
  } else {
    y.fail("boundary.type", "unknown boundary type '" + type + "' (open, dirichlet, periodic, antiperiodic)");
  }
}

void check_geometry(const YamlAccess& y, const RegionsModel& m) {
  const auto& b = m.boundary;
  const double tol = 1e-12;
  // A region or a gap much thinner than the refinement floor makes Delaunay refinement
  // (angle bound) fill its whole length with elements of its width: refuse it.
  const double feature = kFeatureFraction * m.mesh.min_size;
  const auto mm = [](double v) { return fmt_mm(v); };
  const auto thin = [&](double w) { return w > 0 && w < feature; };
  const std::string floor_note = " (less than mesh.min_size / 10 = " + mm(feature) + " mm; the mesh cannot resolve it)";
  for (size_t i = 0; i < m.regions.size(); ++i) {
    const auto& r = m.regions[i];
    const std::string key = "regions[" + std::to_string(i) + "]";
    if (std::max(std::abs(r.z0), std::abs(r.z1)) > kMaxLength) y.fail(key + ".z", "must lie within +-1e6 mm");
    if (r.r1 > kMaxLength) y.fail(key + ".r", "must lie within 1e6 mm of the axis");
    if (r.r1 - r.r0 < feature) y.fail(key + ".r", "region '" + r.name + "' is " + mm(r.r1 - r.r0) + " mm wide" + floor_note);
    if (r.z1 - r.z0 < feature) y.fail(key + ".z", "region '" + r.name + "' is " + mm(r.z1 - r.z0) + " mm high" + floor_note);
    if (thin(r.r0))
      y.fail(key + ".r", "region '" + r.name + "' leaves a gap of " + mm(r.r0) + " mm to the axis" + floor_note);
    if (b.type == Boundary::Type::Periodic || b.type == Boundary::Type::AntiPeriodic) {
      if (thin(b.r_max - r.r1))
        y.fail(key + ".r", "region '" + r.name + "' leaves a gap of " + mm(b.r_max - r.r1) + " mm to boundary.r_max" + floor_note);
      if (thin(r.z0 - b.z0) || thin(b.z1 - r.z1))
        y.fail(key + ".z", "region '" + r.name + "' leaves a thin gap to the period ends boundary.z" + floor_note);
    }
    if (b.type == Boundary::Type::Periodic || b.type == Boundary::Type::AntiPeriodic) {
      if ((r.z0 < b.z0 - tol && r.z1 > b.z0 + tol) || (r.z0 < b.z1 - tol && r.z1 > b.z1 + tol))
        y.fail(key + ".z", "region '" + r.name + "' is cut by the periodic boundary; split it at the period ends");
      if (r.z0 < b.z0 - tol || r.z1 > b.z1 + tol)
        y.fail(key + ".z", "region '" + r.name + "' lies outside the period boundary.z");
      if (r.r1 > b.r_max + tol) y.fail(key + ".r", "region '" + r.name + "' extends beyond boundary.r_max");
    } else {
      const double far = std::hypot(r.r1, std::max(std::abs(r.z0 - b.z_centre), std::abs(r.z1 - b.z_centre)));
      if (far >= 0.98 * b.radius)
        y.fail(key, "region '" + r.name + "' reaches outside the boundary radius (or too close to it)");
    }
    for (size_t j = 0; j < i; ++j) {
      const auto& q = m.regions[j];
      const double ov_r = std::min(q.r1, r.r1) - std::max(q.r0, r.r0);
      const double ov_z = std::min(q.z1, r.z1) - std::max(q.z0, r.z0);
      if (ov_r > tol && ov_z > tol)
        y.fail(key, "region '" + r.name + "' overlaps region '" + q.name + "'");
      // facing each other across a thin gap: -ov is the gap width
      if ((ov_z > tol && thin(-ov_r)) || (ov_r > tol && thin(-ov_z)))
        y.fail(key, "region '" + r.name + "' and region '" + q.name + "' are separated by a gap of " +
                        mm(ov_z > tol ? -ov_r : -ov_z) + " mm" + floor_note);
    }
  }
}

}  // namespace

const Material& RegionsModel::material_of(const Region& r) const {
  for (const auto& m : materials)
    if (m.name == r.material) return m;
  throw std::logic_error("material lookup after validation failed");
}

int RegionsModel::body_index(const std::string& name) const {
  for (size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i] == name) return static_cast<int>(i);
  return -1;
}

RegionsModel load_regions_model(const std::string& path) {
  const YamlAccess y(path);
  const YAML::Node root = y.load();
  y.allow_keys(root, "", {"model", "materials", "regions", "boundary", "mesh", "description"});
  const std::string kind = y.text(root["model"], "model");
  if (kind != "regions") y.fail("model", "expected 'regions' here (got '" + kind + "')");
  RegionsModel m;
  m.file = path;
  const std::string base = std::filesystem::path(path).parent_path().string();
  y.require_map(root["materials"], "materials");
  y.unique_keys(root["materials"], "materials");
  for (const auto& kv : root["materials"])
    m.materials.push_back(parse_material(y, kv.first.as<std::string>(), kv.second, base));
  const YAML::Node regs = root["regions"];
  if (!regs || !regs.IsSequence() || regs.size() == 0) y.fail("regions", "expected a non-empty list");
  for (size_t i = 0; i < regs.size(); ++i) m.regions.push_back(parse_region(y, m, regs[i], static_cast<int>(i)));
  for (size_t i = 0; i < m.regions.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (m.regions[i].name == m.regions[j].name) y.fail("regions", "duplicate region name '" + m.regions[i].name + "'");
  for (const auto& r : m.regions)
    if (!r.body.empty() && m.body_index(r.body) < 0) m.bodies.push_back(r.body);
  parse_boundary(y, m, root["boundary"]);
  if (root["mesh"]) {
    const YAML::Node n = root["mesh"];
    y.require_map(n, "mesh");
    y.allow_keys(n, "mesh", {"size", "min_size", "order", "min_angle_deg", "grading"});
    if (n["size"]) m.mesh.size = kMm * y.positive(n["size"], "mesh.size");
    if (n["min_size"]) m.mesh.min_size = kMm * y.positive(n["min_size"], "mesh.min_size");
    if (m.mesh.size < kMinMeshSize) y.fail("mesh.size", "must be at least 0.001 mm");
    if (m.mesh.min_size < kMinMeshSize) y.fail("mesh.min_size", "must be at least 0.001 mm");
    if (n["order"]) {
      const double o = y.number(n["order"], "mesh.order");
      if (o != 1 && o != 2) y.fail("mesh.order", "element order must be 1 or 2");
      m.mesh.order = static_cast<int>(o);
    }
    if (n["min_angle_deg"]) {
      m.mesh.min_angle_deg = y.positive(n["min_angle_deg"], "mesh.min_angle_deg");
      if (m.mesh.min_angle_deg > 28) y.fail("mesh.min_angle_deg", "must be <= 28 (refinement may not terminate)");
    }
    if (n["grading"]) {
      m.mesh.grading = y.positive(n["grading"], "mesh.grading");
      if (m.mesh.grading < kMinGrading) y.fail("mesh.grading", "must be at least 0.05 (a finer grading meshes the whole domain finely)");
    }
    if (m.mesh.min_size > m.mesh.size) y.fail("mesh.min_size", "must not exceed mesh.size");
  }
  check_geometry(y, m);
  return m;
}

}  // namespace zg::model
