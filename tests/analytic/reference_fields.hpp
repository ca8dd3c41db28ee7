#pragma once
// Independent analytic reference for the zgear FEM tests (header-only, C++17).
//
// SI units throughout: metres, tesla, amperes, newtons, henries. Axisymmetric geometry:
// (r, z) cylindrical coordinates, every loop/sheet/ring is coaxial with the z axis. A
// positive current (or J, or surface current density) circulates in +phi, i.e.
// counter-clockwise seen from +z, and produces +B_z inside the loop.
//
// Contents
//   ellipK, ellipE, ellipKE_m      complete elliptic integrals (own AGM implementation)
//   loop_mutual_inductance         M of two coaxial circular filaments (H)
//   loop_loop_force_z              axial force on loop 2 from loop 1 (N)
//   loop_field                     (B_r, B_z) of one circular filament (T)
//   Ring, ring_ring_force_z        force between axially magnetised rings, mu_rec = 1 (N)
//   ring_above_iron_force_z        ring above an infinitely permeable half-space z < 0 (N)
//   ring_dipole_moment             m = M V (A m^2)
//   solenoid_axis_Bz               closed-form axial field of a thick solenoid (T)
//
// Nothing here depends on the solver; mu0 is the pre-2019 exact value 4 pi 1e-7 H/m, the
// same as zg::solver::kMu0 (the 2019 SI value differs by ~1e-10 relative).

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace zg::analytic {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMu0 = 4e-7 * kPi;  // H/m

// ---------------------------------------------------------------------------------------
// Complete elliptic integrals, parameter m = k^2 (k = modulus), complementary mc = 1 - m.
//
// Arithmetic-geometric mean: a0 = 1, b0 = sqrt(mc), c0 = k;
//   a_{n+1} = (a_n + b_n)/2,  b_{n+1} = sqrt(a_n b_n),  c_{n+1} = (a_n - b_n)/2 = c_n^2/(4 a_{n+1})
// (the last form avoids the cancellation a_n - b_n). Then (Gauss / Legendre)
//   K = pi / (2 a_inf),   E = K (1 - sum_{n>=0} 2^{n-1} c_n^2) = K (1 + mc - S) / 2,
// with S = sum_{n>=1} 2^n c_n^2 (all terms positive, so S is accurate to a few ulp).
// Two exact by-products used below without cancellation:
//   (2 - m) K - 2 E = K S,      K - E = K (m + S) / 2.
// For m > 1/2 the sum 1 + mc - S cancels (by a factor ~K), so E is taken instead from the
// Legendre relation E K' + E' K - K K' = pi/2 with the complementary AGM (primes = mc):
//   E = pi / (2 K') + K (K' - E') / K' = pi / (2 K') + K (mc + S') / 2   (no cancellation).
// The caller passes m and mc separately so that near k -> 1 mc keeps full relative accuracy.
// ---------------------------------------------------------------------------------------
namespace detail {
struct Agm {
  double K;  // K(m)
  double S;  // sum_{n>=1} 2^n c_n^2
};
inline Agm agm(double m, double mc) {
  if (!(m >= 0.0) || !(mc > 0.0)) return {std::numeric_limits<double>::infinity(), 1.0};
  double a = 1.0, b = std::sqrt(mc), c2 = m, S = 0.0, p = 1.0;  // c2 = c_n^2, p = 2^n
  for (int n = 0; n < 64; ++n) {
    const double an = 0.5 * (a + b);
    const double cn = c2 / (4.0 * an);
    b = std::sqrt(a * b);
    a = an;
    c2 = cn * cn;
    p *= 2.0;
    S += p * c2;
    if (cn <= 1e-10 * a) break;  // next c ~ cn^2/(4a): its terms are below 1e-20 relative
  }
  return {kPi / (2.0 * a), S};
}
}  // namespace detail

struct EllipticKE {
  double K, E;
};
inline EllipticKE ellipKE_m(double m, double mc) {
  const detail::Agm d = detail::agm(m, mc);
  if (m <= 0.5) return {d.K, 0.5 * d.K * (1.0 + mc - d.S)};
  const detail::Agm c = detail::agm(mc, m);
  return {d.K, kPi / (2.0 * c.K) + 0.5 * d.K * (mc + c.S)};
}
// Modulus form, 0 <= k < 1 (K(1) = inf, E(1) = 1).
inline double ellipK(double k) { return ellipKE_m(k * k, (1.0 - k) * (1.0 + k)).K; }
inline double ellipE(double k) {
  if (k >= 1.0) return 1.0;
  return ellipKE_m(k * k, (1.0 - k) * (1.0 + k)).E;
}

// ---------------------------------------------------------------------------------------
// Two coaxial filaments: loop 1 radius a at z = 0, loop 2 radius b at z = dz.
//   q = (a+b)^2 + dz^2,  p = (a-b)^2 + dz^2,  m = k^2 = 4ab/q,  mc = p/q.
// Mutual inductance (Maxwell): M = mu0 sqrt(ab) [(2 - m)K - 2E]/k = mu0 sqrt(q) K S / 2.
// Force: at fixed currents F_z = I1 I2 dM/d(dz). Equivalently from the Lorentz force
// dF = I2 dl x B1 with dl = b dphi e_phi and e_phi x e_r = -e_z:  F_z = -2 pi b I2 B_r1(b, dz),
// and the filament field (Smythe) B_r = mu0 I z / (2 pi r sqrt(q)) [-K + (a^2+r^2+z^2)/p E].
// Using (a^2+b^2+dz^2)/p = (1+mc)/(2 mc) and the AGM identities the bracket becomes
//   [(2-m)E - 2 mc K] / (2 mc) = K [m^2 - (2-m) S] / (4 mc)
// which has no cancellation in the far field (there the two-term form loses (a/dz)^2).
//   F_z = -mu0 I1 I2 dz sqrt(q) K [m^2 - (2-m) S] / (4 p)
// Sign: parallel currents attract, so F_z < 0 for dz > 0 when I1 I2 > 0. F_z is odd in dz.
// a = b, dz = 0 is singular (coincident filaments); 0 is returned (symmetric value).
// ---------------------------------------------------------------------------------------
inline double loop_mutual_inductance(double a, double b, double dz) {
  const double q = (a + b) * (a + b) + dz * dz, p = (a - b) * (a - b) + dz * dz;
  if (q <= 0.0) return 0.0;
  if (p <= 0.0) return std::numeric_limits<double>::infinity();
  const detail::Agm d = detail::agm(4.0 * a * b / q, p / q);
  return 0.5 * kMu0 * std::sqrt(q) * d.K * d.S;
}

inline double loop_loop_force_z(double a, double b, double dz, double I1, double I2) {
  const double q = (a + b) * (a + b) + dz * dz, p = (a - b) * (a - b) + dz * dz;
  if (p <= 0.0 || dz == 0.0 || a <= 0.0 || b <= 0.0) return 0.0;
  const double m = 4.0 * a * b / q;
  const detail::Agm d = detail::agm(m, p / q);
  return -kMu0 * I1 * I2 * dz * std::sqrt(q) * d.K * (m * m - (2.0 - m) * d.S) / (4.0 * p);
}

// Field of a filament of radius a, current I, in the plane z = 0, at (r, z). With
// (a^2 - r^2 - z^2)/p = 2a(a - r)/p - 1 and K - E = K (m+S)/2:
//   B_z = mu0 I / (2 pi sqrt(q)) [K (m + S)/2 + 2 a (a - r) E / p],
//   B_r = mu0 I z / (2 pi r sqrt(q)) K [m^2 - (2-m) S] / (4 mc)     (B_r = 0 on the axis).
struct FieldRZ {
  double Br, Bz;
};
inline FieldRZ loop_field(double a, double I, double r, double z) {
  const double q = (a + r) * (a + r) + z * z, p = (a - r) * (a - r) + z * z;
  if (p <= 0.0) return {0.0, std::numeric_limits<double>::infinity()};
  const double m = 4.0 * a * r / q, mc = p / q;
  const EllipticKE ke = ellipKE_m(m, mc);
  const detail::Agm d = detail::agm(m, mc);
  const double c = kMu0 * I / (2.0 * kPi * std::sqrt(q));
  const double Bz = c * (0.5 * ke.K * (m + d.S) + 2.0 * a * (a - r) * ke.E / p);
  const double Br = (r > 0.0) ? c * z / r * ke.K * (m * m - (2.0 - m) * d.S) / (4.0 * mc) : 0.0;
  return {Br, Bz};
}

// ---------------------------------------------------------------------------------------
// Adaptive Gauss-Kronrod (7/15) quadrature, global bisection of the interval with the largest
// error estimate |K15 - G7| (pessimistic: K15 is far more accurate than G7), until
//   sum err <= max(rel_tol |I|, 1e-14 * integral of |f|)   (floor = round-off level).
// `breaks` must contain the end points; interior kinks/peaks should be listed too.
// ---------------------------------------------------------------------------------------
namespace detail {
struct Segment {
  double a, b, val, err, absval;
  bool operator<(const Segment& o) const { return err < o.err; }
};
template <class F>
Segment gk15(const F& f, double a, double b) {
  static constexpr double x[8] = {0.991455371120812639, 0.949107912342758525, 0.864864423359769073,
                                  0.741531185599394440, 0.586087235467691130, 0.405845151377397167,
                                  0.207784955007898468, 0.0};
  static constexpr double wk[8] = {0.022935322010529225, 0.063092092629978553, 0.104790010322250184,
                                   0.140653259715525919, 0.169004726639267903, 0.190350578064785410,
                                   0.204432940075298892, 0.209482141084727828};
  static constexpr double wg[4] = {0.129484966168869693, 0.279705391489276668, 0.381830050505118945,
                                   0.417959183673469388};  // Gauss nodes are x[1], x[3], x[5], x[7]
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  const double f0 = f(c);
  double sk = wk[7] * f0, sg = wg[3] * f0, sa = wk[7] * std::fabs(f0);
  for (int i = 0; i < 7; ++i) {
    const double f1 = f(c - h * x[i]), f2 = f(c + h * x[i]);
    sk += wk[i] * (f1 + f2);
    sa += wk[i] * (std::fabs(f1) + std::fabs(f2));
    if (i % 2 == 1) sg += wg[i / 2] * (f1 + f2);
  }
  return {a, b, sk * h, std::fabs((sk - sg) * h), sa * std::fabs(h)};
}
template <class F>
double integrate(const F& f, std::vector<double> breaks, double rel_tol, double* err_out = nullptr,
                 int max_segments = 20000) {
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  std::vector<Segment> heap;
  double val = 0.0, err = 0.0, absval = 0.0;
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    heap.push_back(gk15(f, breaks[i], breaks[i + 1]));
    val += heap.back().val, err += heap.back().err, absval += heap.back().absval;
  }
  std::make_heap(heap.begin(), heap.end());
  while (!heap.empty() && static_cast<int>(heap.size()) < max_segments &&
         err > std::max(rel_tol * std::fabs(val), 1e-14 * absval)) {
    std::pop_heap(heap.begin(), heap.end());
    const Segment s = heap.back();
    const double mid = 0.5 * (s.a + s.b);
    if (!(mid > s.a && mid < s.b)) break;  // interval cannot be split any more
    const Segment l = gk15(f, s.a, mid), r = gk15(f, mid, s.b);
    heap.back() = l;
    std::push_heap(heap.begin(), heap.end());
    heap.push_back(r);
    std::push_heap(heap.begin(), heap.end());
    val += l.val + r.val - s.val, err += l.err + r.err - s.err, absval += l.absval + r.absval - s.absval;
    if (heap.size() % 64 == 0) {  // periodic exact re-sum against drift of the running sums
      val = err = absval = 0.0;
      for (const Segment& t : heap) val += t.val, err += t.err, absval += t.absval;
    }
  }
  val = err = 0.0;
  for (const Segment& t : heap) val += t.val, err += t.err;
  if (err_out) *err_out = err;
  return val;
}
}  // namespace detail

// ---------------------------------------------------------------------------------------
// Axially magnetised ring magnet, recoil permeability 1, uniform M = Br/mu0 along z
// (Br signed: > 0 means magnetised towards +z). r_in = 0 gives a solid cylinder.
//
// Equivalent currents: K_b = M x n on the surface. On the outer cylinder n = +e_r, so
// K = +M e_phi; on the inner cylinder n = -e_r, K = -M e_phi; the end faces carry none.
// (mu_rec = 1, so the magnet does not disturb any other field and the rigid-body force
// is exactly that between the equivalent current sheets; the charge model gives the same.)
//
// Two sheets (radius a, z1 in [z1a,z1b], K1 A/m) and (radius b, z2 in [z2a,z2b], K2):
//   F = K1 K2 int int f(z2 - z1) dz1 dz2,  f(u) = loop_loop_force_z(a, b, u, 1, 1).
// Since f depends on u = z2 - z1 only, F = K1 K2 int f(u) w(u) du with w(u) the length of
// {z1 in [z1a,z1b] : z1 + u in [z2a,z2b]} (a trapezoid in u). f is odd, so folding onto u >= 0:
//   F = K1 K2 int_0^U f(u) [w(u) - w(-u)] du,   U = max |z2 - z1|.
// The folding cancels the odd near-singularity of f at u = 0 analytically: sheets with
// |a - b| << size that overlap in z (concentric rings) give a smooth integrand, and for a = b
// (touching rings, f ~ -1/u) the factor w(u) - w(-u) = O(u) keeps it bounded. Remaining sharp
// features (width ~|a - b| or ~gap) sit at break points, where the adaptive rule refines.
// ---------------------------------------------------------------------------------------
struct Ring {
  double r_in, r_out;  // m, 0 <= r_in < r_out
  double z_lo, z_hi;   // m, z_lo < z_hi
  double Br;           // T, signed remanence along +z
};

inline double ring_dipole_moment(const Ring& g) {  // m_z = M V (A m^2), signed
  return g.Br / kMu0 * kPi * (g.r_out * g.r_out - g.r_in * g.r_in) * (g.z_hi - g.z_lo);
}

namespace detail {
struct Sheet {
  double r, z0, z1, K;
};
inline int ring_sheets(const Ring& g, Sheet s[2]) {
  if (!(g.r_in >= 0.0 && g.r_out > g.r_in && g.z_hi > g.z_lo))
    throw std::invalid_argument("zg::analytic::Ring: need 0 <= r_in < r_out and z_lo < z_hi");
  const double M = g.Br / kMu0;
  s[0] = {g.r_out, g.z_lo, g.z_hi, M};
  if (g.r_in == 0.0) return 1;
  s[1] = {g.r_in, g.z_lo, g.z_hi, -M};
  return 2;
}
inline double sheet_sheet_force_z(const Sheet& s1, const Sheet& s2, double rel_tol, double* err) {
  auto w = [&](double u) { return std::max(0.0, std::min(s1.z1, s2.z1 - u) - std::max(s1.z0, s2.z0 - u)); };
  auto g = [&](double u) { return loop_loop_force_z(s1.r, s2.r, u, 1.0, 1.0) * (w(u) - w(-u)); };
  const double k1 = s2.z0 - s1.z0, k2 = s2.z1 - s1.z1, e1 = s2.z0 - s1.z1, e2 = s2.z1 - s1.z0;
  const double U = std::max(std::fabs(e1), std::fabs(e2));
  std::vector<double> br = {0.0, U, std::fabs(k1), std::fabs(k2), std::fabs(e1), std::fabs(e2)};
  // Scale of the peak of f near u = 0 for close radii, and of the gap for nearby sheets.
  const double dr = std::fabs(s1.r - s2.r), gap = std::min(std::fabs(e1), std::fabs(e2));
  for (double s : {dr, 3.0 * dr, 10.0 * dr, 3.0 * gap, 10.0 * gap})
    if (s > 0.0 && s < U) br.push_back(s);
  return s1.K * s2.K * integrate(g, br, rel_tol, err);
}
}  // namespace detail

// Axial force ON ring2 due to ring1 (N). Positive = ring2 pushed towards +z.
// Accuracy: each of the <= 4 sheet pairs is integrated to rel_tol (default 1e-12, verified
// against an independent magnetic-charge/Hankel computation in test_analytic_reference.cpp).
// If abs_err is given it receives the summed quadrature error estimate (N).
inline double ring_ring_force_z(const Ring& ring1, const Ring& ring2, double rel_tol = 1e-12,
                                double* abs_err = nullptr) {
  detail::Sheet s1[2], s2[2];
  const int n1 = detail::ring_sheets(ring1, s1), n2 = detail::ring_sheets(ring2, s2);
  double F = 0.0, E = 0.0;
  for (int i = 0; i < n1; ++i)
    for (int j = 0; j < n2; ++j) {
      double e = 0.0;
      F += detail::sheet_sheet_force_z(s1[i], s2[j], rel_tol, &e);
      E += e;
    }
  if (abs_err) *abs_err = E;
  return F;
}

// Ring above an infinitely permeable half-space z < 0 (requires ring.z_lo >= 0).
// Image rule for mu -> inf: the tangential H vanishes on the surface z = 0, which is met by
// mirroring every current element at (r, phi, z) to (r, phi, -z) with the SAME azimuthal
// current (a horizontal current is attracted to iron, i.e. by a parallel image). The image
// sheets are therefore K = +M on r_out and -M on r_in over z in [-z_hi, -z_lo]: the image is
// the mirrored ring with the SAME magnetisation sign (Br_image = +Br, still along +z for
// Br > 0). Cross-check with charges: the top face (+M at z_hi) images to -M at -z_hi, which is
// the bottom face of a +z-magnetised image ring. Force on the real ring = force from the image
// (its own field exerts no net force); it is always attractive (<= 0).
inline double ring_above_iron_force_z(const Ring& ring, double rel_tol = 1e-12, double* abs_err = nullptr) {
  if (ring.z_lo < 0.0) throw std::invalid_argument("ring_above_iron_force_z: ring must lie in z >= 0");
  const Ring image{ring.r_in, ring.r_out, -ring.z_hi, -ring.z_lo, ring.Br};
  return ring_ring_force_z(image, ring, rel_tol, abs_err);
}

// ---------------------------------------------------------------------------------------
// Thick solenoid: azimuthal current density J (A/m^2) in r in [a, b], z in [-L/2, L/2].
// On the axis a filament (radius r, current dI at z') gives mu0 dI r^2 / (2 (r^2 + u^2)^{3/2}),
// u = z - z'. With dI = J dr dz':
//   int r^2/(r^2+u^2)^{3/2} du = u / sqrt(r^2+u^2),   int dr / sqrt(r^2+u^2) = ln(r + sqrt(r^2+u^2)),
//   B_z(z) = (mu0 J / 2) [F(z + L/2) - F(z - L/2)],  F(u) = u ln[(b + sqrt(b^2+u^2)) / (a + sqrt(a^2+u^2))].
// F is evaluated as u log1p((b - a)(1 + (a+b)/(sa+sb)) / (a + sa)), sa,b = sqrt(a,b^2 + u^2),
// which stays accurate for |u| >> b. Long-solenoid limit: B_z(0) -> mu0 J (b - a); at an end
// of a long solenoid B_z -> half of that. a = 0 (solid coil) is allowed.
// ---------------------------------------------------------------------------------------
inline double solenoid_axis_Bz(double a, double b, double L, double J, double z) {
  auto F = [a, b](double u) {
    if (u == 0.0) return 0.0;
    const double sa = std::hypot(a, u), sb = std::hypot(b, u);
    return u * std::log1p((b - a) * (1.0 + (a + b) / (sa + sb)) / (a + sa));
  };
  return 0.5 * kMu0 * J * (F(z + 0.5 * L) - F(z - 0.5 * L));
}

}  // namespace zg::analytic
