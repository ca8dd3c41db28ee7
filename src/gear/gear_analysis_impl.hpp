// The gear analysis behind analyze_gear (gear/gear_analysis.hpp), private to its five
// sources: gear_analysis.cpp (set-up, the order of the steps and the threads),
// gear_analysis_input.cpp (input curve, stall, static test, temperatures, displacement
// ratio), gear_analysis_fast.cpp (fast curve, k_a local, fast stall, fast stage over
// temperature), gear_analysis_effective.cpp (k_a effective, the working amplitude, k_a against
// amplitude) and gear_analysis_summary.cpp (damping, device, ratios, notes, demagnetisation,
// counters).
#pragma once
#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <tuple>
#include <fmt/core.h>
#include "gear/curve_sampling.hpp"
#include "gear/device_static_test.hpp"
#include "gear/gear_equilibrium.hpp"
#include "gear/local_stiffness.hpp"
#include "gear/mirror_symmetry.hpp"
#include "study/eddy_damping.hpp"
#include "study/sliding_study.hpp"
#include "gear/gear_analysis.hpp"
#include "common/task_graph.hpp"

namespace zg::gear::detail {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kSlopeWarning = 0.02;  // slope change above which a local stiffness is flagged
inline constexpr double kCellFarFromDevice = 0.05;  // cell-to-device stall difference that earns a warning
inline constexpr int kLocalStiffnessGapLayers = 6;  // at least this many across the inner gap in study S (run)
inline constexpr int kFewPeriods = 4;              // at most this many periods: the cell-scope note suggests the device
using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Initial sample counts per curve from the counts. Cogging between two toothed/poled parts
// with a and b features per common length L has period L / lcm(a, b); three samples per
// shortest predicted period. The sampling is then refined until its measured
// interpolation error is small (sample_curve).
inline int samples_for(int harmonic, int minimum) {
  int n = std::max(minimum, 3 * harmonic + 2);
  return (n + 3) / 4 * 4;
}

// The three-point parabola through F(x0 - d), F(x0), F(x0 + d): its vertex and value.
inline double parabola_peak(double fm, double f0, double fp, double x0, double d, double& x_at) {
  const double curv = fm - 2 * f0 + fp;
  if (!(std::abs(curv) > 0)) {
    x_at = x0;
    return f0;
  }
  const double t = std::clamp(0.5 * (fm - fp) / curv, -1.0, 1.0);
  x_at = x0 + t * d;
  return f0 + 0.25 * (fp - fm) * t;
}

// The worst magnet working point seen by a study, kept with where it happened.
// The stage's shift is given as its periodic image in [-period/2, period/2); the least margin
// per temperature is kept as well.
struct DemagRecord {
  double margin = std::numeric_limits<double>::infinity();
  double field = std::numeric_limits<double>::quiet_NaN();  // H.M_hat at the least margin (A/m)
  std::string where;
  std::map<double, double> by_T;  // C -> least margin (A/m)
  void take(const study::SlidingStudy& s, const std::string& stage, double T_C, double period) {
    take(s.worst_magnet_margin(), stage, T_C, period);
  }
  std::map<std::string, GearFigures::KneeShare> past_knee;  // by stack (body)
  void take(const study::SlidingStudy::MagnetMargin& w, const std::string& stage, double T_C, double period) {
    if (!std::isfinite(w.margin)) return;
    const auto wrapped = [&](double s) { return period > 0 ? s - period * std::floor(s / period + 0.5) : s; };
    for (const auto& [body, k] : w.past_knee) {
      GearFigures::KneeShare& mine = past_knee[body];
      if (mine.where.empty() || k.share > mine.share)
        mine = {k.share, fmt::format("{} with the {} stage at {:.3f} mm, {:.0f} C", k.region, stage,
                                     wrapped(k.shift) * 1e3, T_C)};
    }
    const auto it = by_T.find(T_C);
    if (it == by_T.end() || w.margin < it->second) by_T[T_C] = w.margin;
    if (w.margin < margin) {
      margin = w.margin, field = w.field;
      const double x = wrapped(w.shift);
      where = fmt::format("{} with the {} stage at {:.3f} mm, {:.0f} C (H.M = {:.0f} kA/m)", w.region, stage, x * 1e3,
                          T_C, w.field * 1e-3);
    }
  }
  void take(const DemagRecord& o) {
    for (const auto& [T, m] : o.by_T) {
      const auto it = by_T.find(T);
      if (it == by_T.end() || m < it->second) by_T[T] = m;
    }
    if (o.margin < margin) margin = o.margin, where = o.where;
    for (const auto& [body, k] : o.past_knee) {
      GearFigures::KneeShare& mine = past_knee[body];
      if (mine.where.empty() || k.share > mine.share) mine = k;
    }
  }
};

// One gear analysis: the cell model and its two sliding studies set up once, one named
// step per figure. Each step uses one study; steps on different studies may run at once.
class GearAnalysis {
 public:
  GearAnalysis(const GearDesign& d, const AnalysisOptions& opt, const std::function<void(const std::string&)>& progress);

  GearFigures run();
  // The input stage alone (AnalysisOptions::fast_stage off): its curve, the stall and the
  // stall over temperature on the input's study, nothing of the fast stage.
  GearFigures run_input_stage();
  // The device's parts as steps of the analysis's graph (run): after the input's steps and
  // the fast stage's stable point.
  void add_device_steps(TaskGraph& steps, TaskGraph::Id input, TaskGraph::Id near);

 private:
  void say(const std::string& s);
  void timed(const std::string& name, const std::function<void()>& step);
  void in_parallel(const std::function<void()>& a, const std::function<void()>& b);

  CurveSampling sampling(const char* what, int body, double period, int n, int max_doublings);

  // Input stage (gear_analysis_input.cpp).
  void sample_input_curve();
  void static_test_figures();
  void input_local_stiffness();
  double stall_near(double s0, double& s_at);
  void find_stall();
  void displacement_ratio();
  std::vector<double> temperatures() const;
  std::vector<model::Material> materials_at(double T_C) const;
  void input_over_temperature();

  // --- Fast stage (gear_analysis_fast.cpp; k_a effective: gear_analysis_effective.cpp), the
  // input locked. Its curve over one pole-pair pitch is sampled from the counts and not
  // refined: resolving the shortest cogging ripple over the whole pitch would take ~4 samples
  // per ripple period (the prototype: 176-352 positions), while the curve only serves the
  // gearing harmonic, cogging, the plots and the peak's neighbourhood. The
  // figures that see the ripple come from direct solves: the peak by a parabola, the local
  // k_a by a stencil on the band lattice at the stable point, k_a effective by the describing
  // function's quadrature on the working stroke, each with its measured convergence.
  // A fast-stage study and the forces it has solved (the fast stage's force at x, solved once
  // per position and study; on a mirror-symmetric cell the negative shifts are the positive
  // ones' mirror images in fast_force, and solved in fast_force_solved: the local k_a's stencil).
  struct FastSide {
    std::unique_ptr<study::SlidingStudy> st;
    std::map<double, double> memo;
    // Where kept (study C's quadrature: keep_solutions), each solved position's shared
    // unknowns, which start the cell mesh's solves at the same positions.
    bool keep_solutions = false;
    std::map<double, Eigen::VectorXd> solutions;
  };
  double fast_force(FastSide& side, double x);
  double fast_force_solved(FastSide& side, double x);  // at x itself, even where the cell is odd
  double fast_force_jump(FastSide& side, double x);
  void warm_start_from_curve(FastSide& side, double x);
  CurveSampling fast_sampling();
  void fast_curve_figures(SampledCurve sc);
  void fast_equilibrium();
  void fast_local_stiffness();     // on study S (fs_)
  void fast_local_stiffness_coarse_gap();  // on study B (fb_)
  void extrapolate_local_stiffness();      // k_a from the two (after the graph)
  struct Stencil {
    LocalStiffness slope;
    double step = 0;          // the points' spacing (m)
    bool on_lattice = false;  // the band's lattice (x -+ S/2, -+ 3S/2), else x -+ delta, -+ 2 delta
  };
  Stencil stencil_at(FastSide& side, double x0);
  void fast_stall(FastSide& side);
  std::vector<std::pair<double, double>> fast_stall_candidates() const;  // (x, the most its lobe could reach)
  void count_fast_stiffness_positions(int n);  // from any thread
  void fast_effective_stiffness();
  void effective_stiffness_on_curve_mesh();  // on study C (fc_), when the curve has a mesh of its own
  ForceAt quadrature_sweep(FastSide& side);  // a study's forces along a quadrature's rounds
  int describing_points_first_round() const;
  int describing_points_cell_round() const;  // the first round on the cell's mesh
  // A round's M points as solved (on a mirror-symmetric cell a negative shift as its mirror
  // image), nearest the stable point first; the nearer half is what study A presolves.
  std::vector<double> describing_points_by_distance(int M) const;  // M: the round's points
  void presolve_describing_points(FastSide& side, const std::vector<double>& xs, size_t first, size_t last);
  // The fast curve on a mesh of its own (AnalysisOptions::fast_curve_mesh): its preset.
  MeshPreset fast_curve_preset() const;
  void choose_curves_mesh();  // g_.fast_curve_mesh and the two *_curve_apart_ (run and run_input_stage alike)
  model::RegionsModel curves_cell() const;  // the cell on the curves' preset (g_.fast_curve_mesh)
  double working_amplitude();
  void amplitude_figures();
  void fast_over_temperature(study::SlidingStudy& st, double x);

  // Damping, device, summaries (gear_analysis_summary.cpp).
  // Half the central differences' span of the damping: a sixteenth of the shorter sample
  // spacing (second order; the step's error below 1e-4 there).
  double damping_step() const { return std::min(ls_ / 24, h_fast_ > 0 ? h_fast_ / 16 : ls_ / 24); }
  void damping_at_equilibrium();
  void damping_over_stroke();
  void damping_along_input();
  void summarise_damping();
  double whole_part_thickness(const std::string& region, double piece_thickness) const;
  void plan_device();
  // The device's design and whether it is paired (solved on another preset beside that
  // preset's cell): for its static test (static_test = true) or its fast-stage stiffness.
  MeshPreset device_mesh(bool static_test) const;
  GearDesign device_design(bool static_test) const;
  bool device_paired(bool static_test) const;
  void device_part(int part);
  void device_fast_part(int part);
  void device_damping();  // the fast stage's eddy damping on the device (static test's mesh)
  void device_figures();
  void derive_ratios();
  void summarise_demagnetisation();
  void collect_statistics();
  void collect_fast_solves();  // GearFigures::fast_solves, from studies A and B

  void note(const std::string& s);
  // x's periodic image in [-period/2, period/2).
  static double nearest_image(double x, double period) { return x - period * std::floor(x / period + 0.5); }
  // A fast-stage shift on a mirror plane of a mirror-symmetric cell (0 or half a period, as
  // fast_equilibrium sets them): the force is odd about it too.
  bool on_fast_mirror_plane(double x) const { return odd_ && (x == 0 || x == 0.5 * lf_); }
  static double dominant_period(const TrigInterpolant& f);

  const GearDesign& d_;
  const AnalysisOptions& opt_;
  std::function<void(const std::string&)> progress_;
  std::mutex progress_mutex_;
  const model::RegionsModel cell_;
  // The fast stage's direct-solve studies (A, B, S) on their own preset (fast_stage_mesh: the
  // design's fast_mesh_quality, else its mesh_quality) and that cell; the input's on cell_.
  const MeshPreset fast_mesh_;
  const model::RegionsModel fast_cell_;
  double per_device_ = 1, ls_ = 0, lf_ = 0;
  double x_fast_peak_curve_ = 0, x_fast_peak_ = 0;  // the fast curve's peak; refined by the stall's parabola
  double h_fast_ = 0;                               // the fast curve's sample spacing
  int nf_ = 0;                                      // its samples
  Equilibrium fast_eq_guess_;                       // its stable point nearest nominal
  int i_in_ = -1, i_fast_ = -1, displacement_positions_ = 0;
  // positions solved by each step
  int input_curve_positions_ = 0, input_stiffness_positions_ = 0, stall_positions_ = 0, fast_curve_positions_ = 0;
  int amplitude_positions_ = 0, damping_positions_ = 0, fast_on_study_b_ = 0;
  bool fast_stable_ = false;
  bool fast_resolves_ripple_ = true;  // the fast curve has >= 3 samples per shortest cogging period
  study::StudyOptions so_;
  std::unique_ptr<study::SlidingStudy> in_;
  // k_in's stencil: the input study's twin (same strips), started from the curve's sample
  // nearest the stable point (its shared unknowns), so that it runs beside the stall.
  std::unique_ptr<study::SlidingStudy> in_k_;
  // The input curve's study when the curves have a mesh of their own (input_curve_apart_: the
  // fast curve's preset), else none and the curve is on in_ (gear_analysis_input.cpp).
  std::unique_ptr<study::SlidingStudy> ic_;
  study::SlidingStudy& input_curve_study() { return ic_ ? *ic_ : *in_; }
  // A shared-unknown start on in_ (and its twin) from one of the input curve's samples.
  Eigen::VectorXd input_start_from_curve(const Eigen::VectorXd& sample) const;
  Eigen::VectorXd input_stall_start_;  // the curve's sample nearest its peak, for the stall search
  struct InputStencil {
    LocalStiffness input, fast;  // -dF/dx of the input's and the fast stage's force (device)
  };
  // k_in's stencil at x on in_k_ (direct solves), both forces' slopes from the same solves.
  InputStencil input_stencil(double x, bool odd_about_x);
  Eigen::VectorXd input_stencil_start_;
  bool input_stable_ = false;  // the input curve has a stable point (k_in and the static test)
  FastSide fa_, fb_;  // two fast-stage studies of the same strips (see run)
  FastSide fs_;       // the local k_a's stencil: the cell with a finer inner gap (see run)
  FastSide fc_;       // the fast curve's study, when on a mesh of its own (and the fast stall's)
  DescribingStiffness k_eff_curve_mesh_;  // k_a effective's quadrature on study C's mesh
  // The curves on a mesh of their own: the input curve when its preset is not the cell's, the
  // fast curve when it is not the fast stage's direct solves' (then study C, fc_).
  bool input_curve_apart_ = false, fast_curve_apart_ = false;
  std::unique_ptr<TrigInterpolant> fin_, ffast_;
  std::vector<Eigen::VectorXd> fast_solutions_;  // the fast curve's samples (warm starts)
  bool odd_ = false;                              // mirror-symmetric cell: odd forces
  DemagRecord demag_in_, demag_fast_, demag_fast_b_;
  study::EddyDamping damping_;  // at the equilibrium, the cell's
  std::unique_ptr<DeviceStaticTestSweep> device_;
  std::unique_ptr<DeviceFastStiffnessSweep> device_fast_;  // k_a effective on the device
  study::EddyDamping device_damping_;  // the fast stage's on the device (device_damping)
  GearFigures g_;
};

}  // namespace zg::gear::detail
