// ex_tva_case_study: the paper's theoretical case study (Valiente-Blanco et al. 2018, section 2.4,
// Table 1) rebuilt from the zgear library.
//
// What it shows:
//  - how a host structure and a Z-TVA are described (zg::tva::HostStructure, ZtvaParameters);
//  - the closed-form optimum tunings: Den Hartog for a classic TVA of mass n^2 m_a, and the
//    grounded-damper variant for the Z-TVA, whose eddy damper acts against the stator;
//  - the numerical minimax of the host peak with the 1 % structural damping (NLopt);
//  - what the two absorbers do to the host and to the force into the ground.
// It prints Table 1 next to the paper's values and exits with 1 if any check fails.
//
// Run: ./ex_tva_case_study   (no arguments, no files written)
#include <cmath>
#include <cstdio>
#include <string>

#include "tva/tva_study.hpp"

using namespace zg::tva;

namespace {

// Prints one Table 1 row and checks our value against the paper's printed one.
void row(int& failures, const char* what, double ours, double paper, double tolerance) {
  const bool ok = std::abs(ours - paper) <= tolerance;
  if (!ok) ++failures;
  std::printf("  %-34s %10.5g   paper %8.4g   %s\n", what, ours, paper, ok ? "ok" : "MISMATCH");
}

}  // namespace

int main() {
  // The engine of the case study: 5 t on a 4.8e7 N/m mount, 1 % structural damping.
  HostStructure engine;
  engine.name = "CROR engine";
  engine.m = 5000;
  engine.k = 4.8e7;
  engine.zeta = 0.01;

  // The Z-TVA of Table 1: the prototype's gear (n = 7, m_a = 3.3 kg, 6 kg of structure).
  ZtvaParameters ztva;
  ztva.name = "Z-TVA of Table 1";
  ztva.n = 7;
  ztva.m_a = 3.3;
  ztva.k_a = 45e3;  // the prototype's spring; the study re-tunes it for this host
  ztva.zeta = 0.18;
  ztva.structural_mass = 6;
  ztva.stall_force = 4670;
  ztva.input_stroke = 5e-3;

  const TvaStudy s = run_tva_study(engine, ztva);
  int failures = 0;

  std::printf("Host natural frequency sqrt(k/m)/2pi = %.2f Hz (the paper's text names 18 Hz)\n\n",
              engine.natural_frequency_Hz());
  std::printf("Table 1, classic TVA:\n");
  row(failures, "inertial mass n^2 m_a [kg]", s.classic_optimum.mass, 161.7, 0.05);
  row(failures, "mass ratio mu", s.mu_e, 0.032, 5e-4);
  row(failures, "optimal damping (closed form)", s.classic_closed_form.damping_ratio, 0.11, 5e-3);
  row(failures, "optimal frequency ratio", s.classic_closed_form.frequency_ratio, 0.969, 5e-4);
  std::printf("Table 1, Z-TVA:\n");
  row(failures, "inertial mass m_a [kg]", ztva.m_a, 3.3, 1e-9);
  row(failures, "total weight [kg]", ztva.total_mass(), 9.3, 1e-9);
  row(failures, "mass ratio mu = m_a/m", s.mu, 0.00066, 5e-6);
  row(failures, "n^2 mu", s.mu_e, 0.032, 5e-4);
  row(failures, "optimal damping (closed form)", s.ztva_closed_form.damping_ratio, 0.111, 5e-4);
  // The paper's 1.016 follows from the rounded mu_e = 0.032; the exact 0.03234 gives 1.0166.
  row(failures, "optimal frequency ratio", s.ztva_closed_form.frequency_ratio, 1.016, 1e-3);

  std::printf("\nNumeric minimax with the structural damping (NLopt COBYLA):\n");
  std::printf("  classic: f = %.4f, zeta = %.4f, peak |X k/F| = %.3f\n",
              s.classic_numeric.tuning.frequency_ratio, s.classic_numeric.tuning.damping_ratio, s.classic.host.value);
  std::printf("  Z-TVA:   f = %.4f, zeta = %.4f, peak |X k/F| = %.3f  (k_a = %.2f N/mm, f_a = %.2f Hz)\n",
              s.ztva_numeric.tuning.frequency_ratio, s.ztva_numeric.tuning.damping_ratio, s.ztva.host.value,
              s.ztva_optimum.k_a * 1e-3, s.ztva_numeric.tuning.frequency_ratio * engine.natural_frequency_Hz());
  std::printf("  no absorber: peak |X k/F| = %.2f\n", s.none.host.value);
  std::printf("Peak force into the ground |F_T/F|: none %.2f, classic %.3f, Z-TVA %.3f\n",
              s.none.transmissibility.value, s.classic.transmissibility.value, s.ztva.transmissibility.value);
  std::printf("  -> the %s transmits the larger peak force (the paper reports the Z-TVA's as lower).\n",
              s.ztva.transmissibility.value > s.classic.transmissibility.value ? "Z-TVA" : "classic TVA");
  std::printf("Mass: classic %.1f kg vs Z-TVA %.1f kg (%.0f x lighter)\n", s.classic_optimum.mass,
              ztva.total_mass(), s.classic_optimum.mass / ztva.total_mass());

  // Both absorbers must tame the 50x resonance, to similar peaks (the paper's Fig. 4).
  if (!(s.none.host.value > 49 && s.none.host.value < 51)) ++failures;
  if (!(s.classic.host.value < 8 && s.ztva.host.value < 8)) ++failures;
  if (!(std::abs(s.classic.host.value - s.ztva.host.value) < 0.1 * s.classic.host.value)) ++failures;
  if (failures) std::printf("\n%d check(s) failed\n", failures);
  return failures ? 1 : 0;
}
