// FEM engine, test 3: solenoids (azimuthal current regions), with and without a steel core.
//   (a) a finite thick solenoid in air, open boundary: B_z on the axis against the closed
//       form of tests/analytic (solenoid_axis_Bz), and the flux through a disk inside the
//       bore (2 pi r A, from the potential itself) against the filaments' mutual inductance;
//   (b) an infinitely long solenoid, as one period of a periodic box: the interior field is
//       uniform and equals mu0 n I = mu0 J (b - a) corrected for the return flux that the
//       condition A = 0 at r_max forces through the annulus outside the winding;
//   (c) the same with an AISI 1010 core, deep in saturation and on the steep (unsaturated)
//       part of the curve: the core flux against the B-H table, through the 1-D solution of
//       Ampere's law with the same zero-net-flux closure.
//
// Why the return-flux correction: with A = 0 on the axis and at r = r_max, the net flux
// 2 pi r_max A(r_max) through the disk r < r_max is zero, so the flux of the bore comes back
// uniformly through r in [b, r_max]. H_z(r) obeys dH_z/dr = -J exactly (Ampere, no z
// dependence), so H_z = H_in in the bore, H_in - J (r - a) in the winding and
// H_in - J (b - a) outside; H_in follows from the zero-net-flux condition, which is affine
// in H_in for a given core flux density and affine in J: for air it gives H_in directly;
// with the steel core we fix (H_in, B_core) at a row of the B-H table and solve for J.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analytic/reference_fields.hpp"
#include "fem_fixtures.hpp"
#include "solver/constants.hpp"
#include "solver/reference_element.hpp"

using namespace zg;
using zg::testing::finish;
using zg::testing::rect;

namespace {

constexpr double mm = 1e-3;
constexpr double kMu0 = analytic::kMu0;
// Points "on the axis" are taken 1e-7 m off it: at r = 0 exactly, rounding leaves r ~ 1e-19
// and A ~ 1e-20 in flux_density's A / r term (the limit 2 dA/dr is only taken for r == 0).
// The true field changes by ~ (r / L)^2 ~ 1e-11 over that offset.
constexpr double kAxis = 1e-7;

// The element of the FE space containing (r, z) and the reference coordinates there.
struct Located {
  int e = -1;
  double xi = 0, eta = 0;
};
Located locate(const solver::FeSpace& s, double r, double z) {
  Located best;
  double best_violation = 1e300;
  for (size_t e = 0; e < s.elements.size(); ++e) {
    const auto& el = s.elements[e];
    const auto& p0 = s.nodes[el[0]];
    const auto& p1 = s.nodes[el[1]];
    const auto& p2 = s.nodes[el[2]];
    const double a = p1.r - p0.r, b = p2.r - p0.r, c = p1.z - p0.z, d = p2.z - p0.z;
    const double det = a * d - b * c;
    const double xi = (d * (r - p0.r) - b * (z - p0.z)) / det;
    const double eta = (-c * (r - p0.r) + a * (z - p0.z)) / det;
    const double v = std::max({-xi, -eta, xi + eta - 1, 0.0});
    if (v < best_violation) best_violation = v, best = {static_cast<int>(e), xi, eta};
    if (v == 0) break;
  }
  return best;
}

// A (Wb/m) interpolated at (r, z).
double potential_at(const solver::MagnetostaticSystem& sys, const std::vector<double>& A, double r, double z) {
  const auto& s = sys.space();
  const Located p = locate(s, r, z);
  double N[6], dx[6], de[6];
  solver::shape_functions(s.order, p.xi, p.eta, N, dx, de);
  double a = 0;
  for (int i = 0; i < solver::nodes_per_triangle(s.order); ++i) a += N[i] * A[s.elements[p.e][i]];
  return a;
}

// (B_r, B_z) (T) at (r, z).
void flux_density_at(const solver::MagnetostaticSystem& sys, const std::vector<double>& A, double r, double z,
                     double& Br, double& Bz) {
  const Located p = locate(sys.space(), r, z);
  double rr, zz;
  sys.flux_density(p.e, A, p.xi, p.eta, Br, Bz, rr, zz);
}

model::Material air() { return zg::testing::linear_material("air", 1.0); }

model::Region coil(const std::string& name, double r0, double r1, double z0, double z1, double J) {
  model::Region g = rect(name, "", "air", r0, r1, z0, z1);
  g.current_density = J;
  return g;
}

// ---------------------------------------------------------------------------------------
// (a) Finite thick solenoid.
struct FiniteSolenoid {
  double a = 10 * mm, b = 15 * mm, L = 40 * mm, J = 1e7;  // 10 A/mm^2
};

struct FiniteOutcome {
  double bz0, bz_exact0, bz1, bz_exact1, z1, phi, phi_exact, r_phi;
  int unknowns;
};

FiniteOutcome solve_finite(const FiniteSolenoid& c, double size, double radius) {
  model::RegionsModel m;
  m.materials.push_back(air());
  // Split at z = 0, and an air region in the bore, so that the centre plane and the axis
  // carry element edges.
  m.regions.push_back(coil("coil-", c.a, c.b, -0.5 * c.L, 0, c.J));
  m.regions.push_back(coil("coil+", c.a, c.b, 0, 0.5 * c.L, c.J));
  m.regions.push_back(rect("bore-", "", "air", 0, c.a, -0.5 * c.L, 0));
  m.regions.push_back(rect("bore+", "", "air", 0, c.a, 0, 0.5 * c.L));
  m.regions.push_back(rect("beyond", "", "air", 0, c.b, 0.5 * c.L, 0.5 * c.L + 10 * mm));
  m.boundary.type = model::Boundary::Type::Open;
  m = finish(m, radius, size, size / 8);
  study::StudyOptions opt;
  opt.force_check = false;
  study::MagnetostaticStudy s(m, opt);
  s.setup();
  s.solve();
  const auto A = s.system().node_values(s.solution());
  FiniteOutcome o{};
  double br;
  flux_density_at(s.system(), A, kAxis, 0, br, o.bz0);
  o.bz_exact0 = analytic::solenoid_axis_Bz(c.a, c.b, c.L, c.J, 0);
  o.z1 = 0.6 * c.L;  // beyond the end of the winding
  flux_density_at(s.system(), A, kAxis, o.z1, br, o.bz1);
  o.bz_exact1 = analytic::solenoid_axis_Bz(c.a, c.b, c.L, c.J, o.z1);
  // Flux through the disk r < r_phi on the centre plane: Phi = 2 pi r A(r, 0), against the
  // sum over the winding's filaments of their mutual inductance with the circle r_phi
  // (elliptic integrals, adaptive quadrature to 1e-12; smooth since r_phi < a).
  o.r_phi = 0.5 * c.a;
  o.phi_exact = c.J * analytic::detail::integrate(
                          [&](double R) {
                            return analytic::detail::integrate(
                                [&](double zp) { return analytic::loop_mutual_inductance(R, o.r_phi, zp); },
                                {-0.5 * c.L, 0.0, 0.5 * c.L}, 1e-12);
                          },
                          {c.a, c.b}, 1e-12);
  o.phi = 2 * analytic::kPi * o.r_phi * potential_at(s.system(), A, o.r_phi, 0);
  o.unknowns = s.result().unknowns;
  return o;
}

// ---------------------------------------------------------------------------------------
// (b, c) One period of an infinitely long solenoid: winding r in [a, b], optional steel
// core r in [0, rc], A = 0 at r_max.
struct LongSolenoid {
  double rc = 0;  // core radius (0: none)
  double a = 12 * mm, b = 16 * mm, r_max = 40 * mm, period = 8 * mm;
  double J = 0;   // A/m^2
};

struct Range {
  double lo = 1e300, hi = -1e300;
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
  double worst(double exact) const { return std::max(std::abs(lo / exact - 1), std::abs(hi / exact - 1)); }
};

struct LongOutcome {
  double phi_core = 0;  // 2 pi r A(r) at r = rc (core), or r = a / 2 (no core) (Wb)
  Range bz_inner;       // B_z at r <= 0.7 of the bore (or core) radius
  Range bz_edge;        // B_z at 0.9 and 0.99 of it (next to the winding or the core surface)
  Range bz_outer;       // B_z in the return annulus
  double br_inner = 0;  // max |B_r| at the inner points
  int unknowns = 0, iterations = 0;
};

// Default Newton options (the core, the only body, feels no force by symmetry: see
// NewtonConvergesWhenTheOnlyForceIsZero below).
LongOutcome solve_long(const LongSolenoid& c, double size, const model::Material* steel,
                       const std::string& core_body = "core") {
  model::RegionsModel m;
  m.materials.push_back(air());
  if (steel) m.materials.push_back(*steel);
  m.regions.push_back(coil("winding", c.a, c.b, 0, c.period, c.J));
  // The return annulus gets the same element size as the rest (the far-field cap would make
  // it 4 mm): there A = c1 r + c2 / r, which P2 does not represent exactly.
  m.regions.push_back(rect("annulus", "", "air", c.b, c.r_max, 0, c.period));
  if (c.rc > 0) m.regions.push_back(rect("core", core_body, steel ? steel->name : "air", 0, c.rc, 0, c.period));
  m.boundary.type = model::Boundary::Type::Periodic;
  m.boundary.z0 = 0, m.boundary.z1 = c.period, m.boundary.r_max = c.r_max;
  m = finish(m, 0, size, size / 8);
  study::StudyOptions opt;
  opt.force_check = false;
  study::MagnetostaticStudy s(m, opt);
  s.setup();
  s.solve();
  const auto A = s.system().node_values(s.solution());
  LongOutcome o;
  const double r_flux = c.rc > 0 ? c.rc : 0.5 * c.a;
  o.phi_core = 2 * analytic::kPi * r_flux * potential_at(s.system(), A, r_flux, 0.37 * c.period);
  const double r_bore = c.rc > 0 ? c.rc : c.a;
  for (double fz : {0.0, 0.25, 0.5, 0.8, 1.0}) {
    const double z = fz * c.period;
    double br, bz;
    for (double fr : {0.0, 0.1, 0.3, 0.5, 0.7}) {
      flux_density_at(s.system(), A, std::max(fr * r_bore, kAxis), z, br, bz);
      o.bz_inner.add(bz);
      o.br_inner = std::max(o.br_inner, std::abs(br));
    }
    for (double fr : {0.9, 0.99}) {
      flux_density_at(s.system(), A, fr * r_bore, z, br, bz);
      o.bz_edge.add(bz);
    }
    for (double fr : {0.25, 0.5, 0.75}) {
      flux_density_at(s.system(), A, c.b + fr * (c.r_max - c.b), z, br, bz);
      o.bz_outer.add(bz);
    }
  }
  o.unknowns = s.result().unknowns;
  o.iterations = s.result().newton.iterations;
  return o;
}

// Net flux (Wb) through r < r_max for the bore field strength H_in and core flux density
// B_core, from H_z(r) = H_in (r < a), H_in - J (r - a) (winding), H_in - J (b - a) (r > b).
// Affine in H_in (for fixed B_core) and in J.
double net_flux(const LongSolenoid& c, double H_in, double B_core) {
  const double pi = analytic::kPi;
  // int_a^b (r - a) 2 pi r dr
  const double ramp = 2 * pi * ((c.b * c.b * c.b - c.a * c.a * c.a) / 3 - c.a * (c.b * c.b - c.a * c.a) / 2);
  double phi = B_core * pi * c.rc * c.rc;                                           // core
  phi += kMu0 * H_in * pi * (c.a * c.a - c.rc * c.rc);                              // air, core to winding
  phi += kMu0 * (H_in * pi * (c.b * c.b - c.a * c.a) - c.J * ramp);                 // winding
  phi += kMu0 * (H_in - c.J * (c.b - c.a)) * pi * (c.r_max * c.r_max - c.b * c.b);  // return annulus
  return phi;
}

}  // namespace

// (a) Finite thick solenoid a = 10, b = 15, L = 40 mm, J = 10 A/mm^2, open boundary at
// 150 mm; P2, mesh 1 mm. Measured (h = 2 / 1 / 0.5 mm): B_z(0) -1.6e-5 / -5.8e-6 / -3.0e-6,
// B_z(0.6 L) +1.5e-4 / +2.3e-4 / -1.3e-4 (a point value of a derivative 4 mm from the coil's
// corner: mesh-dependent in sign), Phi(a/2) -4.0e-6 / -2.8e-6 / -2.2e-6. Doubling the open
// boundary radius changes them by <= 1.4e-6, 1.6e-4 (mesh noise: the mesh is regenerated),
// 1.3e-6. Tolerances: 1e-4 on B_z(0),
// 1e-3 on B_z(0.6 L), 3e-5 on the flux (>= 4x the measured error; the task asked 0.1-0.3 %).
TEST(Solenoid, FiniteThickSolenoidAxisField) {
  const FiniteSolenoid c;
  const FiniteOutcome o = solve_finite(c, 1 * mm, 150 * mm);
  std::printf("finite solenoid, %d unknowns: Bz(0) %.7f T exact %.7f (%+.2e); Bz(%.0f mm) %.7f T exact %.7f (%+.2e); "
              "Phi(r = %.0f mm) %.7e Wb exact %.7e (%+.2e)\n",
              o.unknowns, o.bz0, o.bz_exact0, o.bz0 / o.bz_exact0 - 1, o.z1 / mm, o.bz1, o.bz_exact1,
              o.bz1 / o.bz_exact1 - 1, o.r_phi / mm, o.phi, o.phi_exact, o.phi / o.phi_exact - 1);
  EXPECT_NEAR(o.bz0, o.bz_exact0, 1e-4 * o.bz_exact0);
  EXPECT_NEAR(o.bz1, o.bz_exact1, 1e-3 * o.bz_exact1);
  EXPECT_NEAR(o.phi, o.phi_exact, 3e-5 * o.phi_exact);
}

// (b) Infinitely long solenoid, air core: a = 12, b = 16 mm, r_max = 40 mm, J = 10 A/mm^2.
// The bore field is uniform, B_in = mu0 H_in with H_in from the zero-net-flux closure:
// 0.044066 T, i.e. mu0 n I = mu0 J (b - a) = 0.050265 T less the return flux's share
// (12 %: A = 0 at r_max makes the net flux zero, so mu0 n I alone is not the answer here).
// In the bore the exact A = B_in r / 2 lies in the P2 space; in the winding and the return
// annulus it does not (A carries 1/r terms): that error reaches the bore as a bias of ~1e-7
// (1.6e-7 when the annulus is left to the 4 mm far-field cap) and, within one element of the
// winding, as point errors up to ~2e-5 (h = 1 mm; 1e-5 at 0.5 mm); in the annulus the point
// error of B_z is ~1.3e-4 B_in (A''' ~ c2 / r^4 is largest next to the winding; 2.5e-4 of
// the return field at h = 0.5 mm, 9e-4 at 1 mm). Asserted (h = 1 mm): B_z at r <= 0.7 a
// within 1e-6 of B_in, |B_r| <= 1e-6 B_in there, the flux at a/2 within 1e-6, and the
// return field B_in - mu0 J (b - a) (Ampere's law across the winding) within 5e-4 B_in.
TEST(Solenoid, InfinitelyLongAirCore) {
  LongSolenoid c;
  c.J = 1e7;
  const LongOutcome o = solve_long(c, 1 * mm, nullptr);
  const double H_in = -net_flux(c, 0, 0) / (net_flux(c, 1, 0) - net_flux(c, 0, 0));
  const double b_in = kMu0 * H_in, b_out = kMu0 * (H_in - c.J * (c.b - c.a));
  const double phi = b_in * analytic::kPi * 0.25 * c.a * c.a;
  std::printf("long solenoid, %d unknowns: B_in exact %.9f T (mu0 n I %.9f T); Bz(r <= 0.7 a) in [%.9f, %.9f] "
              "(worst %.1e), |Br| <= %.1e T; next to the winding [%.9f, %.9f] (worst %.1e); Phi(a/2) %+.2e; "
              "return field %.6f T exact %.6f (worst %.1e)\n",
              o.unknowns, b_in, kMu0 * c.J * (c.b - c.a), o.bz_inner.lo, o.bz_inner.hi, o.bz_inner.worst(b_in),
              o.br_inner, o.bz_edge.lo, o.bz_edge.hi, o.bz_edge.worst(b_in), o.phi_core / phi - 1, o.bz_outer.lo,
              b_out, o.bz_outer.worst(b_out));
  EXPECT_LE(o.bz_inner.worst(b_in), 1e-6);
  EXPECT_LE(o.br_inner, 1e-6 * b_in);
  EXPECT_NEAR(o.phi_core, phi, 1e-6 * phi);
  EXPECT_LE(o.bz_outer.worst(b_out) * std::abs(b_out), 5e-4 * b_in);
}

// (c) The same winding around an AISI 1010 core rc = 10 mm (air gap to a = 12 mm), r_max =
// 80 mm. The core field strength H_in is chosen at rows of the shipped table
// (data/bh/aisi1010.csv, copied here so the reference does not go through BHCurve): the
// core must then carry exactly B_table pi rc^2, and J follows from the closure (affine in
// J). Deep saturation (H = 79.6 and 158.8 kA/m, B = 2.16 and 2.27 T) and the steep,
// unsaturated part (H = 251.6 A/m, B = 0.63 T, mu_r ~ 2000). Measured flux errors +2.7e-7,
// +2.4e-7, -5.8e-7 (the annulus discretisation, as in (b); -1.6e-5 for the unsaturated core
// when the annulus is left at the 4 mm cap: there the core's high differential permeability
// passes the annulus error on). Tolerance 1e-4 (the task asked 0.2 %). B_z at r <= 0.7 rc
// within 1e-4 of the table value.
TEST(Solenoid, InfinitelyLongSteelCore) {
  const model::Material steel = zg::testing::steel_1010();
  struct Row {
    double H, B;
  };
  for (const Row row : {Row{79577.472, 2.161612}, Row{158777.930, 2.272386}, Row{251.646, 0.631899}}) {
    LongSolenoid c;
    c.rc = 10 * mm, c.r_max = 80 * mm;
    c.J = 0;
    const double f0 = net_flux(c, row.H, row.B);
    c.J = 1;
    const double f1 = net_flux(c, row.H, row.B);
    c.J = -f0 / (f1 - f0);
    const LongOutcome o = solve_long(c, 1 * mm, &steel);
    const double phi = row.B * analytic::kPi * c.rc * c.rc;
    std::printf("steel core, H = %.1f A/m, J = %.3f A/mm^2, %d unknowns, %d Newton steps: core flux %.7e Wb, table "
                "%.7e (%+.2e); Bz in the core [%.6f, %.6f] T vs %.6f\n",
                row.H, c.J * 1e-6, o.unknowns, o.iterations, o.phi_core, phi, o.phi_core / phi - 1, o.bz_inner.lo,
                o.bz_inner.hi, row.B);
    EXPECT_NEAR(o.phi_core, phi, 1e-4 * phi);
    EXPECT_LE(o.bz_inner.worst(row.B), 1e-4);
  }
}

// Two regressions of Newton's force criterion (NewtonSolver::solve), found with these models
// (both failed before commit 48fe365: the residual reached ~1e-12 in a few steps, then Newton
// kept iterating at the round-off floor, to max_iterations, and the study threw).
// 1. A nonlinear model whose regions belong to no body: the force vector is empty, and
//    `settled` required !f_prev.empty(), which then never held.
TEST(Solenoid, NewtonConvergesWithoutBodies) {
  LongSolenoid c;
  c.rc = 10 * mm, c.r_max = 80 * mm, c.J = 2e7;
  const model::Material steel = zg::testing::steel_1010();
  LongOutcome o;
  ASSERT_NO_THROW(o = solve_long(c, 2 * mm, &steel, ""));
  EXPECT_LE(o.iterations, 15);
}
// 2. A body whose force is zero (the core of an infinite solenoid, by symmetry; measured
//    fz ~ 3e-12 N unsaturated, up to 4e-9 N saturated: round-off of stresses ~ B^2 / mu0):
//    the change of round-off-level forces has to be accepted as settled. (It was compared
//    with force_tol * max(max |f|, 1e-12 N), ~1e-7 of the round-off itself, met only by
//    chance: 34 steps, 31 at the floor.) Unsaturated and deeply saturated (H = 159 kA/m).
TEST(Solenoid, NewtonConvergesWhenTheOnlyForceIsZero) {
  const model::Material steel = zg::testing::steel_1010();
  for (double J : {2.091e6, 4.7606e7}) {
    LongSolenoid c;
    c.rc = 10 * mm, c.r_max = 80 * mm, c.J = J;
    LongOutcome o;
    ASSERT_NO_THROW(o = solve_long(c, 1 * mm, &steel)) << "J = " << J;
    std::printf("J = %.3f A/mm^2: %d Newton steps\n", J * 1e-6, o.iterations);
    EXPECT_LE(o.iterations, 15) << "J = " << J;
  }
}
