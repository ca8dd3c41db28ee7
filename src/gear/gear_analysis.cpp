// analyze_gear: the gear analysis set up once and its steps run in a fixed order on two
// threads (gear_analysis_impl.hpp lists the steps and where each lives).
#include "gear/gear_analysis_impl.hpp"

namespace zg::gear::detail {

GearAnalysis::GearAnalysis(const GearDesign& d, const AnalysisOptions& opt, const std::function<void(const std::string&)>& progress)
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

GearFigures GearAnalysis::run() {
  const auto t0 = Clock::now();
  in_ = std::make_unique<study::SlidingStudy>(cell_, so_, "input");
  fa_.st = std::make_unique<study::SlidingStudy>(cell_, so_, "fast");
  g_.fast_curve_mesh = fast_curve_preset();
  curve_apart_ = g_.fast_curve_mesh != d_.mesh_quality;
  if (curve_apart_) {
    GearDesign dc = d_;
    dc.mesh_quality = g_.fast_curve_mesh;
    curve_st_ = std::make_unique<study::SlidingStudy>(expand_gear(dc, Scope::Cell), so_, "fast");
  }
  in_parallel(
      [&] {
        in_->setup();
        if (curve_st_) curve_st_->setup();
      },
      [&] {
        fa_.st->setup();
        fb_.st = fa_.st->twin();
      });
  // Which study solves what is fixed here, so the figures do not depend on the threads.
  // Thread A: the input curve, the stall (also over temperature). Thread B: the fast curve.
  // On a mesh of its own (the default when the cell is finer than coarse) the curve costs B
  // ~a third of A's steps, so B goes on with the fast-stage steps that need only the curve
  // (fast_steps_beside_the_input); on the cell's mesh two studies share it, A taking the last
  // sixth after its steps (measured on the prototype, draft: a fast position costs ~2.2 input
  // positions; the last quarter left A 2.7 s behind B, the last sixth: cell 19.3 -> 18.6 s).
  // Then, with the curve known: A takes k_a effective (the rest of it), the fast stage over
  // temperature, the device's static test (two studies on the coarse pair, ~5.5 s each) and
  // its eddy damping (a study of its own on the same mesh, ~4 s); B the stencil and the fast
  // stall (unless done beside the input), the displacement ratio, the cell's eddy damping and
  // the device's fast-stage stiffness (two studies, ~9 s each). Each device part is a study of
  // its own, so which thread runs it does not change a figure.
  SplitCurve fast(fast_sampling());
  const int n_fast = fast.to_solve(), cut = curve_apart_ ? n_fast : n_fast - n_fast / 6;
  fast_on_input_thread_ = n_fast - cut;
  in_parallel(
      [&] {
        timed("input curve", [&] { sample_input_curve(); });
        timed("stall", [&] { find_stall(); });
        timed("input over temperature", [&] { input_over_temperature(); });
        if (cut < n_fast) timed("fast curve, last sixth", [&] { fast.solve(*fb_.st, cut, n_fast); });
      },
      [&] {
        timed("fast curve", [&] { fast.solve(curve_apart_ ? *curve_st_ : *fa_.st, 0, cut); });
        if (!curve_apart_) return;
        fast_curve_figures(fast.finish());
        fast_steps_beside_the_input();
      });
  fast_curve_positions_ = curve_apart_ ? curve_st_->positions() : fa_.st->positions() + fb_.st->positions();
  if (curve_apart_)
    note(fmt::format("the fast curve solved on the {} mesh (the cell's: {}); its direct solves (stable point, k_a "
                     "local and effective, fast stall) on the cell's; the curve's positions do not enter the "
                     "demagnetisation margins",
                     g_.fast_curve_mesh, d_.mesh_quality));
  if (opt_.device) plan_device();
  if (!curve_apart_) fast_curve_figures(fast.finish());
  if (fast_stable_) {
    if (!fast_steps_done_) {
      timed("fast equilibrium", [&] { fast_equilibrium(); });
      g_.working_amplitude = working_amplitude();
    }
    if (device_ && opt_.device_fast_stiffness && g_.working_amplitude > 0)
      device_fast_ = std::make_unique<DeviceFastStiffnessSweep>(device_design(false), so_, g_.fast_equilibrium,
                                                                g_.working_amplitude, device_paired(false));
    const int a0 = fa_.st->positions(), b0 = fb_.st->positions();
    int b1 = b0;
    // With the curve apart and no device, the fast stage over temperature goes to the second
    // thread (study A), which has only the input study's displacement ratio and damping left.
    const bool fast_T_on_b = curve_apart_ && !device_;
    // A lean analysis leaves the second thread nothing but a share of k_a effective's solves.
    const bool lean = !opt_.fast_local_stiffness && !opt_.displacement_ratio && !opt_.damping && !device_;
    if (lean && !fast_steps_done_)
      timed("fast effective stiffness, both studies", [&] { presolve_describing_points_on_both_studies(); });
    in_parallel(
        [&] {
          timed("fast effective stiffness", [&] { fast_effective_stiffness(); });
          b1 = fb_.st->positions();
          if (!fast_T_on_b) timed("fast over temperature", [&] { fast_over_temperature(*fb_.st, x_fast_peak_curve_); });
          if (device_) timed("device static test, input at and above its equilibrium", [&] { device_part(0); });
          if (device_) timed("device static test, input below its equilibrium", [&] { device_part(1); });
          if (device_fast_ && opt_.damping) timed("device eddy damping", [&] { device_damping(); });
        },
        [&] {
          if (opt_.fast_local_stiffness && !fast_steps_done_)
            timed("fast stiffness and stall", [&] { fast_local_stiffness_and_stall(); });
          g_.fast_stiffness_positions += fa_.st->positions() - a0;
          if (opt_.displacement_ratio) timed("displacement ratio", [&] { displacement_ratio(); });
          if (opt_.damping) timed("eddy damping", [&] { damping_at_equilibrium(); });
          if (opt_.damping && opt_.damping_over_stroke) timed("eddy damping over the stroke", [&] { damping_over_stroke(); });
          if (opt_.damping && opt_.damping_along_input > 0)
            timed("eddy damping along the input curve", [&] { damping_along_input(); });
          if (fast_T_on_b) timed("fast over temperature", [&] { fast_over_temperature(*fa_.st, x_fast_peak_curve_); });
          if (device_fast_) timed("device fast-stage stiffness, first part", [&] { device_fast_part(0); });
          if (device_fast_) timed("device fast-stage stiffness, second part", [&] { device_fast_part(1); });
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

void GearAnalysis::say(const std::string& s) {
  if (!progress_) return;
  std::lock_guard<std::mutex> lock(progress_mutex_);
  progress_(s);
}

void GearAnalysis::timed(const std::string& name, const std::function<void()>& step) {
  const auto t0 = Clock::now();
  step();
  std::lock_guard<std::mutex> lock(progress_mutex_);
  g_.step_times.push_back({name, seconds_since(t0)});
}

// Runs a and b, on two threads when allowed (else a, then b); rethrows the first failure.
// Neither may wait for the other: each works on its own studies.
void GearAnalysis::in_parallel(const std::function<void()>& a, const std::function<void()>& b) {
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

CurveSampling GearAnalysis::sampling(const char* what, int body, double period, int n, int max_doublings) {
  CurveSampling cs;
  cs.what = what, cs.body = body, cs.period = period, cs.n = n, cs.max_doublings = max_doublings;
  cs.scale = per_device_, cs.tolerance = opt_.curve_tolerance, cs.odd = odd_;
  cs.say = [this](const std::string& m) { say(m); };
  return cs;
}

void GearAnalysis::note(const std::string& s) {
  std::lock_guard<std::mutex> lock(progress_mutex_);
  g_.notes.push_back(s);
}

// Period of the largest ripple harmonic.
double GearAnalysis::dominant_period(const TrigInterpolant& f) {
  int best = 0;
  for (int k = 2; k <= f.max_harmonic(); ++k)
    if (best == 0 || f.harmonic_amplitude(k) > f.harmonic_amplitude(best)) best = k;
  return best > 0 ? f.period() / best : 0.0;
}

}  // namespace zg::gear::detail

namespace zg::gear {

solver::NewtonOptions gear_newton_options() {
  solver::NewtonOptions o;
  o.residual_tol = 1e-4;
  o.force_tol = 1e-5;
  // Newton steps after a position's first by conjugate gradients on its factorisation:
  // bench_gear_sweep on the prototype cell (draft), input stage at 0.5 mm steps, 3.04 -> 1.21
  // factorisations and 2.33 -> 3.57 positions/s; the fast stage at 3 mm steps 5.06 -> 3.97,
  // 1.36 -> 1.53 positions/s (its Jacobian moves more between iterates).
  o.krylov = true;
  return o;
}

GearFigures analyze_gear(const GearDesign& d, const AnalysisOptions& opt,
                         const std::function<void(const std::string&)>& progress) {
  return detail::GearAnalysis(d, opt, progress).run();
}

}  // namespace zg::gear
