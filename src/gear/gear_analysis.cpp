// analyze_gear: the gear analysis set up once and its steps run as a graph on up to two
// threads (gear_analysis_impl.hpp lists the steps and where each lives).
#include "gear/gear_analysis_impl.hpp"

namespace zg::gear::detail {

namespace {
// The design's periodic cell meshed on preset p.
model::RegionsModel cell_on(GearDesign d, MeshPreset p) {
  d.mesh_quality = p;
  return expand_gear(d, Scope::Cell);
}
}  // namespace

GearAnalysis::GearAnalysis(const GearDesign& d, const AnalysisOptions& opt, const std::function<void(const std::string&)>& progress)
    : d_(d),
      opt_(opt),
      progress_(progress),
      cell_(expand_gear(d, Scope::Cell)),
      fast_mesh_(fast_stage_mesh(d)),
      fast_cell_(fast_mesh_ == d.mesh_quality ? cell_ : cell_on(d, fast_mesh_)) {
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
  if (!opt_.fast_stage) return run_input_stage();
  in_ = std::make_unique<study::SlidingStudy>(cell_, so_, "input");
  in_->set_uniform_band_lines(true);  // k_in's stencil on the band lattice (gear_analysis_input.cpp)
  fa_.st = std::make_unique<study::SlidingStudy>(fast_cell_, so_, "fast");
  // Uniform band lines, as when study A held the stencil (its k_a effective and the amplitude
  // curve were measured so; study S holds the stencil now).
  fa_.st->set_uniform_band_lines(true);
  choose_curves_mesh();
  if (input_curve_apart_ || fast_curve_apart_) {
    const model::RegionsModel curve_cell = curves_cell();
    if (fast_curve_apart_) fc_.st = std::make_unique<study::SlidingStudy>(curve_cell, so_, "fast");
    // The input curve there too: its samples serve the interpolant (cogging, the gearing
    // harmonic, where the peak and the stable point lie, the static test's largest slopes,
    // solved directly where they lie) and the plots; stall, k_in and every other input figure
    // are direct solves on the cell's mesh, started from the samples (gear_analysis_input.cpp).
    // The prototype cell, one thread: the curve 4.3 -> 1.9 s, its figures within 1e-5 but the
    // input's cogging (-2.3 %: 64.5 -> 63.1 N, the coarse mesh's resolution of its ripple).
    if (input_curve_apart_) ic_ = std::make_unique<study::SlidingStudy>(curve_cell, so_, "input");
  }
  // Study S: the local k_a's stencil at the stable point, on the cell with the inner gap
  // meshed finer than the preset's: the local slope is the figure the inner gap's resolution
  // decides, and it converges only at first order in the layers across it (the prototype at
  // draft, the rest of the mesh as it is: 3 layers 58.45 N/mm, 6 58.02, 9 57.92, 12 57.83, 18
  // 57.78; c / L fits them, limit ~57.64; what decides is the gap's part between the band and
  // the teeth), while forces, k_in and k_a effective hold within 0.1 % at the preset's layers.
  // 6 layers: 95 k unknowns instead of 65 k, three solves. Study B's own stencil (the preset's
  // layers) beside it gives the limit: k_a is their extrapolation in the layers (3 more solves
  // on B; gear_analysis_fast.cpp, extrapolate_local_stiffness).
  if (opt_.fast_local_stiffness) {
    GearDesign ds = d_;
    ds.mesh_quality = fast_mesh_;
    ds.inner_gap_layers = std::max(gap_layers(fast_mesh_), kLocalStiffnessGapLayers);
    fs_.st = std::make_unique<study::SlidingStudy>(expand_gear(ds, Scope::Cell), so_, "fast");
    fs_.st->set_uniform_band_lines(true);  // the stencil on the band lattice (gear_analysis_fast.cpp)
  }
  in_parallel(
      [&] {
        in_->setup();
        in_k_ = in_->twin();
        if (ic_) ic_->setup();
        if (fc_.st) fc_.st->setup();
        if (fs_.st) fs_.st->setup();
      },
      [&] {
        fa_.st->setup();
        fb_.st = fa_.st->twin();
      });
  // The analysis's steps as a graph (common/task_graph.hpp): each step works on its own
  // studies, and steps on the same study wait for each other, so every study solves the same
  // positions in the same order whatever the threads, and the figures are those of one thread.
  // Two workers take the first ready step in the order below. Studies: in_ (the input stage,
  // the fast locked; later both moving), fc_ (the fast curve on a mesh of its own), fa_
  // and fb_ (the fast stage on the cell's mesh; on the cell's mesh they share the curve, fb_
  // the last sixth), fs_ (the local k_a's stencil, a finer inner gap), and the device's, each
  // of its own.
  // The order below is the workers' preference among ready steps. Measured with bench_analyze
  // - 2 (the prototype cell: draft, the curve on coarse; twentieth session): one worker takes
  // the input's curve, stall and temperatures (7.1 s), the other the fast curve (5.0 s) and
  // the stencil (0.9 s), then k_a effective's nearer half (3.3 s); the first the fast stall and
  // temperatures and the farther half (1.8 + 2.3 s), the second the displacement ratio and
  // damping (2.3 s): the cell 11.8 s, where two fixed phases gave 12.5 s; the n = 5 gear,
  // whose input curve is two thirds of its work, 20.4 -> 17.5 s; the prototype with its device
  // 27.0 -> 27.5 s (the device's four long parts, ~30 s, dominate; its order tried: this one
  // is best of three). Twenty-first session: the stencil on study S (2.1 s, its first solve
  // cold on 95 k unknowns) and the damping as a step of its own (ready once the input's steps
  // and the stable point are): the cell 12.9-13.3 s. Twenty-second session: the fast stall a
  // step of its own, first after the curve (the displacement ratio waits for it, not for the
  // fast stage's temperatures), k_a effective's nearer half preferred to the stencil, every
  // study's first direct solve started from the curve's field (warm_start_from_curve): one
  // worker the fast curve, the fast stall, the nearer half, the damping and the displacement
  // ratio (4.8 + 1.4 + 3.2 + 1.0 + 1.1 s), the other the input's steps, the stencil, the fast
  // stage's temperatures and the farther half (6.3 + 1.6 + 0.4 + 2.1 s): the cell 11.9-12.1 s;
  // with the fast stall's scan across its peak's ripple (1.5 s, the temperatures after it 0.6 s)
  // 12.0-12.3 s. Twenty-fourth session: k_a effective's quadrature on study C after the fast
  // stall (1.7 s), its difference on the cell's mesh half the points it had (3.1 s for eight,
  // on A and B), the damping preferred before them: one worker the input's steps, the damping,
  // the nearer half, the fast stage's temperatures, the preset layers' stencil and the farther
  // half, the other the fast curve, the fast stall, study C's quadrature, the stencil and the
  // displacement ratio: the cell 12.1-12.8 s.
  SplitCurve fast(fast_sampling());
  const int n_fast = fast.to_solve(), cut = fast_curve_apart_ ? n_fast : n_fast - n_fast / 6;
  fast_on_study_b_ = n_fast - cut;
  TaskGraph steps;
  const auto input_curve = steps.add("input curve", {}, [&] { timed("input curve", [&] { sample_input_curve(); }); });
  const auto input = steps.add("stall, temperatures", {input_curve}, [&] {
    timed("stall", [&] { find_stall(); });
    timed("input over temperature", [&] { input_over_temperature(); });
  });
  const auto curve = steps.add("fast curve", {}, [&] {
    timed("fast curve", [&] { fast.solve(fast_curve_apart_ ? *fc_.st : *fa_.st, 0, cut); });
  });
  std::vector<TaskGraph::Id> curve_parts{curve};
  if (cut < n_fast)
    curve_parts.push_back(steps.add("fast curve, last sixth", {}, [&] {
      timed("fast curve, last sixth", [&] { fast.solve(*fb_.st, cut, n_fast); });
    }));
  const auto curve_known = steps.add("fast curve figures", curve_parts, [&] {
    fast_curve_positions_ = fast_curve_apart_ ? fc_.st->positions() : fa_.st->positions() + fb_.st->positions();
    fast_curve_figures(fast.finish());
  });
  // Study B: the fast stall (the curve's lobes searched on the curve's study, one solve on the
  // cell's mesh at the summit: gear_analysis_fast.cpp), then the fast stage over temperature
  // there (the summit's solve starts it warm and preconditions it).
  const auto stall = steps.add("fast stall", {curve_known}, [&] {
    if (!fast_stable_ || !opt_.fast_local_stiffness) return;
    const int b0 = fb_.st->positions();
    timed("fast stall", [&] { fast_stall(fb_); });
    count_fast_stiffness_positions(fb_.st->positions() - b0);
  });
  // Study A: the stable point and the working amplitude.
  const auto near = steps.add("fast stable point", {curve_known}, [&] {
    if (!fast_stable_) return;
    const int a0 = fa_.st->positions();
    timed("fast equilibrium", [&] { fast_equilibrium(); });
    g_.working_amplitude = working_amplitude();
    count_fast_stiffness_positions(fa_.st->positions() - a0);
  });
  // The input study again, both stages moving: the eddy damping at the equilibrium (as soon
  // as the input's curve and the fast stage's stable point are known), then the displacement
  // ratio, after the fast stall (its force tolerance is a share of it) and the stencil (its
  // equilibrium search starts from the local slope).
  const auto damping = steps.add("eddy damping", {input, near}, [&] {
    if (!fast_stable_ || !opt_.damping) return;
    timed("eddy damping", [&] { damping_at_equilibrium(); });
    if (opt_.damping_over_stroke) timed("eddy damping over the stroke", [&] { damping_over_stroke(); });
    if (opt_.damping_along_input > 0) timed("eddy damping along the input curve", [&] { damping_along_input(); });
  });
  // k_a effective's first quadrature round on the cell's mesh: the nearer half on study A, the
  // rest on study B; where the curve has a mesh of its own, those are the difference's points
  // and study C solves the whole quadrature on its mesh once the fast stall is done with it,
  // before them: each of their points then starts from C's solution there (twenty-sixth
  // session, the prototype on one thread: the two halves 14 + 11 -> 8 + 8 Newton steps, 8 + 6
  // -> 4 + 3 factorisations, 3.4 -> 2.4 s).
  TaskGraph::Id on_curve_mesh = near;
  if (fast_curve_apart_)
    on_curve_mesh = steps.add("k_a effective on the curve's mesh", {near, stall}, [&] {
      if (!fast_stable_ || !(g_.working_amplitude > 0)) return;
      const int c0 = fc_.st->positions();
      fc_.keep_solutions = true;  // they start the cell mesh's solves at the same points
      timed("fast effective stiffness, the curve's mesh", [&] { effective_stiffness_on_curve_mesh(); });
      fc_.keep_solutions = false;
      count_fast_stiffness_positions(fc_.st->positions() - c0);
    });
  steps.add("k_a effective, nearer half", {near, on_curve_mesh}, [&] {
    if (!fast_stable_ || !(g_.working_amplitude > 0)) return;
    const int a0 = fa_.st->positions();
    timed("fast effective stiffness, nearer half", [&] {
      const std::vector<double> xs = describing_points_by_distance(describing_points_cell_round());
      presolve_describing_points(fa_, xs, 0, xs.size() / 2);
    });
    count_fast_stiffness_positions(fa_.st->positions() - a0);
  });
  // Study S: the stencil there.
  const auto stencil = steps.add("fast local stiffness", {near}, [&] {
    if (!fast_stable_ || !fs_.st) return;
    const int s0 = fs_.st->positions();
    timed("fast stiffness", [&] { fast_local_stiffness(); });
    count_fast_stiffness_positions(fs_.st->positions() - s0);
  });
  const auto far = steps.add("fast over temperature", {stall}, [&] {
    timed("fast over temperature", [&] { fast_over_temperature(*fb_.st, x_fast_peak_); });
  });
  // Study B: the local k_a's stencil on the preset's mesh too (the layers' extrapolation:
  // fast_local_stiffness_coarse_gap), then the farther half.
  const auto stencil_b = steps.add("fast local stiffness, the preset's gap layers", {near, far}, [&] {
    if (!fast_stable_ || !fs_.st) return;
    const int b0 = fb_.st->positions();
    timed("fast stiffness, the preset's gap layers", [&] { fast_local_stiffness_coarse_gap(); });
    count_fast_stiffness_positions(fb_.st->positions() - b0);
  });
  steps.add("k_a effective, farther half", {near, far, stencil_b, on_curve_mesh}, [&] {
    if (!fast_stable_ || !(g_.working_amplitude > 0)) return;
    const int b0 = fb_.st->positions();
    timed("fast effective stiffness, farther half", [&] {
      const std::vector<double> xs = describing_points_by_distance(describing_points_cell_round());
      presolve_describing_points(fb_, xs, xs.size() / 2, xs.size());
    });
    count_fast_stiffness_positions(fb_.st->positions() - b0);
  });
  if (opt_.device) add_device_steps(steps, input, near);
  steps.add("displacement ratio", {damping, stencil, stall}, [&] {
    if (fast_stable_ && opt_.displacement_ratio) timed("displacement ratio", [&] { displacement_ratio(); });
  });
  // Last in the order: k_in's stencil on the input study's twin (three solves, the
  // prototype 0.6 s) fills a worker's wait rather than lengthening the input study's chain.
  steps.add("input stiffness", {input_curve}, [&] { timed("input stiffness", [&] { input_local_stiffness(); }); });
  steps.run(g_.threads);
  if (input_curve_apart_ && fast_curve_apart_ && fast_mesh_ == d_.mesh_quality)
    note(fmt::format("both curves solved on the {} mesh (the cell's: {}); their direct solves (stall, k_in, the "
                     "stable point, k_a local and effective, fast stall, temperatures) on the cell's; the input "
                     "curve's positions enter the demagnetisation margins (the magnets' corners are meshed alike "
                     "on every preset), the fast curve's do not",
                     to_string(g_.fast_curve_mesh), to_string(d_.mesh_quality)));
  else if (fast_mesh_ != d_.mesh_quality)
    note(fmt::format("the input stage's direct solves (stall, k_in, the static test, damping, displacement ratio) on "
                     "the {} mesh, the fast stage's (its stable point, k_a local and effective, fast stall, "
                     "temperatures) on the {} mesh (fast_mesh_quality); the input curve on the {} mesh{}, the fast "
                     "curve on the {}{}",
                     to_string(d_.mesh_quality), to_string(fast_mesh_), to_string(g_.fast_curve_mesh),
                     input_curve_apart_ ? " (its positions enter the demagnetisation margins)" : "",
                     to_string(g_.fast_curve_mesh),
                     fast_curve_apart_ ? "" : " (on the fast stage's direct-solve studies themselves)"));
  if (fast_stable_ && fs_.st) extrapolate_local_stiffness();
  if (fast_stable_) {
    // The quadrature, its first round read from the two studies' forces (further rounds, if
    // its check asks for them, on study B).
    timed("fast effective stiffness", [&] { fast_effective_stiffness(); });
    if (opt_.amplitude_curve) {
      const int start = fa_.st->positions();
      timed("amplitude curve", [&] { amplitude_figures(); });
      amplitude_positions_ = fa_.st->positions() - start;
    }
  }
  demag_fast_.take(*fa_.st, "fast", d_.temperature_C, lf_);
  demag_fast_b_.take(*fb_.st, "fast", d_.temperature_C, lf_);
  if (device_) device_figures();
  collect_fast_solves();
  derive_ratios();
  summarise_damping();
  summarise_demagnetisation();
  collect_statistics();
  g_.time_s = seconds_since(t0);
  return g_;
}

GearFigures GearAnalysis::run_input_stage() {
  const auto t0 = Clock::now();
  in_ = std::make_unique<study::SlidingStudy>(cell_, so_, "input");
  in_->set_uniform_band_lines(true);
  in_->setup();
  in_k_ = in_->twin();
  // The input curve where the whole analysis samples it (run), so that its input figures are
  // this run's bit for bit.
  choose_curves_mesh();
  if (input_curve_apart_) {
    ic_ = std::make_unique<study::SlidingStudy>(curves_cell(), so_, "input");
    ic_->setup();
  }
  timed("input curve", [&] { sample_input_curve(); });
  timed("input stiffness", [&] { input_local_stiffness(); });
  timed("stall", [&] { find_stall(); });
  timed("input over temperature", [&] { input_over_temperature(); });
  summarise_demagnetisation();
  collect_statistics();
  note("the input stage alone (the fast stage's figures, the damping and the device not computed)");
  g_.time_s = seconds_since(t0);
  return g_;
}

// The device's steps: its static test (two studies), its fast-stage stiffness (two) and its damping,
// ahead of the displacement ratio and damping (each part is long: taken when ready, they
// leave the short ones to fill the end).
void GearAnalysis::add_device_steps(TaskGraph& steps, TaskGraph::Id input, TaskGraph::Id near) {
  const auto plan = steps.add("device plan", {input}, [&] { plan_device(); });
  const auto plan_fast = steps.add("device fast-stage plan", {plan, near}, [&] {
    if (device_ && fast_stable_ && opt_.device_fast_stiffness && g_.working_amplitude > 0)
      device_fast_ = std::make_unique<DeviceFastStiffnessSweep>(device_design(false), so_, g_.fast_equilibrium,
                                                                g_.working_amplitude, device_paired(false));
  });
  for (int part : {0, 1})
    steps.add("device fast-stage stiffness", {plan_fast}, [this, part] {
      if (device_fast_)
        timed(part == 0 ? "device fast-stage stiffness, first part" : "device fast-stage stiffness, second part",
              [&] { device_fast_part(part); });
    });
  for (int part : {0, 1})
    steps.add("device static test", {plan}, [this, part] {
      if (device_)
        timed(part == 0 ? "device static test, input at and above its equilibrium"
                        : "device static test, input below its equilibrium",
              [&] { device_part(part); });
    });
  steps.add("device eddy damping", {plan_fast}, [&] {
    if (device_fast_ && opt_.damping) timed("device eddy damping", [&] { device_damping(); });
  });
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

void GearAnalysis::choose_curves_mesh() {
  g_.fast_curve_mesh = fast_curve_preset();
  input_curve_apart_ = g_.fast_curve_mesh != d_.mesh_quality;
  fast_curve_apart_ = g_.fast_curve_mesh != fast_mesh_;
}

model::RegionsModel GearAnalysis::curves_cell() const { return cell_on(d_, g_.fast_curve_mesh); }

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
