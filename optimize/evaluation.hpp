// One evaluation of a candidate: parse it, analyse it (analyze_gear on the periodic cell with
// lean options, or the full analysis for the confirmation), and measure it against the spec's
// constraints. A failed evaluation (invalid geometry, mesh or Newton failure) is an infeasible
// point with its reason, never an exception.
#pragma once
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "gear/gear_analysis.hpp"
#include "sizing_spec.hpp"

namespace zg::opt {

// A constraint lo <= value <= hi (either side may be infinite). Its violation is normalised by
// `scale` so that the constraints are comparable (NLopt gets (lo - v)/scale and (v - hi)/scale).
struct Constraint {
  std::string name, unit;  // unit of value/lo/hi as reported (the report converts from SI)
  double value = 0, lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  double scale = 1;
  double to_unit = 1;      // SI -> reported unit factor
  bool known = true;       // false: could not be computed (failed evaluation)
  double violation() const;  // >= 0, normalised
  double slack() const;      // distance to the nearest bound, normalised (negative when violated)
};

// Factors that carry the search's figures (periodic cell, search mesh) to the confirming
// analysis's (the full device when the spec asks, the confirmation mesh): measured at a
// confirmed design, applied to the search's later evaluations, re-checked by the next
// confirmation. 1: none measured yet. Each holds where it was measured: a candidate is
// assessed with the calibration measured nearest to it (search::Context::calibration_for),
// since the factors differ between designs (the prototype spec: the base's stall factor 0.4 %
// and its margin offset 12.6 kA/m off at a winner 0.3 of the box away).
struct Calibration {
  double stall = 1, f_n = 1;
  // Added to the search's demagnetisation margin (A/m): the confirming analysis's margin minus
  // the search's at the same design. An offset, not a factor: the margin crosses zero. It is
  // the worst 0.5 % of a magnet near a corner, which the search's coarse mesh put tens of kA/m
  // off until the magnets' corners were meshed for it (gear_expand.cpp; the prototype spec's
  // offset at the base +26.0 kA/m before, +0.6 after).
  double demag_margin = 0;
  // Headroom asked of the search beyond the bounds, from the second calibration on: the spread
  // (largest minus least) of the calibrations measured so far in the run, margin offsets (A/m)
  // and stall factors (relative to the least). A calibrated search drives an active
  // constraint onto its bound, and the next confirmation, re-meshed, scatters about it by as
  // much as the calibrations do (the prototype spec: margin offsets +0.6, +0.2, -0.8 kA/m at
  // the base and two winners; without the headroom its third winner confirmed 0.09 kA/m short).
  double demag_headroom = 0, stall_headroom = 0;
  std::string basis;  // what they were measured on
  // The stall force's quantile at targets.stall_force_N.quantile over the nominal (1 - z
  // sigma_rel; 1: none): applied to every assessment, the confirmation's too.
  double stall_quantile = 1;
  // Where it was measured: normalised parameters and count combination (empty: not placed, e.g.
  // the quantile factor alone; it then applies everywhere).
  std::vector<double> x;
  int combo = -1;
  bool none() const {
    return stall == 1 && f_n == 1 && demag_margin == 0 && stall_quantile == 1 && demag_headroom == 0 && stall_headroom == 0;
  }
};


struct Evaluation {
  int combo = 0;
  std::vector<double> x, values;  // normalised and in the keys' units
  bool ok = false;                // the design parsed and the analysis ran
  std::string reason;             // why not
  double objective = 0;           // normalised, minimised
  double objective_value = 0;     // in objective_unit
  std::string objective_unit;
  std::vector<Constraint> constraints;
  Calibration calibration;        // applied to stall_hot, f_n and the demagnetisation margin in the constraints
  bool feasible = false;
  double max_violation = 0;
  double time_s = 0;
  // Figures (SI) for the history and the report.
  double stall_hot = 0, stall_ref = 0, f_n = 0, k_a = 0, m_a = 0, m_total = 0, magnet_volume = 0;
  double od = 0, length = 0;
  gear::GearFigures figures;
  gear::GearDesign design;
  YAML::Node document;
  std::vector<std::string> notes;         // from the analysis
  std::vector<std::string> assess_notes;  // from the last assessment
  bool from_cache = false;                // read back from an earlier run's cache
};

// The search's figures (w) carried to the confirming analysis's (c) at one design: the
// ratios of the stall force and f_n, the demagnetisation margin's difference (when the spec
// constrains it and both computed it). `base`: the quantile factor and anything not measured.
Calibration measured_calibration(const SizingSpec& s, const Evaluation& w, const Evaluation& c, Calibration base,
                                 std::string basis);

// Search: the lean analysis on the search mesh; Confirm: the full analysis (the device's scope
// when the spec says); Calibrate: the confirmation's analysis of what the calibration reads
// (stall force, and f_n on the device when the spec asks) without the figures no constraint
// reads (damping, displacement ratio, local k_a unless f_n is local).
enum class EvalMode { Search, Confirm, Calibrate };

// The figures the constraints need decide whether the fast stage is analysed at all: a spec
// on the stall force and geometry only is evaluated from the input curve alone.
bool needs_fast_stage(const SizingSpec& s);

Evaluation evaluate_candidate(const SizingSpec& s, int combo, const std::vector<double>& x, EvalMode mode,
                              const std::function<void(const std::string&)>& progress = {});

// Factors on the magnets' remanence (a tolerance study's Br spread; 1: the grade's own).
struct Remanence {
  double stator = 1, fast = 1;
};
// The same for a whole design document (x and values stay empty).
Evaluation evaluate_document(const SizingSpec& s, int combo, const YAML::Node& doc, EvalMode mode,
                             const std::function<void(const std::string&)>& progress = {}, const Remanence& br = {});

// The constraints, feasibility and objective of an evaluation, its stall force and f_n times
// `cal` (evaluate_candidate assesses with none; the search re-assesses under a calibration).
void assess(const SizingSpec& s, const Calibration& cal, Evaluation& e);

// `c` with the headroom (Calibration::demag_headroom, stall_headroom) the spread of `earlier`
// and `c` itself gives.
Calibration with_headroom(const std::vector<Calibration>& earlier, Calibration c);

// Number of constraints evaluate_candidate reports for this spec (fixed for a run).
int constraint_count(const SizingSpec& s);

// Magnet volume of the device's stator and fast stacks (m^3).
double magnet_volume(const gear::GearDesign& d);

// The analysis's options for the stall force alone at the design's temperature: the input
// stage's steps of analyze_gear (its curve over `steps` positions of one tooth pitch, 0: the
// analysis's own count; its stall parabola and the solve at its vertex), no doubling, no
// temperature sweep — what a sizing evaluation runs when no fast-stage figure is constrained.
gear::AnalysisOptions stall_only_options(int steps);

// analyze_gear's stall force with stall_only_options (the same code path as every other
// evaluation's stall force).
double stall_force_only(const gear::GearDesign& d, int steps);

}  // namespace zg::opt
