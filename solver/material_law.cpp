#include "solver/material_law.hpp"

#include <cmath>

#include "solver/constants.hpp"

namespace zg::solver {

MaterialLaw MaterialLaw::air() { return linear(1.0); }

MaterialLaw MaterialLaw::linear(double mu_r) {
  MaterialLaw m;
  m.kind = Kind::Linear;
  m.nu = kNu0 / mu_r;
  return m;
}

MaterialLaw MaterialLaw::magnet(double mu_rec, double br_r, double br_z) {
  MaterialLaw m;
  m.kind = Kind::Magnet;
  m.nu = kNu0 / mu_rec;
  m.br_r = br_r;
  m.br_z = br_z;
  return m;
}

MaterialLaw MaterialLaw::nonlinear(std::shared_ptr<const BHCurve> curve) {
  MaterialLaw m;
  m.kind = Kind::Nonlinear;
  m.curve = std::move(curve);
  return m;
}

bool MaterialLaw::is_vacuum() const {
  return kind == Kind::Linear && std::abs(nu - kNu0) <= 1e-12 * kNu0;
}

MaterialPoint evaluate(const MaterialLaw& law, double Br, double Bz, bool with_energy) {
  MaterialPoint p{};
  switch (law.kind) {
    case MaterialLaw::Kind::Linear:
      p.Hr = law.nu * Br, p.Hz = law.nu * Bz;
      p.Krr = p.Kzz = law.nu, p.Krz = 0;
      p.psi = 0.5 * law.nu * (Br * Br + Bz * Bz);
      break;
    case MaterialLaw::Kind::Magnet: {
      const double dr = Br - law.br_r, dz = Bz - law.br_z;
      p.Hr = law.nu * dr, p.Hz = law.nu * dz;
      p.Krr = p.Kzz = law.nu, p.Krz = 0;
      p.psi = 0.5 * law.nu * (dr * dr + dz * dz);
      break;
    }
    case MaterialLaw::Kind::Nonlinear: {
      const double b2 = Br * Br + Bz * Bz;
      double nu, dnu;
      law.curve->reluctivity(b2, nu, dnu);
      p.Hr = nu * Br, p.Hz = nu * Bz;
      p.Krr = nu + 2 * dnu * Br * Br;
      p.Krz = 2 * dnu * Br * Bz;
      p.Kzz = nu + 2 * dnu * Bz * Bz;
      if (with_energy) p.psi = law.curve->energy(std::sqrt(b2));
      break;
    }
  }
  return p;
}

}  // namespace zg::solver
