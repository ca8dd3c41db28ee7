#include "tva/host.hpp"

#include <cmath>

#include "common/input_error.hpp"
#include "tva/parameter_file.hpp"

namespace zg::tva {

double HostStructure::omega_n() const { return std::sqrt(k / m); }
double HostStructure::natural_frequency_Hz() const { return omega_n() / (2 * M_PI); }
double HostStructure::c() const { return 2 * zeta * std::sqrt(k * m); }

void validate_host(const HostStructure& h, const std::string& file) {
  if (!(h.m > 0) || !std::isfinite(h.m)) throw InputError(file, "m_kg", "the host mass must be positive");
  if (!(h.k > 0) || !std::isfinite(h.k))
    throw InputError(file, "k_N_per_m", "the host stiffness must be positive");
  // A structure at or beyond critical damping has no resonance to absorb.
  if (!(h.zeta >= 0 && h.zeta < 1))
    throw InputError(file, "zeta", "the structural damping ratio must be in [0, 1)");
  if (h.excitation_force && !(*h.excitation_force > 0))
    throw InputError(file, "excitation_force_N", "the force amplitude must be positive");
}

HostStructure host_from_file(const ParameterFile& f) {
  f.reject_unknown_keys({"name", "m_kg", "k_N_per_m", "zeta", "excitation_force_N"});
  HostStructure h;
  h.name = f.text("name", "host");
  h.m = f.number("m_kg");
  h.k = f.number("k_N_per_m");
  h.zeta = f.number("zeta");
  h.excitation_force = f.optional_number("excitation_force_N");
  validate_host(h, f.file());
  return h;
}

HostStructure read_host(const std::string& path) { return host_from_file(ParameterFile::load(path)); }

}  // namespace zg::tva
