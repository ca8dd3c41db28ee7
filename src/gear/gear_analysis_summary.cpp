// The gear analysis's closing steps: eddy damping, the full device's static test, the ratios
// and their warnings, demagnetisation and the counters.
#include "gear/gear_analysis_impl.hpp"

namespace zg::gear::detail {

// --- Eddy-current damping at the equilibrium (input and fast stage at their stable
// points), on the input study, which moves both: central differences a sixteenth of the
// shorter sample spacing apart (second order; the step's error is below 1e-4 there).
void GearAnalysis::damping_at_equilibrium() {
  say("eddy-current damping at the equilibrium");
  const double step = damping_step();
  const int before = in_->positions();
  // With the input curve on a mesh of its own, in_ has solved nothing near the equilibrium:
  // start from the curve's sample nearest it, as k_in's stencil does (prototype, one thread:
  // 7 -> 4 factorisations).
  if (ic_ && input_stencil_start_.size() > 0) in_->set_warm_start(input_stencil_start_);
  damping_ = study::eddy_damping(*in_, {{"input", g_.input_equilibrium}, {"fast", g_.fast_equilibrium}},
                                 {"input", "fast"}, step);
  damping_positions_ = in_->positions() - before;
}

// --- c_a over the fast stage's working stroke: the damping of the fast stage alone (3
// solves: -/+ the step and the point) at x_eq + X sin(t_j), t_j = 2 pi j / 16, and the
// power-weighted mean over a cycle (trapezoid in t, exact for a smooth periodic integrand's
// low harmonics; the 8-phase value on every other node is its check). On a mirror-symmetric
// cell with both stages' equilibria at 0, c(-x) = c(x): the shifts at and above zero only.
void GearAnalysis::damping_over_stroke() {
  const double X = g_.working_amplitude;
  if (!(X > 0)) return;
  say("eddy damping over the fast stage's stroke");
  const double step = damping_step();
  const bool even = odd_ && g_.fast_equilibrium == 0 && g_.input_equilibrium == 0;
  constexpr int M = 16;
  std::map<double, double> c_at;  // by shift from x_eq
  const int before = in_->positions();
  const auto c = [&](double u) {
    // Shifts equal up to rounding (sin of mirrored phases) are one shift: keyed to 1 nm.
    const double key = std::round((even ? std::abs(u) : u) * 1e9) * 1e-9;
    if (!c_at.count(key))
      c_at[key] = per_device_ * study::eddy_damping(*in_, {{"input", g_.input_equilibrium}, {"fast", g_.fast_equilibrium + key}},
                                                    {"fast"}, step).C(0, 0);
    return c_at[key];
  };
  double num = 0, den = 0, num_half = 0, den_half = 0;
  for (int j = 0; j < M; ++j) {
    const double t = 2 * kPi * j / M, w = std::cos(t) * std::cos(t), v = c(X * std::sin(t));
    num += w * v, den += w;
    if (j % 2 == 0) num_half += w * v, den_half += w;
  }
  g_.c_a_effective = num / den;
  g_.c_a_effective_change = g_.c_a_effective != 0 ? std::abs(num_half / den_half / g_.c_a_effective - 1) : 0.0;
  for (const auto& [u, v] : c_at) g_.c_a_stroke_shift.push_back(u), g_.c_a_stroke.push_back(v);
  damping_positions_ += in_->positions() - before;
}

// A part the cell's end cuts in two (a concentrator at z = 0: its other piece lies at the
// far end, NAME_a / NAME_b in a periodic cell, another junction's name in an anti-periodic
// half cell) is one conductor: its skin-depth check takes the whole part's axial length, not
// a piece's (a 1 mm concentrator would otherwise pass as two 0.5 mm ones). A part running
// through the whole cell (a tube) is as long as the stack: its radial side counts.
double GearAnalysis::whole_part_thickness(const std::string& region, double piece_thickness) const {
  const double z0 = cell_.boundary.z0, z1 = cell_.boundary.z1, eps = 1e-9;
  const auto it = std::find_if(cell_.regions.begin(), cell_.regions.end(), [&](const auto& g) { return g.name == region; });
  if (it == cell_.regions.end()) return piece_thickness;
  const model::Region& g = *it;
  const bool at_start = std::abs(g.z0 - z0) < eps, at_end = std::abs(g.z1 - z1) < eps;
  if (at_start && at_end) return g.r1 - g.r0;
  if (!at_start && !at_end) return piece_thickness;
  for (const auto& h : cell_.regions)
    if (&h != &g && h.material == g.material && std::abs(h.r0 - g.r0) < eps && std::abs(h.r1 - g.r1) < eps &&
        (at_start ? std::abs(h.z1 - z1) < eps : std::abs(h.z0 - z0) < eps))
      return std::min(g.r1 - g.r0, (g.z1 - g.z0) + (h.z1 - h.z0));
  return piece_thickness;
}

// --- The damping matrix along the input curve: at n shifts over one tooth pitch from the
// input's equilibrium (the fast stage locked at its cell position, as the curve has it), and
// one pitch on, where the cell is the same again: how far the two differ is the check.
void GearAnalysis::damping_along_input() {
  const int n = opt_.damping_along_input;
  if (n <= 0) return;
  say(fmt::format("eddy damping along the input curve ({} shifts)", n + 1));
  const int before = in_->positions();
  for (int k = 0; k <= n; ++k) {
    const double s = g_.input_equilibrium + k * ls_ / n;
    const study::EddyDamping e = study::eddy_damping(*in_, {{"input", s}, {"fast", 0.0}}, {"input", "fast"}, damping_step());
    g_.damping_input_shift.push_back(s);
    g_.damping_along_input.push_back(
        {per_device_ * e.C(0, 0), per_device_ * e.C(0, 1), per_device_ * e.C(1, 0), per_device_ * e.C(1, 1)});
  }
  const auto &first = g_.damping_along_input.front(), &last = g_.damping_along_input.back();
  const double scale = std::abs(first[0]) + std::abs(first[3]);
  for (int i = 0; i < 4; ++i)
    g_.damping_along_input_check = std::max(g_.damping_along_input_check, scale > 0 ? std::abs(last[i] - first[i]) / scale : 0.0);
  damping_positions_ += in_->positions() - before;
}

void GearAnalysis::summarise_damping() {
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
    s.thickness = whole_part_thickness(c.region, c.thickness);
    if (s.thickness <= s.skin_depth) g_.c_a_valid += s.c_fast;
    else if (std::find(thick.begin(), thick.end(), c.material) == thick.end()) thick.push_back(c.material);
    g_.damping_shares.push_back(s);
  }
  // Magnetically air (titanium, copper, aluminium): not in the field model (gear_expand)
  // unless --damping-structure puts them there, so their currents are not computed.
  std::vector<std::string> unseen;
  for (const GearMaterial* x : {&d_.tube, &d_.spacer, &d_.shaft, &d_.housing})
    if (!d_.in_field(*x) && x->conductivity > 0 && !x->laminated &&
        std::find(unseen.begin(), unseen.end(), x->name) == unseen.end())
      unseen.push_back(x->name);
  if (!unseen.empty()) {
    std::string list;
    for (const auto& t : unseen) list += (list.empty() ? "" : ", ") + t;
    note("eddy damping: conducting parts that are magnetically air (" + list +
         ": tube, spacers, shaft, housing) are not in the field model; their currents are not included (analyze "
         "--damping-structure includes them)");
  }
  const double m = g_.masses.fast, k = g_.k_a_effective > 0 ? g_.k_a_effective : g_.k_a;
  if (k > 0 && m > 0) g_.zeta_a = g_.c_a / (2 * std::sqrt(k * m));
  if (g_.device_fast.damping_done) {  // the whole device: its own scale, its stacks' ends
    g_.device_c_a = g_.device_fast.damping.C(0, 0);
    for (const auto& c : g_.device_fast.damping.conductors)
      if (c.thickness <= study::skin_depth(c.conductivity, c.mu_r, g_.damping_frequency)) g_.device_c_a_valid += c.C(0, 0);
    const double kd = g_.device_fast.k_effective;
    if (kd > 0 && m > 0) g_.device_zeta_a = g_.device_c_a / (2 * std::sqrt(kd * m));
  }
  if (k > 0 && m > 0) g_.zeta_a_effective = g_.c_a_effective / (2 * std::sqrt(k * m));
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
void GearAnalysis::plan_device() {
  if (g_.input_curve.force.empty() || g_.fast_force_vs_input.force.empty()) {
    note("device: not solved (the cell's input curve is missing)");
    return;
  }
  CellInputCurves c;
  c.input = &g_.input_curve, c.fast = &g_.fast_force_vs_input, c.period = ls_;
  c.equilibrium = g_.input_equilibrium, c.stall_shift = g_.stall_shift, c.ratio = g_.ratio_kinematic;
  const double h = opt_.static_test_half_range > 0 ? opt_.static_test_half_range : 4.5e-3;
  device_ = std::make_unique<DeviceStaticTestSweep>(device_design(true), so_, c, h, device_paired(true));
  if (device_paired(true))
    note(fmt::format("device: its static test solved on the {} mesh beside the {} cell at the same shifts; its figures are "
                     "this ({}) cell's plus that pair's difference (the end effects){}",
                     to_string(device_mesh(true)), to_string(device_mesh(true)), to_string(d_.mesh_quality),
                     opt_.device_mesh ? "" : " (the default; --device-mesh sets it)"));
}

// The device's mesh preset: the one asked for (--device-mesh) for both parts; else the static
// test on `coarse` paired with the coarse cell, the fast-stage stiffness on the fast stage's own
// (the cell's unless the design sets fast_mesh_quality).
// Measured (README, "A cheaper device, paired"; against the same analysis at `normal` with a
// `normal` device): the coarse pair keeps the static test's stall force, k_in, k_in,test and
// k_a,test within 9e-4 on the prototype and the n = 4 gear (the draft device itself: 1.8e-3)
// at a third of the cost, but moves the n = 4 device's k_a effective by 2.6e-3: past the
// 0.2 % the defaults hold, so the fast-stage stiffness is not paired unless asked.
MeshPreset GearAnalysis::device_mesh(bool static_test) const {
  if (opt_.device_mesh) return *opt_.device_mesh;
  return static_test ? MeshPreset::Coarse : fast_mesh_;
}
GearDesign GearAnalysis::device_design(bool static_test) const {
  GearDesign d = d_;
  set_mesh_preset(d, device_mesh(static_test));
  return d;
}
// Paired where the device's preset is not that of the cell studies its figures join: the
// input's for the static test, the fast stage's for its stiffness.
bool GearAnalysis::device_paired(bool static_test) const {
  return device_mesh(static_test) != (static_test ? d_.mesh_quality : fast_mesh_);
}

void GearAnalysis::device_part(int part) {
  const auto td = Clock::now();
  say(fmt::format("device: static test, {} of {} positions", part == 0 ? "first part" : "second part",
                  device_->positions()));
  device_->solve_part(part);
  std::lock_guard<std::mutex> lock(progress_mutex_);
  g_.device_time_s += seconds_since(td);
}

void GearAnalysis::device_fast_part(int part) {
  const auto td = Clock::now();
  say(fmt::format("device: fast-stage stiffness, {} of {} positions", part == 0 ? "first part" : "second part",
                  device_fast_->shifts().size()));
  device_fast_->solve_part(part);
  std::lock_guard<std::mutex> lock(progress_mutex_);
  g_.device_time_s += seconds_since(td);
}

void GearAnalysis::device_damping() {
  const auto td = Clock::now();
  say("device: eddy damping at the fast stage's equilibrium");
  device_damping_ = device_fast_damping(device_design(true), so_, g_.fast_equilibrium, damping_step());
  std::lock_guard<std::mutex> lock(progress_mutex_);
  g_.device_time_s += seconds_since(td);
}

void GearAnalysis::device_figures() {
  g_.device = device_->figures(g_.k_input, g_.fast_slope_vs_input != 0 ? std::optional<double>(g_.fast_slope_vs_input)
                                                                       : std::nullopt);
  const DeviceStaticTest& t = g_.device;
  g_.device_done = true;
  g_.scope = "cell + device";
  g_.device_stall_force = t.stall_force, g_.device_stall_shift = t.stall_shift;
  g_.device_k_input = t.k_input;
  g_.device_unknowns = t.unknowns, g_.device_solves = t.newton_iterations;
  if (device_fast_ && g_.k_a_effective > 0) {
    g_.device_fast = device_fast_->figures(g_.k_a_effective, [&](double x) { return fast_force(fb_, x); });
    g_.device_fast.damping = device_damping_;
    g_.device_fast.damping_done = device_damping_.C.rows() == 1;
    if (g_.device_fast.k_effective > 0 && g_.masses.fast > 0)
      g_.device_natural_frequency_effective = std::sqrt(g_.device_fast.k_effective / g_.masses.fast) / (2 * kPi);
  }
}

void GearAnalysis::derive_ratios() {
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
                     "with the device's k_a effective and f_n when solved, every other figure is the cell's",
                     g.device_stall_force, g.stall_force, 100 * off, g.device_k_input * 1e-3,
                     g.device.k_a_test * 1e-3, g.device.force_ratio));
    if (g.device_fast.done && g.k_a_effective > 0 &&
        std::abs(g.device_fast.difference) > kCellFarFromDevice * g.k_a_effective)
      note(fmt::format("WARNING: on the full device the fast stage's k_a effective at {:.2f} mm is {:.2f} N/mm, "
                       "{:+.0f} % from the cell's {:.2f} (the stacks' ends: a force the cell does not have); f_n "
                       "{:.2f} Hz on the device, {:.2f} Hz on the cell",
                       g.device_fast.amplitude * 1e3, g.device_fast.k_effective * 1e-3,
                       100 * g.device_fast.difference / g.k_a_effective, g.k_a_effective * 1e-3,
                       g.device_natural_frequency_effective, g.natural_frequency_effective));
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
    note(fmt::format("WARNING: k_a effective moved by {:.1e} between {} and {} quadrature points{} (tolerance {:.1g}): "
                     "it is uncertain by about that much",
                     g.k_a_effective_change, g.describing_points / 2, g.describing_points,
                     g.describing_correction_points > 0
                         ? fmt::format(" on the fast curve's mesh and {} and {} for the difference from the cell's",
                                       g.describing_correction_points / 2, g.describing_correction_points)
                         : std::string(),
                     opt_.curve_tolerance));
  if (g.fast_curve_error > opt_.curve_tolerance)
    note(fmt::format("the fast curve's {} samples leave {:.1e} of its peak unresolved (cogging shorter than two "
                     "sample spacings): its cogging figure and the raw-peak ratio carry that (fast_curve.png draws the "
                     "direct solves beside its samples, fast_solves.csv lists them); k_a, k_a "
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

void GearAnalysis::summarise_demagnetisation() {
  DemagRecord demag = demag_in_;
  demag.take(demag_fast_);
  demag.take(demag_fast_b_);
  // The full device's solves (its end magnets included), at the design's temperature; the
  // static test's only when it ran on the cell's mesh: paired, it ran on `coarse`, whose
  // margins lie tens of kA/m below the cell's (the prototype: -37 kA/m on the coarse device
  // beside -12 on the draft cell), and the least margin would be that mesh's whatever the
  // cell's (the same reason the fast curve's positions, on their own mesh, do not count).
  if (g_.device.done && !device_paired(true)) demag.take(g_.device.worst_margin, "input (device)", d_.temperature_C, 0);
  else if (g_.device.done && std::isfinite(g_.device.worst_margin.margin))
    note(fmt::format("demagnetisation: the device's static test ran on the {} mesh (paired): its margins ({:.1f} kA/m at "
                     "least, that mesh's) are not counted; the device's magnets are checked where its fast stage is solved{}",
                     to_string(device_mesh(true)), g_.device.worst_margin.margin * 1e-3,
                     g_.device_fast.done ? "" : " (not solved in this analysis: the device's end magnets are unchecked)"));
  if (g_.device_fast.done) demag.take(g_.device_fast.worst_margin, "fast (device)", d_.temperature_C, 0);
  if (std::isfinite(demag.margin)) {
    g_.demag_min_margin = demag.margin;
    g_.demag_worst_field = demag.field;
    g_.demag_ok = demag.margin >= 0;
    g_.demag_worst = demag.where;
    for (const auto& [T, m] : demag.by_T) g_.demag_margin_vs_T.push_back({T, m});
    if (!g_.demag_ok) note("WARNING: a magnet is driven past its knee (-knee_fraction Hcj): " + demag.where);
  } else {
    note("demagnetisation margins not computed: no magnet material gives Hcj");
  }
  for (const auto& [stack, s] : {std::pair{"stator", &d_.stator}, std::pair{"fast", &d_.fast}}) {
    if (!(s->magnet.Hcj > 0)) {
      g_.demag_unchecked.push_back(stack);
      continue;
    }
    g_.demag_knee_fraction[stack] = s->magnet.knee_fraction;
    const auto it = demag.past_knee.find(stack);
    if (it == demag.past_knee.end()) continue;
    g_.demag_past_knee[stack] = it->second;
    if (it->second.share > 0)
      note(fmt::format("demagnetisation: {:.2f} % of a {} magnet's volume is past its knee ({}): that share is lost "
                       "for good",
                       100 * it->second.share, stack, it->second.where));
  }
  if (!g_.demag_unchecked.empty() && std::isfinite(demag.margin))
    for (const auto& stack : g_.demag_unchecked)
      note(fmt::format("demagnetisation: the {} magnets ({}) give no Hcj: unchecked (the margin above is the other "
                       "stack's only, not a pass for these)",
                       stack, stack == std::string("stator") ? d_.stator.magnet.name : d_.fast.magnet.name));
}

void GearAnalysis::collect_statistics() {
  std::vector<const study::SlidingStudy*> all;
  for (const study::SlidingStudy* st :
       {in_.get(), in_k_.get(), ic_.get(), fa_.st.get(), fb_.st.get(), fc_.st.get(), fs_.st.get()})
    if (st) all.push_back(st);
  g_.unknowns = 0, g_.solves = 0, g_.analyses = 0, g_.positions = 0, g_.newton_iterations = 0, g_.factorizations = 0;
  for (const auto* st : all) {
    g_.unknowns = std::max(g_.unknowns, st->unknowns());
    g_.solves += st->solves();
    g_.analyses += st->analyses();
    g_.positions += st->positions();
    g_.newton_iterations += st->newton_iterations();
    g_.factorizations += st->factorizations();
  }
  g_.notes.push_back(fmt::format(
      "positions solved: input curve {} ({} samples{}), k_in's stencil {}, stall search {}, fast curve {} ({} "
      "samples, {} of them on a second study), fast stiffnesses and stall {}, amplitude curve {}, displacement "
      "ratio {}, eddy damping {}, temperatures {}",
      input_curve_positions_, g_.input_curve.shift.size(), odd_ ? ", the rest mirrored" : "",
      input_stiffness_positions_, stall_positions_, fast_curve_positions_, g_.fast_curve.shift.size(),
      fast_on_study_b_, g_.fast_stiffness_positions, amplitude_positions_, displacement_positions_,
      damping_positions_,
      g_.positions - input_curve_positions_ - input_stiffness_positions_ - stall_positions_ - fast_curve_positions_ -
          g_.fast_stiffness_positions - amplitude_positions_ - displacement_positions_ - damping_positions_));
}

}  // namespace zg::gear::detail
