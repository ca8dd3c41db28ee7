// The figures of one Z-TVA (a linear magnetic gear used as a tuned vibration absorber) that the
// dynamics need, as produced by `zgear export` and read by `zgear tva`. SI units inside; the file
// names every unit in its keys (k_a_N_per_mm, m_a_kg, ...). Optional figures are std::nullopt when
// not known (a measured input stiffness, a stroke limit, ...), never a made-up default.
#pragma once
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace zg::tva {

class ParameterFile;

struct Envelope {
  std::optional<double> outer_diameter;  // [m]
  std::optional<double> length;          // [m]
};

struct ZtvaParameters {
  std::string name;
  std::string source;  // free text: where the figures come from
  double n = 0;        // gear ratio: fast-stage / input displacement
  double k_a = 0;      // magnetic spring between the fast stage and the virtual stage n x [N/m]
  double m_a = 0;      // fast-stage (inertial) mass [kg]
  double zeta = 0;     // fast-stage damping ratio c_a / (2 sqrt(k_a m_a)); damper to the stator
  std::optional<double> k_in;  // measured input stiffness, fast stage locked [N/m]
  std::optional<double> f_n;   // measured fast-stage natural frequency [Hz]
  std::optional<double> stall_force;                    // at the reference temperature [N]
  std::optional<double> stall_force_reference_temperature;  // [deg C]
  double stall_force_slope = 0;                         // d F_stall / d T [N / deg C]
  std::optional<double> temperature;                    // working temperature [deg C]
  double structural_mass = 0;  // everything but the fast stage (stator, input, housing) [kg]
  Envelope envelope;
  std::optional<double> input_stroke;  // allowed input displacement amplitude [m]
  std::optional<double> fast_stroke;   // allowed fast-stage displacement amplitude [m]
  double friction_force = 0;           // Coulomb force of the input bearings [N]

  double c_a() const;                         // [N s/m]
  double omega_a() const;                     // sqrt(k_a / m_a) [rad/s]
  double natural_frequency_Hz() const;        // from k_a and m_a (not the measured f_n)
  double total_mass() const { return m_a + structural_mass; }
  double classic_equivalent_mass() const { return n * n * m_a; }  // reflected mass n^2 m_a
  double input_stiffness_from_gear() const { return n * n * k_a; }  // eq. 24
  // Stall force at the working temperature (linear in T), if a stall force is known.
  std::optional<double> stall_force_at_temperature() const;
  // The fast-stage stroke limit: given, or n times the input stroke (the fast stage is built to
  // follow the full input stroke), or unknown.
  std::optional<double> fast_stroke_limit() const;
};

// Reads .yaml/.yml/.json; throws zg::InputError naming the file and the offending key.
ZtvaParameters read_ztva_parameters(const std::string& path);
ZtvaParameters ztva_parameters_from_file(const ParameterFile& file);

// Checks ranges and consistency; `file` is used in the messages.
void validate_ztva_parameters(const ZtvaParameters& p, const std::string& file);

// Writes YAML (with comments stating each unit and the derived figures) or JSON, by extension,
// through report::write_atomically. Reading the result gives back the same values.
void write_ztva_parameters(const ZtvaParameters& p, const std::string& path);
std::string ztva_parameters_to_yaml(const ZtvaParameters& p);
nlohmann::json ztva_parameters_to_json(const ZtvaParameters& p);

}  // namespace zg::tva
