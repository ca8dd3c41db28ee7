// Independent checks of tests/analytic/reference_fields.hpp (the analytic reference that the
// FEM tests compare against). Each check uses a different route from the header:
//   elliptic integrals   vs tabulated values, Gamma(1/4), power series, std::comp_ellint_*
//   filament force/field vs brute-force Biot-Savart + Lorentz sums over both loops
//   far fields           vs dipole formulas (with the first correction for the loops)
//   ring magnets         vs the magnetic-CHARGE model evaluated with a Hankel transform
//                        (Bessel J1, no elliptic integrals), symmetry and sign rules
//   thick solenoid       vs 2-D quadrature of the filament axis field, long-coil limits
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "analytic/reference_fields.hpp"

namespace {

using zg::analytic::kMu0;
using zg::analytic::kPi;
using zg::analytic::Ring;

double rel(double x, double ref) { return std::fabs(x - ref) / std::fabs(ref); }

// ---- Gauss-Legendre nodes by Newton iteration on P_n (three-term recurrence) -------------
struct GaussLegendre {
  std::vector<double> x, w;
  explicit GaussLegendre(int n) : x(n), w(n) {
    for (int i = 0; i < n; ++i) {
      double t = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = t;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
          p0 = p1, p1 = p2;
        }
        dp = n * (t * p1 - p0) / (t * t - 1.0);
        const double dt = p1 / dp;
        t -= dt;
        if (std::fabs(dt) < 1e-16) break;
      }
      x[i] = t;
      w[i] = 2.0 / ((1.0 - t * t) * dp * dp);
    }
  }
  template <class F>
  double integrate(const F& f, double a, double b) const {
    double s = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) s += w[i] * f(0.5 * (a + b) + 0.5 * (b - a) * x[i]);
    return 0.5 * (b - a) * s;
  }
};

// ---- Bessel J1: libstdc++ for small x, own Hankel asymptotic series for x >= 20 ----------
// J1(x) = sqrt(2/(pi x)) (P cos chi - Q sin chi), chi = x - 3 pi/4,
// P = sum (-1)^j a_{2j} x^{-2j}, Q = sum (-1)^j a_{2j+1} x^{-2j-1}, a_{k+1}/a_k = (4 - (2k+1)^2)/(8(k+1)).
double J1(double x) {
  if (x < 20.0) return std::cyl_bessel_j(1.0, x);
  double P = 0.0, Q = 0.0, t = 1.0;
  for (int k = 0; k < 80; ++k) {
    switch (k % 4) {
      case 0: P += t; break;
      case 1: Q += t; break;
      case 2: P -= t; break;
      default: Q -= t; break;
    }
    const double tn = t * (4.0 - (2.0 * k + 1.0) * (2.0 * k + 1.0)) / (8.0 * (k + 1.0) * x);
    if (std::fabs(tn) >= std::fabs(t) || std::fabs(tn) < 1e-18) break;
    t = tn;
  }
  const double s = std::sin(x), c = std::cos(x), h = 1.0 / std::sqrt(2.0);
  const double cchi = h * (s - c), schi = -h * (s + c);  // cos, sin of x - 3 pi/4
  return std::sqrt(2.0 / (kPi * x)) * (P * cchi - Q * schi);
}

// ---- Magnetic-charge model of two coaxial axially magnetised rings ------------------------
// Faces carry sigma = M.n: +M on the top (z_hi), -M on the bottom (z_lo). The potential of a
// uniformly charged disk (radius R, sigma) follows from 1/|x| = int_0^inf e^{-k|z|} J0(k rho) dk
// and the angular average of J0(k|rho - rho'|) = J0(k rho) J0(k rho'):
//   phi = (sigma/2) int dk e^{-k|z|} J0(k rho) R J1(k R)/k.
// H_z = -d phi/dz integrated over a coaxial disk (radius R2, sigma2) at distance d gives
//   F = mu0 pi sigma1 sigma2 sgn(d) int_0^inf e^{-k|d|} R1 J1(k R1) R2 J1(k R2) dk / k,
// and an annulus replaces R J1(kR) by r_out J1(k r_out) - r_in J1(k r_in). Coplanar disjoint
// annuli (d = 0) exert no axial force (H_z = 0 in the plane outside a charged sheet).
double charge_model_force(const Ring& r1, const Ring& r2) {
  const double M1 = r1.Br / kMu0, M2 = r2.Br / kMu0;
  struct Term {
    double d, c;
  };
  std::vector<Term> terms;
  double dmin = 1e300;
  const double z1[2] = {r1.z_hi, r1.z_lo}, z2[2] = {r2.z_hi, r2.z_lo}, s[2] = {1.0, -1.0};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      const double d = z2[j] - z1[i];
      if (d == 0.0) continue;
      terms.push_back({std::fabs(d), s[i] * s[j] * (d > 0 ? 1.0 : -1.0)});
      dmin = std::min(dmin, std::fabs(d));
    }
  auto g = [](const Ring& r, double k) {
    return r.r_out * J1(k * r.r_out) - (r.r_in > 0.0 ? r.r_in * J1(k * r.r_in) : 0.0);
  };
  auto integrand = [&](double k) {
    double e = 0.0;
    for (const Term& t : terms) e += t.c * std::exp(-k * t.d);
    return g(r1, k) * g(r2, k) / k * e;
  };
  const double rmax = std::max(r1.r_out, r2.r_out);
  const double kmax = 40.0 / dmin;  // e^{-40}: truncation far below 1e-12
  const double h = std::min(kPi / (4.0 * rmax), 2.0 / dmin);
  const int n = static_cast<int>(std::ceil(kmax / h));
  static const GaussLegendre gl(16);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += gl.integrate(integrand, i * h, (i + 1) * h);
  return kMu0 * kPi * M1 * M2 * sum;
}

// ---- Brute-force Biot-Savart + Lorentz: both loops discretised (periodic trapezoid rule) --
double biot_savart_loop_force(double a, double b, double dz, double I1, double I2, int N1, int N2) {
  std::vector<double> x1(N1), y1(N1), dx1(N1), dy1(N1);
  for (int j = 0; j < N1; ++j) {
    const double p = 2 * kPi * j / N1, dl = 2 * kPi * a / N1;
    x1[j] = a * std::cos(p), y1[j] = a * std::sin(p), dx1[j] = -dl * std::sin(p), dy1[j] = dl * std::cos(p);
  }
  double F = 0.0;
  for (int i = 0; i < N2; ++i) {
    const double p = 2 * kPi * (i + 0.37) / N2, dl = 2 * kPi * b / N2;  // offset: no shared angles
    const double x2 = b * std::cos(p), y2 = b * std::sin(p), dx2 = -dl * std::sin(p), dy2 = dl * std::cos(p);
    double Bx = 0.0, By = 0.0;
    for (int j = 0; j < N1; ++j) {
      const double Rx = x2 - x1[j], Ry = y2 - y1[j], Rz = dz;
      const double R2 = Rx * Rx + Ry * Ry + Rz * Rz, inv3 = 1.0 / (R2 * std::sqrt(R2));
      // dl1 x R with dl1 = (dx1, dy1, 0)
      Bx += dy1[j] * Rz * inv3;
      By += -dx1[j] * Rz * inv3;
    }
    F += dx2 * By - dy2 * Bx;  // (dl2 x B)_z
  }
  return kMu0 * I1 * I2 / (4 * kPi) * F;
}

void biot_savart_field(double a, double I, double r, double z, int N, double& Br, double& Bz) {
  double Bx = 0.0, Bzs = 0.0;  // field point (r, 0, z)
  for (int j = 0; j < N; ++j) {
    const double p = 2 * kPi * j / N, dl = 2 * kPi * a / N;
    const double dx = -dl * std::sin(p), dy = dl * std::cos(p);
    const double Rx = r - a * std::cos(p), Ry = -a * std::sin(p), Rz = z;
    const double R2 = Rx * Rx + Ry * Ry + Rz * Rz, inv3 = 1.0 / (R2 * std::sqrt(R2));
    Bx += dy * Rz * inv3;
    Bzs += (dx * Ry - dy * Rx) * inv3;
  }
  Br = kMu0 * I / (4 * kPi) * Bx;
  Bz = kMu0 * I / (4 * kPi) * Bzs;
}

double dipole_force(double m1, double m2, double z) { return -3.0 * kMu0 * m1 * m2 / (2.0 * kPi * std::pow(z, 4)); }

}  // namespace

// ================================ elliptic integrals =====================================
TEST(AnalyticReference, EllipticSpecialAndTabulatedValues) {
  using zg::analytic::ellipE;
  using zg::analytic::ellipK;
  EXPECT_NEAR(ellipK(0.0), kPi / 2, 1e-16);
  EXPECT_NEAR(ellipE(0.0), kPi / 2, 1e-16);
  EXPECT_DOUBLE_EQ(ellipE(1.0), 1.0);
  // k = 1/sqrt(2): K = Gamma(1/4)^2 / (4 sqrt(pi)), and Legendre with K = K' gives E = K/2 + pi/(4K).
  const double ks = std::sqrt(0.5), Kl = std::pow(std::tgamma(0.25), 2) / (4 * std::sqrt(kPi));
  EXPECT_LT(rel(ellipK(ks), Kl), 1e-15);
  EXPECT_LT(rel(ellipE(ks), Kl / 2 + kPi / (4 * Kl)), 1e-15);
  const double tab[][3] = {{0.1, 1.5747455615173559527, 1.5668619420216682912},
                           {0.5, 1.6857503548125960429, 1.4674622093394271555},
                           {0.9, 2.2805491384227702046, 1.1716970527816141412},
                           {0.99, 3.356600523361192376, 1.028475809028804001}};
  for (const auto& t : tab) {
    EXPECT_LT(rel(ellipK(t[0]), t[1]), 3e-16) << t[0];
    EXPECT_LT(rel(ellipE(t[0]), t[2]), 3e-16) << t[0];
  }
}

TEST(AnalyticReference, EllipticVsSeriesAndLibstdcxx) {
  using zg::analytic::ellipE;
  using zg::analytic::ellipK;
  // Power series K = pi/2 sum c_n^2 m^n, E = pi/2 sum c_n^2 m^n / (1 - 2n), c_n = (2n-1)!!/(2n)!!.
  for (double k : {0.05, 0.3, 0.6}) {
    double c = 1.0, mk = 1.0, K = 0.0, E = 0.0;
    for (int n = 0; n < 200; ++n) {
      K += c * c * mk, E += c * c * mk / (1.0 - 2.0 * n);
      c *= (2.0 * n + 1) / (2.0 * n + 2), mk *= k * k;
    }
    EXPECT_LT(rel(ellipK(k), kPi / 2 * K), 1e-15) << k;
    EXPECT_LT(rel(ellipE(k), kPi / 2 * E), 1e-15) << k;
  }
  // libstdc++ (Carlson R_F / R_D: an unrelated algorithm). It forms 1 - k^2 itself and so
  // loses accuracy as k -> 1 (7e-15 at k = 0.9, 3e-14 at 0.95, 1e-12 at 1 - 1e-10; checked with mpmath).
  for (double k : {1e-6, 0.2, 0.45, 0.7, 0.8, 0.9}) {
    EXPECT_LT(rel(ellipK(k), std::comp_ellint_1(k)), 2e-14) << k;
    EXPECT_LT(rel(ellipE(k), std::comp_ellint_2(k)), 2e-14) << k;
  }
  // Close to k = 1: 40-digit values (mpmath) at the exactly representable k = 1 - 2^-n.
  const double near1[][3] = {{10, 4.5074135978990422666, 1.0039123555568176367},
                             {20, 7.9711961389836741945, 1.0000071250860012987},
                             {34, 12.823222840717641212, 1.0000000007173059765}};
  for (const auto& t : near1) {
    const double k = 1.0 - std::ldexp(1.0, -static_cast<int>(t[0]));
    EXPECT_LT(rel(ellipK(k), t[1]), 5e-16) << k;
    EXPECT_LT(rel(ellipE(k), t[2]), 5e-16) << k;
  }
}

TEST(AnalyticReference, EllipticLegendreRelation) {
  for (double m : {1e-9, 0.01, 0.2, 0.5, 0.77, 0.999, 1 - 1e-9}) {
    const double mc = 1.0 - m;  // exact complementary pair (m, 1 - m) in binary
    const auto a = zg::analytic::ellipKE_m(m, mc), b = zg::analytic::ellipKE_m(mc, m);
    EXPECT_NEAR(a.E * b.K + b.E * a.K - a.K * b.K, kPi / 2, 2e-15 * a.K * b.K) << m;
  }
}

TEST(AnalyticReference, AdaptiveQuadratureSelfCheck) {
  using zg::analytic::detail::integrate;
  EXPECT_NEAR(integrate([](double x) { return std::sqrt(x); }, {0.0, 1.0}, 1e-13), 2.0 / 3.0, 1e-13);
  EXPECT_NEAR(integrate([](double x) { return std::log(x); }, {0.0, 1.0}, 1e-13), -1.0, 1e-13);
  EXPECT_NEAR(integrate([](double x) { return 1e-4 / (x * x + 1e-8); }, {-1.0, 0.5, 1.0}, 1e-13),
              2e-4 * 1e4 * std::atan(1e4), 1e-12);  // sharp peak away from any break point
}

// ==================================== filaments ==========================================
TEST(AnalyticReference, LoopLoopForceVsBiotSavart) {
  const double cfg[][3] = {{0.020, 0.015, 0.010}, {0.010, 0.010, 0.003}, {0.030, 0.010, -0.005}, {0.015, 0.025, 0.040}};
  for (const auto& c : cfg) {
    const double F = zg::analytic::loop_loop_force_z(c[0], c[1], c[2], 3.0, 2.0);
    const double Fb = biot_savart_loop_force(c[0], c[1], c[2], 3.0, 2.0, 800, 400);
    EXPECT_LT(rel(F, Fb), 1e-10) << c[0] << " " << c[1] << " " << c[2] << ": " << F << " vs " << Fb;
    EXPECT_EQ(F < 0, c[2] > 0);  // parallel currents attract
  }
  EXPECT_GT(zg::analytic::loop_loop_force_z(0.02, 0.015, 0.01, 1.0, -1.0), 0.0);  // antiparallel repel
}

TEST(AnalyticReference, LoopFieldVsBiotSavartAndForceVsInductance) {
  const double pts[][2] = {{0.0, 0.01}, {0.005, 0.002}, {0.03, -0.01}, {0.019, 0.0}, {0.05, 0.04}};
  for (const auto& p : pts) {
    double Br, Bz;
    biot_savart_field(0.02, 5.0, p[0], p[1], 2000, Br, Bz);
    const auto B = zg::analytic::loop_field(0.02, 5.0, p[0], p[1]);
    EXPECT_NEAR(B.Br, Br, 1e-10 * std::hypot(Br, Bz)) << p[0] << "," << p[1];
    EXPECT_NEAR(B.Bz, Bz, 1e-10 * std::hypot(Br, Bz)) << p[0] << "," << p[1];
  }
  // F = I1 I2 dM/dz (central difference, 4th order)
  const double a = 0.02, b = 0.012, z = 0.007, h = 1e-4;
  auto M = [&](double zz) { return zg::analytic::loop_mutual_inductance(a, b, zz); };
  const double dM = (8 * (M(z + h) - M(z - h)) - (M(z + 2 * h) - M(z - 2 * h))) / (12 * h);
  EXPECT_LT(rel(zg::analytic::loop_loop_force_z(a, b, z, 1.0, 1.0), dM), 1e-8);
}

TEST(AnalyticReference, LoopLoopFarFieldDipole) {
  // F / F_dip = 1 - (5/2)(a^2 + b^2)/z^2 + O(z^-4) (flux of the off-axis-expanded loop field).
  const double a = 0.01, b = 0.02, I1 = 2.0, I2 = 7.0;
  for (double z : {0.2, 0.5, 1.0, 3.0}) {
    const double e = (a * a + b * b) / (z * z);
    const double Fd = dipole_force(I1 * kPi * a * a, I2 * kPi * b * b, z);
    const double F = zg::analytic::loop_loop_force_z(a, b, z, I1, I2);
    EXPECT_NEAR(F / Fd, 1.0 - 2.5 * e, 10 * e * e) << z;
  }
}

// ================================== ring magnets =========================================
TEST(AnalyticReference, RingRingFarFieldDipole) {
  const Ring r1{0.010, 0.020, 0.0, 0.010, 1.39};
  double err[2];
  int i = 0;
  for (double Z : {0.5, 1.0}) {
    const Ring r2{0.005, 0.015, Z, Z + 0.008, -1.2};
    const double Fd = dipole_force(zg::analytic::ring_dipole_moment(r1), zg::analytic::ring_dipole_moment(r2), Z + 0.004 - 0.005);
    err[i++] = rel(zg::analytic::ring_ring_force_z(r1, r2), Fd);
  }
  EXPECT_LT(err[0], 1e-2);
  EXPECT_NEAR(err[1] / err[0], 0.25, 0.02);  // next multipole term decays as 1/Z^2
}

TEST(AnalyticReference, RingRingSymmetryAndSigns) {
  using zg::analytic::ring_ring_force_z;
  const Ring a{0.010, 0.020, 0.000, 0.010, 1.39}, b{0.000, 0.015, 0.0105, 0.020, 1.1};
  const double F = ring_ring_force_z(a, b);
  EXPECT_LT(F, 0.0);  // parallel magnets stacked on the axis attract
  EXPECT_LT(rel(ring_ring_force_z(b, a), -F), 1e-11);
  Ring bf = b;
  bf.Br = -b.Br;
  EXPECT_LT(rel(ring_ring_force_z(a, bf), -F), 1e-12);
  // translation invariance and mirror z -> -z (magnetisations flip: force unchanged on the other ring)
  const Ring as{a.r_in, a.r_out, a.z_lo + 0.3, a.z_hi + 0.3, a.Br}, bs{b.r_in, b.r_out, b.z_lo + 0.3, b.z_hi + 0.3, b.Br};
  EXPECT_LT(rel(ring_ring_force_z(as, bs), F), 1e-11);
  const Ring am{a.r_in, a.r_out, -a.z_hi, -a.z_lo, -a.Br}, bm{b.r_in, b.r_out, -b.z_hi, -b.z_lo, -b.Br};
  EXPECT_LT(rel(ring_ring_force_z(am, bm), -F), 1e-11);
  // equal-height concentric rings at zero offset: no axial force (exactly)
  EXPECT_EQ(ring_ring_force_z(Ring{0.021, 0.030, 0, 0.01, 1.3}, Ring{0.010, 0.020, 0, 0.01, 1.3}), 0.0);
  // convergence: default tolerance vs a much tighter one
  double e = 0.0;
  const double Ft = ring_ring_force_z(a, b, 1e-15, &e);
  EXPECT_LT(rel(F, Ft), 1e-12);
}

namespace {
struct RingCase {
  const char* name;
  Ring r1, r2;
};
const RingCase kCases[] = {
    {"stacked 2 mm, Br +-1.39", {0.010, 0.020, 0.000, 0.010, 1.39}, {0.010, 0.020, 0.012, 0.022, -1.39}},
    {"stacked 0.2 mm gap", {0.010, 0.020, 0.000, 0.010, 1.39}, {0.010, 0.020, 0.0102, 0.0202, 1.39}},
    {"stacked, different radii, 1 mm", {0.008, 0.020, 0.000, 0.012, 1.2}, {0.0, 0.014, 0.013, 0.019, 1.39}},
    {"concentric offset 3 mm", {0.021, 0.030, 0.000, 0.010, 1.39}, {0.010, 0.020, 0.003, 0.013, 1.39}},
    {"concentric 0.5 mm gap, offset 7 mm", {0.0205, 0.030, 0.000, 0.010, 1.39}, {0.010, 0.020, 0.007, 0.015, -1.2}},
    {"concentric 0.5 mm gap, offset 0, unequal heights", {0.0105, 0.025, -0.006, 0.006, 1.39}, {0.004, 0.010, -0.003, 0.006, 1.3}},
    {"cylinder in ring, partial overlap", {0.012, 0.022, 0.000, 0.010, 1.0}, {0.0, 0.0115, 0.006, 0.020, 1.39}},
    {"stacked 0.2 mm gap, radii shifted 0.5 mm", {0.010, 0.020, 0.000, 0.010, 1.39}, {0.0105, 0.0205, 0.0102, 0.0152, -1.1}},
    {"two cylinders, 0.2 mm gap", {0.0, 0.010, -0.020, 0.000, 1.39}, {0.0, 0.008, 0.0002, 0.0042, 1.39}},
};
}  // namespace

TEST(AnalyticReference, RingRingVsChargeModel) {
  for (const RingCase& c : kCases) {
    double err = 0.0;
    const double F = zg::analytic::ring_ring_force_z(c.r1, c.r2, 1e-12, &err);
    const double Fq = charge_model_force(c.r1, c.r2);
    // observed agreement: ~1e-15 (the brief asks for 1e-6)
    EXPECT_NEAR(F, Fq, 1e-11 * std::fabs(Fq)) << c.name << ": current " << F << " charge " << Fq;
    EXPECT_LT(err, 1e-10 * std::fabs(F) + 1e-12) << c.name;
  }
}

TEST(AnalyticReference, RingAboveIron) {
  using zg::analytic::ring_above_iron_force_z;
  const Ring g{0.010, 0.020, 0.001, 0.011, 1.39};
  const double F = ring_above_iron_force_z(g);
  const Ring image{g.r_in, g.r_out, -g.z_hi, -g.z_lo, g.Br};
  EXPECT_LT(F, 0.0);  // attracted to iron
  EXPECT_LT(rel(F, charge_model_force(image, g)), 1e-11);
  Ring gn = g;
  gn.Br = -g.Br;
  EXPECT_LT(rel(ring_above_iron_force_z(gn), F), 1e-12);  // ~Br^2: either polarity attracts
  // far from the iron: dipole and its (same-sign) image at distance 2 h
  const double h = 0.6;
  const Ring far{0.010, 0.020, h - 0.005, h + 0.005, 1.39};
  const double m = zg::analytic::ring_dipole_moment(far);
  EXPECT_LT(rel(ring_above_iron_force_z(far), dipole_force(m, m, 2 * h)), 2e-3);
  // touching the iron (equal-radius sheets meet): finite, and the approach follows the
  // edge law F(g) - F(0) ~ g (ln(1/g) + c) of abutting current sheets (ratio ~8, not 10).
  auto Fg = [&](double gap) { return ring_above_iron_force_z(Ring{0.010, 0.020, gap, 0.010 + gap, 1.39}); };
  const double F0 = Fg(0.0), d7 = Fg(1e-7) - F0, d8 = Fg(1e-8) - F0;
  EXPECT_TRUE(std::isfinite(F0));
  EXPECT_GT(d8, 0.0);
  EXPECT_GT(d7 / d8, 7.5);
  EXPECT_LT(d7 / d8, 9.0);
}

TEST(AnalyticReference, SampleValuesForFemComparison) {
  // Regression values (N); the charge-model test above validates the same configurations.
  using zg::analytic::ring_ring_force_z;
  const double F1 = ring_ring_force_z(kCases[0].r1, kCases[0].r2);
  const double F2 = ring_ring_force_z(kCases[3].r1, kCases[3].r2);
  const double F3 = ring_ring_force_z(kCases[1].r1, kCases[1].r2);
  const double F4 = zg::analytic::ring_above_iron_force_z(Ring{0.010, 0.020, 0.001, 0.011, 1.39});
  std::printf("  stacked r[10,20] z[0,10] / z[12,22] mm, Br +1.39/-1.39 T: F2 = %.12g N\n", F1);
  std::printf("  concentric r[21,30] / r[10,20] mm, 10 mm tall, offset 3 mm, Br 1.39/1.39: F2 = %.12g N\n", F2);
  std::printf("  stacked r[10,20] mm, 0.2 mm gap, Br 1.39/1.39: F2 = %.12g N\n", F3);
  std::printf("  ring r[10,20] z[1,11] mm above iron z<0, Br 1.39: F = %.12g N\n", F4);
  EXPECT_GT(F1, 0.0);  // opposed magnetisations repel
  EXPECT_GT(F2, 0.0);  // parallel side-by-side magnets: the raised inner ring is pushed further up
  EXPECT_LT(F3, 0.0);
}

// ================================= thick solenoid ========================================
TEST(AnalyticReference, SolenoidAxisField) {
  using zg::analytic::solenoid_axis_Bz;
  const double J = 3e6;
  // long-solenoid limits
  const double a = 0.01, b = 0.02, L = 200.0;
  EXPECT_LT(rel(solenoid_axis_Bz(a, b, L, J, 0.0), kMu0 * J * (b - a)), 1e-7);
  EXPECT_LT(rel(solenoid_axis_Bz(a, b, L, J, L / 2), 0.5 * kMu0 * J * (b - a)), 1e-4);
  EXPECT_LT(rel(solenoid_axis_Bz(a, b, L, J, -L / 2), 0.5 * kMu0 * J * (b - a)), 1e-4);
  // short coils vs 2-D Gauss-Legendre quadrature of mu0 dI r^2 / (2 (r^2 + u^2)^{3/2})
  const GaussLegendre gl(40);
  const double coils[][3] = {{0.01, 0.02, 0.03}, {0.0, 0.015, 0.01}, {0.02, 0.05, 0.004}};
  for (const auto& c : coils) {
    for (double z : {0.0, 0.3 * c[2], 0.5 * c[2], 2.0 * c[2], -0.05}) {
      if (c[0] == 0.0 && std::fabs(z) <= 0.5 * c[2]) continue;  // integrand singular on the winding
      double B = 0.0;
      const int nr = 8, nz = 8;
      for (int i = 0; i < nr; ++i)
        for (int j = 0; j < nz; ++j) {
          const double r0 = c[0] + (c[1] - c[0]) * i / nr, r1 = c[0] + (c[1] - c[0]) * (i + 1) / nr;
          const double z0 = -0.5 * c[2] + c[2] * j / nz, z1 = -0.5 * c[2] + c[2] * (j + 1) / nz;
          B += gl.integrate([&](double r) {
            return gl.integrate([&](double zp) {
              const double u = z - zp;
              return kMu0 * J * r * r / (2.0 * std::pow(r * r + u * u, 1.5));
            }, z0, z1);
          }, r0, r1);
        }
      EXPECT_LT(rel(solenoid_axis_Bz(c[0], c[1], c[2], J, z), B), 1e-12) << c[0] << " " << c[1] << " " << c[2] << " z=" << z;
    }
  }
}
