// Optimum tuning of the classic TVA and of the Z-TVA: the closed forms of the fixed-point
// (equal-peak) method for an undamped host, and a numerical minimax of the host's peak
// |X k / F| with NLopt that includes the host's structural damping.
#pragma once
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "tva/coupled_response.hpp"
#include "tva/peak_search.hpp"

namespace zg::tva {

// Den Hartog's optimum of the classic TVA (damper between absorber and host), mass ratio
// mu = M / m. damping_ratio is the absorber's own zeta = C / (2 M omega_a).
Tuning den_hartog_tuning(double mu);
// The same damping referred to the host frequency, C / (2 M omega_n): Den Hartog's own form.
double den_hartog_host_referenced_damping(double mu);
// Optimum of the grounded-damper absorber (the Z-TVA: damper between the fast mass and the
// stator), effective mass ratio mu_e = n^2 m_a / m < 1; own zeta = c_a / (2 m_a omega_a).
Tuning grounded_damper_tuning(double mu_e);

// Frequency ratios g = omega / omega_n of the two fixed points, where |X k / F| of the undamped
// host does not depend on the absorber damping, for a given frequency ratio f.
std::array<double, 2> classic_fixed_points(double mu, double f);
std::array<double, 2> grounded_fixed_points(double mu_e, double f);

// A host response curve as a function of the excitation frequency ratio g and the tuning.
using TunedResponse = std::function<double(double g, const Tuning& t)>;

struct MinimaxOptions {
  PeakScan scan{0.05, 4.0, 4001, 1e-10};  // in g = omega / omega_n
  double f_lo = 0.3, f_hi = 3.0;          // bounds of the frequency ratio
  double zeta_lo = 1e-4, zeta_hi = 0.95;  // bounds of the damping ratio
  int max_evaluations = 3000;
  double x_tolerance = 1e-9;              // relative, on (f, zeta)
};

struct NumericOptimum {
  Tuning tuning;
  double peak = 0;           // highest |X k / F| at the optimum
  std::vector<Peak> peaks;   // every local maximum there (two nearly equal ones at an optimum)
  int evaluations = 0;
  std::string algorithm;
};

// Minimises the highest peak of h over (f, zeta) starting from `start`, as the epigraph problem
// min t subject to (highest peak below g = f) <= t and (highest peak above g = f) <= t, solved
// by COBYLA. Splitting at g = f keeps each constraint smooth where the global maximum is not:
// at the optimum the two peaks lie on either side of the absorber's own frequency.
NumericOptimum minimise_highest_peak(const TunedResponse& h, const Tuning& start,
                                     const MinimaxOptions& options = {});

// |X k / F| of the host with a tuned absorber of the given kind, as used by the optimiser.
TunedResponse classic_host_response(const HostStructure& host, double absorber_mass);
TunedResponse ztva_host_response(const HostStructure& host, double n, double m_a);

NumericOptimum optimise_classic(const HostStructure& host, double absorber_mass,
                                const MinimaxOptions& options = {});
NumericOptimum optimise_ztva(const HostStructure& host, double n, double m_a,
                             const MinimaxOptions& options = {});

}  // namespace zg::tva
