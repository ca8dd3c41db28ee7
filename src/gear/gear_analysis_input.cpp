// The gear analysis's input-stage steps: the input curve, the stall, the cell's static test,
// the stall over temperature and the displacement ratio.
#include "gear/gear_analysis_impl.hpp"

namespace zg::gear::detail {

// --- Input curve over one tooth pitch, the fast stage locked.
void GearAnalysis::sample_input_curve() {
  const int n0 = opt_.input_steps > 0 ? opt_.input_steps
                                      : samples_for(std::lcm(d_.teeth, d_.stator.poles) / d_.teeth, 24);
  CurveSampling cs = sampling("input", i_in_, ls_, n0 * opt_.sample_factor, opt_.max_doublings);
  cs.other_body = i_fast_;
  cs.keep_solutions = true;  // k_in's stencil starts from the sample nearest the stable point
  // Zero by symmetry: not solved (k_in's stencil starts from the nearest solved sample).
  cs.solve_mirror_planes = false;
  study::SlidingStudy& st = input_curve_study();
  SampledCurve sc = sample_curve(st, cs);
  input_curve_positions_ = st.positions();
  g_.input_curve = std::move(sc.curve);
  g_.fast_force_vs_input = std::move(sc.other);
  g_.input_curve_error = sc.error, g_.input_slope_change = sc.slope_change;
  fin_ = std::make_unique<TrigInterpolant>(g_.input_curve, ls_);
  g_.gearing_force_input = fin_->harmonic_amplitude(1);
  g_.cogging_input = fin_->ripple_without(1);
  g_.cogging_period_input = dominant_period(*fin_);
  // A start on in_ from the solved sample nearest x (none: empty).
  const auto start_near = [&](double x) -> Eigen::VectorXd {
    const size_t n = sc.solutions.size();
    size_t best = n;
    double d_best = 0;
    for (size_t k = 0; k < n; ++k) {
      const double d = std::abs(nearest_image(g_.input_curve.shift[k] - x, ls_));
      if (sc.solutions[k].size() > 0 && (best == n || d < d_best)) best = k, d_best = d;
    }
    return best < n ? input_start_from_curve(sc.solutions[best]) : Eigen::VectorXd();
  };
  const auto eq_in = stable_points(*fin_);
  if (!eq_in.empty()) {
    const Equilibrium e = nearest(eq_in, 0.0, ls_);
    // The periodic image nearest nominal: the cell cannot tell x from x + pitch, the device
    // (solved at this shift) can — its teeth move against the stack's ends.
    g_.input_equilibrium = nearest_image(e.x, ls_);
    g_.k_input = -e.slope;
    input_stable_ = true;
    input_stencil_start_ = start_near(g_.input_equilibrium);
  } else {
    note("the input curve has no stable equilibrium");
  }
  // The stall search's start: the sample nearest the interpolant's peak (on in_ the curve's
  // last sample was, when the curve was solved there).
  if (ic_) {
    double s_peak = 0;
    peak_abs(*fin_, s_peak);
    input_stall_start_ = start_near(s_peak);
  }
  demag_in_.take(st, "input", d_.temperature_C, ls_);
}

Eigen::VectorXd GearAnalysis::input_start_from_curve(const Eigen::VectorXd& sample) const {
  return ic_ ? ic_->field_at(sample, in_->common_places()) : sample;
}

// k_in from direct solves at the stable point, as the local k_a: the interpolant's slope is the
// sum of its harmonics' slopes, j times their amplitudes, and the sliding band's error at
// positions off its lattice enters every sample a little differently: on the prototype cell its
// harmonics above the cogging's (13 ... 40 of 80 samples) stand 1e-6 ... 7e-6 of the fundamental,
// each with j times that share of the slope, and moved k_in by -0.08 % (draft) and +0.06 %
// (refined) when the samples doubled; the staggered stencil on the band lattice (x0 -+ S/2,
// -+ 3S/2, one band error for all four) moved +0.06 % under the check's refinement where the
// curve's slope moved +0.22 %. Its truncation, (3/640) (2 pi j S / pitch)^4 of harmonic j's
// share of the slope, is below 7e-2 of that share up to j = 10 with S <= pitch / 32 (the
// prototype's S = pitch / 73, its tenth harmonic's share 7e-4). A band not uniform, or coarser:
// x0 -+ d, -+ 2d with d a quarter of the input curve's spacing.
//
// On the input study's twin (the same strips), started from the curve's sample nearest the
// stable point, so that it may run beside the stall and the temperatures on the other worker;
// then the static test's figures, which read k_in.
void GearAnalysis::input_local_stiffness() {
  if (!input_stable_) return;
  study::SlidingStudy& st = *in_k_;
  const int before = st.positions();
  const double S = st.band_lattice();
  const bool on_mirror = odd_ && std::abs(g_.input_equilibrium) < 1e-9 * ls_;
  const double x0 = on_mirror ? 0.0 : g_.input_equilibrium;
  if (input_stencil_start_.size() > 0) st.set_warm_start(input_stencil_start_);
  g_.k_input_curve = g_.k_input;
  g_.k_input_on_band_lattice = S > 0 && S <= ls_ / 32;
  g_.k_input_stencil_step = g_.k_input_on_band_lattice ? S : ls_ / static_cast<double>(g_.input_curve.shift.size()) / 4;
  const InputStencil k = input_stencil(x0, on_mirror);
  g_.k_input = k.input.k, g_.k_input_uncertainty = k.input.uncertainty;
  if (!g_.fast_force_vs_input.force.empty()) {
    g_.fast_slope_vs_input = -k.fast.k;
    g_.fast_slope_vs_input_curve = TrigInterpolant(g_.fast_force_vs_input, ls_).slope(x0);
  }
  static_test_figures();
  input_stiffness_positions_ = st.positions() - before;
}

// Both forces' slopes against the input at x, from the stencil's direct solves on k_in's
// study (each point's forces kept: the fast stage's force at the same points gives its slope
// against the input, the static test's k_a,test, from the same solves).
GearAnalysis::InputStencil GearAnalysis::input_stencil(double x, bool odd_about_x) {
  study::SlidingStudy& st = *in_k_;
  std::vector<std::pair<double, std::vector<double>>> solved;
  const auto forces_at = [&](double xs) -> const std::vector<double>& {
    for (const auto& [at, f] : solved)
      if (at == xs) return f;
    solved.emplace_back(xs, st.solve_at(xs));
    return solved.back().second;
  };
  const auto F = [&](double xs) { return per_device_ * forces_at(xs)[i_in_]; };
  const auto F_fast = [&](double xs) { return per_device_ * forces_at(xs)[i_fast_]; };
  const double h = g_.k_input_stencil_step;
  const auto stencil = [&](const ForceAt& f) {
    return g_.k_input_on_band_lattice ? local_stiffness_staggered(f, x, h, odd_about_x) : local_stiffness(f, x, h);
  };
  InputStencil out;
  out.input = stencil(F);
  out.fast = stencil(F_fast);  // no new solves: the same points
  return out;
}

// The static test as the paper ran it (its Fig. 10): the fast stage locked, the input moved
// quasi-statically over +-h about its equilibrium, both forces recorded; k_in,test = the
// largest |dF_in/dx|, k_a,test = the largest |dF_fast/dx_in| / n over that range (from the
// two curves' interpolants at 1/100 of the range), and eq. 24's ratio with them. Where the
// largest slope is the stable point's (the shipped mirror-symmetric designs), it is the
// interpolant's corrected by its error there, where k_in's stencil (direct solves:
// input_local_stiffness) gives both slopes (largest_slope): the fast force's interpolant alone moved k_a,test by
// +0.31 % on the prototype when its 40 samples became 48 (47.29 -> 47.44 N/mm; the stencil
// 47.44), the band's error off its lattice as in k_in.
void GearAnalysis::static_test_figures() {
  const double h = opt_.static_test_half_range;
  if (!(h > 0) || g_.fast_force_vs_input.force.empty()) return;
  const TrigInterpolant ff(g_.fast_force_vs_input, ls_);
  const double x0 = g_.input_equilibrium;
  LargestSlope kin = largest_slope([&](double x) { return fin_->slope(x); }, x0, h, -g_.k_input - fin_->slope(x0));
  LargestSlope kfast = largest_slope([&](double x) { return ff.slope(x); }, x0, h,
                                     g_.fast_slope_vs_input - g_.fast_slope_vs_input_curve);
  // A largest slope off the stable point: the stencil's direct solves there (the largest slope
  // is stationary where it lies, so the interpolant's error in placing it costs nothing to
  // first order). gear-n4, its largest slopes 2.8 mm off: read from the interpolants, its
  // k_a,test moved -0.144 % under the check's refinement with the curve on the cell's mesh
  // and -0.276 % with the curve on coarse.
  for (LargestSlope* ls : {&kin, &kfast})
    if (!ls->corrected) {
      const InputStencil k = input_stencil(ls->x, false);
      ls->slope = std::abs(ls == &kin ? k.input.k : k.fast.k);
    }
  if (!kin.corrected || !kfast.corrected)
    note(fmt::format("static test: the largest slope{} of the input curve lie{} off its stable point (k_in,test at "
                     "{:.2f} mm, k_a,test at {:.2f} mm): from direct solves there",
                     !kin.corrected && !kfast.corrected ? "s" : "", !kin.corrected && !kfast.corrected ? "" : "s",
                     kin.x * 1e3, kfast.x * 1e3));
  const double n = std::abs(g_.ratio_kinematic);
  g_.static_test_half_range = h;
  g_.k_input_test = kin.slope;
  if (n > 0) g_.k_a_test = kfast.slope / n;
  if (g_.k_a_test > 0) g_.ratio_stiffness_test = std::sqrt(g_.k_input_test / g_.k_a_test);
}

// Stall: a parabola through three solves a small step apart around the interpolant's
// peak (its vertex error is O(step^4)), then one solve at the vertex.
double GearAnalysis::stall_near(double s0, double& s_at) {
  const double dstep = ls_ / 48;
  const double fm = std::abs(in_->solve_at(s0 - dstep)[i_in_]), f0 = std::abs(in_->solve_at(s0)[i_in_]),
               fp = std::abs(in_->solve_at(s0 + dstep)[i_in_]);
  return per_device_ * parabola_peak(fm, f0, fp, s0, dstep, s_at);
}

void GearAnalysis::find_stall() {
  const int before = in_->positions();
  say("stall force search");
  double s_peak = 0;
  const double f_peak = peak_abs(*fin_, s_peak);
  s_peak = nearest_image(s_peak, ls_);  // the device is solved at this shift
  if (input_stall_start_.size() > 0) in_->set_warm_start(input_stall_start_);
  double stall = stall_near(s_peak, g_.stall_shift);
  // Without the mirror symmetry the curve's other lobe (the force's other sign) is a peak of
  // its own; within 2e-3 of this one (the curve's interpolation tolerance; its mesh's force
  // error, 6e-4 on coarse, is below it) it may be the higher: solved too. gear-n4: lobes
  // 2471.6 and 2472.2 N on the coarse curve, their stalls 2501.9 and 2502.7 N.
  if (!odd_) {
    const double sign = fin_->value(s_peak) > 0 ? 1.0 : -1.0;
    double x_other = s_peak, f_other = 0;
    for (int k = 0; k < 512; ++k) {
      const double x = s_peak + ls_ * k / 512.0, f = -sign * fin_->value(x);
      if (f > f_other) f_other = f, x_other = x;
    }
    if (f_other >= (1 - 2e-3) * f_peak) {
      double at = 0;
      const double other = stall_near(nearest_image(x_other, ls_), at);
      if (other > stall) stall = other, g_.stall_shift = at;
    }
  }
  const std::vector<double> f_stall = in_->solve_at(g_.stall_shift);
  g_.stall_force = per_device_ * std::abs(f_stall[i_in_]);
  // Force ratio at stall, as a bench holding both stages measures it: the input's force
  // over the force the fast stage's lock carries, in the same configuration.
  if (std::abs(f_stall[i_fast_]) > 0) g_.ratio_force = std::abs(f_stall[i_in_] / f_stall[i_fast_]);
  demag_in_.take(*in_, "input", d_.temperature_C, ls_);
  stall_positions_ = in_->positions() - before;
}

// --- Displacement ratio (the paper's Fig. 12): hold the input at -S and +S (the stroke),
// find the fast stage's stable equilibrium near the kinematic prediction x*(0) + n s, and
// take the slope. The stage is released at the prediction and settles along its force.
void GearAnalysis::displacement_ratio() {
  if (!fast_stable_) return;
  const int before = in_->positions();
  // Tolerances: 1e-6 of the fast stall force, and 1e-4 of the fast stage's travel: the ratio
  // to 1e-4 at most, twenty times inside the convergence check's 0.2 % (the root returned is
  // the regula falsi's next estimate, well inside its last step). 1e-5 cost the prototype two
  // more solves (7 -> 4, the ratio moved 4e-7) and gear-n4 one.
  const double a = opt_.displacement_span > 0 ? opt_.displacement_span : d_.stroke > 0 ? d_.stroke : 5e-3;
  g_.displacement_span = a;
  const double ftol = 1e-6 * std::max(1.0, g_.fast_stall_force) / per_device_;
  const double xtol = 1e-4 * std::abs(g_.ratio_kinematic) * a;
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
std::vector<double> GearAnalysis::temperatures() const {
  std::vector<double> T;
  if (!opt_.temperature_sweep || opt_.temperature_points < 2) return T;
  const auto [lo, hi] = opt_.temperature_range_C.value_or(std::pair{d_.T_lo_C, d_.T_hi_C});
  for (int k = 0; k < opt_.temperature_points; ++k) T.push_back(lo + (hi - lo) * k / (opt_.temperature_points - 1));
  return T;
}

std::vector<model::Material> GearAnalysis::materials_at(double T_C) const {
  GearDesign dt = d_;
  dt.temperature_C = T_C;
  return expand_gear(dt, Scope::Cell).materials;
}

void GearAnalysis::input_over_temperature() {
  const auto T = temperatures();
  if (T.empty()) {
    note("stall force over temperature not computed (--no-temperature); demagnetisation margins at " +
         fmt::format("{:.0f} C only", d_.temperature_C));
    return;
  }
  for (double T_C : T) {
    g_.temperatures_C.push_back(T_C);
    if (std::abs(T_C - d_.temperature_C) < 1e-9) {
      // The design's own temperature: the stall found above (a direct solve at its parabola's
      // vertex; its positions' margins taken there).
      g_.stall_vs_T.push_back(g_.stall_force);
      continue;
    }
    say(fmt::format("stall force at {:.0f} C", T_C));
    in_->set_materials(materials_at(T_C));
    in_->reset_magnet_margin();
    double s_at = 0;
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

}  // namespace zg::gear::detail
