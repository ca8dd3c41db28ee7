// The paper's static test (its Fig. 10) on the full device: the fast stage locked to a load
// cell, the input moved quasi-statically over +-half_range about its equilibrium, the input's
// and the fast stage's forces recorded against the input's displacement. zgear solves the
// same on the finite device (gear/gear_design.hpp: expand_device_in_box), the input sliding
// through bands in the two air gaps, so that neighbouring positions share their meshes and
// the curve carries no re-meshing noise.
//
// The curves are sampled every tooth pitch / 24 over the range (and over the stall shift,
// when it lies beyond), and read through an interpolant shaped by the periodic cell: the
// device's force is the cell's trigonometric interpolant plus a cubic spline of the device
// minus the cell at the samples (the end effects vary slowly; the ripple the samples could
// not resolve is the cell's). The same figures from every other sample are the
// interpolation check (an upper bound of the error: the spline's error falls as step^4).
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gear/force_curve.hpp"
#include "gear/gear_design.hpp"
#include "study/eddy_damping.hpp"
#include "study/sliding_study.hpp"

namespace zg::gear {

struct DeviceStaticTest {
  std::vector<double> shift, f_input, f_fast;  // m, N: the solved samples, by shift
  double half_range = 0;                       // m
  double stall_force = 0, stall_shift = 0;     // the largest |F_in| near the cell's stall shift
  double equilibrium = 0, k_input = 0;         // F_in = 0 near the cell's equilibrium; -dF_in/dx there
  double k_input_test = 0, k_a_test = 0, ratio_test = 0;  // max |dF_in/dx|, max |dF_fast/dx| / n, sqrt ratio
  double k_a_test_shift = 0;                   // m: where |dF_fast/dx| is largest
  double force_ratio = 0;                      // |F_in / F_fast| at the stall shift (a bench holding both)
  // Largest relative change of stall, k_in, k_in,test and k_a,test when every other sample is
  // dropped: what the interpolation may still be off by (an upper bound).
  double interpolation_change = 0;
  double box_length = 0, box_radius = 0;       // m: the periodic box the device is solved in
  int unknowns = 0, positions = 0, newton_iterations = 0, analyses = 0;
  bool mirror_symmetric = false;  // only the positive shifts were solved (F(-x) = -F(x))
  MeshPreset mesh = MeshPreset::Coarse;  // the device's mesh preset
  bool paired = false;            // end effects from that preset's cell (else the analysis's cell curve)
  study::SlidingStudy::MagnetMargin worst_margin;  // of the device's magnets (end magnets included)
  bool done = false;
};

// What the device's curves are read against: the cell's curves over one tooth pitch (device
// scale) and where the cell found the equilibrium and the stall.
struct CellInputCurves {
  const ForceCurve* input = nullptr;  // F_in (x_in), fast locked
  const ForceCurve* fast = nullptr;   // F_fast (x_in)
  double period = 0, equilibrium = 0, stall_shift = 0, ratio = 0;  // m, m, m, n (kinematic)
};

// The device's static test, set up once and solved in two parts (on two threads, each its
// own study: the positions at and above the equilibrium ascending, those below descending),
// then read. Each part's results depend only on that part: the figures do not depend on the
// threads.
// The periodic cell that pairs a device solved on its own mesh preset (see below): the cell of
// that preset and its forces' factor to the device's scale; `on` false: no pair.
struct PairedCell {
  bool on = false;
  model::RegionsModel model;
  double scale = 1;
  static PairedCell of(const GearDesign& d, bool on);
};

// The end effects on another mesh (`paired`): the device is solved on `d`'s mesh preset and,
// beside it at the same shifts, the periodic cell of that same preset (the pair); the device
// curve is the finer cell's interpolant plus the pair's difference. The two meshes' errors in
// the periodic part of the device largely cancel in the difference, so a coarse pair carries
// the end effects of a finer cell (measured in gear_analysis.hpp's AnalysisOptions::device_mesh).
class DeviceStaticTestSweep {
 public:
  DeviceStaticTestSweep(const GearDesign& d, const study::StudyOptions& so, const CellInputCurves& cell,
                        double half_range, bool paired = false);
  int positions() const;  // solved (with odd forces: the positive shifts only)
  void solve_part(int part);  // 0 or 1
  // `cell_k_input` (N/m, device scale; 0: none): the cell's k_in at its equilibrium from direct
  // solves (GearFigures::k_input). The device's input slopes (k_in, k_in,test) then take the
  // cell's part from the cell curve's interpolant corrected by its error at the equilibrium
  // (the interpolant's slope carries the band's error off its lattice: gear_analysis_input.cpp);
  // the end effects' part is the spline's. `cell_fast_slope` (N/m, device scale): the cell's
  // dF_fast/dx_in there from the same direct solves (GearFigures::fast_slope_vs_input), the
  // same correction for k_a,test.
  DeviceStaticTest figures(double cell_k_input = 0, std::optional<double> cell_fast_slope = std::nullopt) const;

 private:
  model::RegionsModel box_;
  study::StudyOptions so_;
  CellInputCurves cell_;
  double half_range_ = 0;
  std::vector<double> x_, f_in_, f_fast_;  // by shift
  MeshPreset mesh_ = MeshPreset::Coarse;
  PairedCell pair_;                         // the cell on the device's mesh preset (paired)
  std::vector<double> p_in_, p_fast_;       // its forces at x_ (device scale)
  int split_ = 0;                           // x_[split_] is the equilibrium
  study::SlidingStudy::MagnetMargin margin_[2];  // each part's worst magnet working point
  bool odd_ = false;                        // mirror-symmetric at zero shifts: F(-x) = -F(x)
  int unknowns_[2] = {0, 0}, newton_[2] = {0, 0}, analyses_[2] = {0, 0};
};

// The fast stage's effective (describing-function) stiffness on the full device at amplitude
// X about x_eq, the input held: the cell's k_a effective (its quadrature of direct solves)
// plus the describing function of the device-minus-cell difference at 16 quadrature points
// (the end effects vary slowly along the stroke; the cell's ripple cancels in the difference),
// checked against 8. With odd forces (a mirror-symmetric device, x_eq = 0) only the positive
// nodes are solved: 4 positions, in two parts as the static test's.
struct DeviceFastStiffness {
  double k_effective = 0, amplitude = 0;  // N/m, m
  double difference = 0;                  // N/m: its share from the end effects (device minus cell)
  double change = 0;                      // |k(16) - k(8)| / k(16): the quadrature check
  int positions = 0;
  study::SlidingStudy::MagnetMargin worst_margin;  // of the device's magnets over these solves
  // The eddy damping of the fast stage on the whole device at x_eq, the input held (C is 1x1,
  // N s/m, the stacks' ends included), and its conductors' shares (device_fast_damping, set
  // by the analysis when it computes it).
  study::EddyDamping damping;
  bool damping_done = false;
  bool done = false;
};

class DeviceFastStiffnessSweep {
 public:
  DeviceFastStiffnessSweep(const GearDesign& d, const study::StudyOptions& so, double x_eq, double X, bool paired = false);
  const std::vector<double>& shifts() const { return x_; }  // the fast-stage shifts solved
  void solve_part(int part);                                 // 0 or 1
  // From the cell's k_a effective at the same amplitude and the cell's force at x_eq + x
  // (paired: the pair's cell force instead, solved beside the device).
  DeviceFastStiffness figures(double k_cell, const std::function<double(double)>& cell_force) const;

 private:
  model::RegionsModel box_;
  study::StudyOptions so_;
  double x_eq_ = 0, X_ = 0;
  bool odd_ = false;
  std::vector<double> x_, f_;  // shifts solved and the device's fast-stage force there
  PairedCell pair_;
  std::vector<double> p_;      // the pair's cell force there (device scale)
  study::SlidingStudy::MagnetMargin margin_[2];
};

// The fast stage's eddy damping on the whole device `d` (its own mesh preset) at x_eq, the
// input held: central differences of +-step on a sliding study of its own (3 solves). The
// analysis solves it on the static test's mesh (coarse by default): on the n = 4 gear coarse
// and draft devices give c_a 7e-4 apart (tests/test_device_static_test.cpp), and the draft
// device's 199 k unknowns cost the prototype ~10 s more.
study::EddyDamping device_fast_damping(const GearDesign& d, const study::StudyOptions& so, double x_eq, double step);

}  // namespace zg::gear
