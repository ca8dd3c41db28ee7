// Motion without re-meshing: a periodic magnet array and a ring of steel teeth sliding past
// it through a band in the 1 mm air gap (study/sliding_study.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "fem_fixtures.hpp"
#include "study/sliding_study.hpp"

using namespace zg;

namespace {
constexpr double mm = 1e-3;

// One 20 mm period: magnets +z / -z at r 10..20 mm (body "stator"); two steel teeth at
// r 21..25 mm (body "teeth"), 1 mm air gap (fem_fixtures.hpp).
model::RegionsModel cell(double h) { return zg::testing::sliding_teeth_cell(h); }

study::StudyOptions fast() {
  study::StudyOptions o;
  o.force_check = false;
  return o;
}

// The cell with nonlinear AISI 1010 teeth, and the gear analysis's Newton: Krylov steps to the
// analysis's tolerances.
model::RegionsModel nonlinear_cell() {
  model::RegionsModel m = cell(0.5 * mm);
  m.materials[1] = zg::testing::steel_1010("iron");
  return m;
}
study::StudyOptions krylov_newton() {
  study::StudyOptions o = fast();
  o.newton.residual_tol = 1e-4, o.newton.force_tol = 1e-5, o.newton.krylov = true;
  return o;
}

double teeth_force_remeshed(double h, double shift) {
  study::MagnetostaticStudy s(study::shifted_model(cell(h), "teeth", shift), fast());
  s.run();
  return s.result().bodies[1].fz;
}

// Least-squares polynomial of `degree` in the sample index (normal equations, Gaussian
// elimination): the largest deviation of f from it, and its coefficients in c (c[0] + c[1] k + ...).
double deviation_from_polynomial(const std::vector<double>& f, int degree, std::vector<double>& c) {
  const int n = static_cast<int>(f.size()), m = degree + 1;
  std::vector<std::vector<double>> A(m, std::vector<double>(m + 1, 0.0));
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < m; ++j) A[i][j] += std::pow(k, i + j);
      A[i][m] += std::pow(k, i) * f[k];
    }
  for (int i = 0; i < m; ++i)
    for (int r = i + 1; r < m; ++r) {
      const double q = A[r][i] / A[i][i];
      for (int j = i; j <= m; ++j) A[r][j] -= q * A[i][j];
    }
  c.assign(m, 0.0);
  for (int i = m - 1; i >= 0; --i) {
    double v = A[i][m];
    for (int j = i + 1; j < m; ++j) v -= A[i][j] * c[j];
    c[i] = v / A[i][i];
  }
  double dev = 0;
  for (int k = 0; k < n; ++k) {
    double p = 0;
    for (int i = m - 1; i >= 0; --i) p = p * k + c[i];
    dev = std::max(dev, std::abs(f[k] - p));
  }
  return dev;
}
}  // namespace

// The sliding-band force against independent re-meshed solves of the shifted model.
TEST(Sliding, MatchesRemeshedSolves) {
  for (double h : {0.5 * mm, 0.25 * mm}) {
    study::SlidingStudy s(cell(h), fast(), "teeth");
    s.setup();
    double worst = 0, amp = 0;
    for (double shift : {0.0, 0.7 * mm, 1.3 * mm, 1.5 * mm, -1.0 * mm, -2.2 * mm}) {
      const double fs = s.solve_at(shift)[1], fr = teeth_force_remeshed(h, shift);
      std::printf("h %.2f mm, shift %+.2f mm: sliding %+.5f N, re-meshed %+.5f N\n", h / mm, shift / mm, fs, fr);
      worst = std::max(worst, std::abs(fs - fr));
      amp = std::max(amp, std::abs(fr));
    }
    std::printf("  largest difference %.2e of the largest force\n", worst / amp);
    // Both are discretisations at the same nominal size (re-meshed solves carry their own
    // mesh noise): measured 8.8e-3 at 0.5 mm, 2.9e-3 at 0.25 mm. Asserted where they have
    // converged: within 0.5 % of the force amplitude.
    if (h < 0.3 * mm) {
      EXPECT_LT(worst, 5e-3 * amp) << "h = " << h;
    }
  }
}

// A full period later the sliding mesh is the same mesh: the force repeats exactly. Half a
// period later the teeth face the opposite magnets: by symmetry the same force again.
TEST(Sliding, PeriodicInTheShift) {
  study::SlidingStudy s(cell(0.5 * mm), fast(), "teeth");
  s.setup();
  const double f0 = s.solve_at(0.8 * mm)[1], fh = s.solve_at(10.8 * mm)[1], fp = s.solve_at(20.8 * mm)[1];
  std::printf("F(0.8 mm) %+.8f N, F(10.8 mm) %+.8f N, F(20.8 mm) %+.8f N\n", f0, fh, fp);
  EXPECT_NEAR(fp, f0, 1e-8 * std::abs(f0));
  EXPECT_NEAR(fh, f0, 1e-3 * std::abs(f0));
}

// No re-meshing noise: 11 positions 0.01 mm apart change the force smoothly (deviation
// from a quadratic fit below 1e-4 of the force amplitude), and a mesh twice as fine gives
// the same curve within 0.5 % of the amplitude.
TEST(Sliding, NoRemeshNoiseAndConverges) {
  std::vector<std::vector<double>> curves;
  double amp = 0;
  for (double h : {0.5 * mm, 0.25 * mm}) {
    study::SlidingStudy s(cell(h), fast(), "teeth");
    s.setup();
    if (amp == 0)
      for (double z = 0; z < 10 * mm; z += 0.5 * mm) amp = std::max(amp, std::abs(s.solve_at(z)[1]));
    std::vector<double> f;
    for (int k = 0; k <= 10; ++k) f.push_back(s.solve_at(2.5 * mm + 0.01 * mm * k)[1]);
    std::vector<double> c;
    const double dev = deviation_from_polynomial(f, 2, c);
    std::printf("h %.2f mm: amplitude %.4f N, slope %.3f N/mm, deviation from smooth %.2e N = %.2e of amplitude, "
                "%d analyses for %d positions, %d unknowns\n",
                h / mm, amp, c[1] / 0.01, dev, dev / amp, s.analyses(), 20 + 11, s.unknowns());
    EXPECT_LT(dev, 1e-4 * amp) << "h = " << h;
    curves.push_back(f);
  }
  double diff = 0;
  for (int k = 0; k <= 10; ++k) diff = std::max(diff, std::abs(curves[0][k] - curves[1][k]));
  std::printf("0.5 mm vs 0.25 mm mesh: largest difference %.2e of the amplitude\n", diff / amp);
  EXPECT_LT(diff, 5e-3 * amp);
}

// New materials on the same meshes (what a temperature sweep does): with linear media and
// the magnets the only source, the field scales with Br and the force with Br^2, exactly.
// (The study keeps its strips' linear element terms between positions: new materials must
// replace them, or the force would not change.)
TEST(Sliding, NewMaterialsScaleTheForceWithBrSquared) {
  const model::RegionsModel m = cell(0.5 * mm);
  study::SlidingStudy s(m, fast(), "teeth");
  s.setup();
  const double f1 = s.solve_at(1.3 * mm)[1];
  std::vector<model::Material> mats = m.materials;
  for (auto& mat : mats)
    if (mat.type == model::Material::Type::Magnet) mat.Br *= 0.9;
  s.set_materials(mats);
  const double f2 = s.solve_at(1.3 * mm)[1];
  std::printf("F(Br) %+.8f N, F(0.9 Br) %+.8f N, ratio %.8f (0.81 expected)\n", f1, f2, f2 / f1);
  EXPECT_NEAR(f2 / f1, 0.81, 1e-7);
}

// A jump back to a position solved before starts from that position's solution (kept with the
// last 64 solved), not from the last one's: the cell above with nonlinear AISI 1010 teeth,
// swept 0..8 mm in 2 mm steps, then at 8 mm again and back at 2 mm. The start there is the
// converged solution with its band (the same connectivity: measured first residuals 8.6e-8
// and 4.0e-6, where the band's unknowns started from their edges' means gave 0.31 and 0.68),
// so a single Newton step, the one that confirms the forces have settled, ends the solve; and
// the force is the first visit's to the forces' tolerance (1e-5 of the largest).
TEST(Sliding, AJumpBackStartsFromTheNearestSolvedPosition) {
  model::RegionsModel m = nonlinear_cell();
  const study::StudyOptions o = krylov_newton();
  study::SlidingStudy s(m, o, "teeth");
  s.setup();
  double f2 = 0, fmax = 0;
  for (double x : {0.0, 2.0, 4.0, 6.0, 8.0}) {
    const double f = s.solve_at(x * mm)[1];
    if (x == 2.0) f2 = f;
    fmax = std::max(fmax, std::abs(f));
  }
  s.solve_at(8.0 * mm);
  std::printf("again at 8 mm: first residual %.2e\n", s.last_report().residual_history.front());
  EXPECT_LT(s.last_report().residual_history.front(), o.newton.residual_tol);
  const double back = s.solve_at(2.0 * mm)[1];
  const solver::NewtonReport& r = s.last_report();
  std::printf("back at 2 mm: first residual %.2e, %d steps, %d factorisations; force %+.6f N (first visit %+.6f N)\n",
              r.residual_history.front(), r.iterations, r.factorizations, back, f2);
  EXPECT_LT(r.residual_history.front(), o.newton.residual_tol);
  EXPECT_LE(r.iterations, 1);
  EXPECT_NEAR(back, f2, o.newton.force_tol * fmax);
}

// The same place at another temperature (the magnets' Br 5 % lower) on the nonlinear cell:
// the band has the same connectivity, and the factorisation kept from the first solve there
// differs from the new Jacobians only by the steel's changed working points, so conjugate
// gradients on it take every Newton step: no factorisation at all. The force is a fresh
// study's (new materials, its own factorisations) to the two solves' force tolerances.
TEST(Sliding, AnotherTemperatureAtTheSamePlaceTakesNoFactorisation) {
  model::RegionsModel m = nonlinear_cell();
  const study::StudyOptions o = krylov_newton();
  study::SlidingStudy s(m, o, "teeth");
  s.setup();
  s.solve_at(1.3 * mm);
  std::vector<model::Material> mats = m.materials;
  for (auto& mat : mats)
    if (mat.type == model::Material::Type::Magnet) mat.Br *= 0.95;
  s.set_materials(mats);
  const double f = s.solve_at(1.3 * mm)[1];
  const solver::NewtonReport& r = s.last_report();
  m.materials = mats;
  study::SlidingStudy fresh(m, o, "teeth");
  fresh.setup();
  const double f_fresh = fresh.solve_at(1.3 * mm)[1];
  std::printf("at 0.95 Br: %d steps, %d on the kept factorisation, %d factorisations; force %+.7f N, fresh %+.7f N "
              "(%d factorisations)\n",
              r.iterations, r.krylov_on_held, r.factorizations, f, f_fresh, fresh.last_report().factorizations);
  EXPECT_EQ(r.factorizations, 0);
  EXPECT_GE(r.krylov_on_held, 1);
  EXPECT_NEAR(f, f_fresh, 2 * o.newton.force_tol * std::abs(f_fresh));
}

// With uniform band lines the band's nodes lie on a lattice (period / 2^k), and between two
// re-zips the band adds a sawtooth to the force: a drift, then a jump where nodes pass each other. Forces a lattice spacing S apart carry the same band error, so their
// difference is smooth where the force itself is not: 19 shifts S/6 apart over three lattice
// cells, the force's deviation from a smooth (quartic) fit (its jumps) against that of
// F(x + S) - F(x).
TEST(Sliding, ForcesABandLatticeApartCarryTheSameBandError) {
  study::SlidingStudy s(cell(0.5 * mm), fast(), "teeth");
  s.set_uniform_band_lines(true);
  s.setup();
  const double S = s.band_lattice(), period = 20 * mm;
  const double N = period / S;
  std::printf("band lattice %.6f mm = period / %.3f\n", S / mm, N);
  ASSERT_GT(S, 0);
  EXPECT_NEAR(N, std::round(N), 1e-6);
  std::vector<double> f, d;
  for (int j = 0; j <= 18; ++j) {
    const double x = 2.5 * mm + j * S / 6;
    const double fx = s.solve_at(x)[1];
    f.push_back(fx);
    d.push_back(s.solve_at(x + S)[1] - fx);
  }
  std::vector<double> cf, cd;
  const double dev_f = deviation_from_polynomial(f, 4, cf), dev_d = deviation_from_polynomial(d, 4, cd);
  std::printf("force: deviation from smooth %.3e N; F(x + S) - F(x): %.3e N\n", dev_f, dev_d);
  // Not to zero: the band's error at a re-zip depends on the field there, which a shift of S
  // moves by the phase 2 pi S / lambda of the force's period (10 mm, two teeth per 20 mm):
  // the jumps of F(x + S) - F(x) are that fraction of F's (measured 0.100 at 2 pi S / lambda
  // = 0.098). Asserted within twice that fraction.
  const double lambda = 10 * mm, fraction = 2 * M_PI * S / lambda;
  std::printf("ratio %.3f, the field's phase over S %.3f\n", dev_d / dev_f, fraction);
  EXPECT_LT(dev_d, 2 * fraction * dev_f);
}

// The analyses a study keeps for revisits (one factorisation per band connectivity) stay
// within its byte budget: with a budget below one factorisation it keeps the newest alone,
// re-analyses where it returns, and its forces are the unbudgeted study's to the Newton
// force tolerance of each (the budget changes what is reused, not what is solved).
TEST(Sliding, KeptAnalysesStayWithinTheirByteBudget) {
  const model::RegionsModel m = nonlinear_cell();
  const study::StudyOptions o = krylov_newton();
  study::SlidingStudy all(m, o, "teeth"), one(m, o, "teeth");
  one.set_kept_bytes_budget(1);
  all.setup(), one.setup();
  double fmax = 0, worst = 0;
  for (double x : {0.0, 2.0, 4.0, 6.0, 8.0, 2.0, 4.0}) {
    const double fa = all.solve_at(x * mm)[1], fo = one.solve_at(x * mm)[1];
    fmax = std::max(fmax, std::abs(fa));
    worst = std::max(worst, std::abs(fa - fo));
  }
  std::printf("kept: %zu analyses, %zu bytes (unbudgeted) against %zu, %zu bytes; analyses %d against %d; "
              "largest force difference %.2e N of %.3f N\n",
              all.kept_analyses(), all.kept_factor_bytes(), one.kept_analyses(), one.kept_factor_bytes(),
              all.analyses(), one.analyses(), worst, fmax);
  EXPECT_EQ(one.kept_analyses(), 1u);
  EXPECT_GT(all.kept_analyses(), 1u);
  EXPECT_LE(one.kept_factor_bytes() * 2, all.kept_factor_bytes());
  EXPECT_GT(one.analyses(), all.analyses());  // the returns to 2 and 4 mm analyse again
  EXPECT_LE(worst, 2 * o.newton.force_tol * fmax);
}
