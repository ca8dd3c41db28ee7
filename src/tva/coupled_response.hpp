// Harmonic response of the host structure (mass m on k, c to ground, force F e^{jwt}) with no
// absorber, with a classic TVA, or with a Z-TVA (paper eq. 16). All results are complex
// amplitudes per newton of excitation force; SI units.
//
// Z-TVA, physical coordinates x (host = input stage) and x_a (fast stage):
//   m x''   + c x' + k x + n k_a (n x - x_a) = F           (the gear multiplies the spring force)
//   m_a x_a'' + c_a x_a' + k_a (x_a - n x)   = 0           (eq. 6, damper to the stator)
// With y = x_a / n this is a classic absorber of mass n^2 m_a and stiffness n^2 k_a whose damper
// n^2 c_a goes to ground instead of to the host. The ground receives the mount force, the stator
// reaction (n - 1) F_fast and the damper force; their sum is what momentum balance gives,
//   F_T = F - m x'' - m_a x_a''  (the stator is grounded, so F_T is not k x + c x'').
#pragma once
#include <complex>

#include "tva/host.hpp"

namespace zg::tva {

enum class DamperReference {
  stator,         // the Z-TVA: eddy damping between the fast mass and the stator (ground)
  virtual_stage,  // damper across the magnetic spring (for n = 1: a classic TVA, for the limit test)
};

struct ZtvaDynamics {
  double n = 1;
  double m_a = 0;  // [kg]
  double k_a = 0;  // [N/m]
  double c_a = 0;  // [N s/m]
  DamperReference damper = DamperReference::stator;
};

// Classic TVA: absorber mass on a spring and a damper, both attached to the host.
struct ClassicTva {
  double mass = 0;       // [kg]
  double stiffness = 0;  // [N/m]
  double damping = 0;    // [N s/m]
};

struct CoupledResponse {
  std::complex<double> x;              // host displacement [m/N]
  std::complex<double> x_a;            // absorber mass displacement (fast stage) [m/N], 0 if none
  std::complex<double> absorber_force; // force the absorber exerts on the host's input [N/N]
  std::complex<double> transmitted;    // F_T / F, force into the ground [-]
};

CoupledResponse respond_without_absorber(const HostStructure& host, double omega);
CoupledResponse respond_with_classic(const HostStructure& host, const ClassicTva& tva, double omega);
CoupledResponse respond_with_ztva(const HostStructure& host, const ZtvaDynamics& z, double omega);

// Tuning in the dimensionless terms of the optimum formulas: frequency_ratio = omega_a / omega_n
// (absorber over host natural frequency), damping_ratio = the absorber's own zeta.
struct Tuning {
  double frequency_ratio = 1;
  double damping_ratio = 0;
};

// The absorbers with mass fixed and tuned as asked, relative to the host's natural frequency.
ClassicTva tune_classic(const HostStructure& host, double absorber_mass, const Tuning& t);
ZtvaDynamics tune_ztva(const HostStructure& host, double n, double m_a, const Tuning& t);
// The classic TVA with the same reflected figures as a Z-TVA: n^2 m_a, n^2 k_a, n^2 c_a.
ClassicTva classic_equivalent(const ZtvaDynamics& z);
Tuning tuning_of(const HostStructure& host, const ZtvaDynamics& z);

}  // namespace zg::tva
