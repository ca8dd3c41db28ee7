#include "tva/optimum_tuning.hpp"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>
#include <stdexcept>

namespace zg::tva {

// Notation for both derivations: host undamped, g = w / w_n, f = w_a / w_n, u = g^2, absorber
// mass M (n^2 m_a for the Z-TVA), mu = M / m, own damping ratio zeta = C / (2 M w_a).
// Dividing the two equations of motion by k, the host response is
//     X k / F = (A + j B) / (C + j D),   A = f^2 - u,  B = 2 zeta f g,
// and |X k / F| is independent of zeta exactly where A / C = +-B / D: the "fixed points".
//
// Classic TVA (Den Hartog). C = (1 - u) A - mu f^2 u, D = B (1 - (1 + mu) u).
//  - Fixed points: A / C = -1 / (1 - (1 + mu) u) gives
//        (2 + mu) u^2 - 2 (1 + (1 + mu) f^2) u + 2 f^2 = 0,
//    with |X k / F| = 1 / |1 - (1 + mu) u| there (the absorber locked to the host).
//  - Equal heights need 1 - (1 + mu) u1 = -(1 - (1 + mu) u2), i.e. u1 + u2 = 2 / (1 + mu);
//    the root sum 2 (1 + (1 + mu) f^2) / (2 + mu) then gives  f = 1 / (1 + mu).
//  - Damping: asking for a horizontal tangent at each fixed point and averaging the two zeta^2
//    gives Den Hartog's (C / (2 M w_n))^2 = 3 mu / (8 (1 + mu)^3). Our zeta uses w_a = f w_n,
//    so zeta = that / f:  zeta^2 = 3 mu / (8 (1 + mu)). (The paper's Table 1 value 0.11 is this
//    own-frequency form; the host-referred form would give 0.105.)
Tuning den_hartog_tuning(double mu) {
  if (!(mu > 0)) throw std::invalid_argument("den_hartog_tuning: mass ratio must be positive");
  return Tuning{1 / (1 + mu), std::sqrt(3 * mu / (8 * (1 + mu)))};
}

double den_hartog_host_referenced_damping(double mu) {
  return std::sqrt(3 * mu / (8 * std::pow(1 + mu, 3)));
}

// Grounded damper (Z-TVA, y = x_a / n). The absorber row is (K - M w^2 + j w C) Y = K X, the
// host row (k + K - m w^2) X - K Y = F, so with S = 1 + mu f^2 - u:
//     C = S A - mu f^4,  D = B S.
//  - Fixed points: A / C = -1 / S (the other sign needs mu f^4 = 0), i.e. 2 A S = mu f^4:
//        u^2 - (1 + (1 + mu) f^2) u + f^2 + mu f^4 / 2 = 0,
//    with |X k / F| = 1 / |S| there (the absorber locked to the ground by a stiff damper).
//  - Equal heights: S1 = -S2, i.e. u1 + u2 = 2 (1 + mu f^2) = 1 + (1 + mu) f^2, so
//        f^2 = 1 / (1 - mu),  f = 1 / sqrt(1 - mu)   (> 1: the absorber is tuned above the host).
//  - Damping: d|H|^2/du = 0 at a fixed point, using C = -S A, C' = -(A + S), S' = A' = -1, gives
//        zeta_i^2 = A_i (A_i + 2 S_i) / (4 f^2 u_i) = (A_i^2 + mu f^4) / (4 f^2 u_i);
//    the mean of zeta_1^2 and zeta_2^2, with the root sum and product above, reduces to
//        zeta^2 = 3 mu / (8 (1 - mu / 2))   (Ren's result; test_tva_tuning rebuilds it from the
//    fixed points numerically). mu must stay below 1: for mu >= 1 no equal-peak tuning exists.
Tuning grounded_damper_tuning(double mu_e) {
  if (!(mu_e > 0 && mu_e < 1))
    throw std::invalid_argument("grounded_damper_tuning: mass ratio must be in (0, 1)");
  return Tuning{1 / std::sqrt(1 - mu_e), std::sqrt(3 * mu_e / (8 * (1 - mu_e / 2)))};
}

namespace {
std::array<double, 2> positive_roots_as_g(double a, double b, double c) {
  // a u^2 + b u + c = 0, both roots real and positive for these quadratics.
  const double disc = std::sqrt(b * b - 4 * a * c);
  const double u1 = (-b - disc) / (2 * a), u2 = (-b + disc) / (2 * a);
  return {std::sqrt(u1), std::sqrt(u2)};
}
}  // namespace

std::array<double, 2> classic_fixed_points(double mu, double f) {
  return positive_roots_as_g(2 + mu, -2 * (1 + (1 + mu) * f * f), 2 * f * f);
}

std::array<double, 2> grounded_fixed_points(double mu_e, double f) {
  const double f2 = f * f;
  return positive_roots_as_g(1.0, -(1 + (1 + mu_e) * f2), f2 + mu_e * f2 * f2 / 2);
}

namespace {

struct EpigraphProblem {
  const TunedResponse* h;
  const MinimaxOptions* options;
  int evaluations = 0;
};

// Highest |H| on one side of g = f (side 0: below, side 1: above).
double side_peak(const EpigraphProblem& p, const Tuning& t, int side) {
  PeakScan s = p.options->scan;
  const double split = std::clamp(t.frequency_ratio, s.lo * 1.01, s.hi * 0.99);
  if (side == 0) s.hi = split; else s.lo = split;
  s.points = std::max(3, p.options->scan.points / 2);
  return highest_peak([&](double g) { return (*p.h)(g, t); }, s).value;
}

double epigraph_objective(unsigned, const double* v, double* grad, void*) {
  if (grad) { grad[0] = 0; grad[1] = 0; grad[2] = 1; }
  return v[2];
}

template <int Side>
double epigraph_constraint(unsigned, const double* v, double* grad, void* data) {
  auto* p = static_cast<EpigraphProblem*>(data);
  if (grad) throw std::logic_error("COBYLA needs no gradient");
  ++p->evaluations;
  return side_peak(*p, Tuning{v[0], v[1]}, Side) - v[2];
}

}  // namespace

NumericOptimum minimise_highest_peak(const TunedResponse& h, const Tuning& start,
                                     const MinimaxOptions& o) {
  EpigraphProblem problem{&h, &o, 0};
  auto curve_at = [&](const Tuning& t) { return [&h, t](double g) { return h(g, t); }; };
  const double start_peak = highest_peak(curve_at(start), o.scan).value;

  nlopt::opt opt(nlopt::LN_COBYLA, 3);
  opt.set_lower_bounds({o.f_lo, o.zeta_lo, 0.0});
  opt.set_upper_bounds({o.f_hi, o.zeta_hi, 10 * start_peak});
  opt.set_min_objective(epigraph_objective, nullptr);
  opt.add_inequality_constraint(epigraph_constraint<0>, &problem, 1e-12 * start_peak);
  opt.add_inequality_constraint(epigraph_constraint<1>, &problem, 1e-12 * start_peak);
  opt.set_initial_step({0.02 * start.frequency_ratio, 0.2 * start.damping_ratio + 1e-3,
                        0.05 * start_peak});
  opt.set_xtol_rel(o.x_tolerance);
  opt.set_maxeval(o.max_evaluations);

  std::vector<double> v{std::clamp(start.frequency_ratio, o.f_lo, o.f_hi),
                        std::clamp(start.damping_ratio, o.zeta_lo, o.zeta_hi), start_peak};
  double t = 0;
  try {
    opt.optimize(v, t);
  } catch (const nlopt::roundoff_limited&) {
    // COBYLA stops on round-off near a kink; v holds its best point, which is still checked below.
  }
  NumericOptimum r;
  r.tuning = Tuning{v[0], v[1]};
  r.peaks = find_peaks(curve_at(r.tuning), o.scan);
  r.peak = highest_peak(curve_at(r.tuning), o.scan).value;
  // Never report worse than the start (COBYLA can end on a slightly infeasible point).
  if (r.peak > start_peak) {
    r.tuning = start;
    r.peaks = find_peaks(curve_at(start), o.scan);
    r.peak = start_peak;
  }
  r.evaluations = problem.evaluations;
  r.algorithm = "NLopt LN_COBYLA on the epigraph form (min t, side peaks <= t)";
  return r;
}

TunedResponse classic_host_response(const HostStructure& host, double absorber_mass) {
  return [host, absorber_mass](double g, const Tuning& t) {
    const ClassicTva tva = tune_classic(host, absorber_mass, t);
    return std::abs(respond_with_classic(host, tva, g * host.omega_n()).x) * host.k;
  };
}

TunedResponse ztva_host_response(const HostStructure& host, double n, double m_a) {
  return [host, n, m_a](double g, const Tuning& t) {
    const ZtvaDynamics z = tune_ztva(host, n, m_a, t);
    return std::abs(respond_with_ztva(host, z, g * host.omega_n()).x) * host.k;
  };
}

NumericOptimum optimise_classic(const HostStructure& host, double absorber_mass,
                                const MinimaxOptions& o) {
  return minimise_highest_peak(classic_host_response(host, absorber_mass),
                               den_hartog_tuning(absorber_mass / host.m), o);
}

NumericOptimum optimise_ztva(const HostStructure& host, double n, double m_a,
                             const MinimaxOptions& o) {
  const double mu_e = n * n * m_a / host.m;
  return minimise_highest_peak(ztva_host_response(host, n, m_a), grounded_damper_tuning(mu_e), o);
}

}  // namespace zg::tva
