#include "evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include <fmt/core.h>

#include "candidate.hpp"
#include "study/sliding_study.hpp"

namespace zg::opt {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

double ring(double ri, double ro, double h) { return kPi * (ro * ro - ri * ri) * h; }

double device_length(const gear::GearDesign& d) {
  return std::max({d.housing_length, d.tube_length, d.shaft_length, d.stator_stack_length(), d.teeth_stack_length(),
                   d.fast_stack_length()});
}

// The fast stage's gearing stiffness at the working amplitude X: the describing stiffness of the
// fundamental harmonic alone of the fast curve (amplitude R over the period lambda), which for
// F = -R sin(kappa u) is R kappa 2 J1(kappa X) / (kappa X). Cogging (the other harmonics) is
// what makes the real curve's effective stiffness differ from it.
double gearing_stiffness(const gear::ForceCurve& c, double lambda, double X) {
  const int n = static_cast<int>(c.force.size());
  if (n < 4) return 0;
  double a = 0, b = 0;
  for (int i = 0; i < n; ++i) {
    const double th = 2 * kPi * i / n;
    a += 2 * c.force[i] * std::cos(th) / n, b += 2 * c.force[i] * std::sin(th) / n;
  }
  const double R = std::hypot(a, b), kappa = 2 * kPi / lambda, u = kappa * X;
  return u > 1e-9 ? R * kappa * 2 * std::cyl_bessel_j(1.0, u) / u : R * kappa;
}

Constraint range(const std::string& name, const std::string& unit, double to_unit, double v, double lo, double hi, double scale) {
  Constraint c;
  c.name = name, c.unit = unit, c.to_unit = to_unit, c.value = v, c.lo = lo, c.hi = hi, c.scale = scale;
  return c;
}

}  // namespace

double Constraint::violation() const {
  if (!known) return 1;
  return std::max({0.0, (lo - value) / scale, (value - hi) / scale});
}
double Constraint::slack() const {
  if (!known) return -1;
  return std::min((value - lo) / scale, (hi - value) / scale);
}

double magnet_volume(const gear::GearDesign& d) {
  double v = 0;
  for (const gear::MagnetStack* s : {&d.stator, &d.fast}) {
    const double c = s->has_concentrator ? s->concentrator_length : 0;
    v += ring(s->r_inner, s->r_outer, d.periods * s->poles * (d.L / s->poles - c));
  }
  return v;
}

int constraint_count(const SizingSpec& s) {
  return 2 + !!s.ratio + !!s.f_n + !!s.stall_min + !!s.m_a + !!s.m_eff + !!s.od_max + !!s.length_max + !!s.stroke_min +
         !!s.demag_min_margin + !!s.demag_max_share + !!s.cogging_tol + !!s.zeta;
}

bool needs_fast_stage(const SizingSpec& s) {
  return s.f_n || s.cogging_tol || s.demag_min_margin || s.demag_max_share || s.zeta;
}

gear::AnalysisOptions stall_only_options(int steps) {
  gear::AnalysisOptions o;
  o.fast_stage = false;
  o.input_steps = steps;
  o.max_doublings = 0;
  o.temperature_sweep = false;
  o.static_test_half_range = 0;
  return o;
}

double stall_force_only(const gear::GearDesign& d, int steps) { return gear::analyze_gear(d, stall_only_options(steps)).stall_force; }

Evaluation evaluate_candidate(const SizingSpec& s, int combo, const std::vector<double>& x, EvalMode mode,
                              const std::function<void(const std::string&)>& progress) {
  std::optional<YAML::Node> doc;
  try {
    doc = candidate_document(s, s.combinations[combo], parameter_values(s, x));
  } catch (const std::exception& ex) {
    Evaluation e;
    e.combo = combo, e.x = x, e.values = parameter_values(s, x);
    e.reason = ex.what();
    assess(s, Calibration{}, e);
    return e;
  }
  Evaluation e = evaluate_document(s, combo, *doc, mode, progress);
  e.x = x, e.values = parameter_values(s, x);
  return e;
}

Evaluation evaluate_document(const SizingSpec& s, int combo, const YAML::Node& doc, EvalMode mode,
                             const std::function<void(const std::string&)>& progress, const Remanence& br) {
  const auto t0 = std::chrono::steady_clock::now();
  Evaluation e;
  e.combo = combo;
  const bool fast = needs_fast_stage(s) || mode != EvalMode::Search;
  const double hot_tol = 0.5;  // C: a sweep point this close to T_hot counts as T_hot
  try {
    e.document = doc;
    e.design = parse_candidate(s, e.document);
    // A scaled grade is a material of its own (the stacks may share the grade's name).
    for (auto [stack, f] : {std::pair{&e.design.stator, br.stator}, std::pair{&e.design.fast, br.fast}})
      if (f != 1) stack->magnet.Br *= f, stack->magnet.name += fmt::format(" ({} Br x {:.6f})", stack == &e.design.stator ? "stator" : "fast", f);
    gear::GearDesign d = e.design;
    if (mode == EvalMode::Search) gear::set_mesh_preset(d, s.search.mesh);
    else if (s.search.confirm_mesh) gear::set_mesh_preset(d, *s.search.confirm_mesh);
    if (fast) {
      gear::AnalysisOptions o;
      o.input_amplitude = s.search.input_amplitude;
      // Search: the spec's lean steps (0: analyze_gear's own choice); confirmation: its defaults,
      // plus the full device's stall force when the spec asks for the device scope.
      // The search keeps its lean sampling (no doubling: the confirmation measures and refines it).
      // k_a effective from 32 quadrature points (16 solves; on the prototype 4.8e-4 from 64).
      // Search and calibration skip the figures no constraint reads: the damping (unless a
      // damping ratio is targeted), the displacement ratio and (unless f_n is the local one)
      // the local k_a.
      const auto only_constrained_figures = [&] {
        o.damping = s.zeta.has_value(), o.displacement_ratio = false, o.fast_local_stiffness = !s.f_n_effective;
      };
      if (mode == EvalMode::Search)
        only_constrained_figures(), o.input_steps = s.search.input_steps, o.fast_step = s.search.fast_step,
        o.max_doublings = 0, o.describing_points = 32, o.threads = s.search.analysis_threads;
      else o.device = s.search.confirm_scope == gear::Scope::Device;
      if (mode == EvalMode::Calibrate) only_constrained_figures(), o.device_fast_stiffness = s.f_n_device;
      // The stall at the hottest temperature comes from analyze_gear's own temperature sweep
      // over [temperature_C, T_hot]: its last point is T_hot; k_a, f_n stay at temperature_C.
      o.temperature_sweep = s.T_hot_C > d.temperature_C + hot_tol;
      o.temperature_points = mode == EvalMode::Search ? 2 : 3;
      o.temperature_range_C = std::pair{d.temperature_C, std::max(s.T_hot_C, d.temperature_C + 1)};
      e.figures = gear::analyze_gear(d, o, progress);
      const gear::GearFigures& g = e.figures;
      e.stall_ref = g.stall_force;
      e.stall_hot = g.stall_force;
      if (o.temperature_sweep) {
        if (g.temperatures_C.empty() || std::abs(g.temperatures_C.back() - s.T_hot_C) > hot_tol)
          throw std::runtime_error(fmt::format("the analysis gave no stall force at {:.1f} C", s.T_hot_C));
        e.stall_hot = g.stall_vs_T.back();
      }
      // The device's stall force is solved at temperature_C only: carry it to T_hot with the
      // cell's own ratio F_cell(T_hot) / F_cell(temperature_C) (end effects barely depend on Br).
      if (g.device_done && g.stall_force > 0) {
        e.stall_hot = g.device_stall_force * (e.stall_hot / g.stall_force);
        e.stall_ref = g.device_stall_force;
        e.notes.push_back(fmt::format("stall force from the full device ({:.0f} N at {:.0f} C; cell {:.0f} N), carried to "
                                      "{:.0f} C by the cell's temperature ratio",
                                      g.device_stall_force, d.temperature_C, g.stall_force, s.T_hot_C));
      }
      e.k_a = s.f_n_effective ? g.k_a_effective : g.k_a;
      e.f_n = s.f_n_effective ? g.natural_frequency_effective : g.natural_frequency;
      if (s.f_n_device && g.device_done) {
        if (!(g.device_fast.k_effective > 0))
          throw std::runtime_error("the device's k_a effective was not computed (no stable fast-stage point)");
        e.notes.push_back(fmt::format("f_n from the full device's k_a effective ({:.2f} Hz; cell {:.2f} Hz)",
                                      g.device_natural_frequency_effective, e.f_n));
        e.k_a = g.device_fast.k_effective, e.f_n = g.device_natural_frequency_effective;
      }
    } else {
      // Only the stall force matters: the analysis's input-stage steps at T_hot (Br(T) in the
      // magnets), the design otherwise as it is.
      gear::GearDesign dh = d;
      dh.temperature_C = s.T_hot_C;
      e.figures = gear::analyze_gear(dh, stall_only_options(s.search.input_steps), progress);
      e.stall_hot = e.figures.stall_force;
    }
    e.ok = true;
  } catch (const std::exception& ex) {
    e.ok = false;
    e.reason = ex.what();
  }
  if (e.ok) {
    e.m_a = e.figures.masses.fast, e.m_total = e.figures.masses.total, e.magnet_volume = magnet_volume(e.design);
    e.od = 2 * e.design.envelope_radius(), e.length = device_length(e.design);
  }
  assess(s, Calibration{}, e);
  e.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return e;
}

Calibration measured_calibration(const SizingSpec& s, const Evaluation& w, const Evaluation& c, Calibration base,
                                 std::string basis) {
  if (w.stall_hot > 0 && c.stall_hot > 0) base.stall = c.stall_hot / w.stall_hot;
  if (w.f_n > 0 && c.f_n > 0) base.f_n = c.f_n / w.f_n;
  const double mw = w.figures.demag_min_margin, mc = c.figures.demag_min_margin;
  if (s.demag_min_margin && std::isfinite(mw) && std::isfinite(mc)) base.demag_margin = mc - mw;
  base.basis = std::move(basis);
  base.x = w.x, base.combo = w.combo;
  return base;
}

Calibration with_headroom(const std::vector<Calibration>& earlier, Calibration c) {
  double m_lo = c.demag_margin, m_hi = c.demag_margin, s_lo = c.stall, s_hi = c.stall;
  for (const Calibration& b : earlier) {
    m_lo = std::min(m_lo, b.demag_margin), m_hi = std::max(m_hi, b.demag_margin);
    s_lo = std::min(s_lo, b.stall), s_hi = std::max(s_hi, b.stall);
  }
  c.demag_headroom = m_hi - m_lo;
  c.stall_headroom = s_lo > 0 ? s_hi / s_lo - 1 : 0;
  return c;
}

void assess(const SizingSpec& s, const Calibration& cal, Evaluation& e) {
  e.calibration = cal;
  e.constraints.clear();
  e.assess_notes.clear();
  e.max_violation = 0;
  const CountCombination& cc = s.combinations[e.combo];
  const gear::GearDesign& d = e.design;
  const gear::GearFigures& g = e.figures;
  const double f_n = e.f_n * cal.f_n, stall_hot = e.stall_hot * cal.stall * cal.stall_quantile * (1 - cal.stall_headroom);
  // The constraints, in a fixed order (NLopt needs a constant count).
  auto& C = e.constraints;
  const double n = cc.ratio();
  if (s.ratio) C.push_back(range("gear ratio (kinematic)", "-", 1, n, *s.ratio - *s.ratio_tol, *s.ratio + *s.ratio_tol, *s.ratio));
  if (s.f_n)
    C.push_back(range(s.f_n_effective ? (s.f_n_device ? "natural frequency (device, effective k_a)" : "natural frequency (effective k_a)")
                                      : "natural frequency (local k_a)",
                      "Hz", 1, f_n,
                      *s.f_n - *s.f_n_tol, *s.f_n + *s.f_n_tol, *s.f_n));
  if (s.stall_min)
    C.push_back(range(s.stall_quantile > 0 ? fmt::format("stall force at {:.0f} C, {:.0f} % of units (tolerances, first order)",
                                                          s.T_hot_C, 100 * s.stall_quantile)
                                            : fmt::format("stall force at {:.0f} C", s.T_hot_C),
                      "N", 1, stall_hot, *s.stall_min, kInf, *s.stall_min));
  if (s.stall_min && cal.stall_headroom > 0)
    e.assess_notes.push_back(fmt::format("stall force: {:.2f} % of headroom asked (the calibrations' spread)", 100 * cal.stall_headroom));
  if (s.m_a) C.push_back(range("fast-stage mass m_a", "kg", 1, e.m_a, *s.m_a - *s.m_a_tol, *s.m_a + *s.m_a_tol, *s.m_a));
  if (s.m_eff)
    C.push_back(range("effective mass n^2 m_a", "kg", 1, n * n * e.m_a, *s.m_eff - *s.m_eff_tol, *s.m_eff + *s.m_eff_tol, *s.m_eff));
  if (s.od_max) C.push_back(range("outer diameter", "mm", 1e3, e.od, -kInf, *s.od_max, *s.od_max));
  if (s.length_max) C.push_back(range("length", "mm", 1e3, e.length, -kInf, *s.length_max, *s.length_max));
  if (s.stroke_min) C.push_back(range("input stroke (each way)", "mm", 1e3, d.stroke, *s.stroke_min, kInf, *s.stroke_min));
  C.push_back(range("inner running clearance", "mm", 1e3, d.inner_clearance(), s.min_clearance, kInf, s.min_clearance));
  C.push_back(range("outer running clearance", "mm", 1e3, d.outer_clearance(), s.min_clearance, kInf, s.min_clearance));
  if (s.demag_min_margin) {
    const bool computed = e.ok && std::isfinite(g.demag_min_margin);
    C.push_back(range(computed ? "demagnetisation margin" : "demagnetisation margin (not computed by analyze_gear: skipped)",
                      "kA/m", 1e-3, computed ? g.demag_min_margin + cal.demag_margin - cal.demag_headroom : 0,
                      computed ? *s.demag_min_margin : -kInf, kInf, 1e5));
    if (computed && cal.demag_margin != 0)
      e.assess_notes.push_back(fmt::format("demagnetisation margin {:.1f} kA/m as analysed, {:+.1f} kA/m by calibration",
                                           g.demag_min_margin * 1e-3, cal.demag_margin * 1e-3));
    if (computed && cal.demag_headroom > 0)
      e.assess_notes.push_back(fmt::format("demagnetisation margin: {:.1f} kA/m of headroom asked (the calibrations' spread)",
                                           cal.demag_headroom * 1e-3));
    if (e.ok && !computed) e.assess_notes.push_back("demagnetisation margin not computed by analyze_gear yet: constraint not checked");
    if (computed && !g.demag_worst.empty()) e.assess_notes.push_back("demagnetisation, worst point: " + g.demag_worst);
  }
  if (s.demag_max_share) {
    double share = 0;
    std::string where;
    for (const auto& [stack, k] : g.demag_past_knee)
      if (k.share > share || where.empty()) share = k.share, where = stack + ": " + k.where;
    const bool computed = e.ok && !g.demag_past_knee.empty();
    C.push_back(range(computed ? "demagnetisation: largest share of a magnet's volume past its knee"
                               : "demagnetisation share past the knee (not computed: skipped)",
                      "%", 100, computed ? share : 0, -kInf, computed ? *s.demag_max_share : kInf, 0.01));
    if (computed && share > 0) e.assess_notes.push_back("demagnetisation, largest share past the knee: " + where);
  }
  if (s.zeta)
    C.push_back(range("eddy damping ratio zeta_a", "-", 1, g.zeta_a, *s.zeta - *s.zeta_tol, *s.zeta + *s.zeta_tol, *s.zeta));
  if (s.cogging_tol) {
    const double lf = e.ok ? 2 * d.L / d.fast.poles : 1;
    const double kg = e.ok ? gearing_stiffness(g.fast_curve, lf, g.working_amplitude) : 0;
    const double dev = kg > 0 ? g.k_a_effective / kg - 1 : 1e3;
    C.push_back(range("fast cogging: k_a,eff / gearing k_a - 1", "-", 1, dev, -*s.cogging_tol, *s.cogging_tol, 1));
  }
  for (Constraint& c : C) {
    c.known = e.ok;
    e.max_violation = std::max(e.max_violation, c.violation());
  }
  e.feasible = e.ok && e.max_violation == 0;
  // Objective, normalised by the base design's value (or a nominal force) so that NLopt's
  // tolerances mean the same for every objective.
  const gear::GearMasses mb = gear::gear_masses(s.base_design);
  switch (s.objective) {
    case Objective::MinTotalMass:
      e.objective_unit = "kg", e.objective_value = e.m_total, e.objective = e.m_total / mb.total;
      break;
    case Objective::MaxStallForce:
      e.objective_unit = "N", e.objective_value = stall_hot, e.objective = -stall_hot / s.stall_min.value_or(1000.0);
      break;
    case Objective::MinMagnetVolume:
      e.objective_unit = "cm3", e.objective_value = e.magnet_volume * 1e6,
      e.objective = e.magnet_volume / magnet_volume(s.base_design);
      break;
  }
  if (!e.ok) e.objective = 10;  // worse than any real design: NLopt moves away from it
}

}  // namespace zg::opt
