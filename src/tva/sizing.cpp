#include "tva/sizing.hpp"

#include <cmath>
#include <stdexcept>

namespace zg::tva {

PeakLoads peak_loads(const HostStructure& host, const ZtvaDynamics& z, const PeakScan& scan) {
  const double wn = host.omega_n();
  auto peak_of = [&](auto quantity) {
    return highest_peak([&](double g) { return quantity(respond_with_ztva(host, z, g * wn)); }, scan).value;
  };
  PeakLoads l;
  l.input_force = peak_of([](const CoupledResponse& r) { return std::abs(r.absorber_force); });
  l.input_displacement = peak_of([](const CoupledResponse& r) { return std::abs(r.x); });
  l.fast_displacement = peak_of([](const CoupledResponse& r) { return std::abs(r.x_a); });
  l.transmitted = peak_of([](const CoupledResponse& r) { return std::abs(r.transmitted); });
  return l;
}

ZtvaSizing size_ztva_for_gear_ratio(const HostStructure& host, double mu_e, double n) {
  if (!(mu_e > 0 && mu_e < 1)) throw std::invalid_argument("sizing: mu_e must be in (0, 1)");
  if (!(n >= 1)) throw std::invalid_argument("sizing: the gear ratio must be >= 1");
  ZtvaSizing s;
  s.mu_e = mu_e;
  s.n = n;
  s.m_a = mu_e * host.m / (n * n);
  const MinimaxOptions options;
  const NumericOptimum opt = optimise_ztva(host, n, s.m_a, options);
  const ZtvaDynamics z = tune_ztva(host, n, s.m_a, opt.tuning);
  s.k_a = z.k_a;
  s.c_a = z.c_a;
  s.tuning = opt.tuning;
  s.absorber_frequency_Hz = opt.tuning.frequency_ratio * host.natural_frequency_Hz();
  s.k_in = n * n * z.k_a;
  s.classic_equivalent_mass = n * n * s.m_a;
  s.host_peak = opt.peak;
  s.loads = peak_loads(host, z, options.scan);
  return s;
}

ZtvaSizing size_ztva_for_fast_mass(const HostStructure& host, double mu_e, double m_a) {
  if (!(m_a > 0)) throw std::invalid_argument("sizing: the fast-stage mass must be positive");
  const double n = std::sqrt(mu_e * host.m / m_a);
  if (n < 1) throw std::invalid_argument("sizing: this fast-stage mass needs a gear ratio below 1");
  return size_ztva_for_gear_ratio(host, mu_e, n);
}

double mass_ratio_for_peak(const HostStructure& host, double target_peak) {
  // The gear ratio does not matter here: only n^2 m_a enters the host response.
  auto achieved = [&](double mu) { return optimise_ztva(host, 1.0, mu * host.m).peak; };
  double lo = 1e-6, hi = 0.9;
  if (achieved(hi) > target_peak)
    throw std::invalid_argument("sizing: the target peak is not reachable with mu_e < 0.9");
  if (achieved(lo) <= target_peak) return lo;
  // Bisection in log(mu): mu spans decades; 40 halvings reach ~1e-5 relative.
  for (int i = 0; i < 40; ++i) {
    const double mid = std::sqrt(lo * hi);
    (achieved(mid) > target_peak ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace zg::tva
