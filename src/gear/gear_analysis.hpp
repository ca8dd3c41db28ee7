// The gear figures of a tubular magnetic gear, from force-shift curves of its periodic cell
// (each stage moved through the sliding band, the others held): stall forces, stable
// equilibria and stiffnesses, the effective (describing-function) fast-stage stiffness at a
// working amplitude, gear ratio three ways, cogging, masses, natural frequency, and the stall
// force over temperature.
#pragma once
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "gear/gear_design.hpp"

namespace zg::gear {

struct ForceCurve {
  std::vector<double> shift;  // m
  std::vector<double> force;  // N per device (cell force x common lengths in the device)
};

struct GearFigures {
  // Gear ratio: kinematic (counts); force ratio at stall; sqrt(k_in / k_a) (local and effective).
  double ratio_kinematic = 0, ratio_force = 0, ratio_stiffness = 0, ratio_stiffness_effective = 0;
  double ratio_displacement = 0;                       // d x_fast* / d s_input (0: not found)
  std::vector<double> fast_equilibrium_at_input;       // x* (m) with the input at -/+ amplitude
  double stall_force = 0, stall_shift = 0, fast_stall_force = 0;      // N, m
  double k_input = 0, input_equilibrium = 0;                            // N/m, m
  double k_a = 0, fast_equilibrium = 0;                                 // local, at the real stable point
  double k_a_effective = 0, working_amplitude = 0;                      // N/m, fast-stage amplitude (m)
  double natural_frequency = 0, natural_frequency_effective = 0;        // Hz
  double cogging_input = 0, cogging_fast = 0;                           // N: ripple beyond the gearing harmonic
  double temperature_C = 0;
  std::vector<double> temperatures_C, stall_vs_T;                       // C, N
  double stall_slope_N_per_C = 0;
  // Demagnetisation: the worst working point of every magnet, H.M_hat (A/m, negative when
  // opposing), against its knee -Hcj(T), over the solved positions and temperatures.
  // margin = H.M_hat + Hcj(T) (A/m); ok when every margin >= 0. NaN: not computed.
  double demag_min_margin = std::numeric_limits<double>::quiet_NaN();
  bool demag_ok = true;
  std::string demag_worst;  // which magnet, where and at what temperature
  GearMasses masses;
  ForceCurve input_curve, fast_curve;  // input moved (fast locked); fast moved (input locked)
  int unknowns = 0, solves = 0, positions = 0, analyses = 0;
  double time_s = 0;
  std::string scope = "cell";
  std::vector<std::string> notes;  // what was not computed, and why
};

struct AnalysisOptions {
  int input_steps = 56;          // positions over one tooth pitch
  double fast_step = 0.7e-3;     // m, step of the fast-stage curve (below the shortest cogging period)
  double input_amplitude = 1e-3; // m: the working amplitude is the fast-stage amplitude n times this
  bool temperature_sweep = true;
  int temperature_points = 3;
};

GearFigures analyze_gear(const GearDesign& d, const AnalysisOptions& opt,
                         const std::function<void(const std::string&)>& progress = {});

// First-harmonic (describing-function) stiffness of a force curve F(x) sampled periodically
// over [x0, x0 + period): k = -(1/(pi X)) int_0^{2 pi} F(xe + X sin t) sin t dt.
double describing_stiffness(const ForceCurve& c, double period, double xe, double X);

}  // namespace zg::gear
