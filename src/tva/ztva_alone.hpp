// The Z-TVA on its own, its input driven with a harmonic displacement X (paper eqs. 6-15): what
// the component tests of the paper measure (Figs. 15 and 17), and the prototype identities
// linking its measured figures (eqs. 17, 24, 25).
//
// Model (eq. 6): m_a x_a'' + c_a x_a' + k_a (x_a - n x) = 0. The fast mass m_a is pulled by the
// magnetic spring k_a toward the "virtual stage" n x; the eddy-current damper c_a acts between
// the fast mass and the stator (ground), not across the spring.
#pragma once
#include <complex>

namespace zg::tva {

struct ZtvaDynamics;

struct ZtvaForcedInput {
  std::complex<double> displacement_ratio;  // X_a / (n X) (eqs. 7, 8) [-]
  std::complex<double> fast_stage_force;    // F_fast = k_a (n X - X_a) per metre of input [N/m]
  std::complex<double> input_force;         // F_in = n F_fast per metre of input (eq. 13) [N/m]
};

// Complex amplitudes per unit input displacement at angular frequency omega [rad/s].
ZtvaForcedInput respond_to_forced_input(const ZtvaDynamics& z, double omega);

// Eq. 15: amplitude of the measured input force at input amplitude x_amplitude [m], the gear
// term |F_in| plus the Coulomb force of the input bearings (their peak adds to the amplitude).
double input_force_amplitude_with_friction(const ZtvaDynamics& z, double omega, double x_amplitude,
                                           double friction_force);

// Prototype identities.
double natural_frequency_Hz(double stiffness, double mass);                     // sqrt(k/m)/2pi
double gear_ratio_from_stiffnesses(double k_input, double k_fast);               // eq. 24: sqrt(k_in/k_a)
double undamped_from_damped_frequency(double damped_frequency, double zeta);     // eq. 25
// Frequency of the maximum of |X_a / (n X)|: f_a sqrt(1 - 2 zeta^2) (for zeta < 1/sqrt 2), which is
// neither the damped frequency f_a sqrt(1 - zeta^2) nor f_a; the paper's eq. 25 uses the damped one.
double displacement_peak_frequency(double natural_frequency, double zeta);

}  // namespace zg::tva
