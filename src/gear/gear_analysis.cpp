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
  in_parallel([&] { in_->setup(); }, [&] {
    fa_.st->setup();
    fb_.st = fa_.st->twin();
  });
  // Two fast-stage studies of the same strips share the fast stage's work; which study
  // solves what is fixed here, so the figures do not depend on the threads. Thread A: the
  // input curve, the stall (also over temperature), then the last sixth of the fast curve
  // (study B); thread B: the rest of the fast curve (study A). (Measured on the prototype,
  // draft: a fast position costs ~2.2 input positions; with the curve samples' force
  // tolerance the last quarter left A 2.7 s behind B, the last sixth: cell 19.3 -> 18.6 s.)
  // Then, with the curve known: A takes k_a effective, the fast stage over temperature, the
  // device's static test (two studies on the coarse pair, ~5.5 s each) and its eddy damping
  // (a study of its own on the same mesh, ~4 s); B the stencil, the fast stall, the
  // displacement ratio, the cell's eddy damping and the device's fast-stage stiffness (two
  // studies, ~9 s each). Each device part is a study of its own, so which thread runs it does
  // not change a figure (prototype with the device: 50.3 s at the start of the twelfth
  // session, 38 s so).
  SplitCurve fast(fast_sampling());
  const int n_fast = fast.to_solve(), cut = n_fast - n_fast / 6;
  fast_on_input_thread_ = n_fast - cut;
  in_parallel(
      [&] {
        timed("input curve", [&] { sample_input_curve(); });
        timed("stall", [&] { find_stall(); });
        timed("input over temperature", [&] { input_over_temperature(); });
        timed("fast curve, last sixth", [&] { fast.solve(*fb_.st, cut, n_fast); });
      },
      [&] { timed("fast curve", [&] { fast.solve(*fa_.st, 0, cut); }); });
  fast_curve_positions_ = fa_.st->positions() + fb_.st->positions();
  if (opt_.device) plan_device();
  fast_curve_figures(fast.finish());
  if (fast_stable_) {
    timed("fast equilibrium", [&] { fast_equilibrium(); });
    g_.working_amplitude = working_amplitude();
    if (device_ && opt_.device_fast_stiffness && g_.working_amplitude > 0)
      device_fast_ = std::make_unique<DeviceFastStiffnessSweep>(device_design(false), so_, g_.fast_equilibrium,
                                                                g_.working_amplitude, device_paired(false));
    const int a0 = fa_.st->positions(), b0 = fb_.st->positions();
    int b1 = b0;
    // A lean analysis leaves the second thread nothing but a share of k_a effective's solves.
    const bool lean = !opt_.fast_local_stiffness && !opt_.displacement_ratio && !opt_.damping && !device_;
    if (lean) timed("fast effective stiffness, both studies", [&] { presolve_describing_points_on_both_studies(); });
    in_parallel(
        [&] {
          timed("fast effective stiffness", [&] { fast_effective_stiffness(); });
          b1 = fb_.st->positions();
          timed("fast over temperature", [&] { fast_over_temperature(*fb_.st, x_fast_peak_curve_); });
          if (device_) timed("device static test, input at and above its equilibrium", [&] { device_part(0); });
          if (device_) timed("device static test, input below its equilibrium", [&] { device_part(1); });
          if (device_fast_ && opt_.damping) timed("device eddy damping", [&] { device_damping(); });
        },
        [&] {
          if (opt_.fast_local_stiffness) timed("fast stiffness and stall", [&] { fast_local_stiffness_and_stall(); });
          g_.fast_stiffness_positions = fa_.st->positions() - a0;
          if (opt_.displacement_ratio) timed("displacement ratio", [&] { displacement_ratio(); });
          if (opt_.damping) timed("eddy damping", [&] { damping_at_equilibrium(); });
          if (opt_.damping && opt_.damping_over_stroke) timed("eddy damping over the stroke", [&] { damping_over_stroke(); });
          if (opt_.damping && opt_.damping_along_input > 0)
            timed("eddy damping along the input curve", [&] { damping_along_input(); });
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
  return o;
}

GearFigures analyze_gear(const GearDesign& d, const AnalysisOptions& opt,
                         const std::function<void(const std::string&)>& progress) {
  return detail::GearAnalysis(d, opt, progress).run();
}

}  // namespace zg::gear
