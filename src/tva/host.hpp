// The host structure the absorber is fitted to: a single mass on a spring and a viscous
// damper to ground (e.g. an engine on its mounts). SI units inside.
#pragma once
#include <optional>
#include <string>

namespace zg::tva {

class ParameterFile;

struct HostStructure {
  std::string name;
  double m = 0;     // main mass [kg]
  double k = 0;     // mount stiffness [N/m]
  double zeta = 0;  // structural damping ratio c / (2 sqrt(k m)) [-]
  // Optional harmonic force amplitude [N]: with it the report checks stall force and strokes.
  std::optional<double> excitation_force;

  double omega_n() const;       // undamped natural angular frequency sqrt(k/m) [rad/s]
  double natural_frequency_Hz() const;
  double c() const;             // viscous damping coefficient [N s/m]
};

// Reads a host file (.yaml/.yml/.json). Keys: m_kg, k_N_per_m, zeta (all required),
// name, excitation_force_N (optional). Throws zg::InputError naming file and key.
HostStructure read_host(const std::string& path);
HostStructure host_from_file(const ParameterFile& file);

// Throws zg::InputError(file, key, ...) if a value is out of its physical range.
void validate_host(const HostStructure& host, const std::string& file);

}  // namespace zg::tva
