#include "tva/ztva_alone.hpp"

#include <cmath>

#include "tva/coupled_response.hpp"

namespace zg::tva {

ZtvaForcedInput respond_to_forced_input(const ZtvaDynamics& z, double omega) {
  using cd = std::complex<double>;
  const cd jw(0.0, omega);
  // Eq. 6 in the frequency domain with X = 1: (k_a - m_a w^2 + j w c_a) X_a = k_a n X. If the
  // damper were across the spring (to the virtual stage) it would also pull with j w c_a n X.
  const bool across = z.damper == DamperReference::virtual_stage;
  const cd stiffness = z.k_a - z.m_a * omega * omega + jw * z.c_a;
  const cd drive = (z.k_a + (across ? jw * z.c_a : cd(0.0))) * z.n;
  const cd x_a = drive / stiffness;
  ZtvaForcedInput r;
  r.displacement_ratio = x_a / z.n;
  // The force the gear carries across the magnetic spring (plus a cross damper, if any).
  r.fast_stage_force = (z.k_a + (across ? jw * z.c_a : cd(0.0))) * (z.n - x_a);
  r.input_force = z.n * r.fast_stage_force;
  return r;
}

double input_force_amplitude_with_friction(const ZtvaDynamics& z, double omega, double x_amplitude,
                                           double friction_force) {
  return std::abs(respond_to_forced_input(z, omega).input_force) * x_amplitude + std::abs(friction_force);
}

double natural_frequency_Hz(double stiffness, double mass) {
  return std::sqrt(stiffness / mass) / (2 * M_PI);
}

double gear_ratio_from_stiffnesses(double k_input, double k_fast) { return std::sqrt(k_input / k_fast); }

double undamped_from_damped_frequency(double damped_frequency, double zeta) {
  return damped_frequency / std::sqrt(1 - zeta * zeta);
}

double displacement_peak_frequency(double natural_frequency, double zeta) {
  return natural_frequency * std::sqrt(1 - 2 * zeta * zeta);
}

}  // namespace zg::tva
