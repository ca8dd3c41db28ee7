// A sizing spec (`model: gear_spec`, issue 5): a base gear design, the free parameters (YAML key
// paths of the base design with bounds), the admissible count combinations, the targets and
// constraints, the objective and the search settings. Units as in the YAML keys at the edge,
// SI inside (metres, newtons, kilograms, hertz).
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "gear/gear_design.hpp"

namespace zg::opt {

// One free parameter: the value at `key` (a dotted path into the base design, in that key's own
// units) moves within [lo, hi]; every key in `also` moves by the same amount (e.g. the housing
// follows the stator's outer radius). `pitch_fraction` parameters set input.tooth.length_mm as a
// fraction of the tooth pitch, so they stay valid when the common length or the counts change.
struct FreeParameter {
  std::string key;
  double lo = 0, hi = 0;
  bool integer = false;
  bool pitch_fraction = false;
  std::vector<std::string> also;
};

// A manufacturing tolerance: a half-width in the key's units (uniform spread), or the
// remanence of a stack's magnets in percent.
struct ToleranceItem {
  enum class Kind { Dimension, StatorBr, FastBr };
  std::string key;
  double half_width = 0;
  Kind kind = Kind::Dimension;
};

struct CountCombination {
  int teeth = 0, stator_poles = 0, fast_poles = 0;
  int periods = 0;  // common lengths in the device (0: the base design's)
  // Discrete choices of text keys (`choices:`, e.g. stator.sleeve.material: copper): key, value.
  std::vector<std::pair<std::string, std::string>> choices;
  double ratio() const { return gear::kinematic_ratio(teeth, stator_poles); }
  std::string choices_text() const;  // "key=value; key=value", empty without choices
};

enum class Objective { MinTotalMass, MaxStallForce, MinMagnetVolume };
const char* objective_name(Objective o);

// cobyla | auglag_bobyqa (local, multi-start) | isres | direct (NLopt's global GN_ISRES and
// GN_ORIG_DIRECT_L: one run per combination over the whole box; `starts` is not used).
enum class SearchAlgorithm { Cobyla, AuglagBobyqa, Isres, Direct };
const std::vector<std::string>& search_algorithms();  // their names, in the enum's order
SearchAlgorithm parse_search_algorithm(const std::string& s);  // std::invalid_argument naming them otherwise
std::string to_string(SearchAlgorithm a);
inline bool is_global(SearchAlgorithm a) { return a == SearchAlgorithm::Isres || a == SearchAlgorithm::Direct; }

struct SearchSettings {
  SearchAlgorithm algorithm = SearchAlgorithm::Cobyla;
  int starts = 3;                    // multi-start points per count combination
  unsigned seed = 1;
  int max_evaluations = 60;          // over the whole run (all combinations)
  double max_time_s = 600;
  double xtol_rel = 1e-3, ftol_rel = 1e-4;  // NLopt tolerances on the normalised parameters
  double initial_step = 0.25;        // fraction of each parameter's range
  gear::MeshPreset mesh = gear::MeshPreset::Draft;  // evaluation mesh preset
  int input_steps = 16;              // 0: analyze_gear's choice from the counts
  double fast_step = 1.0e-3;         // m; 0: analyze_gear's choice
  double input_amplitude = 1e-3;     // m (working amplitude = n times this at the fast stage)
  bool confirm = true;               // a full analysis of the winner
  std::optional<gear::MeshPreset> confirm_mesh;  // unset: the base design's own preset
  gear::Scope confirm_scope = gear::Scope::Device;
  // Confirmations at most: after a failed one, the search's figures are calibrated to it and
  // the search resumes from its winner with what is left of the budget (0, internal: none;
  // the base calibration still runs).
  int confirm_rounds = 3;
  // With a device-scope confirmation: analyse the base design both ways first and search on
  // the cell's figures times the measured ratios.
  bool calibrate_at_base = true;
  // NLopt runs of the first round side by side, each evaluation then on one thread (two
  // single-threaded evaluations at once beat one on two threads by ~17 % on the prototype
  // spec); the results do not depend on it.
  int parallel_starts = 2;
  int analysis_threads = 2;  // threads of one search evaluation (internal: set by the search)
};

struct SizingSpec {
  std::string file;                  // the spec file (for messages)
  std::string base_file;             // absolute path of the base design
  YAML::Node base;                   // the base design's document, file paths made absolute
  gear::GearDesign base_design;      // parsed, for reference values
  std::vector<FreeParameter> parameters;
  std::vector<CountCombination> combinations;
  std::string combinations_note;     // how they were found (or why there are none)

  // Targets and constraints (nullopt: not imposed).
  std::optional<double> ratio, ratio_tol;                     // kinematic n, from the counts
  std::optional<double> f_n, f_n_tol;                         // Hz
  bool f_n_effective = true;                                  // effective (describing) k_a, else local
  bool f_n_device = false;   // the confirmation checks the full device's f_n (effective k_a with the stacks' ends)
  std::optional<double> stall_min;                            // N, at T_hot
  // Feasibility at a quantile of the tolerance spread: the stall force's q-quantile (first
  // order, normal: nominal x (1 - z_q sigma_rel), sigma_rel from the spec's tolerances at the
  // base design) must reach stall_min. 0: the nominal design's force.
  double stall_quantile = 0;
  double T_hot_C = 0;                                         // hottest temperature honoured
  std::optional<double> m_a, m_a_tol;                         // kg (fast-stage mass)
  std::optional<double> m_eff, m_eff_tol;                     // kg (n^2 m_a)
  std::optional<double> od_max, length_max;                   // m
  std::optional<double> stroke_min;                           // m, input stroke each way
  double min_clearance = 1e-3;                                // m, running clearance of each gap
  std::optional<double> demag_min_margin;                     // A/m
  // The largest share of one magnet's volume past its knee, over the stacks, positions and
  // temperatures solved (0..1): how much a knee crossing costs, not only whether one happens.
  std::optional<double> demag_max_share;
  std::optional<double> cogging_tol;                          // |k_eff / k_gearing - 1|
  // The eddy damping ratio zeta_a = c_a / (2 sqrt(k_a,eff m_a)) of the cell (c_a from every
  // conducting part, as analyze reports it): e.g. a sleeve's thickness sized to it.
  std::optional<double> zeta, zeta_tol;
  Objective objective = Objective::MinTotalMass;
  // lengths: derived (default) — the shaft, the tube and the housing of a candidate keep the
  // base design's length beyond what they must hold (the shaft: the fast stack; the tube: the
  // teeth stack; the housing: the stator stack and the fast stage's travel, shaft + 2 n stroke),
  // so that they follow the stacks; fixed — they keep the base's lengths. A length that is a
  // free parameter is never derived.
  bool derive_lengths = true;
  std::vector<ToleranceItem> tolerances;  // `tolerances:` (optimize --spread)
  SearchSettings search;
};

// Relative `file:` entries of a design document made absolute against `dir`.
void absolutise_files(YAML::Node n, const std::filesystem::path& dir);

// Reads and checks a spec; every problem is a zg::InputError naming the file and the key.
SizingSpec load_sizing_spec(const std::string& path);

// True when the YAML file's `model:` is gear_spec (used by batch to dispatch).
bool is_sizing_spec(const YAML::Node& root);

}  // namespace zg::opt
