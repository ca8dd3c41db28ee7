// The converse of the response analysis: what a Z-TVA must be to tame a given host. From an
// effective mass ratio mu_e = n^2 m_a / m (or from a target host peak, which sets mu_e) and either
// the gear ratio or the fast-stage mass, it gives n, m_a, k_a, zeta, the input stiffness and the
// peak loads per newton of excitation: the targets the gear sizing optimiser has to meet.
#pragma once
#include "tva/coupled_response.hpp"
#include "tva/optimum_tuning.hpp"

namespace zg::tva {

// Peak amplitudes over frequency, per newton of excitation force.
struct PeakLoads {
  double input_force = 0;         // |F_in| / F: the gear must hold it below its stall force [-]
  double input_displacement = 0;  // |X| / F [m/N]
  double fast_displacement = 0;   // |X_a| / F, fast stage relative to the stator [m/N]
  double transmitted = 0;         // |F_T| / F [-]
};
PeakLoads peak_loads(const HostStructure& host, const ZtvaDynamics& z, const PeakScan& scan_in_g);

struct ZtvaSizing {
  double mu_e = 0;
  double n = 0;
  double m_a = 0;     // [kg]
  double k_a = 0;     // [N/m]
  double c_a = 0;     // [N s/m]
  Tuning tuning;      // numeric minimax optimum (host damping included)
  double absorber_frequency_Hz = 0;
  double k_in = 0;                     // n^2 k_a [N/m]
  double classic_equivalent_mass = 0;  // n^2 m_a [kg]
  double host_peak = 0;                // max |X k / F| achieved
  PeakLoads loads;
};

// Fixing the gear ratio n: m_a = mu_e m / n^2.
ZtvaSizing size_ztva_for_gear_ratio(const HostStructure& host, double mu_e, double n);
// Fixing the fast-stage mass m_a: n = sqrt(mu_e m / m_a).
ZtvaSizing size_ztva_for_fast_mass(const HostStructure& host, double mu_e, double m_a);

// Smallest mu_e whose optimally tuned Z-TVA keeps max |X k / F| at or below target_peak
// (bisection on the numeric optimum, which falls monotonically with mu_e). Throws
// std::invalid_argument if the target is not reachable with mu_e < 0.9.
double mass_ratio_for_peak(const HostStructure& host, double target_peak);

}  // namespace zg::tva
