// The whole absorber study behind `zgear tva` and the case-study example: optimum tunings of
// the classic TVA (mass n^2 m_a on the host) and of the Z-TVA for one host, their peaks, the
// Z-TVA's loads against its stall force and strokes, the converse sizing, and the curves
// (host response, transmissibility, the forced-input Z-TVA of the paper's Figs. 15 and 17).
#pragma once
#include <optional>
#include <utility>
#include <vector>

#include "tva/coupled_response.hpp"
#include "tva/host.hpp"
#include "tva/optimum_tuning.hpp"
#include "tva/sizing.hpp"
#include "tva/ztva_parameters.hpp"

namespace zg::tva {

struct StudyOptions {
  std::optional<double> f_min_Hz, f_max_Hz;  // curve range; default 0.25 x lowest, 2 x highest resonance
  int points = 2001;                         // curve samples
  double input_amplitude = 0.7e-3;           // forced-input sweep amplitude [m] (the paper's 0.7 mm)
};

// Peaks of one configuration over frequency (g = omega / omega_n of the host).
struct ConfigurationPeaks {
  Peak host;             // max |X k / F|
  Peak transmissibility; // max |F_T / F|
};

// Largest excitation force amplitude [N] the Z-TVA takes before one of its limits is reached.
struct ForceLimits {
  std::optional<double> by_stall_force, by_input_stroke, by_fast_stroke;
  std::optional<double> governing() const;
};

struct Curves {
  std::vector<double> f_Hz;
  // host with: none, classic optimum, Z-TVA optimum, Z-TVA as given in the file
  std::vector<double> host_none, host_classic, host_ztva, host_ztva_given;          // |X k/F|
  std::vector<double> trans_none, trans_classic, trans_ztva, trans_ztva_given;      // |F_T/F|
  std::vector<double> ztva_fast_per_N, ztva_input_force_per_N, classic_relative_per_N;
  // the Z-TVA as given, its input driven at StudyOptions::input_amplitude
  std::vector<double> alone_ratio, alone_phase_deg, alone_fast_force_N, alone_input_force_N,
      alone_input_force_with_friction_N;
};

struct TvaStudy {
  HostStructure host;
  ZtvaParameters absorber;
  StudyOptions options;
  double mu = 0;    // m_a / m
  double mu_e = 0;  // n^2 m_a / m
  Tuning classic_closed_form, ztva_closed_form;
  double classic_closed_form_host_referenced_zeta = 0;
  NumericOptimum classic_numeric, ztva_numeric;
  ClassicTva classic_optimum;
  ZtvaDynamics ztva_optimum, ztva_given;
  ConfigurationPeaks none, classic, ztva, ztva_as_given;
  PeakLoads loads_optimum, loads_given;
  ForceLimits limits_optimum, limits_given;
  ZtvaSizing sizing;  // converse: for this host, mu_e and gear ratio
  Curves curves;
};

// Throws std::invalid_argument if n^2 m_a >= m (no equal-peak tuning) or the range is empty.
TvaStudy run_tva_study(const HostStructure& host, const ZtvaParameters& absorber,
                       const StudyOptions& options = {});

// The curve range [Hz] run_tva_study uses: the options' bounds or the defaults.
std::pair<double, double> curve_range_Hz(const HostStructure& host, const ZtvaParameters& absorber,
                                         const StudyOptions& options);

// The absorber as the file gives it (k_a, c_a from zeta), damper to the stator.
ZtvaDynamics dynamics_of(const ZtvaParameters& p);

}  // namespace zg::tva
