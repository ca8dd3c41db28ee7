// The gear analysis's fast-stage steps: the fast curve and its figures, the stable point,
// k_a local (stencil), the fast stall and the fast stage over temperature (k_a effective and
// against amplitude: gear_analysis_effective.cpp).
#include <algorithm>
#include <array>
#include <functional>
#include <utility>

#include "gear/gear_analysis_impl.hpp"

namespace zg::gear::detail {

double GearAnalysis::fast_force(FastSide& side, double x) {
  if (odd_ && x < 0) return -fast_force(side, -x);
  return fast_force_solved(side, x);
}

double GearAnalysis::fast_force_solved(FastSide& side, double x) {
  const auto it = side.memo.find(x);
  if (it != side.memo.end()) return it->second;
  const double f = side.memo[x] = per_device_ * side.st->solve_at(x)[i_fast_];
  if (side.keep_solutions) side.solutions[x] = side.st->common_solution();
  return f;
}

// The first solve of a series of direct solves away from the last one starts from the
// curve's two samples around it, interpolated linearly (the rest of a series follows as a
// sweep: each start extrapolated from the two before).
double GearAnalysis::fast_force_jump(FastSide& side, double x) {
  if (odd_ && x < 0) return -fast_force_jump(side, -x);
  warm_start_from_curve(side, x);
  return fast_force(side, x);
}

// On another mesh than the curve's (study C's when the curve has its own, study S's always)
// the samples start the solve through their field at the study's unknowns
// (SlidingStudy::field_at: the field at the same material points).
void GearAnalysis::warm_start_from_curve(FastSide& side, double x) {
  const int n = static_cast<int>(fast_solutions_.size());
  if (n > 1 && !side.memo.count(x)) {
    const double u = (x - std::floor(x / lf_) * lf_) / lf_ * n;
    const int k = std::min(static_cast<int>(u), n - 1);
    const double w = u - k;
    const Eigen::VectorXd& a = fast_solutions_[k];
    const Eigen::VectorXd* b = k + 1 < n && fast_solutions_[k + 1].size() > 0 ? &fast_solutions_[k + 1] : nullptr;
    // The curve's samples are on study C's mesh, else on studies A and B's (twins).
    const study::SlidingStudy& curve_study = fast_curve_apart_ ? *fc_.st : *fa_.st;
    const bool other_mesh = fast_curve_apart_ ? &side != &fc_ : &side == &fs_;
    const auto on_side = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
      return other_mesh ? curve_study.field_at(v, side.st->common_places()) : v;
    };
    if (a.size() > 0 && b && b->size() == a.size())
      side.st->set_warm_start(on_side((1 - w) * a + w * *b));
    else if (a.size() > 0 || b)
      side.st->set_warm_start(on_side(a.size() > 0 && (w < 0.5 || !b) ? a : *b));
  }
}

// The fast curve's samples: three per its shortest predicted cogging period (h_fast per
// period) and at least kFastCurveSamples. Its figures are direct solves, but for the gearing
// harmonic, the curve's fundamental, into which N samples fold the harmonics N -+ 1: the
// sidebands 6k -+ 1 of gear-n4's cogging (h_fast 6) fold in at N = 24 and 28 (its fundamental
// 638.2 N at both, 641.2 / 640.7 / 641.1 N at 32 / 48 / 64 on the same mesh, so k_a of the
// gearing harmonic moved +0.38 % under --check); the other shipped designs have 32 or more.
constexpr int kFastCurveSamples = 32;

CurveSampling GearAnalysis::fast_sampling() {
  const int h_fast =
      2 * std::max(std::lcm(d_.fast.poles, d_.teeth), std::lcm(d_.fast.poles, d_.stator.poles)) / d_.fast.poles;
  int nf = opt_.fast_step > 0 ? std::max(8, static_cast<int>(std::ceil(lf_ / opt_.fast_step)))
                              : samples_for(h_fast, kFastCurveSamples);
  nf += nf % 2;  // even: the interpolation error takes every other sample
  nf *= opt_.sample_factor;
  fast_resolves_ripple_ = nf >= samples_for(h_fast, 0);
  nf_ = nf;
  h_fast_ = lf_ / nf;  // the curve's sample spacing
  CurveSampling cs = sampling("fast", i_fast_, lf_, nf, 0);
  // Warm starts for the direct solves (on another mesh through their field: warm_start_from_curve).
  cs.keep_solutions = true;
  return cs;
}

// The curve's own figures: gearing harmonic, cogging, where the peak and the stable point lie.
void GearAnalysis::fast_curve_figures(SampledCurve sc) {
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
  // The stage rests near the gearing harmonic's stable point; where the ripple makes several
  // stable points, the one nearest to it. A curve too coarse to resolve the ripple (a lean
  // step given to the analysis) would place spurious ones: the harmonic's point is then used
  // (on a mirror-symmetric cell it lies on the mirror plane or half a period away, F = 0 there).
  const double x_ref = ffast_->fundamental_stable_point();
  if (!fast_resolves_ripple_) {
    double x = nearest_image(x_ref, lf_);
    if (odd_) x = std::abs(x) < 0.25 * lf_ ? 0.0 : 0.5 * lf_;
    fast_eq_guess_ = {x, -g_.k_a_gearing};
    note(fmt::format("the fast curve's {} samples do not resolve its ripple: the stable point is the gearing "
                     "harmonic's, x = {:.3f} mm",
                     nf_, x * 1e3));
    fast_stable_ = g_.k_a_gearing > 0;
    return;
  }
  const auto eq_fast = stable_points(*ffast_);
  if (eq_fast.empty()) {
    note("the fast-stage curve has no stable equilibrium");
    return;
  }
  fast_eq_guess_ = nearest(eq_fast, x_ref, lf_);
  fast_eq_guess_.x = nearest_image(fast_eq_guess_.x, lf_);
  fast_stable_ = true;
}

// The interpolant's stable point moved onto F = 0: a first step with the interpolant's slope,
// then secant steps on the solves' own slope until a step is below 1e-4 of the curve's sample
// spacing (at most four solves, never beyond half a spacing from the start). One step left the
// point wherever the curve's error put it to second order (gear-n4-compact: 5.6 um apart
// between the curve on coarse and on draft; now 1 nm). A curve that does not resolve the
// ripple gives the gearing harmonic's stable point, which the cogging may put far from any
// zero of F: one step then, as the note on it says.
void GearAnalysis::fast_equilibrium() {
  say("fast-stage stiffness at the stable point");
  const Equilibrium& e = fast_eq_guess_;
  const double h = h_fast_;
  const double a = std::abs(nearest_image(e.x, lf_));
  if (odd_ && a < 0.5 * h) {
    g_.fast_equilibrium = 0;  // on the mirror plane: F = 0 exactly
  } else if (odd_ && std::abs(a - 0.5 * lf_) < 0.5 * h) {
    g_.fast_equilibrium = 0.5 * lf_;  // odd about half a period too: F(lf/2) = -F(-lf/2) = -F(lf/2)
  } else {
    double x0 = e.x, f0 = fast_force_jump(fa_, x0), slope = e.slope;
    double x = slope < 0 ? x0 - f0 / slope : x0;
    for (int k = 1; k < 4 && fast_resolves_ripple_ && std::abs(x - x0) > 1e-4 * h; ++k) {
      const double f = fast_force(fa_, x);
      slope = (f - f0) / (x - x0);
      if (!(slope < 0)) break;  // not a stable zero's neighbourhood: keep the last point
      x0 = x, f0 = f;
      x = std::clamp(x - f / slope, e.x - 0.5 * h, e.x + 0.5 * h);
    }
    g_.fast_equilibrium = x;
  }
}

// The local k_a's stencil at the stable point on one study, no point simply mirrored (on a
// mirror-symmetric cell neither: the discrete cell is not exactly symmetric, F_h(0) is some
// 0.04 N per cell on the prototype, and a mirrored point would put that even part into the
// slope as F_h(0) / delta: +2 % on the prototype at draft, not shrinking as the mesh is refined
// with delta).
// Where the band lines are uniform (studies A and S mesh them so: gear_analysis.cpp), their lattice
// S (mesh::band_lattice), and S is at most a quarter of the curve's spacing, the points are
// x -+ S/2, -+ 3S/2: the sliding band's sawtooth error (a jump at every re-zip, a drift
// between: on the prototype at draft ~0.04 N per 0.19 mm, 1 % of the local slope) is the same
// at all four and cancels; S <= h/4 keeps the stencil's error within (3/640)(pi/4)^4 = 2e-3 of
// the slope of the shortest ripple the curve resolves (two spacings). Else x -+ h/16, -+ h/8.
// On a mirror plane (x0 = 0 or half a period on an odd cell) the outer negative point is not
// solved but taken from the odd part and the inner points' even part: F_h(x0 - 3S/2) =
// -F_h(x0 + 3S/2) + 2 e(3S/2) with e(3S/2) ~ e(S/2) = (F_h(x0 - S/2) + F_h(x0 + S/2)) / 2; the
// even part's change over S enters the slope with weight 1/24 (~1e-5 of k_a on the prototype).
// Study S has a mesh of its own (a finer inner gap): it starts from the curve's field at x0
// (warm_start_from_curve), then sweeps the stencil.
GearAnalysis::Stencil GearAnalysis::stencil_at(FastSide& side, double x0) {
  const double h = h_fast_, S = side.st->band_lattice();
  const bool on_mirror = on_fast_mirror_plane(x0);
  const auto F = [&](double x) { return fast_force_solved(side, x); };
  Stencil s;
  s.on_lattice = S > 0 && S <= h / 4;
  s.step = s.on_lattice ? S : h / 16;
  s.slope = s.on_lattice ? local_stiffness_staggered(F, x0, S, on_mirror) : local_stiffness(F, x0, h / 16);
  return s;
}

// The stencil on the preset's layers across the inner gap (study B, study A's twin: off the
// nearer half's way), for the extrapolation in the layers (extrapolate_local_stiffness).
void GearAnalysis::fast_local_stiffness_coarse_gap() {
  warm_start_from_curve(fb_, g_.fast_equilibrium);  // study B was last near the fast stall
  g_.k_a_at_gap_layers.first = stencil_at(fb_, g_.fast_equilibrium).slope.k;
}

void GearAnalysis::fast_local_stiffness() {
  const double x0 = g_.fast_equilibrium;
  warm_start_from_curve(fs_, x0);  // the first point's start: the curve's field there
  const Stencil st = stencil_at(fs_, x0);
  const LocalStiffness& loc = st.slope;
  g_.k_a_stencil_step = st.step, g_.k_a_on_band_lattice = st.on_lattice;
  g_.k_a = loc.k;  // until extrapolate_local_stiffness, after the graph (the displacement ratio's guess reads it)
  g_.k_a_uncertainty = loc.uncertainty;
  if (!fast_resolves_ripple_ && !(loc.k > 0))
    note(fmt::format("WARNING: the local k_a at the gearing harmonic's stable point is {:.2f} N/mm: the cogging makes "
                     "it unstable, and the fast stage rests elsewhere; a fast curve that resolves the ripple (the "
                     "default step) finds where",
                     loc.k * 1e-3));
}

// The slope converges at first order in the layers L across the inner gap (the prototype at
// draft, the rest of the mesh as it is: k(L) = k_inf + c / L fits 3 ... 18 layers within
// 0.05 N/mm): from L_B (the preset's, study B) and L_S (study S's),
// k_inf = (L_S k_S - L_B k_B) / (L_S - L_B).
void GearAnalysis::extrapolate_local_stiffness() {
  const double LB = gap_layers(fast_mesh_), LS = std::max<double>(LB, kLocalStiffnessGapLayers);
  const double kS = g_.k_a, kB = g_.k_a_at_gap_layers.first;
  if (!(LS > LB) || kB == 0) {
    g_.k_a_at_gap_layers = {0, 0};  // one mesh's stencil: nothing extrapolated
    return;
  }
  g_.k_a_gap_layers = {LB, LS};
  g_.k_a_at_gap_layers.second = kS;
  g_.k_a = (LS * kS - LB * kB) / (LS - LB);
  note(fmt::format("local k_a: {:.3f} N/mm with {:.0f} layers across the inner gap, {:.3f} with {:.0f}: {:.3f} N/mm "
                   "extrapolated to infinitely many (first order in the layers)",
                   kB * 1e-3, LB, kS * 1e-3, LS, g_.k_a * 1e-3));
}

namespace {

// The largest F near x0 (F(x0) = f0 given): the bracket x0 -+ d moved by d until its middle is
// the largest, then successive parabolic interpolation (each vertex solved and put in the
// bracket) until the vertex moves less than d / 8. The largest F solved and where. A lobe
// that cannot reach `beat` (another lobe's summit, found before) is left at its bracket: the
// bracket's parabola's vertex below beat by more than 1e-3 of it. That vertex is the summit
// to ~3e-4 (the prototype's lobes: 716.995 against 717.223 N climbed, 710.373 against 710.4);
// the prototype's second lobe (0.95 % below) and gear-n11's third (5.5 %) are left so.
std::pair<double, double> climb_to_peak(const std::function<double(double)>& F, double x0, double f0, double d,
                                        double beat) {
  std::array<double, 3> X{x0 - d, x0, x0 + d}, Fx{F(x0 - d), f0, F(x0 + d)};
  for (int k = 0; k < 8 && !(Fx[1] >= Fx[0] && Fx[1] >= Fx[2]); ++k) {
    if (Fx[0] > Fx[2]) {
      const double x = X[0] - d;
      X = {x, X[0], X[1]}, Fx = {F(x), Fx[0], Fx[1]};
    } else {
      const double x = X[2] + d;
      X = {X[1], X[2], x}, Fx = {Fx[1], Fx[2], F(x)};
    }
  }
  const double curvature = 2 * Fx[1] - Fx[0] - Fx[2];  // the bracket's points are d apart
  if (beat > 0 && Fx[1] >= Fx[0] && Fx[1] >= Fx[2] && curvature > 0 &&
      Fx[1] + (Fx[2] - Fx[0]) * (Fx[2] - Fx[0]) / (8 * curvature) < (1 - 1e-3) * beat)
    return {X[1], Fx[1]};
  for (int k = 0; k < 6; ++k) {
    const double a = X[1] - X[0], b = X[1] - X[2], den = a * (Fx[1] - Fx[2]) - b * (Fx[1] - Fx[0]);
    if (!(std::abs(den) > 0)) break;
    const double v = std::clamp(X[1] - 0.5 * (a * a * (Fx[1] - Fx[2]) - b * b * (Fx[1] - Fx[0])) / den, X[0], X[2]);
    const bool settled = std::abs(v - X[1]) < d / 8;
    const double fv = F(v);
    if (v < X[1]) {
      if (fv >= Fx[1]) X = {X[0], v, X[1]}, Fx = {Fx[0], fv, Fx[1]};
      else X[0] = v, Fx[0] = fv;
    } else {
      if (fv >= Fx[1]) X = {X[1], v, X[2]}, Fx = {Fx[1], fv, Fx[2]};
      else X[2] = v, Fx[2] = fv;
    }
    if (settled) break;
  }
  return {X[1], Fx[1]};
}

}  // namespace

// The fast stall: the largest |F| near the curve's peak. The curve's peak only says where to
// look: a ripple of about half its spacing rides on the peak (gear-n5: lobes 1.1 mm apart
// within 0.3 %; one parabola through x -+ h/4 about the curve's peak moved by 0.17-0.79 % on
// n4, n5 and n11 when the samples doubled). So a scan at h/8 over +-h/2 (of the default
// spacing: twice the samples scan the same reach twice as densely) picks the lobe, successive
// parabolic interpolation climbs it to h/64 (climb_to_peak), both on the curve's own study;
// the curve's other lobes that could be higher (fast_stall_candidates) are climbed from their
// best samples; one solve on the cell's mesh at the highest summit gives the stall (where the
// force is stationary, the coarse mesh's error in placing it costs nothing to first order).
void GearAnalysis::fast_stall(FastSide& side) {
  say("fast-stage stall force");
  FastSide& search = fast_curve_apart_ ? fc_ : side;
  const double d = h_fast_ / 8;
  const int reach = 4 * std::max(1, opt_.sample_factor);
  const auto F = [&](double x) { return std::abs(fast_force(search, x)); };
  double x_best = x_fast_peak_curve_, f_best = -1;
  const auto candidates = fast_stall_candidates();
  for (size_t i = 0; i < candidates.size(); ++i) {
    const auto& [xc, could_reach] = candidates[i];
    if (could_reach < f_best) continue;  // its lobe cannot top the summit found
    // The interpolant's peak (i = 0): the scan picks the highest of the ripples there;
    // another lobe: climbed from its best sample.
    const double x_first = i == 0 ? xc - reach * d : xc;
    double x0 = x_first, f0 = std::abs(fast_force_jump(search, x_first));
    if (i == 0) {
      for (int k = -reach + 1; k <= reach; ++k)
        if (const double f = F(xc + k * d); f > f0) f0 = f, x0 = xc + k * d;
    }
    const auto [x_top, f_top] = climb_to_peak(F, x0, f0, d, f_best);
    if (f_top > f_best) f_best = f_top, x_best = x_top;
  }
  x_fast_peak_ = x_best;
  g_.fast_stall_force = &search == &side ? f_best : std::abs(fast_force_jump(side, x_best));
}

// Where the fast stall's search starts: the curve interpolant's peak, then the curve's other
// lobes that may be higher. A lobe's best sample lies within h/2 of its summit, so at most
// `drop` below it: R (1 - cos(pi h / p)) for a ripple of half-height R (the cogging figure) and
// period p (its dominant one), plus the gearing harmonic's own fall over h/2. A lobe whose
// best sample (a local maximum of |F| among the samples) is within `drop` of the largest
// sample may be the highest (gear-n11: lobes 6 mm apart within 3 %, three samples each, and
// the interpolant's peak on one 0.66 % below the highest). At most three more than the peak,
// each with the most its lobe could reach (its sample + drop): fast_stall searches a lobe only
// if that tops the summit found so far.
std::vector<std::pair<double, double>> GearAnalysis::fast_stall_candidates() const {
  std::vector<std::pair<double, double>> xs{{x_fast_peak_curve_, std::numeric_limits<double>::infinity()}};
  const std::vector<double>& X = g_.fast_curve.shift;
  const std::vector<double>& Fc = g_.fast_curve.force;
  const int n = static_cast<int>(Fc.size());
  if (n < 3) return xs;
  const double p = g_.cogging_period_fast > 0 ? g_.cogging_period_fast : lf_;
  const double drop = g_.cogging_fast * (1 - std::cos(std::min(kPi, kPi * h_fast_ / p))) +
                      g_.gearing_force_fast * (1 - std::cos(kPi * h_fast_ / lf_));
  double top = 0;
  for (double f : Fc) top = std::max(top, std::abs(f));
  std::vector<std::pair<double, double>> lobes;  // (|F|, x) of the samples' local maxima
  for (int i = 0; i < n; ++i) {
    const double f = std::abs(Fc[i]), fl = std::abs(Fc[(i + n - 1) % n]), fr = std::abs(Fc[(i + 1) % n]);
    // On a mirror-symmetric cell |F(lf - x)| = |F(-x)| = |F(x)|: the image in [0, lf/2].
    if (f >= fl && f >= fr && f >= top - drop) lobes.push_back({f, odd_ ? std::min(X[i], lf_ - X[i]) : X[i]});
  }
  std::sort(lobes.begin(), lobes.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [f, xm] : lobes) {
    bool seen = false;
    for (const auto& [y, reach] : xs) {
      const double ym = odd_ ? std::abs(nearest_image(y, lf_)) : y;
      seen = seen || std::abs(nearest_image(xm - ym, lf_)) <= 0.5 * h_fast_ + 1e-12;
    }
    if (!seen && xs.size() < 4) xs.push_back({xm, f + drop});
  }
  return xs;
}

void GearAnalysis::count_fast_stiffness_positions(int n) {
  std::lock_guard<std::mutex> lock(progress_mutex_);
  g_.fast_stiffness_positions += n;
}

void GearAnalysis::collect_fast_solves() {
  std::map<double, double> all;  // the images first, so that a shift solved itself keeps its own force
  if (odd_)
    for (const FastSide* side : {&fa_, &fb_})
      for (const auto& [x, f] : side->memo) all[-x] = -f;
  for (const FastSide* side : {&fa_, &fb_})
    for (const auto& [x, f] : side->memo) all[x] = f;
  g_.fast_solves.assign(all.begin(), all.end());
}

MeshPreset GearAnalysis::fast_curve_preset() const {
  if (opt_.fast_curve_mesh) return *opt_.fast_curve_mesh;
  return MeshPreset::Coarse;  // the coarsest: the cell's own when it is coarse
}

// The fast stage at the curve's force peak at each temperature: its magnets' working
// points (study B, then back at the design's temperature).
void GearAnalysis::fast_over_temperature(study::SlidingStudy& st, double x) {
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

}  // namespace zg::gear::detail
