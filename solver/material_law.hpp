// Constitutive laws H(B) of the regions, and the stored-energy density whose derivative
// they are. The FE formulation minimises Pi(A) = int psi(B) dV - int J A dV, so every law
// provides psi, H = dpsi/dB and the tangent dH/dB.
//   linear:  psi = nu |B|^2 / 2
//   magnet:  psi = nu_rec |B - Br|^2 / 2   (B = mu0 mu_rec H + Br: recoil line through Br)
//   B-H:     psi = int_0^|B| H(b) db       (isotropic soft steel)
#pragma once
#include <memory>

#include "solver/bh_curve.hpp"

namespace zg::solver {

struct MaterialLaw {
  enum class Kind { Linear, Magnet, Nonlinear };
  Kind kind = Kind::Linear;
  double nu = 0;             // reluctivity 1/(mu0 mu_r) for Linear and Magnet (recoil)
  double br_r = 0, br_z = 0;  // remanence vector (T), Magnet only
  std::shared_ptr<const BHCurve> curve;  // Nonlinear only

  static MaterialLaw air();
  static MaterialLaw linear(double mu_r);
  static MaterialLaw magnet(double mu_rec, double br_r, double br_z);
  static MaterialLaw nonlinear(std::shared_ptr<const BHCurve> curve);
  bool is_vacuum() const;  // mu_r == 1 and no remanence: where the Maxwell stress tensor applies
};

struct MaterialPoint {
  double Hr, Hz;           // field strength (A/m)
  double Krr, Krz, Kzz;    // tangent dH/dB (symmetric)
  double psi;              // stored energy density (J/m^3)
};

// The law evaluated at one flux density. The energy density (psi) costs a B-H law three
// more curve evaluations: with_energy = false leaves it 0 (assembly needs H and the tangent only).
MaterialPoint evaluate(const MaterialLaw& law, double Br, double Bz, bool with_energy = true);

}  // namespace zg::solver
