// The gear figures of a tubular magnetic gear, from force-shift curves of its periodic cell
// (each stage moved through the sliding band, the others held): stall forces, stable
// equilibria and stiffnesses, the effective (describing-function) fast-stage stiffness at a
// working amplitude, gear ratio three ways, cogging, masses, natural frequency, and the stall
// force over temperature.
#pragma once
#include <functional>
#include <array>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gear/amplitude_curve.hpp"
#include "gear/device_static_test.hpp"
#include "gear/force_curve.hpp"
#include "gear/gear_design.hpp"
#include "solver/newton_solver.hpp"

namespace zg::gear {

struct GearFigures {
  // Gear ratio: kinematic (counts); force ratio at stall (input force / fast-stage force in
  // the stall configuration), from the gearing (first) harmonics of the two curves, and from
  // their raw peaks; sqrt(k_in / k_a) with k_a effective, local and of the gearing harmonic.
  double ratio_kinematic = 0, ratio_force = 0, ratio_force_gearing = 0, ratio_force_peaks = 0;
  double ratio_stiffness = 0, ratio_stiffness_effective = 0, ratio_stiffness_gearing = 0;
  double ratio_displacement = 0;                       // (x*(+S) - x*(-S)) / 2S (0: not found)
  double displacement_span = 0;                        // S (m)
  std::vector<double> fast_equilibrium_at_input;       // x* (m) with the input at -/+ S
  double stall_force = 0, stall_shift = 0, fast_stall_force = 0;      // N, m
  double k_input = 0, input_equilibrium = 0;                            // N/m, m
  double k_a = 0, fast_equilibrium = 0;                                 // local, at the real stable point
  double k_a_effective = 0, working_amplitude = 0;                      // N/m, fast-stage amplitude (m)
  double k_a_gearing = 0;             // 2 pi / lambda_f x the fast curve's first harmonic (N/m)
  double gearing_force_input = 0, gearing_force_fast = 0;  // first-harmonic amplitudes (N)
  double natural_frequency = 0, natural_frequency_effective = 0;        // Hz
  double cogging_input = 0, cogging_fast = 0;                           // N: ripple beyond the gearing harmonic
  double cogging_period_input = 0, cogging_period_fast = 0;             // m: of the largest ripple harmonic
  double temperature_C = 0;
  std::vector<double> temperatures_C, stall_vs_T;                       // C, N
  double stall_slope_N_per_C = 0;
  // Demagnetisation: the worst working point of every magnet, H.M_hat (A/m, negative when
  // opposing), against its knee -knee_fraction Hcj(T) (0.9 unless the material says), over
  // the solved positions and temperatures.
  // margin = H.M_hat + knee (A/m); ok when every margin >= 0. NaN: not computed.
  double demag_min_margin = std::numeric_limits<double>::quiet_NaN();
  double demag_worst_field = std::numeric_limits<double>::quiet_NaN();  // H.M_hat there (A/m)
  bool demag_ok = true;
  std::string demag_worst;  // which magnet, where and at what temperature
  // Stacks whose magnet material gives no Hcj ("stator", "fast"): not checked, never passed.
  std::vector<std::string> demag_unchecked;
  std::vector<std::pair<double, double>> demag_margin_vs_T;  // (C, least margin A/m) per temperature solved
  // Per checked stack ("stator", "fast"): the largest share of one magnet's volume whose
  // working point lies past its knee (0..1) at any position and temperature solved, and where.
  struct KneeShare {
    double share = 0;
    std::string where;
  };
  std::map<std::string, KneeShare> demag_past_knee;
  std::map<std::string, double> demag_knee_fraction;  // per stack, of Hcj
  GearMasses masses;
  ForceCurve input_curve, fast_curve;
  ForceCurve fast_force_vs_input;  // the locked fast stage's force along the input curve
  // The paper's static test (Fig. 10) on the cell's curves: fast stage locked, the input over
  // +-half_range about its equilibrium; k_in,test = max |dF_in/dx|, k_a,test = max
  // |dF_fast/dx_in| / n, ratio_stiffness_test = sqrt(k_in,test / k_a,test) (eq. 24). 0: not computed.
  double static_test_half_range = 0, k_input_test = 0, k_a_test = 0, ratio_stiffness_test = 0;
  // Measured interpolation error of each curve: the interpolant of every other sample
  // against the samples it skipped, as a fraction of the curve's peak (an upper bound for
  // the interpolant of all samples); and the change of the stable-point slope between the
  // two. The sampling doubles until the value error is within AnalysisOptions::curve_tolerance;
  // a slope change above 2 % flags the local stiffness (a note).
  // The fast curve is not refined: its stiffnesses come from direct solves (below), and it
  // serves the gearing harmonic, the peak's neighbourhood, cogging and the plots.
  double input_curve_error = 0, fast_curve_error = 0;
  // The fast stage's direct solves on the cell's mesh with the input at 0 (shift m, force N
  // per device), ascending in shift; on a mirror-symmetric cell with their images (-x, -F).
  // Where they lie closer than the fast curve's samples (the working stroke, the peak) they
  // show the ripple the curve leaves unresolved (fast_curve.png, fast_solves.csv).
  std::vector<std::pair<double, double>> fast_solves;
  // The mesh preset both curves were solved on (AnalysisOptions::fast_curve_mesh).
  MeshPreset fast_curve_mesh = MeshPreset::Coarse;
  double input_slope_change = 0;
  // k_in's stencil at the input's stable point (gear_analysis_input.cpp): its points' spacing
  // (m; the band's lattice S, points at x -+ S/2, -+ 3S/2, or else a quarter of the input
  // curve's spacing, points at x -+ d, -+ 2d), its difference from the central difference
  // (N/m), and the input curve interpolant's slope there (N/m), which k_in was before.
  double k_input_stencil_step = 0, k_input_uncertainty = 0, k_input_curve = 0;
  bool k_input_on_band_lattice = false;
  // The fast stage's force slope against the input, dF_fast/dx_in (N/m), at the input's stable
  // point: from k_in's stencil (the same solves) and from the input curve's interpolant of
  // the fast force; the static tests' k_a,test take the difference as their correction.
  double fast_slope_vs_input = 0, fast_slope_vs_input_curve = 0;
  // Fast-stage stiffnesses from direct solves (gear/local_stiffness.hpp): the local k_a's
  // stencil minus its central difference (N/m), the describing function's
  // quadrature points and its measured change from half of them (fraction).
  double k_a_uncertainty = 0, k_a_effective_change = 0;
  // The local k_a's stencil: the spacing of its points (m) and whether it is the band's
  // lattice (points at x -+ S/2, -+ 3S/2: the band's error cancels) or the fallback
  // (x -+ delta, -+ 2 delta with delta a sixteenth of the fast curve's spacing).
  double k_a_stencil_step = 0;
  // The local k_a's stencils at two layer counts across the inner gap (study A's, study S's)
  // and k_a = their extrapolation to infinitely many (first order in the layers).
  std::pair<double, double> k_a_gap_layers{0, 0}, k_a_at_gap_layers{0, 0};
  bool k_a_on_band_lattice = false;
  int describing_points = 0, fast_stiffness_positions = 0;
  // k_a effective's points on the cell's mesh, where the fast curve has a mesh of its own
  // (the quadrature of the difference; describing_points: the curve mesh's); else 0.
  int describing_correction_points = 0;
  // k_a effective against the fast stage's amplitude (AnalysisOptions::amplitude_curve): from
  // a grid of direct solves between the stable point and the slip amplitude (the fast stall's
  // shift), its spacing, and how far its value at the working amplitude is from the direct
  // describing quadrature's (fraction; the grid's interpolation check).
  AmplitudeCurve amplitude_curve;
  double amplitude_grid_step = 0, amplitude_curve_check = 0;
  bool curves_converged = true;  // the input curve and the fast stiffnesses within tolerance
  // solves: linear solves, CG iterations included; factorizations: numeric factorisations.
  int unknowns = 0, solves = 0, positions = 0, analyses = 0, newton_iterations = 0, factorizations = 0;
  int threads = 1;
  bool mirror_symmetric = false;  // the curves' negative shifts were mirrored, not solved
  // Wall time of each named step (s), in the order they ran (steps on two threads overlap).
  std::vector<std::pair<std::string, double>> step_times;
  // Motional eddy-current damping at the equilibrium (study/eddy_damping.hpp), on the
  // device's scale (the cell's times its periods): the damping matrix over (input, fast) in
  // N s/m; c_a = C(fast, fast), the fast stage moving with the input held; zeta_a = c_a /
  // (2 sqrt(k_a_effective m_fast)). Each conducting part's share, its skin depth at the
  // effective natural frequency and thickness: the low-frequency estimate holds where the
  // part is thinner than its skin depth (c_a_valid: those parts only).
  struct DampingShare {
    std::string region, body, material;
    double conductivity = 0, c_input = 0, c_fast = 0, skin_depth = 0, thickness = 0;  // S/m, N s/m, m
  };
  bool damping_done = false;
  double damping_matrix[2][2] = {{0, 0}, {0, 0}};
  double c_a = 0, c_a_valid = 0, zeta_a = 0, damping_step = 0, damping_frequency = 0;
  std::vector<DampingShare> damping_shares;
  // With AnalysisOptions::damping_over_stroke: c_a along the fast stage's working stroke
  // (input held at its equilibrium) and its power-weighted mean over a sinusoidal stroke of
  // the working amplitude, c_a_effective = <c(x_eq + X sin t) cos^2 t> / <cos^2 t> (the
  // viscous coefficient that dissipates the same energy per cycle), zeta_a_effective from it;
  // c_a_effective_change: against the quadrature on every other phase.
  std::vector<double> c_a_stroke_shift, c_a_stroke;  // m (from x_eq), N s/m
  double c_a_effective = 0, zeta_a_effective = 0, c_a_effective_change = 0;
  // With the device (and damping): c_a of the fast stage on the full device at its
  // equilibrium (the stacks' ends included; device_fast.damping holds the shares), its parts
  // thinner than their skin depth, and zeta_a with the device's k_a effective. 0: not computed.
  double device_c_a = 0, device_c_a_valid = 0, device_zeta_a = 0;
  // With AnalysisOptions::damping_along_input: the input shifts (m) and the damping matrix of
  // (input, fast) there on the device's scale (N s/m, row-major), and the pitch check: the
  // largest change of an entry one tooth pitch on, against C(input) + C(fast) at the first.
  std::vector<double> damping_input_shift;
  std::vector<std::array<double, 4>> damping_along_input;
  double damping_along_input_check = 0;
  // Full finite device (real stack lengths and ends, in a periodic box), when asked: the
  // paper's static test on it (gear/device_static_test.hpp), and from its curves the device's
  // stall force and k_in (copied below; device_solves: its Newton steps).
  DeviceStaticTest device;
  // The fast stage's k_a effective on the device at the working amplitude (the cell's plus the
  // device-minus-cell difference's describing function) and its f_n; 0: not computed.
  DeviceFastStiffness device_fast;
  double device_natural_frequency_effective = 0;
  bool device_done = false;
  double device_stall_force = 0, device_stall_shift = 0, device_time_s = 0;
  double device_k_input = 0;  // N/m
  int device_unknowns = 0, device_solves = 0;
  double time_s = 0;
  std::string scope = "cell";
  std::vector<std::string> notes;  // what was not computed, and why
};

struct AnalysisOptions {
  // Positions per period of each curve; 0: from the counts, >= 3 per shortest cogging period
  // predicted (teeth vs stator poles for the input, fast poles vs teeth and stator for the
  // fast stage), so that the trigonometric interpolant resolves the cogging harmonics.
  int input_steps = 0;           // over one tooth pitch
  double fast_step = 0;          // m, step of the fast-stage curve over its pole-pair pitch (>= 8 samples)
  // m: the working amplitude is the fast-stage amplitude n times this; 0: the design's
  // operating case (its input or fast-stage amplitude), else 1 mm of input (said in a note).
  double input_amplitude = 0;
  // m: half the input's travel in the static test whose figures are reproduced (the paper's
  // Fig. 10: about 9 mm peak to peak); 0: not computed.
  double static_test_half_range = 4.5e-3;
  // m: the displacement ratio is the slope of x*(s) between s = -span and +span; 0: the
  // design's input stroke (5 mm if it gives none), as in the paper's static test (Fig. 12).
  double displacement_span = 0;
  bool temperature_sweep = true;
  bool device = false;           // also the full device's stall force (scope device)
  // With `device`: also the fast stage's k_a effective on the device (8 device solves).
  bool device_fast_stiffness = true;
  int temperature_points = 3;
  // The stall sweep's temperatures, lowest and highest (C); unset: the design's
  // temperature_range_C. (A sizing spec's hot-end check asks for its own range this way.)
  std::optional<std::pair<double, double>> temperature_range_C;
  // Sampling: the counts' sample numbers are doubled (new samples between the old) until
  // the measured interpolation error (see GearFigures) is within this fraction of the peak,
  // at most max_doublings times.
  double curve_tolerance = 2e-3;
  int max_doublings = 2;
  // Trapezoid points of k_a effective's first quadrature (a multiple of 4; 0: at least 64,
  // more when the amplitude spans many ripple periods); doubled under the same tolerance.
  int describing_points = 0;
  // k_a effective against amplitude from 0.1 mm to the slip amplitude, from direct solves on
  // a grid of `amplitude_grid_fraction` of the fast curve's spacing (1/8: ~7 points per
  // 1.75 mm ripple period on the prototype), the stable point to the fast stall's shift.
  bool amplitude_curve = false;
  // The eddy-current damping matrix at the equilibrium (5 input-study solves).
  bool damping = true;
  // Also c_a along the fast stage's stroke and c_a effective at the working amplitude (16
  // phases; 3 solves at each distinct shift, 5 shifts on a mirror-symmetric cell).
  bool damping_over_stroke = false;
  // Also the 2x2 damping matrix along the input curve: at this many input shifts over one
  // tooth pitch from the input's equilibrium, the fast stage locked as the curve has it, and
  // one pitch on as the check (the cell repeats every tooth pitch). 0: not computed.
  int damping_along_input = 0;
  // The local k_a (a stencil at the stable point) and the fast stall (a parabola at the
  // curve's peak): 8 fast-stage solves. Off, k_a, f_n local, the stiffness ratio and the force
  // ratio of the peaks stay 0 (sizing on the effective k_a reads none of them).
  bool fast_local_stiffness = true;
  // The displacement ratio x*(s) over the static test's span (~6 input-study solves).
  bool displacement_ratio = true;
  // Off: the input stage's figures alone (its curve, k_in, the stall force and the stall over
  // temperature, the input's demagnetisation margins), on one study; every fast-stage figure,
  // the damping, the ratios but the kinematic one and the device stay 0. What a sizing needs
  // when only the stall force is constrained.
  bool fast_stage = true;
  double amplitude_grid_fraction = 0.125;
  // Convergence studies (`analyze --check`): mesh sizes halved `refine` times, sample
  // numbers multiplied by `sample_factor`.
  int refine = 0;
  int sample_factor = 1;
  // Independent steps run on two threads (the input and the fast-stage studies, the device
  // solves: a graph of steps, common/task_graph.hpp); every study solves the same positions
  // in the same order, so the figures do not depend on it.
  int threads = 2;
  // On a mirror-symmetric cell (found by gear/mirror_symmetry.hpp, never assumed) solve only
  // positive shifts: the negative ones are their mirror images (F(-x) = -F(x)).
  bool use_symmetry = true;
  // The full device's mesh preset (scope device), for both its parts: unset, the static test on
  // coarse and the fast-stage stiffness on the cell's (GearAnalysis::device_mesh says why). A
  // preset other than the cell's solves the device on it beside that preset's cell at the same
  // shifts, and the device's figures are this analysis's cell plus the pair's difference (the
  // end effects; device_static_test.hpp).
  std::optional<MeshPreset> device_mesh;
  // The force curves' mesh preset (the fast curve's and, since the twenty-seventh session, the
  // input curve's): unset, coarse when the cell's preset is finer (the fast curve's sampling
  // error, ~4e-2 of its peak on the prototype at 3 mm steps, is a hundred times the coarse
  // mesh's force error, 6e-4), else the cell's. The figures that need the cell's mesh (stall,
  // k_in, the static test's slopes, k_a local and effective, the fast stall, the stable
  // point) are direct solves on it, started where the curves put them; the fast curve's
  // positions then do not enter the demagnetisation margins, the input curve's do.
  std::optional<MeshPreset> fast_curve_mesh;
};

// The Newton tolerances every gear-analysis solve uses: forces are what the figures need,
// so Newton stops when their estimated error is 1e-5 of the largest and the residual 1e-4
// of the sources. Measured on the prototype cell against 1e-6 / 1e-6 (zgear analyze,
// coarse): every figure of report.json within 5e-5 (k_in 1.1e-5, k_a 1e-7, stall 2e-7),
// ten times below the smallest stated uncertainty (k_a effective's 6e-4).
solver::NewtonOptions gear_newton_options();

GearFigures analyze_gear(const GearDesign& d, const AnalysisOptions& opt,
                         const std::function<void(const std::string&)>& progress = {});


}  // namespace zg::gear
