// A gear design -> the generic regions model; the kinematic ratio; the masses.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gear/gear_design.hpp"
#include "model/material_library.hpp"
#include "solver/constants.hpp"

namespace zg::gear {

// Kinematic ratio by field modulation (after Atallah et al. 2005). Per common length L, write
// the stator's magnetomotive force as its fundamental, F_s(z) ~ cos(2 pi p_0 z / L), and the
// teeth (N_s per L, input at position x) as a permeance P(z) ~ P_0 + P_1 cos(2 pi N_s (z - x) / L).
// The gap field F_s P contains, besides the stator's own p_0 harmonic,
//   cos(2 pi [(N_s - p_0) z - N_s x] / L)   and   cos(2 pi [(N_s + p_0) z - N_s x] / L).
// A fast stage with p_f pole pairs at position y, F_f ~ cos(2 pi p_f (z - y) / L), exchanges a
// net force over L only with a harmonic of the same order: p_f = |N_s - p_0| (the design rule
// checked on loading). Its coupling depends on the phase (N_s - p_0) y - N_s x, so holding the
// phase (the gear's stable lock) gives y = N_s / (N_s - p_0) x:
//   n = dy/dx = N_s / (N_s - p_0) = lambda_f / lambda_s   (lambda_f = L / p_f, lambda_s = L / N_s),
// negative when N_s < p_0 (the fast stage moves against the input). Stator fixed, as in the
// Z-TVA (BRIEF §1). The prototype: N_s = 7, p_0 = 6 -> n = 7.
double kinematic_ratio(int teeth, int stator_poles) {
  const int p0 = stator_poles / 2;
  if (teeth == p0) throw std::invalid_argument("kinematic_ratio: teeth equal stator pole pairs (no gearing)");
  return static_cast<double>(teeth) / (teeth - p0);
}
double kinematic_ratio(const GearDesign& d) { return kinematic_ratio(d.teeth, d.stator.poles); }

namespace {
// The element size at a magnet's corners. Its working point (the demagnetisation margin) is
// read where all but the lowest share f = kDemagVolumeFraction of its volume lies, and that
// share sits at a corner: a quarter disc of radius rho = sqrt(4 f A / pi) for a cross-section
// A. Four elements across rho resolve it; the presets' own corner rule (a quarter of the
// element size, none on coarse) put one to two there, and the margin then moved with the mesh
// by up to 36 kA/m (the prototype at the fast stage's positions: -34.6 / -20.4 / -0.2 / +1.5 on
// coarse / draft / normal / fine; with this rule +1.4 / +0.7 / +0.6 / +1.4, bench_demag_noise).
double magnet_corner_size(double dr, double dz) {
  const double rho = std::sqrt(4 * model::Material::kDemagVolumeFraction * dr * dz / solver::kPi);
  return rho / 4;
}

double ring(double ri, double ro, double h) { return solver::kPi * (ro * ro - ri * ri) * h; }

// Magnets and concentrators of a device stack: periods * poles magnets, closed by a
// concentrator at each end (periods * poles + 1 of them).
double stack_magnet_volume(const MagnetStack& s, int periods, double L) {
  const double c = s.has_concentrator ? s.concentrator_length : 0;
  return ring(s.r_inner, s.r_outer, periods * s.poles * (L / s.poles - c));
}
double stack_mass(const MagnetStack& s, int periods, double L) {
  const int n = periods * s.poles;
  const double c = s.has_concentrator ? s.concentrator_length : 0;
  double m = stack_magnet_volume(s, periods, L) * s.magnet.density;
  if (s.has_concentrator) m += ring(s.r_inner, s.r_outer, (n + 1) * c) * s.concentrator.density;
  return m;
}
}  // namespace

GearMasses gear_masses(const GearDesign& d) {
  GearMasses m;
  m.stator = stack_mass(d.stator, d.periods, d.L) +
             ring(d.stator_r_running(), d.stator.r_inner, d.stator_stack_length()) * d.stator_sleeve.material.density;
  m.fast = stack_mass(d.fast, d.periods, d.L) + ring(0, d.shaft_r_outer, d.shaft_length) * d.shaft.density +
           ring(d.fast.r_outer, d.fast_r_running(), d.fast_stack_length()) * d.fast_sleeve.material.density;
  const int nt = d.periods * d.teeth;
  m.input = ring(d.tooth_r_inner, d.tooth_r_outer, nt * d.tooth_length) * d.tooth.density +
            ring(d.tooth_r_inner, d.tooth_r_outer, (nt - 1) * (d.tooth_pitch() - d.tooth_length)) * d.spacer.density;
  if (d.tube_thickness > 0) {
    const double r0 = d.tube_outer_side ? d.tooth_r_outer : d.tooth_r_inner - d.tube_thickness;
    m.input += ring(r0, r0 + d.tube_thickness, d.tube_length) * d.tube.density;
  }
  m.housing = ring(d.stator.r_outer, d.housing_r_outer, d.housing_length) * d.housing.density;
  if (d.has_fins) m.housing += d.fins_fill * ring(d.housing_r_outer, d.fins_r_outer, d.housing_length) * d.housing.density;
  m.structural = d.structural_mass;
  m.stator_magnet_volume = stack_magnet_volume(d.stator, d.periods, d.L);
  m.fast_magnet_volume = stack_magnet_volume(d.fast, d.periods, d.L);
  m.stator_magnet_mass = m.stator_magnet_volume * d.stator.magnet.density;
  m.fast_magnet_mass = m.fast_magnet_volume * d.fast.magnet.density;
  m.total = m.fast + m.input + m.stator + m.housing + m.structural;
  return m;
}

namespace {
constexpr double kHalfPi = solver::kPi / 2;

// One rectangle of a stage before it is placed in the cell or the device (metres).
struct Part {
  std::string name;
  const GearMaterial* mat;
  double r0, r1, z0, z1;
  int sign = 0;             // magnets: +1 = +z, -1 = -z
  bool continuous = false;  // runs through the whole cell (tube, shaft, housing)
};

class Expander {
 public:
  Expander(const GearDesign& d, Scope scope) : d_(d), scope_(scope) {}
  model::RegionsModel run(double input_shift, double fast_shift);

 private:
  // A magnet stack: junction k (concentrator) centred at k tau, magnet k between junctions k and
  // k + 1, +z for even k; in the device, junctions 0 .. n close both ends.
  void stack(std::vector<Part>& out, const MagnetStack& s, const std::string& prefix) const {
    const int n = scope_ == Scope::Cell ? s.poles : d_.periods * s.poles;
    const double tau = d_.L / s.poles, h = s.has_concentrator ? s.concentrator_length / 2 : 0;
    for (int k = 0; k < n; ++k)
      out.push_back({prefix + "_mag" + std::to_string(k), &s.magnet, s.r_inner, s.r_outer, k * tau + h, (k + 1) * tau - h,
                     k % 2 == 0 ? 1 : -1});
    if (s.has_concentrator && !s.concentrator.magnetically_air())
      for (int k = 0; k < n + (scope_ == Scope::Device ? 1 : 0); ++k)
        out.push_back({prefix + "_conc" + std::to_string(k), &s.concentrator, s.r_inner, s.r_outer, k * tau - h, k * tau + h});
  }
  // A part running along the stage: the whole cell, or `len` centred on the device's stacks.
  void continuous(std::vector<Part>& out, const std::string& name, const GearMaterial& m, double r0, double r1,
                  double len, bool conductor = false) const {
    if (m.magnetically_air() && !conductor) return;  // titanium, air: the field does not see it (mass only)
    const double zc = d_.periods * d_.L / 2;
    Part p{name, &m, r0, r1, zc - len / 2, zc + len / 2};
    p.continuous = scope_ == Scope::Cell;
    out.push_back(p);
  }
  void place(const std::vector<Part>& parts, const std::string& body, double shift, model::RegionsModel& m);
  // Cell coordinate of z: reduced into [0, L) and snapped onto the period ends (and the
  // anti-periodic half) when closer than snap_, so that no sliver region or gap is made.
  double reduce(double z) const {
    double r = z - std::floor(z / d_.L) * d_.L;
    if (r < snap_ || r > d_.L - snap_) return 0;
    if (std::abs(r - period_) < snap_) return period_;
    return r;
  }
  void merge_coordinates(model::RegionsModel& m) const;
  void add(model::RegionsModel& m, const Part& p, const std::string& body, const std::string& suffix, double z0, double z1);

  const GearDesign& d_;
  Scope scope_;
  double period_ = 0, snap_ = 0;  // cell length (L or L/2), snap distance (m)
};

// Interfaces that meet across the period end come from different formulas (the last magnet's
// end, poles * tau - c/2, against the first concentrator's wrapped start, L - c/2) and may
// differ in the last bit: a 1e-17 m sliver the mesher would try to resolve. Every z within
// 1 nm of another (far below any feature or the snap distance) is made the same number,
// the period ends exactly.
void Expander::merge_coordinates(model::RegionsModel& m) const {
  std::vector<double*> zs;
  for (auto& g : m.regions) zs.push_back(&g.z0), zs.push_back(&g.z1);
  std::sort(zs.begin(), zs.end(), [](const double* a, const double* b) { return *a < *b; });
  constexpr double kSame = 1e-9;
  for (size_t i = 0; i < zs.size();) {
    size_t j = i + 1;
    while (j < zs.size() && *zs[j] - *zs[j - 1] < kSame) ++j;
    double v = *zs[i];
    for (double end : {0.0, period_})
      if (std::abs(*zs[i] - end) < kSame || std::abs(*zs[j - 1] - end) < kSame) v = end;
    for (size_t k = i; k < j; ++k) *zs[k] = v;
    i = j;
  }
}

void Expander::add(model::RegionsModel& m, const Part& p, const std::string& body, const std::string& suffix, double z0,
                   double z1) {
  model::Region g;
  g.name = p.name + suffix, g.body = body, g.material = p.mat->name;
  g.r0 = p.r0, g.r1 = p.r1, g.z0 = z0, g.z1 = z1;
  if (p.sign != 0) g.has_magnetization = true, g.magnetization_angle = p.sign > 0 ? kHalfPi : -kHalfPi;
  if (p.sign != 0) g.corner_size = magnet_corner_size(p.r1 - p.r0, p.z1 - p.z0);
  m.regions.push_back(g);
  const auto same_name = std::find_if(m.materials.begin(), m.materials.end(),
                                       [&](const model::Material& x) { return x.name == p.mat->name; });
  if (same_name != m.materials.end()) {
    // One name, one material: two parts with one name but different properties would
    // silently share the first one's.
    const model::Material& x = *same_name;
    const GearMaterial& s = *p.mat;
    if (x.density != s.density || x.conductivity != s.conductivity || x.laminated != s.laminated ||
        (s.kind == GearMaterial::Kind::Linear && x.mu_r != s.mu_r) ||
        (s.kind == GearMaterial::Kind::Magnet &&
         (x.mu_rec != s.mu_rec || x.Br != s.Br_at(d_.temperature_C) || x.Hcj != s.Hcj_at(d_.temperature_C) ||
          x.knee_fraction != s.knee_fraction)))
      throw std::invalid_argument("expand_gear: two parts name the material '" + s.name + "' with different properties");
  } else {
    const GearMaterial& s = *p.mat;
    model::Material x;
    x.name = s.name, x.density = s.density, x.conductivity = s.conductivity, x.laminated = s.laminated;
    switch (s.kind) {
      case GearMaterial::Kind::Magnet:
        x.type = model::Material::Type::Magnet;
        x.Br = s.Br_at(d_.temperature_C), x.mu_rec = s.mu_rec, x.Hcj = s.Hcj_at(d_.temperature_C);
        x.knee_fraction = s.knee_fraction;
        break;
      case GearMaterial::Kind::Linear: x.type = model::Material::Type::Linear, x.mu_r = s.mu_r; break;
      case GearMaterial::Kind::BHTable:
        x.type = model::Material::Type::BHTable;
        x.curve = s.bh_file.empty() ? model::shipped_bh_table(s.bh_table) : model::load_bh_table(s.bh_file);
        if (!x.curve) throw std::runtime_error("shipped B-H table '" + s.bh_table + "' not found");
        break;
    }
    m.materials.push_back(x);
  }
}

void Expander::place(const std::vector<Part>& parts, const std::string& body, double shift, model::RegionsModel& m) {
  for (const Part& p : parts) {
    if (scope_ == Scope::Device) {
      add(m, p, body, "", p.z0 + shift, p.z1 + shift);
    } else if (p.continuous) {
      add(m, p, body, "", 0, period_);
    } else {
      // The same coordinate always reduces to the same number, so regions that abut keep
      // abutting after the wrap; a region that crosses the period end is split there.
      const double a = reduce(p.z0 + shift);
      double b = reduce(p.z1 + shift);
      if (b == 0) b = d_.L;
      std::vector<std::pair<double, double>> pieces;
      if (b > a) pieces = {{a, b}};
      else pieces = {{a, d_.L}, {0, b}};
      int k = 0;
      for (auto [z0, z1] : pieces) {
        z1 = std::min(z1, period_);  // anti-periodic half cell: keep [0, L/2)
        if (z1 > z0) add(m, p, body, pieces.size() > 1 ? (k++ == 0 ? "_a" : "_b") : "", z0, z1);
      }
    }
  }
}

model::RegionsModel Expander::run(double input_shift, double fast_shift) {
  const bool anti = scope_ == Scope::Cell && d_.antiperiodic_half_cell();
  period_ = anti ? d_.L / 2 : d_.L;

  // --- the parts of each stage in its own coordinate
  std::vector<Part> stator, input, fast;
  stack(stator, d_.stator, "stator");
  if (d_.stator_sleeve.present())
    continuous(stator, "stator_sleeve", d_.stator_sleeve.material, d_.stator_r_running(), d_.stator.r_inner,
               d_.stator_stack_length(), true);
  if (d_.housing_length > 0)
    continuous(stator, "housing", d_.housing, d_.stator.r_outer, d_.housing_r_outer, d_.housing_length, d_.in_field(d_.housing));
  const double lam = d_.tooth_pitch(), t = d_.tooth_length;
  const int nt = scope_ == Scope::Cell ? d_.teeth : d_.periods * d_.teeth;
  for (int j = 0; j < nt; ++j) {  // tooth j centred at (j + 1/2) lambda_s, spacers between
    const double zc = (j + 0.5) * lam;
    input.push_back({"tooth" + std::to_string(j), &d_.tooth, d_.tooth_r_inner, d_.tooth_r_outer, zc - t / 2, zc + t / 2});
    if (d_.in_field(d_.spacer) && (scope_ == Scope::Cell || j + 1 < nt))
      input.push_back({"spacer" + std::to_string(j), &d_.spacer, d_.tooth_r_inner, d_.tooth_r_outer, zc + t / 2, zc + lam - t / 2});
  }
  if (d_.tube_thickness > 0) {
    const double r0 = d_.tube_outer_side ? d_.tooth_r_outer : d_.tooth_r_inner - d_.tube_thickness;
    continuous(input, "tube", d_.tube, r0, r0 + d_.tube_thickness, d_.tube_length, d_.in_field(d_.tube));
  }
  stack(fast, d_.fast, "fast");
  if (d_.fast_sleeve.present())
    continuous(fast, "fast_sleeve", d_.fast_sleeve.material, d_.fast.r_outer, d_.fast_r_running(), d_.fast_stack_length(), true);
  if (d_.shaft_length > 0) continuous(fast, "shaft", d_.shaft, 0, d_.shaft_r_outer, d_.shaft_length, d_.in_field(d_.shaft));

  // --- mesh: the preset's sizes, bounded by the geometry's pitches and smallest features
  double pitch = std::min({lam, d_.stator_pole_pitch(), d_.fast_pole_pitch()});
  // The air gaps as meshed: between the stages' outermost parts (the sleeves and the tube
  // are parts; a titanium tube only with structure_in_field).
  const double tube_in = d_.tube_thickness > 0 && !d_.tube_outer_side && d_.in_field(d_.tube) ? d_.tube_thickness : 0;
  const double tube_out = d_.tube_thickness > 0 && d_.tube_outer_side && d_.in_field(d_.tube) ? d_.tube_thickness : 0;
  double feature = std::min(d_.tooth_r_inner - tube_in - d_.fast_r_running(), d_.stator_r_running() - d_.tooth_r_outer - tube_out);
  for (const auto* parts : {&stator, &input, &fast})
    for (const Part& p : *parts) feature = std::min({feature, p.r1 - p.r0, p.continuous ? 1e9 : p.z1 - p.z0});
  feature = std::min(feature, lam - t);  // the air between teeth
  // Measured on the prototype cell (fast stage shifted 10 mm): draft forces lie within 0.1 %
  // of fine ones at a quarter of the unknowns. The facing parts of the gaps also get 3.5
  // layers from the mesher's own gap rule.
  // coarse: the draft's sizes with two layers across the gaps and in thin gaps between
  // parts, no corner refinement and a faster growth: measured on the prototype (bench_
  // mesh_accuracy against normal) forces within 5e-4, k_in 1.3e-3, the fast stage's slope
  // at its stable point (short cogging) 1.6e-2, at 25-29 k unknowns instead of 49-60 k, and
  // ~4x cheaper positions. For searches, confirmed on a finer mesh.
  double size = 0, grading = 0;
  const double layers = gap_layers(d_.mesh_quality);
  switch (d_.mesh_quality) {
    case MeshPreset::Coarse: size = std::min(3.0e-3, pitch / 3), grading = 1.0; break;
    case MeshPreset::Draft: size = std::min(3.0e-3, pitch / 3), grading = 0.6; break;
    case MeshPreset::Normal: size = std::min(1.5e-3, pitch / 6), grading = 0.3; break;
    case MeshPreset::Fine: size = std::min(0.75e-3, pitch / 12), grading = 0.2; break;
  }
  model::RegionsModel m;
  m.file = d_.file + " (expanded)";
  m.mesh.size = size;
  m.mesh.grading = grading;
  if (d_.mesh_quality == MeshPreset::Coarse) m.mesh.corner_factor = 1, m.mesh.gap_layers = 2;
  // The floor stays below 0.05 mm so that the loader (which refuses features under
  // min_size / 10) accepts every feature the gear loader allows (>= 0.01 mm).
  m.mesh.min_size = std::min({size / 20, feature / 4, 0.05e-3});
  m.mesh.order = 2;
  // The regions loader refuses slivers below min_size / 10: snap just above that.
  snap_ = 0.11 * m.mesh.min_size;

  place(stator, "stator", 0, m);
  place(input, "input", input_shift, m);
  place(fast, "fast", fast_shift, m);
  merge_coordinates(m);

  // --- the two air gaps as labelled air (no body), fine enough for `layers` elements across:
  // the force masks vary there, and a sliding band can later live in them.
  double zlo = 1e300, zhi = -1e300;
  for (const auto& g : m.regions) zlo = std::min(zlo, g.z0), zhi = std::max(zhi, g.z1);
  if (scope_ == Scope::Cell) zlo = 0, zhi = period_;
  const auto extent = [&](const std::string& body, bool outer) {
    double v = outer ? 0 : 1e300;
    for (const auto& g : m.regions)
      if (g.body == body) v = outer ? std::max(v, g.r1) : std::min(v, g.r0);
    return v;
  };
  model::Material air;
  air.name = "gap_air", air.type = model::Material::Type::Linear, air.mu_r = 1;
  for (const auto& x : m.materials)
    if (x.name == air.name) throw std::invalid_argument("expand_gear: a material may not be called 'gap_air'");
  m.materials.push_back(air);
  const double inner_layers = d_.inner_gap_layers > 0 ? d_.inner_gap_layers : layers;
  for (const auto& [name, r0, r1, across] :
       {std::tuple{"gap_inner", extent("fast", true), extent("input", false), inner_layers},
        std::tuple{"gap_outer", extent("input", true), extent("stator", false), layers}}) {
    model::Region g;
    g.name = name, g.material = air.name, g.r0 = r0, g.r1 = r1, g.z0 = zlo, g.z1 = zhi;
    g.mesh_size = std::max((r1 - r0) / across, m.mesh.min_size);
    m.regions.push_back(g);
  }

  // --- boundary. Cell: A = 0 at r_max, L/2 beyond the envelope: the fast stage's field (period
  // L) decays only as exp(-2 pi d / L) outside the stator, and on the prototype r_max = envelope
  // + L/(2 pi) still moved the forces by 1.6 %, envelope + 0.4 L by 0.1 %. Device: an open
  // boundary well around the stacks.
  if (scope_ == Scope::Cell) {
    m.boundary.type = anti ? model::Boundary::Type::AntiPeriodic : model::Boundary::Type::Periodic;
    m.boundary.z0 = 0, m.boundary.z1 = period_;
    m.boundary.r_max = d_.envelope_radius() + d_.L / 2;
  } else {
    m.boundary.type = model::Boundary::Type::Open;
    m.boundary.z_centre = 0.5 * (zlo + zhi);
    double far = 0;
    for (const auto& g : m.regions)
      far = std::max(far, std::hypot(g.r1, std::max(std::abs(g.z0 - m.boundary.z_centre), std::abs(g.z1 - m.boundary.z_centre))));
    far = std::max(far, std::hypot(d_.envelope_radius(), 0.5 * (zhi - zlo)));
    m.boundary.radius = 1.5 * far;
  }
  for (const auto& g : m.regions)
    if (!g.body.empty() && m.body_index(g.body) < 0) m.bodies.push_back(g.body);
  return m;
}
}  // namespace

model::RegionsModel expand_gear(const GearDesign& d, Scope scope, double input_shift_m, double fast_shift_m) {
  if (!std::isfinite(input_shift_m) || !std::isfinite(fast_shift_m) || std::abs(input_shift_m) > 1e3 ||
      std::abs(fast_shift_m) > 1e3)
    throw std::invalid_argument("expand_gear: stage shifts must be finite and within +-1e6 mm");
  return Expander(d, scope).run(input_shift_m, fast_shift_m);
}

model::RegionsModel expand_device_in_box(const GearDesign& d) {
  model::RegionsModel m = expand_gear(d, Scope::Device);
  double zlo = 1e300, zhi = -1e300;
  for (const auto& g : m.regions) zlo = std::min(zlo, g.z0), zhi = std::max(zhi, g.z1);
  m.file = d.file + " (expanded: device in a periodic box)";
  m.boundary = model::Boundary{};
  m.boundary.type = model::Boundary::Type::Periodic;
  m.boundary.z0 = zlo - d.L, m.boundary.z1 = zhi + d.L;
  m.boundary.r_max = std::max(d.envelope_radius() + d.L / 2, zhi - zlo);
  return m;
}

}  // namespace zg::gear
