// A tubular linear magnetic gear (`model: tubular_gear`, BRIEF.md §1): three coaxial stages
// that share one common length L along z. From the axis outwards:
//   shaft | fast magnets | inner air gap | input teeth (in a tube) | outer air gap |
//   stator magnets | housing (with optional fins).
// The stator and the fast stage are stacks of axially magnetised rings alternating +z/-z
// (like poles facing), optionally with steel flux concentrators between them; the input is a
// stack of steel teeth separated by non-magnetic spacers. The design is read from YAML in mm
// and held here in SI (metres, kelvin differences in C, kg).
//
// Position convention (shift 0 of every stage): a stator concentrator (magnet junction) is
// centred at z = k tau_s, a fast concentrator (junction) at z = k tau_f, a spacer centre at
// z = k lambda_s (teeth centred at (k + 1/2) lambda_s). Magnet k of a stack (between junctions
// k and k + 1) is magnetised +z for even k. The whole pattern is then antisymmetric about
// z = 0 (mirror z -> -z combined with reversing every magnet), so all axial forces vanish at
// zero shift: an equilibrium, stable or not.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "model/regions_model.hpp"

namespace zg::gear {

// A material as the gear file names it: a shipped one (NdFeB grade from data/magnets.csv,
// AISI1010, Ti6Al4V, air) or one defined inline. Values at the reference temperature.
struct GearMaterial {
  enum class Kind { Magnet, BHTable, Linear };
  std::string name;
  Kind kind = Kind::Linear;
  double density = 0;          // kg/m^3
  double conductivity = 0;     // S/m (eddy damping)
  bool laminated = false;      // no azimuthal current
  // magnets (values at T_ref_C; alpha are fractional per C)
  double Br = 0, mu_rec = 1, Hcj = 0;  // T, -, A/m
  double alpha_Br = 0, alpha_Hcj = 0, T_ref_C = 20, T_max_C = 1e9;
  double knee_fraction = model::Material::kDefaultKneeFraction;  // the knee at this share of Hcj(T)
  // linear
  double mu_r = 1;
  // B-H table: a shipped table by name, or an absolute path to a CSV file
  std::string bh_table, bh_file;

  bool magnetically_air() const { return kind == Kind::Linear && mu_r == 1.0; }
  double Br_at(double T_C) const { return Br * (1 + alpha_Br * (T_C - T_ref_C)); }
  double Hcj_at(double T_C) const { return Hcj * (1 + alpha_Hcj * (T_C - T_ref_C)); }
};

// A magnet stack (stator or fast stage): `poles` magnets per common length.
struct MagnetStack {
  int poles = 0;               // magnets per L (even)
  GearMaterial magnet;
  bool has_concentrator = false;
  GearMaterial concentrator;
  double concentrator_length = 0;  // m, one per pole pitch (between magnets)
  double r_inner = 0, r_outer = 0; // m
};

// A conducting sleeve (a damping element, issue 12): a thin non-magnetic tube along a stack,
// on the fast magnets' outer face (moving with the fast stage) or lining the stator bore. It
// is in the field model (for its eddy currents) although magnetically air; it narrows the
// running clearance, not the magnetic gap.
struct Sleeve {
  GearMaterial material;
  double thickness = 0;  // m; 0: no sleeve
  bool present() const { return thickness > 0; }
};

// Mesh quality presets, coarsest first: coarse (sizing searches: forces within ~5e-4 of a
// fine mesh, local slopes ~2 %), draft, normal, fine (see expand_gear and bench_mesh_accuracy).
// By name only at the edges (YAML, command line, reports).
enum class MeshPreset { Coarse, Draft, Normal, Fine };
MeshPreset parse_mesh_preset(const std::string& s);  // std::invalid_argument naming the presets otherwise
std::string to_string(MeshPreset p);
const std::vector<std::string>& mesh_presets();  // their names, coarsest first
int gap_layers(MeshPreset p);                    // elements across each air gap
std::string mesh_presets_text();                 // "coarse, draft, normal or fine"

// Cell: one common length, periodic; device: the finite stacks (expand_gear).
enum class Scope { Cell, Device };
Scope parse_scope(const std::string& s);  // "cell" | "device"; std::invalid_argument otherwise
std::string to_string(Scope s);
const std::vector<std::string>& scopes();  // their names, Scope's order

struct GearDesign {
  std::string file, description;
  double temperature_C = 20;
  double T_lo_C = 20, T_hi_C = 95;       // temperature_range_C
  Scope scope = Scope::Cell;                   // default scope
  MeshPreset mesh_quality = MeshPreset::Normal;
  // The fast stage's direct solves (its k_a stencils, k_a effective, fast stall, temperatures)
  // on a preset of their own (fast_mesh_quality:), where its figures converge on a coarser mesh
  // than the input's; unset: mesh_quality. Any override of the preset (--mesh, a sizing
  // search's mesh) sets both: set_mesh_preset.
  std::optional<MeshPreset> fast_mesh_quality;
  double L = 0;                          // m, common length of all three stages
  int periods = 1;                       // common lengths in the device
  double structural_mass = 0;            // kg: bearings, end caps, rod ends, fasteners
  // The stated operating case (operating_case:): an input amplitude or a fast-stage amplitude
  // (m; 0: not given) and where it comes from.
  double operating_input_amplitude = 0, operating_fast_amplitude = 0;
  std::string operating_source;
  std::vector<std::string> warnings;     // plausibility doubts about a valid design, for the user

  MagnetStack stator;
  GearMaterial housing;                  // stator.r_outer .. housing_r_outer
  double housing_r_outer = 0, housing_length = 0;
  bool has_fins = false;
  double fins_r_outer = 0, fins_fill = 0;

  int teeth = 0;                         // per L
  GearMaterial tooth, spacer, tube;
  double tooth_length = 0, tooth_r_inner = 0, tooth_r_outer = 0;
  double tube_thickness = 0, tube_length = 0;
  bool tube_outer_side = true;           // tube outside the teeth (else inside)
  double stroke = 0;                     // m, input stroke each way (0: not given)

  MagnetStack fast;
  Sleeve stator_sleeve, fast_sleeve;     // stator.sleeve (in the bore), fast.sleeve (on the magnets)
  // The tube, the shaft and the housing as regions of their stages even where they are
  // magnetically air (titanium): their eddy currents then count in the damping, at the cost
  // of the thin regions' mesh (analyze --damping-structure; not a design key).
  bool structure_in_field = false;
  // Elements across the inner air gap (fast stage to input) instead of the preset's
  // gap_layers: the analysis's local-k_a study meshes that gap finer (not a design key).
  int inner_gap_layers = 0;
  bool in_field(const GearMaterial& m) const {
    return !m.magnetically_air() || (structure_in_field && m.conductivity > 0 && !m.laminated);
  }
  GearMaterial shaft;
  double shaft_r_outer = 0, shaft_length = 0;

  double tooth_pitch() const { return L / teeth; }
  double stator_pole_pitch() const { return L / stator.poles; }
  double fast_pole_pitch() const { return L / fast.poles; }
  double envelope_radius() const { return has_fins ? fins_r_outer : housing_r_outer; }
  double inner_gap() const { return tooth_r_inner - fast.r_outer; }    // magnetic gaps
  double outer_gap() const { return stator.r_inner - tooth_r_outer; }
  // The radii the running clearances start from: the sleeves' faces (the magnets' without).
  double fast_r_running() const { return fast.r_outer + fast_sleeve.thickness; }
  double stator_r_running() const { return stator.r_inner - stator_sleeve.thickness; }
  // Running (mechanical) clearances: the tube and the sleeves count as solid.
  double inner_clearance() const { return tooth_r_inner - (tube_outer_side ? 0 : tube_thickness) - fast_r_running(); }
  double outer_clearance() const { return stator_r_running() - tooth_r_outer - (tube_outer_side ? tube_thickness : 0); }
  // Stack lengths in the device: the stator and fast stacks are closed by a concentrator
  // at both ends (when they have concentrators); the teeth stack holds periods * teeth teeth.
  double stator_stack_length() const;
  double fast_stack_length() const;
  double teeth_stack_length() const;
  // A periodic cell may be anti-periodic over L/2: see expand_gear.
  bool antiperiodic_half_cell() const;
};

// Reads and validates a gear design; every problem is an InputError naming file and key.
// The fast stage's direct-solve preset (fast_mesh_quality, else mesh_quality).
MeshPreset fast_stage_mesh(const GearDesign& d);
// One preset for every study: what --mesh and a sizing search's mesh mean.
void set_mesh_preset(GearDesign& d, MeshPreset p);

GearDesign load_gear_design(const std::string& path);
// The same for a document already in memory (e.g. an optimiser's candidate): `name_for_errors`
// names it in messages, and relative file paths inside resolve against its directory.
GearDesign load_gear_design(const YAML::Node& root, const std::string& name_for_errors);

// Kinematic gear ratio n = v_fast / v_input with the stator fixed (field modulation):
// n = N_s / (N_s - p_0), N_s teeth and p_0 stator pole pairs per L. Negative when the
// fast stage moves against the input (N_s < p_0). Derivation in gear_expand.cpp.
double kinematic_ratio(const GearDesign& d);
double kinematic_ratio(int teeth, int stator_poles);

// Masses of the full device from ring volumes pi (ro^2 - ri^2) h and densities (kg).
struct GearMasses {
  double fast = 0;        // magnets + concentrators + shaft (+ sleeve): the absorber's inertial mass m_a
  double input = 0;       // teeth + spacers + tube
  double stator = 0;      // magnets + concentrators (+ sleeve)
  double housing = 0;     // wall + fins
  double structural = 0;  // as given
  double total = 0;
  // The magnets alone (the cost driver), per stack: volume (m^3) and mass (kg).
  double stator_magnet_volume = 0, stator_magnet_mass = 0;
  double fast_magnet_volume = 0, fast_magnet_mass = 0;
};
GearMasses gear_masses(const GearDesign& d);

// The equivalent generic model. Bodies "stator", "input", "fast"; the stage shifts (m) move
// every region of that stage along +z. Cell: one common length L (or L/2 anti-periodic)
// with regions that cross the period ends split and wrapped; device: the finite stacks in
// an open boundary. Non-magnetic parts (mu_r = 1: titanium, air) are left out: the field
// sees them as air and the masses come from gear_masses; the sleeves are the exception
// (regions "stator_sleeve", "fast_sleeve", for their eddy currents).
model::RegionsModel expand_gear(const GearDesign& d, Scope scope, double input_shift_m = 0,
                                double fast_shift_m = 0);

// The full device in a long periodic box instead of its open boundary, so that a stage can
// slide through bands in the air gaps (study/sliding_study.hpp) without re-meshing: the
// stacks with one common length L of air beyond their ends on either side (the image of
// the device one period away sits 2 L off: its field decays as exp(-2 pi z / L) and
// faster), A = 0 at a radius of the device's length or envelope + L/2, whichever is larger.
// Measured on the prototype (draft, input force at stall): margin 2 L moves it by 7e-5,
// radius 1.5x by 2e-5; the open-boundary device, re-meshed, is 9e-4 below.
model::RegionsModel expand_device_in_box(const GearDesign& d);

}  // namespace zg::gear
