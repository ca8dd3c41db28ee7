#include "gear/gear_analysis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <map>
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
#include "study/magnetostatic_study.hpp"
#include "study/sliding_study.hpp"

namespace zg::gear {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSlopeWarning = 0.02;  // slope change above which a local stiffness is flagged
constexpr double kCellFarFromDevice = 0.05;  // cell-to-device stall difference that earns a warning
constexpr int kFewPeriods = 4;              // at most this many periods: the cell-scope note suggests the device
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Initial sample counts per curve from the counts. Cogging between two toothed/poled parts
// with a and b features per common length L has period L / lcm(a, b); three samples per
// shortest predicted period. The sampling is then refined until its measured
// interpolation error is small (sample_curve).
int samples_for(int harmonic, int minimum) {
  int n = std::max(minimum, 3 * harmonic + 2);
  return (n + 3) / 4 * 4;
}

// The three-point parabola through F(x0 - d), F(x0), F(x0 + d): its vertex and value.
double parabola_peak(double fm, double f0, double fp, double x0, double d, double& x_at) {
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
  std::string where;
  std::map<double, double> by_T;  // C -> least margin (A/m)
  void take(const study::SlidingStudy& s, const std::string& stage, double T_C, double period) {
    const auto& w = s.worst_magnet_margin();
    if (!std::isfinite(w.margin)) return;
    const auto it = by_T.find(T_C);
    if (it == by_T.end() || w.margin < it->second) by_T[T_C] = w.margin;
    if (w.margin < margin) {
      margin = w.margin;
      const double x = period > 0 ? w.shift - period * std::floor(w.shift / period + 0.5) : w.shift;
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
  }
};

// One gear analysis: the cell model and its two sliding studies set up once, one named
// step per figure. Each step uses one study; steps on different studies may run at once.
class GearAnalysis {
 public:
  GearAnalysis(const GearDesign& d, const AnalysisOptions& opt, const std::function<void(const std::string&)>& progress)
      : d_(d), opt_(opt), progress_(progress), cell_(expand_gear(d, Scope::Cell)) {
    per_device_ = d.periods * d.L / (cell_.boundary.z1 - cell_.boundary.z0);
    i_in_ = cell_.body_index("input");
    i_fast_ = cell_.body_index("fast");
    ls_ = d.tooth_pitch();
    lf_ = 2 * d.L / d.fast.poles;
    so_.force_check = false;
    so_.refine = opt.refine;
    so_.newton = gear_newton_options();
    g_.temperature_C = d.temperature_C;
    g_.masses = gear_masses(d);
    g_.ratio_kinematic = kinematic_ratio(d);
    g_.threads = std::max(1, opt.threads);
    if (opt.use_symmetry)
      if (const auto plane = find_mirror_plane(cell_)) {
        odd_ = true;
        g_.mirror_symmetric = true;
        g_.notes.push_back(fmt::format(
            "the cell at zero shifts is mirror-symmetric about z = {:.3f} mm (magnetisation mirrored{}): forces "
            "are odd, F(-x) = -F(x), so only positive shifts are solved",
            plane->z * 1e3, plane->reversed ? " and reversed" : ""));
      }
  }

  GearFigures run() {
    const auto t0 = Clock::now();
    in_ = std::make_unique<study::SlidingStudy>(cell_, so_, "input");
    fa_.st = std::make_unique<study::SlidingStudy>(cell_, so_, "fast");
    in_parallel([&] { in_->setup(); }, [&] {
      fa_.st->setup();
      fb_.st = fa_.st->twin();
    });
    // Two fast-stage studies of the same strips share the fast stage's work; which study
    // solves what is fixed here, so the figures do not depend on the threads. Thread A: the
    // input curve, the stall (also over temperature), then the last quarter of the fast
    // curve (study B); thread B: the rest of the fast curve (study A). (Measured on the
    // prototype, draft: a fast position costs ~2.2 input positions, and the input's work
    // is ~60 % of the fast curve's.) Then, with the curve known: A takes k_a effective, the
    // fast stage over temperature and the device's two k_in solves, B the stencil, the fast
    // stall, the displacement ratio, the eddy damping and the device's three stall solves
    // (measured on the prototype, draft with the device: 49 s with all five device solves on
    // B, 38 s split so; each device solve is a study of its own).
    SplitCurve fast(fast_sampling());
    const int n_fast = fast.to_solve(), cut = n_fast - n_fast / 4;
    fast_on_input_thread_ = n_fast - cut;
    in_parallel(
        [&] {
          timed("input curve", [&] { sample_input_curve(); });
          timed("stall", [&] { find_stall(); });
          timed("input over temperature", [&] { input_over_temperature(); });
          timed("fast curve, last quarter", [&] { fast.solve(*fb_.st, cut, n_fast); });
        },
        [&] { timed("fast curve", [&] { fast.solve(*fa_.st, 0, cut); }); });
    fast_curve_positions_ = fa_.st->positions() + fb_.st->positions();
    if (opt_.device) plan_device();
    fast_curve_figures(fast.finish());
    if (fast_stable_) {
      timed("fast equilibrium", [&] { fast_equilibrium(); });
      const int a0 = fa_.st->positions(), b0 = fb_.st->positions();
      int b1 = b0;
      in_parallel(
          [&] {
            timed("fast effective stiffness", [&] { fast_effective_stiffness(); });
            b1 = fb_.st->positions();
            timed("fast over temperature", [&] { fast_over_temperature(*fb_.st, x_fast_peak_curve_); });
            if (device_) timed("device static test, input at and above its equilibrium", [&] { device_part(0); });
          },
          [&] {
            timed("fast stiffness and stall", [&] { fast_local_stiffness_and_stall(); });
            g_.fast_stiffness_positions = fa_.st->positions() - a0;
            timed("displacement ratio", [&] { displacement_ratio(); });
            if (opt_.damping) timed("eddy damping", [&] { damping_at_equilibrium(); });
            if (device_) timed("device static test, input below its equilibrium", [&] { device_part(1); });
          });
      g_.fast_stiffness_positions += b1 - b0;
      if (opt_.amplitude_curve) {
        const int start = fa_.st->positions();
        timed("amplitude curve", [&] { amplitude_figures(); });
        amplitude_positions_ = fa_.st->positions() - start;
      }
    } else {
      in_parallel([&] { timed("fast over temperature", [&] { fast_over_temperature(*fb_.st, x_fast_peak_curve_); }); },
                  [&] {
                    if (device_) timed("device static test", [&] {
                      device_part(1);
                      device_part(0);
                    });
                  });
    }
    demag_fast_.take(*fa_.st, "fast", d_.temperature_C, lf_);
    demag_fast_b_.take(*fb_.st, "fast", d_.temperature_C, lf_);
    if (device_) device_figures();
    derive_ratios();
    summarise_damping();
    summarise_demagnetisation();
    collect_statistics();
    g_.time_s = seconds_since(t0);
    return g_;
  }

 private:
  void say(const std::string& s) {
    if (!progress_) return;
    std::lock_guard<std::mutex> lock(progress_mutex_);
    progress_(s);
  }
  void timed(const std::string& name, const std::function<void()>& step) {
    const auto t0 = Clock::now();
    step();
    std::lock_guard<std::mutex> lock(progress_mutex_);
    g_.step_times.push_back({name, seconds_since(t0)});
  }
  // Runs a and b, on two threads when allowed (else a, then b); rethrows the first failure.
  // Neither may wait for the other: each works on its own studies.
  void in_parallel(const std::function<void()>& a, const std::function<void()>& b) {
    if (g_.threads < 2) {
      a();
      b();
      return;
    }
    auto fa = std::async(std::launch::async, a);
    std::exception_ptr err;
    try {
      b();
    } catch (...) {
      err = std::current_exception();
    }
    fa.get();  // rethrows a's failure (after b is done)
    if (err) std::rethrow_exception(err);
  }

  CurveSampling sampling(const char* what, int body, double period, int n, int max_doublings) {
    CurveSampling cs;
    cs.what = what, cs.body = body, cs.period = period, cs.n = n, cs.max_doublings = max_doublings;
    cs.scale = per_device_, cs.tolerance = opt_.curve_tolerance, cs.odd = odd_;
    cs.say = [this](const std::string& m) { say(m); };
    return cs;
  }

  // --- Input curve over one tooth pitch, the fast stage locked.
  void sample_input_curve() {
    const int n0 = opt_.input_steps > 0 ? opt_.input_steps
                                        : samples_for(std::lcm(d_.teeth, d_.stator.poles) / d_.teeth, 24);
    CurveSampling cs = sampling("input", i_in_, ls_, n0 * opt_.sample_factor, opt_.max_doublings);
    cs.other_body = i_fast_;
    SampledCurve sc = sample_curve(*in_, cs);
    input_curve_positions_ = in_->positions();
    g_.input_curve = std::move(sc.curve);
    g_.fast_force_vs_input = std::move(sc.other);
    g_.input_curve_error = sc.error, g_.input_slope_change = sc.slope_change;
    fin_ = std::make_unique<TrigInterpolant>(g_.input_curve, ls_);
    g_.gearing_force_input = fin_->harmonic_amplitude(1);
    g_.cogging_input = fin_->ripple_without(1);
    g_.cogging_period_input = dominant_period(*fin_);
    const auto eq_in = stable_points(*fin_);
    if (!eq_in.empty()) {
      const Equilibrium e = nearest(eq_in, 0.0, ls_);
      // The periodic image nearest nominal: the cell cannot tell x from x + pitch, the device
      // (solved at this shift) can — its teeth move against the stack's ends.
      g_.input_equilibrium = nearest_image(e.x, ls_);
      g_.k_input = -e.slope;
      static_test_figures();
    } else {
      note("the input curve has no stable equilibrium");
    }
    demag_in_.take(*in_, "input", d_.temperature_C, ls_);
  }

  // The static test as the paper ran it (its Fig. 10): the fast stage locked, the input moved
  // quasi-statically over +-h about its equilibrium, both forces recorded; k_in,test = the
  // largest |dF_in/dx|, k_a,test = the largest |dF_fast/dx_in| / n over that range (from the
  // two curves' interpolants at 1/100 of the range), and eq. 24's ratio with them.
  void static_test_figures() {
    const double h = opt_.static_test_half_range;
    if (!(h > 0) || g_.fast_force_vs_input.force.empty()) return;
    const TrigInterpolant ff(g_.fast_force_vs_input, ls_);
    double kin = 0, kfast = 0;
    for (int k = -100; k <= 100; ++k) {
      const double x = g_.input_equilibrium + h * k / 100;
      kin = std::max(kin, std::abs(fin_->slope(x)));
      kfast = std::max(kfast, std::abs(ff.slope(x)));
    }
    const double n = std::abs(g_.ratio_kinematic);
    g_.static_test_half_range = h;
    g_.k_input_test = kin;
    if (n > 0) g_.k_a_test = kfast / n;
    if (g_.k_a_test > 0) g_.ratio_stiffness_test = std::sqrt(g_.k_input_test / g_.k_a_test);
  }

  // Stall: a parabola through three solves a small step apart around the interpolant's
  // peak (its vertex error is O(step^4)), then one solve at the vertex.
  double stall_near(double s0, double& s_at) {
    const double dstep = ls_ / 48;
    const double fm = std::abs(in_->solve_at(s0 - dstep)[i_in_]), f0 = std::abs(in_->solve_at(s0)[i_in_]),
                 fp = std::abs(in_->solve_at(s0 + dstep)[i_in_]);
    return per_device_ * parabola_peak(fm, f0, fp, s0, dstep, s_at);
  }
  void find_stall() {
    const int before = in_->positions();
    say("stall force search");
    double s_peak = 0;
    peak_abs(*fin_, s_peak);
    s_peak = nearest_image(s_peak, ls_);  // the device is solved at this shift
    stall_near(s_peak, g_.stall_shift);
    const std::vector<double> f_stall = in_->solve_at(g_.stall_shift);
    g_.stall_force = per_device_ * std::abs(f_stall[i_in_]);
    // Force ratio at stall, as a bench holding both stages measures it: the input's force
    // over the force the fast stage's lock carries, in the same configuration.
    if (std::abs(f_stall[i_fast_]) > 0) g_.ratio_force = std::abs(f_stall[i_in_] / f_stall[i_fast_]);
    demag_in_.take(*in_, "input", d_.temperature_C, ls_);
    stall_positions_ = in_->positions() - before;
  }

  // --- Fast stage, the input locked. Its curve over one pole-pair pitch is sampled from the
  // counts and not refined: resolving the shortest cogging ripple over the whole pitch would
  // take ~4 samples per ripple period (the prototype: 176-352 positions), while the curve
  // only serves the gearing harmonic, cogging, the plots and the peak's neighbourhood. The
  // figures that see the ripple come from direct solves: the peak by a parabola, the local
  // k_a by a five-point stencil at the stable point, k_a effective by the describing
  // function's quadrature on the working stroke, each with its measured convergence.
  // A fast-stage study and the forces it has solved (the fast stage's force at x, solved once
  // per position and study; on a mirror-symmetric cell the negative shifts are the positive
  // ones' mirror images).
  struct FastSide {
    std::unique_ptr<study::SlidingStudy> st;
    std::map<double, double> memo;
  };
  double fast_force(FastSide& side, double x) {
    if (odd_ && x < 0) return -fast_force(side, -x);
    const auto it = side.memo.find(x);
    if (it != side.memo.end()) return it->second;
    return side.memo[x] = per_device_ * side.st->solve_at(x)[i_fast_];
  }
  // The first solve of a series of direct solves away from the last one starts from the
  // curve's two samples around it, interpolated linearly (the rest of a series follows as a
  // sweep: each start extrapolated from the two before).
  double fast_force_jump(FastSide& side, double x) {
    if (odd_ && x < 0) return -fast_force_jump(side, -x);
    const int n = static_cast<int>(fast_solutions_.size());
    if (n > 1 && !side.memo.count(x)) {
      const double u = (x - std::floor(x / lf_) * lf_) / lf_ * n;
      const int k = std::min(static_cast<int>(u), n - 1);
      const double w = u - k;
      const Eigen::VectorXd& a = fast_solutions_[k];
      const Eigen::VectorXd* b = k + 1 < n && fast_solutions_[k + 1].size() > 0 ? &fast_solutions_[k + 1] : nullptr;
      if (a.size() > 0 && b && b->size() == a.size())
        side.st->set_warm_start((1 - w) * a + w * *b);
      else if (a.size() > 0 || b)
        side.st->set_warm_start(a.size() > 0 && (w < 0.5 || !b) ? a : *b);
    }
    return fast_force(side, x);
  }
  CurveSampling fast_sampling() {
    const int h_fast =
        2 * std::max(std::lcm(d_.fast.poles, d_.teeth), std::lcm(d_.fast.poles, d_.stator.poles)) / d_.fast.poles;
    int nf = opt_.fast_step > 0 ? std::max(16, static_cast<int>(std::ceil(lf_ / opt_.fast_step)))
                                : samples_for(h_fast, 24);
    nf += nf % 2;  // even: the interpolation error takes every other sample
    nf *= opt_.sample_factor;
    nf_ = nf;
    h_fast_ = lf_ / nf;  // the curve's sample spacing
    CurveSampling cs = sampling("fast", i_fast_, lf_, nf, 0);
    cs.keep_solutions = true;
    return cs;
  }
  // The curve's own figures: gearing harmonic, cogging, where the peak and the stable point lie.
  void fast_curve_figures(SampledCurve sc) {
    g_.fast_curve = std::move(sc.curve);
    g_.fast_curve_error = sc.error;
    fast_solutions_ = std::move(sc.solutions);
    ffast_ = std::make_unique<TrigInterpolant>(g_.fast_curve, lf_);
    g_.gearing_force_fast = ffast_->harmonic_amplitude(1);
    g_.k_a_gearing = 2 * kPi / lf_ * g_.gearing_force_fast;
    g_.cogging_fast = ffast_->ripple_without(1);
    g_.cogging_period_fast = dominant_period(*ffast_);
    peak_abs(*ffast_, x_fast_peak_curve_);
    x_fast_peak_ = x_fast_peak_curve_;
    const auto eq_fast = stable_points(*ffast_);
    if (eq_fast.empty()) {
      note("the fast-stage curve has no stable equilibrium");
      return;
    }
    fast_eq_guess_ = nearest(eq_fast, 0.0, lf_);
    fast_eq_guess_.x = nearest_image(fast_eq_guess_.x, lf_);
    fast_stable_ = true;
  }
  // The interpolant's stable point, moved onto F = 0 by one secant step with its slope.
  void fast_equilibrium() {
    say("fast-stage stiffness at the stable point");
    const Equilibrium& e = fast_eq_guess_;
    const double h = h_fast_;
    if (odd_ && std::abs(e.x) < 0.5 * h) {
      g_.fast_equilibrium = 0;  // on the mirror plane: F = 0 exactly
    } else {
      const double f_e = fast_force_jump(fa_, e.x);
      g_.fast_equilibrium = e.slope < 0 ? e.x - f_e / e.slope : e.x;
    }
  }
  // Study A: the local k_a by a five-point stencil at the stable point, then the fast stall
  // by a parabola through three solves around the curve's peak.
  void fast_local_stiffness_and_stall() {
    const double h = h_fast_;
    if (odd_ && g_.fast_equilibrium == 0) fast_force_jump(fa_, h / 8);  // where the stencil starts (its negative side is mirrored)
    // A sixteenth of the sample spacing: the stencil resolves ripple down to ~2 spacings
    // ((k delta)^4 / 30 < 1e-3 there), and its steps stay above the band's re-meshing jitter.
    const LocalStiffness loc = local_stiffness([&](double x) { return fast_force(fa_, x); }, g_.fast_equilibrium, h / 16);
    g_.k_a = loc.k;
    g_.k_a_uncertainty = loc.uncertainty;
    say("fast-stage stall force");
    const double d = h / 4, x = x_fast_peak_curve_;
    const double fm = std::abs(fast_force_jump(fa_, x - d)), f0 = std::abs(fast_force(fa_, x)),
                 fp = std::abs(fast_force(fa_, x + d));
    g_.fast_stall_force = parabola_peak(fm, f0, fp, x, d, x_fast_peak_);
  }
  // Study B: k_a effective, the describing function's quadrature over the working stroke.
  void fast_effective_stiffness() {
    g_.working_amplitude = working_amplitude();
    if (!(g_.working_amplitude > 0)) return;
    say(fmt::format("fast-stage effective stiffness at {:.2f} mm", g_.working_amplitude * 1e3));
    // Start where the curve's resolved harmonics (up to nf / 2) are integrated exactly.
    const double phase = 2 * kPi * (nf_ / 2) / lf_ * g_.working_amplitude;
    // At least 64: one ascending sweep at ~X/10 steps whose 32-point subset already tells
    // whether it has converged (two rounds of 16 would cost more, each a coarser sweep).
    const int m0 = opt_.describing_points > 0 ? 4 * ((opt_.describing_points + 3) / 4)
                                              : std::max(64, 4 * static_cast<int>(std::ceil((2 * phase + 8) / 4)));
    double last = std::numeric_limits<double>::infinity();
    const DescribingStiffness ds = describing_stiffness_by_solves(
        [&](double x) {
          // Each round starts a sweep at the stroke's far end: a jump.
          const double f = std::abs(x - last) > g_.working_amplitude / 2 ? fast_force_jump(fb_, x) : fast_force(fb_, x);
          last = x;
          return f;
        },
        g_.fast_equilibrium, g_.working_amplitude, m0, opt_.curve_tolerance, opt_.max_doublings);
    g_.k_a_effective = ds.k;
    g_.k_a_effective_change = ds.change;
    g_.describing_points = ds.points;
  }

  // The fast stage's working amplitude and, once, a note saying where it comes from.
  double working_amplitude() {
    const double n = std::abs(g_.ratio_kinematic);
    if (opt_.input_amplitude > 0) {
      note(fmt::format("working amplitude {:.2f} mm = n x {:.2f} mm of input amplitude (given to the analysis)",
                       n * opt_.input_amplitude * 1e3, opt_.input_amplitude * 1e3));
      return n * opt_.input_amplitude;
    }
    if (d_.operating_fast_amplitude > 0) {
      note(fmt::format("working amplitude {:.2f} mm: the design's operating case ({})", d_.operating_fast_amplitude * 1e3,
                       d_.operating_source));
      return d_.operating_fast_amplitude;
    }
    if (d_.operating_input_amplitude > 0) {
      note(fmt::format("working amplitude {:.2f} mm = n x {:.2f} mm of input: the design's operating case ({})",
                       n * d_.operating_input_amplitude * 1e3, d_.operating_input_amplitude * 1e3, d_.operating_source));
      return n * d_.operating_input_amplitude;
    }
    note(fmt::format("working amplitude {:.2f} mm = n x 1 mm of input: a default, the design states no operating_case",
                     n));
    return n * 1e-3;
  }

  // --- k_a effective against amplitude: a grid of direct solves from the stable point to the
  // slip amplitude (the fast stall's shift; on a mirror-symmetric cell one side only), its
  // describing functions for 0.1 mm up to there (log-spaced, the working amplitude and the
  // tests' amplitudes included), checked at the working amplitude against the quadrature.
  void amplitude_figures() {
    const double h = h_fast_;
    say("fast-stage stiffness against amplitude");
    const double x0 = g_.fast_equilibrium;
    const double slip = std::abs(nearest_image(x_fast_peak_ - x0, lf_));
    const double step = h * opt_.amplitude_grid_fraction;
    const int n = static_cast<int>(std::ceil(slip / step));
    if (n < 4 || !(slip > 1e-4)) {
      note(fmt::format("amplitude curve not computed: the slip amplitude ({:.3f} mm) spans fewer than 4 grid steps "
                       "of {:.3f} mm",
                       slip * 1e3, step * 1e3));
      return;
    }
    std::vector<double> xs, fs;
    for (int k = odd_ ? 0 : -n; k <= n; ++k) xs.push_back(x0 + k * step);
    for (size_t i = 0; i < xs.size(); ++i)
      fs.push_back(i == 0 || std::abs(xs[i] - xs[i - 1]) > 2 * step ? fast_force_jump(fa_, xs[i]) : fast_force(fa_, xs[i]));
    std::vector<double> X;
    const double lo = 1e-4, hi = std::min(slip, n * step);
    for (int k = 0; k <= 40; ++k) X.push_back(lo * std::pow(hi / lo, k / 40.0));
    if (g_.working_amplitude > 0 && g_.working_amplitude <= hi) X.push_back(g_.working_amplitude);
    std::sort(X.begin(), X.end());
    g_.amplitude_curve = amplitude_curve(xs, fs, x0, X, odd_);
    g_.amplitude_grid_step = step;
    for (size_t i = 0; i < X.size(); ++i)
      if (X[i] == g_.working_amplitude && g_.k_a_effective != 0)
        g_.amplitude_curve_check = std::abs(g_.amplitude_curve.k_effective[i] / g_.k_a_effective - 1);
  }

  // --- Displacement ratio (the paper's Fig. 12): hold the input at -S and +S (the stroke),
  // find the fast stage's stable equilibrium near the kinematic prediction x*(0) + n s, and
  // take the slope. The stage is released at the prediction and settles along its force.
  void displacement_ratio() {
    if (!fast_stable_) return;
    const int before = in_->positions();
    // Tolerances: 1e-6 of the fast stall force, and 1e-5 of the fast stage's travel.
    const double a = opt_.displacement_span > 0 ? opt_.displacement_span : d_.stroke > 0 ? d_.stroke : 5e-3;
    g_.displacement_span = a;
    const double ftol = 1e-6 * std::max(1.0, g_.fast_stall_force) / per_device_;
    const double xtol = 1e-5 * std::abs(g_.ratio_kinematic) * a;
    say(fmt::format("fast-stage equilibria with the input at -/+ {:.2f} mm", a * 1e3));
    const FastEquilibria fe = fast_equilibria(
        *in_, i_fast_, g_.ratio_kinematic, g_.fast_equilibrium, a, std::max(g_.k_a, g_.k_a_gearing) / per_device_,
        g_.cogging_period_fast > 0 ? g_.cogging_period_fast / 4 : lf_ / 16, ftol, xtol, odd_);
    if (fe.ok) {
      g_.ratio_displacement = fe.ratio;
      g_.fast_equilibrium_at_input = {fe.x_minus, fe.x_plus};
    } else {
      note("displacement ratio: the fast-stage equilibrium search did not converge");
    }
    displacement_positions_ = in_->positions() - before;
  }

  // --- Stall force over temperature: the magnets' Br(T), Hcj(T) on the same meshes (the
  // analyses stay valid), a parabola of solves around the stall shift at each temperature.
  std::vector<double> temperatures() const {
    std::vector<double> T;
    if (!opt_.temperature_sweep || opt_.temperature_points < 2) return T;
    for (int k = 0; k < opt_.temperature_points; ++k)
      T.push_back(d_.T_lo_C + (d_.T_hi_C - d_.T_lo_C) * k / (opt_.temperature_points - 1));
    return T;
  }
  std::vector<model::Material> materials_at(double T_C) const {
    GearDesign dt = d_;
    dt.temperature_C = T_C;
    return expand_gear(dt, Scope::Cell).materials;
  }
  void input_over_temperature() {
    const auto T = temperatures();
    if (T.empty()) {
      note("stall force over temperature not computed (--no-temperature); demagnetisation margins at " +
           fmt::format("{:.0f} C only", d_.temperature_C));
      return;
    }
    for (double T_C : T) {
      say(fmt::format("stall force at {:.0f} C", T_C));
      in_->set_materials(materials_at(T_C));
      in_->reset_magnet_margin();
      double s_at = 0;
      g_.temperatures_C.push_back(T_C);
      g_.stall_vs_T.push_back(stall_near(g_.stall_shift, s_at));
      demag_in_.take(*in_, "input", T_C, ls_);
    }
    in_->set_materials(cell_.materials);  // back at the design's temperature (displacement ratio)
    in_->reset_magnet_margin();
    const int n = static_cast<int>(T.size());
    double mt = 0, mf = 0, stt = 0, stf = 0;
    for (int k = 0; k < n; ++k) mt += g_.temperatures_C[k] / n, mf += g_.stall_vs_T[k] / n;
    for (int k = 0; k < n; ++k) {
      stt += (g_.temperatures_C[k] - mt) * (g_.temperatures_C[k] - mt);
      stf += (g_.temperatures_C[k] - mt) * (g_.stall_vs_T[k] - mf);
    }
    g_.stall_slope_N_per_C = stt > 0 ? stf / stt : 0;
  }
  // The fast stage at the curve's force peak at each temperature: its magnets' working
  // points (study B, then back at the design's temperature).
  void fast_over_temperature(study::SlidingStudy& st, double x) {
    const auto T = temperatures();
    if (T.empty()) return;
    demag_fast_b_.take(st, "fast", d_.temperature_C, lf_);
    for (double T_C : T) {
      st.set_materials(materials_at(T_C));
      st.reset_magnet_margin();
      st.solve_at(x);
      demag_fast_b_.take(st, "fast", T_C, lf_);
    }
    st.set_materials(cell_.materials);
    st.reset_magnet_margin();
  }

  // --- Eddy-current damping at the equilibrium (input and fast stage at their stable
  // points), on the input study, which moves both: central differences a sixteenth of the
  // shorter sample spacing apart (second order; the step's error is below 1e-4 there).
  void damping_at_equilibrium() {
    say("eddy-current damping at the equilibrium");
    const double step = std::min(ls_ / 24, h_fast_ > 0 ? h_fast_ / 16 : ls_ / 24);
    const int before = in_->positions();
    damping_ = study::eddy_damping(*in_, {{"input", g_.input_equilibrium}, {"fast", g_.fast_equilibrium}},
                                   {"input", "fast"}, step);
    damping_positions_ = in_->positions() - before;
  }
  void summarise_damping() {
    if (damping_.C.rows() != 2) return;
    g_.damping_done = true;
    g_.damping_step = damping_.step;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) g_.damping_matrix[i][j] = per_device_ * damping_.C(i, j);
    g_.c_a = g_.damping_matrix[1][1];
    g_.damping_frequency = g_.natural_frequency_effective > 0 ? g_.natural_frequency_effective : g_.natural_frequency;
    std::vector<std::string> thick;
    for (const auto& c : damping_.conductors) {
      GearFigures::DampingShare s;
      s.region = c.region, s.body = c.body, s.material = c.material, s.conductivity = c.conductivity;
      s.c_input = per_device_ * c.C(0, 0), s.c_fast = per_device_ * c.C(1, 1);
      s.skin_depth = study::skin_depth(c.conductivity, c.mu_r, g_.damping_frequency);
      s.thickness = c.thickness;
      if (s.thickness <= s.skin_depth) g_.c_a_valid += s.c_fast;
      else if (std::find(thick.begin(), thick.end(), c.material) == thick.end()) thick.push_back(c.material);
      g_.damping_shares.push_back(s);
    }
    // Magnetically air (titanium, copper, aluminium): not in the field model (gear_expand),
    // so their currents are not computed.
    std::vector<std::string> unseen;
    for (const GearMaterial* x : {&d_.tube, &d_.spacer, &d_.shaft, &d_.housing})
      if (x->magnetically_air() && x->conductivity > 0 && !x->laminated &&
          std::find(unseen.begin(), unseen.end(), x->name) == unseen.end())
        unseen.push_back(x->name);
    if (!unseen.empty()) {
      std::string list;
      for (const auto& t : unseen) list += (list.empty() ? "" : ", ") + t;
      note("eddy damping: conducting parts that are magnetically air (" + list +
           ": tube, spacers, shaft, housing) are not in the field model; their currents are not included");
    }
    const double m = g_.masses.fast, k = g_.k_a_effective > 0 ? g_.k_a_effective : g_.k_a;
    if (k > 0 && m > 0) g_.zeta_a = g_.c_a / (2 * std::sqrt(k * m));
    if (!thick.empty()) {
      std::string list;
      for (const auto& t : thick) list += (list.empty() ? "" : ", ") + t;
      note(fmt::format("eddy damping: parts of {} are thicker than their skin depth at {:.1f} Hz (low-frequency "
                       "estimate not valid there: their share is an upper bound); c_a from the parts where it "
                       "holds: {:.2f} N s/m of {:.2f}",
                       list, g_.damping_frequency, g_.c_a_valid, g_.c_a));
    }
  }

  // --- The full device (gear/device_static_test.hpp): the paper's static test solved on the
  // finite stacks in a periodic box, the input sliding, the fast stage locked; its stall force
  // and k_in come from the same curves. Planned once the cell's input curve is known.
  void plan_device() {
    if (g_.input_curve.force.empty() || g_.fast_force_vs_input.force.empty()) {
      note("device: not solved (the cell's input curve is missing)");
      return;
    }
    CellInputCurves c;
    c.input = &g_.input_curve, c.fast = &g_.fast_force_vs_input, c.period = ls_;
    c.equilibrium = g_.input_equilibrium, c.stall_shift = g_.stall_shift, c.ratio = g_.ratio_kinematic;
    const double h = opt_.static_test_half_range > 0 ? opt_.static_test_half_range : 4.5e-3;
    device_ = std::make_unique<DeviceStaticTestSweep>(d_, so_, c, h);
  }
  void device_part(int part) {
    const auto td = Clock::now();
    say(fmt::format("device: static test, {} of {} positions", part == 0 ? "first part" : "second part",
                    device_->positions()));
    device_->solve_part(part);
    std::lock_guard<std::mutex> lock(progress_mutex_);
    g_.device_time_s += seconds_since(td);
  }
  void device_figures() {
    g_.device = device_->figures();
    const DeviceStaticTest& t = g_.device;
    g_.device_done = true;
    g_.scope = "cell + device";
    g_.device_stall_force = t.stall_force, g_.device_stall_shift = t.stall_shift;
    g_.device_k_input = t.k_input;
    g_.device_unknowns = t.unknowns, g_.device_solves = t.newton_iterations;
  }

  void derive_ratios() {
    GearFigures& g = g_;
    g.ratio_force_gearing = g.gearing_force_fast > 0 ? g.gearing_force_input / g.gearing_force_fast : 0;
    g.ratio_force_peaks = g.fast_stall_force > 0 ? g.stall_force / g.fast_stall_force : 0;
    if (g.k_a > 0 && g.k_input > 0) g.ratio_stiffness = std::sqrt(g.k_input / g.k_a);
    if (g.k_a_effective > 0 && g.k_input > 0) g.ratio_stiffness_effective = std::sqrt(g.k_input / g.k_a_effective);
    if (g.k_a_gearing > 0 && g.k_input > 0) g.ratio_stiffness_gearing = std::sqrt(g.k_input / g.k_a_gearing);
    if (g.k_a > 0) g.natural_frequency = std::sqrt(g.k_a / g.masses.fast) / (2 * kPi);
    if (g.k_a_effective > 0) g.natural_frequency_effective = std::sqrt(g.k_a_effective / g.masses.fast) / (2 * kPi);
    if (g.device_done) {
      const double off = (g.stall_force - g.device_stall_force) / g.device_stall_force;
      note(fmt::format("device stall force {:.1f} N vs cell-based {:.1f} N: the cell is {:+.2f} % off (end effects); "
                       "device k_in {:.1f} N/mm, static test k_a,test {:.2f} N/mm and force ratio at stall {:.3f}; "
                       "every other figure is the cell's",
                       g.device_stall_force, g.stall_force, 100 * off, g.device_k_input * 1e-3,
                       g.device.k_a_test * 1e-3, g.device.force_ratio));
      if (std::abs(off) > kCellFarFromDevice)
        note(fmt::format("WARNING: the periodic cell is {:+.1f} % from the device in stall force: its figures (k_a, "
                         "f_n, the temperature slope) carry end effects of that order; use the device's where given",
                         100 * off));
    } else {
      note("cell scope: device forces are the periodic cell's times the common lengths in the device (no end effects)");
      if (d_.periods <= kFewPeriods)
        note(fmt::format("{} periods: the stacks' ends matter (the 3-period prototype's cell is 5 % above its device "
                         "in stall force); --scope device solves the full device's static test",
                         d_.periods));
    }
    const bool describing_ok = g.describing_points == 0 || g.k_a_effective_change <= opt_.curve_tolerance;
    g.curves_converged = g.input_curve_error <= opt_.curve_tolerance && describing_ok;
    if (g.input_curve_error > opt_.curve_tolerance)
      note(fmt::format("WARNING: the input curve is not resolved within {:.1g} of its peak after {} doublings of its "
                       "sampling ({:.1e}): the stall force and k_in are uncertain",
                       opt_.curve_tolerance, opt_.max_doublings, g.input_curve_error));
    if (!describing_ok)
      note(fmt::format("WARNING: k_a effective moved by {:.1e} between {} and {} quadrature points (tolerance {:.1g}): "
                       "it is uncertain by about that much",
                       g.k_a_effective_change, g.describing_points / 2, g.describing_points, opt_.curve_tolerance));
    if (g.fast_curve_error > opt_.curve_tolerance)
      note(fmt::format("the fast curve's {} samples leave {:.1e} of its peak unresolved (cogging shorter than two "
                       "sample spacings): its plot, its cogging figure and the raw-peak ratio carry that; k_a, k_a "
                       "effective and the fast stall force come from direct solves",
                       g.fast_curve.shift.size(), g.fast_curve_error));
    if (g.input_slope_change > kSlopeWarning)
      note(fmt::format("WARNING: the input curve's local slope changes by {:.0f} % of its largest value when the "
                       "sampling is halved: short-period cogging makes k_in at the stable point uncertain",
                       100 * g.input_slope_change));
    if (g.k_a > 0 && g.k_a_uncertainty > kSlopeWarning * g.k_a)
      note(fmt::format("WARNING: the local k_a's stencil and central difference differ by {:.1f} %: cogging ripple "
                       "shorter than the stencil makes the local stiffness uncertain; k_a effective is the robust figure",
                       100 * g.k_a_uncertainty / g.k_a));
  }

  void summarise_demagnetisation() {
    DemagRecord demag = demag_in_;
    demag.take(demag_fast_);
    demag.take(demag_fast_b_);
    if (std::isfinite(demag.margin)) {
      g_.demag_min_margin = demag.margin;
      g_.demag_ok = demag.margin >= 0;
      g_.demag_worst = demag.where;
      for (const auto& [T, m] : demag.by_T) g_.demag_margin_vs_T.push_back({T, m});
      if (!g_.demag_ok) note("WARNING: a magnet is driven past its knee (-Hcj): " + demag.where);
    } else {
      note("demagnetisation margins not computed: no magnet material gives Hcj");
    }
  }

  void collect_statistics() {
    g_.notes.push_back(fmt::format(
        "positions solved: input curve {} ({} samples{}), stall search {}, fast curve {} ({} samples, {} of them on "
        "the input's thread), fast "
        "stiffnesses and stall {}, amplitude curve {}, displacement ratio {}, eddy damping {}, temperatures {}",
        input_curve_positions_, g_.input_curve.shift.size(), odd_ ? ", the rest mirrored" : "", stall_positions_,
        fast_curve_positions_, g_.fast_curve.shift.size(), fast_on_input_thread_, g_.fast_stiffness_positions, amplitude_positions_,
        displacement_positions_, damping_positions_,
        in_->positions() + fa_.st->positions() + fb_.st->positions() - input_curve_positions_ - stall_positions_ -
            fast_curve_positions_ - g_.fast_stiffness_positions - amplitude_positions_ - displacement_positions_ -
            damping_positions_));
    const std::vector<const study::SlidingStudy*> all{in_.get(), fa_.st.get(), fb_.st.get()};
    g_.unknowns = 0, g_.solves = 0, g_.analyses = 0, g_.positions = 0, g_.newton_iterations = 0;
    for (const auto* st : all) {
      g_.unknowns = std::max(g_.unknowns, st->unknowns());
      g_.solves += st->solves();
      g_.analyses += st->analyses();
      g_.positions += st->positions();
      g_.newton_iterations += st->newton_iterations();
    }
  }

  void note(const std::string& s) {
    std::lock_guard<std::mutex> lock(progress_mutex_);
    g_.notes.push_back(s);
  }
  // x's periodic image in [-period/2, period/2).
  static double nearest_image(double x, double period) { return x - period * std::floor(x / period + 0.5); }
  // Period of the largest ripple harmonic.
  static double dominant_period(const TrigInterpolant& f) {
    int best = 0;
    for (int k = 2; k <= f.max_harmonic(); ++k)
      if (best == 0 || f.harmonic_amplitude(k) > f.harmonic_amplitude(best)) best = k;
    return best > 0 ? f.period() / best : 0.0;
  }

  const GearDesign& d_;
  const AnalysisOptions& opt_;
  std::function<void(const std::string&)> progress_;
  std::mutex progress_mutex_;
  const model::RegionsModel cell_;
  double per_device_ = 1, ls_ = 0, lf_ = 0;
  double x_fast_peak_curve_ = 0, x_fast_peak_ = 0;  // the fast curve's peak; refined by the stall's parabola
  double h_fast_ = 0;                               // the fast curve's sample spacing
  int nf_ = 0;                                      // its samples
  Equilibrium fast_eq_guess_;                       // its stable point nearest nominal
  int i_in_ = -1, i_fast_ = -1, displacement_positions_ = 0;
  int input_curve_positions_ = 0, stall_positions_ = 0, fast_curve_positions_ = 0;  // solved by each step
  int amplitude_positions_ = 0, damping_positions_ = 0, fast_on_input_thread_ = 0;
  bool fast_stable_ = false;
  study::StudyOptions so_;
  std::unique_ptr<study::SlidingStudy> in_;
  FastSide fa_, fb_;  // two fast-stage studies of the same strips (see run)
  std::unique_ptr<TrigInterpolant> fin_, ffast_;
  std::vector<Eigen::VectorXd> fast_solutions_;  // the fast curve's samples (warm starts)
  bool odd_ = false;                              // mirror-symmetric cell: odd forces
  DemagRecord demag_in_, demag_fast_, demag_fast_b_;
  study::EddyDamping damping_;  // at the equilibrium, the cell's
  std::unique_ptr<DeviceStaticTestSweep> device_;
  GearFigures g_;
};

}  // namespace

solver::NewtonOptions gear_newton_options() {
  solver::NewtonOptions o;
  o.residual_tol = 1e-4;
  o.force_tol = 1e-5;
  return o;
}

GearFigures analyze_gear(const GearDesign& d, const AnalysisOptions& opt,
                         const std::function<void(const std::string&)>& progress) {
  return GearAnalysis(d, opt, progress).run();
}

}  // namespace zg::gear
