#include "tva/tva_study.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tva/ztva_alone.hpp"

namespace zg::tva {
namespace {

const PeakScan kScanInG{0.05, 4.0, 8001, 1e-10};

ConfigurationPeaks peaks_of(const HostStructure& h, const std::function<CoupledResponse(double)>& at) {
  const double wn = h.omega_n();
  ConfigurationPeaks p;
  p.host = highest_peak([&](double g) { return std::abs(at(g * wn).x) * h.k; }, kScanInG);
  p.transmissibility = highest_peak([&](double g) { return std::abs(at(g * wn).transmitted); }, kScanInG);
  return p;
}

ForceLimits limits_of(const ZtvaParameters& p, const PeakLoads& l) {
  ForceLimits f;
  if (const auto stall = p.stall_force_at_temperature()) f.by_stall_force = *stall / l.input_force;
  if (p.input_stroke) f.by_input_stroke = *p.input_stroke / l.input_displacement;
  if (const auto fast = p.fast_stroke_limit()) f.by_fast_stroke = *fast / l.fast_displacement;
  return f;
}

void fill_curves(TvaStudy& s) {
  const HostStructure& h = s.host;
  const auto [f0, f1] = curve_range_Hz(h, s.absorber, s.options);
  if (!(f0 > 0 && f1 > f0)) throw std::invalid_argument("the frequency range must satisfy 0 < fmin < fmax");
  if (s.options.points < 2) throw std::invalid_argument("at least 2 curve points are needed");

  Curves& c = s.curves;
  const ClassicTva classic_opt = s.classic_optimum;
  for (int i = 0; i < s.options.points; ++i) {
    const double f = f0 + (f1 - f0) * i / (s.options.points - 1);
    const double w = 2 * M_PI * f;
    const auto none = respond_without_absorber(h, w);
    const auto cl = respond_with_classic(h, classic_opt, w);
    const auto zt = respond_with_ztva(h, s.ztva_optimum, w);
    const auto zg_ = respond_with_ztva(h, s.ztva_given, w);
    c.f_Hz.push_back(f);
    c.host_none.push_back(std::abs(none.x) * h.k);
    c.host_classic.push_back(std::abs(cl.x) * h.k);
    c.host_ztva.push_back(std::abs(zt.x) * h.k);
    c.host_ztva_given.push_back(std::abs(zg_.x) * h.k);
    c.trans_none.push_back(std::abs(none.transmitted));
    c.trans_classic.push_back(std::abs(cl.transmitted));
    c.trans_ztva.push_back(std::abs(zt.transmitted));
    c.trans_ztva_given.push_back(std::abs(zg_.transmitted));
    c.ztva_fast_per_N.push_back(std::abs(zt.x_a));
    c.ztva_input_force_per_N.push_back(std::abs(zt.absorber_force));
    c.classic_relative_per_N.push_back(std::abs(cl.x_a - cl.x));

    const auto alone = respond_to_forced_input(s.ztva_given, w);
    const double X = s.options.input_amplitude;
    c.alone_ratio.push_back(std::abs(alone.displacement_ratio));
    c.alone_phase_deg.push_back(std::arg(alone.displacement_ratio) * 180 / M_PI);
    c.alone_fast_force_N.push_back(std::abs(alone.fast_stage_force) * X);
    c.alone_input_force_N.push_back(std::abs(alone.input_force) * X);
    c.alone_input_force_with_friction_N.push_back(
        input_force_amplitude_with_friction(s.ztva_given, w, X, s.absorber.friction_force));
  }
}

}  // namespace

std::pair<double, double> curve_range_Hz(const HostStructure& h, const ZtvaParameters& a,
                                         const StudyOptions& o) {
  const double lo = std::min(h.natural_frequency_Hz(), a.natural_frequency_Hz());
  const double hi = std::max(h.natural_frequency_Hz(), a.natural_frequency_Hz());
  return {o.f_min_Hz.value_or(0.25 * lo), o.f_max_Hz.value_or(2.0 * hi)};
}

std::optional<double> ForceLimits::governing() const {
  std::optional<double> m;
  for (const auto& v : {by_stall_force, by_input_stroke, by_fast_stroke})
    if (v && (!m || *v < *m)) m = v;
  return m;
}

ZtvaDynamics dynamics_of(const ZtvaParameters& p) {
  return ZtvaDynamics{p.n, p.m_a, p.k_a, p.c_a(), DamperReference::stator};
}

TvaStudy run_tva_study(const HostStructure& host, const ZtvaParameters& absorber,
                       const StudyOptions& options) {
  TvaStudy s;
  s.host = host;
  s.absorber = absorber;
  s.options = options;
  s.mu = absorber.m_a / host.m;
  s.mu_e = absorber.classic_equivalent_mass() / host.m;
  if (!(s.mu_e < 1))
    throw std::invalid_argument("n^2 m_a is not smaller than the host mass: no equal-peak tuning exists");

  const double M = absorber.classic_equivalent_mass();
  s.classic_closed_form = den_hartog_tuning(s.mu_e);
  s.classic_closed_form_host_referenced_zeta = den_hartog_host_referenced_damping(s.mu_e);
  s.ztva_closed_form = grounded_damper_tuning(s.mu_e);
  s.classic_numeric = optimise_classic(host, M);
  s.ztva_numeric = optimise_ztva(host, absorber.n, absorber.m_a);
  s.classic_optimum = tune_classic(host, M, s.classic_numeric.tuning);
  s.ztva_optimum = tune_ztva(host, absorber.n, absorber.m_a, s.ztva_numeric.tuning);
  s.ztva_given = dynamics_of(absorber);

  s.none = peaks_of(host, [&](double w) { return respond_without_absorber(host, w); });
  s.classic = peaks_of(host, [&](double w) { return respond_with_classic(host, s.classic_optimum, w); });
  s.ztva = peaks_of(host, [&](double w) { return respond_with_ztva(host, s.ztva_optimum, w); });
  s.ztva_as_given = peaks_of(host, [&](double w) { return respond_with_ztva(host, s.ztva_given, w); });

  s.loads_optimum = peak_loads(host, s.ztva_optimum, kScanInG);
  s.loads_given = peak_loads(host, s.ztva_given, kScanInG);
  s.limits_optimum = limits_of(absorber, s.loads_optimum);
  s.limits_given = limits_of(absorber, s.loads_given);
  s.sizing = size_ztva_for_gear_ratio(host, s.mu_e, absorber.n);
  fill_curves(s);
  return s;
}

}  // namespace zg::tva
