#include "tva/coupled_response.hpp"

#include <cmath>

namespace zg::tva {
namespace {
using cd = std::complex<double>;

// Solves [a b; b d] [x; y] = [1; 0] (both systems here are symmetric 2x2).
void solve_symmetric(cd a, cd b, cd d, cd& x, cd& y) {
  const cd det = a * d - b * b;
  x = d / det;
  y = -b / det;
}

cd host_dynamic_stiffness(const HostStructure& h, double w) {
  return cd(h.k - h.m * w * w, w * h.c());
}

}  // namespace

CoupledResponse respond_without_absorber(const HostStructure& h, double w) {
  CoupledResponse r;
  r.x = 1.0 / host_dynamic_stiffness(h, w);
  r.transmitted = 1.0 + w * w * h.m * r.x;  // F - m x''
  return r;
}

CoupledResponse respond_with_classic(const HostStructure& h, const ClassicTva& t, double w) {
  // m x'' + c x' + k x + K (x - y) + C (x' - y') = F;  M y'' + K (y - x) + C (y' - x') = 0.
  const cd link(t.stiffness, w * t.damping);
  cd x, y;
  solve_symmetric(host_dynamic_stiffness(h, w) + link, -link, link - t.mass * w * w, x, y);
  CoupledResponse r;
  r.x = x;
  r.x_a = y;
  r.absorber_force = link * (y - x);
  r.transmitted = 1.0 + w * w * (h.m * x + t.mass * y);
  return r;
}

CoupledResponse respond_with_ztva(const HostStructure& h, const ZtvaDynamics& z, double w) {
  // The coupling g acts across x_a - n x: the spring, plus the damper if it is across the spring.
  const cd jw(0.0, w);
  const bool across = z.damper == DamperReference::virtual_stage;
  const cd g = z.k_a + (across ? jw * z.c_a : cd(0.0));
  const cd to_ground = across ? cd(0.0) : jw * z.c_a;
  // Rows: host  [k~ + n^2 g, -n g] ; fast mass [-n g, g - m_a w^2 + to_ground].
  cd x, x_a;
  solve_symmetric(host_dynamic_stiffness(h, w) + z.n * z.n * g, -z.n * g,
                  g - z.m_a * w * w + to_ground, x, x_a);
  CoupledResponse r;
  r.x = x;
  r.x_a = x_a;
  r.absorber_force = z.n * g * (x_a - z.n * x);
  r.transmitted = 1.0 + w * w * (h.m * x + z.m_a * x_a);  // F - m x'' - m_a x_a''
  return r;
}

ClassicTva tune_classic(const HostStructure& h, double mass, const Tuning& t) {
  const double w_a = t.frequency_ratio * h.omega_n();
  ClassicTva c;
  c.mass = mass;
  c.stiffness = mass * w_a * w_a;
  c.damping = 2 * t.damping_ratio * mass * w_a;
  return c;
}

ZtvaDynamics tune_ztva(const HostStructure& h, double n, double m_a, const Tuning& t) {
  const double w_a = t.frequency_ratio * h.omega_n();
  ZtvaDynamics z;
  z.n = n;
  z.m_a = m_a;
  z.k_a = m_a * w_a * w_a;
  z.c_a = 2 * t.damping_ratio * m_a * w_a;
  return z;
}

ClassicTva classic_equivalent(const ZtvaDynamics& z) {
  const double n2 = z.n * z.n;
  return ClassicTva{n2 * z.m_a, n2 * z.k_a, n2 * z.c_a};
}

Tuning tuning_of(const HostStructure& h, const ZtvaDynamics& z) {
  const double w_a = std::sqrt(z.k_a / z.m_a);
  return Tuning{w_a / h.omega_n(), z.c_a / (2 * std::sqrt(z.k_a * z.m_a))};
}

}  // namespace zg::tva
