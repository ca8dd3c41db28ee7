#include "gear/gear_analysis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <fmt/core.h>

#include "study/sliding_study.hpp"

namespace zg::gear {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Periodic linear interpolation of a uniformly sampled curve.
double sample(const ForceCurve& c, double period, double x) {
  const int n = static_cast<int>(c.shift.size());
  const double h = period / n;
  double u = std::fmod(x - c.shift[0], period);
  if (u < 0) u += period;
  const int i = static_cast<int>(std::floor(u / h)) % n;
  const double t = u / h - std::floor(u / h);
  return (1 - t) * c.force[i] + t * c.force[(i + 1) % n];
}

// Stable equilibria (F = 0, dF/dx < 0) of a periodic curve, with the local slope there from
// a quadratic through the three points around the crossing.
struct Equilibrium {
  double x, slope;
};
std::vector<Equilibrium> stable_points(const ForceCurve& c, double period) {
  std::vector<Equilibrium> out;
  const int n = static_cast<int>(c.shift.size());
  const double h = period / n;
  for (int i = 0; i < n; ++i) {
    const double f0 = c.force[i], f1 = c.force[(i + 1) % n];
    if (!(f0 > 0 && f1 <= 0)) continue;
    const double t = f0 / (f0 - f1);
    const double fm = c.force[(i + n - 1) % n], f2 = c.force[(i + 2) % n];
    // Slope at the crossing: average of centred differences at i and i + 1, weighted.
    const double s0 = (f1 - fm) / (2 * h), s1 = (f2 - f0) / (2 * h);
    out.push_back({c.shift[0] + (i + t) * h, (1 - t) * s0 + t * s1});
  }
  return out;
}

// Amplitude of the ripple left after removing the mean and the fundamental harmonic.
double ripple_beyond_fundamental(const ForceCurve& c) {
  const int n = static_cast<int>(c.force.size());
  double a = 0, b = 0, mean = 0;
  for (int i = 0; i < n; ++i) {
    const double th = 2 * kPi * i / n;
    mean += c.force[i] / n;
    a += 2 * c.force[i] * std::cos(th) / n;
    b += 2 * c.force[i] * std::sin(th) / n;
  }
  double lo = 1e300, hi = -1e300;
  for (int i = 0; i < n; ++i) {
    const double th = 2 * kPi * i / n;
    const double r = c.force[i] - mean - a * std::cos(th) - b * std::sin(th);
    lo = std::min(lo, r), hi = std::max(hi, r);
  }
  return 0.5 * (hi - lo);
}

// Largest |F| of a unimodal peak near x_guess: golden-section search on actual solves.
double refine_peak(const std::function<double(double)>& absf, double a, double b, double& x_at, int evals) {
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = absf(c), fd = absf(d);
  for (int k = 0; k < evals; ++k) {
    if (fc > fd) {
      b = d, d = c, fd = fc, c = b - g * (b - a), fc = absf(c);
    } else {
      a = c, c = d, fc = fd, d = a + g * (b - a), fd = absf(d);
    }
  }
  x_at = fc > fd ? c : d;
  return std::max(fc, fd);
}

}  // namespace

double describing_stiffness(const ForceCurve& c, double period, double xe, double X) {
  const int m = 256;
  double s = 0;
  for (int k = 0; k < m; ++k) {
    const double t = 2 * kPi * (k + 0.5) / m;
    s += sample(c, period, xe + X * std::sin(t)) * std::sin(t);
  }
  return -(2 * kPi / m) * s / (kPi * X);
}

GearFigures analyze_gear(const GearDesign& d, const AnalysisOptions& opt,
                         const std::function<void(const std::string&)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  GearFigures g;
  g.temperature_C = d.temperature_C;
  g.masses = gear_masses(d);
  g.ratio_kinematic = kinematic_ratio(d);
  const model::RegionsModel cell = expand_gear(d, Scope::Cell);
  const double cell_len = cell.boundary.z1 - cell.boundary.z0;
  const double per_device = d.periods * d.L / cell_len;  // cell force -> device force
  const int i_in = cell.body_index("input"), i_fast = cell.body_index("fast");
  study::StudyOptions so;
  so.force_check = false;

  // Input curve over one tooth pitch, the fast stage locked.
  const double ls = d.tooth_pitch();
  study::SlidingStudy in(cell, so, "input");
  in.setup();
  for (int k = 0; k < opt.input_steps; ++k) {
    const double s = ls * k / opt.input_steps;
    say(fmt::format("input curve {}/{}", k + 1, opt.input_steps));
    g.input_curve.shift.push_back(s);
    g.input_curve.force.push_back(per_device * in.solve_at(s)[i_in]);
  }
  // Stall: the grid's largest |F|, then a golden-section search on solves around it.
  int kmax = 0;
  for (int k = 0; k < opt.input_steps; ++k)
    if (std::abs(g.input_curve.force[k]) > std::abs(g.input_curve.force[kmax])) kmax = k;
  const double h = ls / opt.input_steps;
  say("stall force search");
  g.stall_force = refine_peak([&](double s) { return per_device * std::abs(in.solve_at(s)[i_in]); },
                              g.input_curve.shift[kmax] - h, g.input_curve.shift[kmax] + h, g.stall_shift, 8);
  const auto eq_in = stable_points(g.input_curve, ls);
  if (!eq_in.empty()) {
    auto best = *std::min_element(eq_in.begin(), eq_in.end(), [](auto& a, auto& b) { return std::abs(a.x) < std::abs(b.x); });
    g.input_equilibrium = best.x;
    g.k_input = -best.slope;
  } else {
    g.notes.push_back("the input curve has no stable equilibrium");
  }
  g.cogging_input = ripple_beyond_fundamental(g.input_curve);

  // Fast curve over one fast pole-pair pitch, the input locked.
  const double lf = 2 * d.L / d.fast.poles;
  const int nf = std::max(16, static_cast<int>(std::ceil(lf / opt.fast_step)));
  study::SlidingStudy fs(cell, so, "fast");
  fs.setup();
  for (int k = 0; k < nf; ++k) {
    const double x = lf * k / nf;
    say(fmt::format("fast curve {}/{}", k + 1, nf));
    g.fast_curve.shift.push_back(x);
    g.fast_curve.force.push_back(per_device * fs.solve_at(x)[i_fast]);
  }
  for (double f : g.fast_curve.force) g.fast_stall_force = std::max(g.fast_stall_force, std::abs(f));
  const auto eq_fast = stable_points(g.fast_curve, lf);
  if (!eq_fast.empty()) {
    // The real stable point nearest the nominal (zero) position, on the periodic curve.
    auto dist = [&](double x) { return std::min(std::fmod(std::abs(x), lf), lf - std::fmod(std::abs(x), lf)); };
    auto best = *std::min_element(eq_fast.begin(), eq_fast.end(), [&](auto& a, auto& b) { return dist(a.x) < dist(b.x); });
    g.fast_equilibrium = best.x;
    g.k_a = -best.slope;
    g.working_amplitude = g.ratio_kinematic * opt.input_amplitude;
    g.k_a_effective = describing_stiffness(g.fast_curve, lf, best.x, g.working_amplitude);
  } else {
    g.notes.push_back("the fast-stage curve has no stable equilibrium");
  }
  g.cogging_fast = ripple_beyond_fundamental(g.fast_curve);
  // Displacement ratio (the paper's Fig. 12): hold the input at +-delta, find the fast
  // stage's equilibrium near the one at zero by secant iterations on solves, n = dx*/ds.
  if (!eq_fast.empty()) {
    const double delta = opt.input_amplitude;
    double xs[2];
    bool ok = true;
    for (int side = 0; side < 2 && ok; ++side) {
      const double s_in = side == 0 ? -delta : delta;
      say(fmt::format("fast equilibrium with the input at {:+.2f} mm", s_in * 1e3));
      auto F = [&](double x) { return in.solve_at(std::map<std::string, double>{{"input", s_in}, {"fast", x}})[i_fast]; };
      // Bracket a stable crossing (F > 0 below, F <= 0 above) nearest the kinematic
      // prediction, stepping outwards; then the Illinois variant of regula falsi.
      const double xp = g.fast_equilibrium + g.ratio_kinematic * s_in, step = 0.5e-3;
      double a = 0, b = 0, fa = 0, fb = 0;
      bool found = false;
      for (int k = 0; k < 24 && !found; ++k) {
        for (int dir : {1, -1}) {
          const double lo = xp + dir * k * step - (dir < 0 ? step : 0), hi = lo + step;
          const double flo = F(lo), fhi = F(hi);
          if (flo > 0 && fhi <= 0) {
            a = lo, b = hi, fa = flo, fb = fhi, found = true;
            break;
          }
        }
      }
      double x1 = 0.5 * (a + b);
      if (found) {
        int side_kept = 0;
        for (int it = 0; it < 40 && b - a > 1e-7; ++it) {
          x1 = (a * fb - b * fa) / (fb - fa);
          const double f1 = F(x1);
          if (f1 > 0) {
            a = x1, fa = f1;
            if (side_kept == -1) fb *= 0.5;
            side_kept = -1;
          } else {
            b = x1, fb = f1;
            if (side_kept == 1) fa *= 0.5;
            side_kept = 1;
          }
          if (std::abs(f1) < 1e-9 * std::max(1.0, g.fast_stall_force)) break;
        }
      }
      ok = found;
      xs[side] = x1;
    }
    if (ok) {
      g.ratio_displacement = (xs[1] - xs[0]) / (2 * delta);
      g.fast_equilibrium_at_input = {xs[0], xs[1]};
    } else {
      g.notes.push_back("displacement ratio: the fast-stage equilibrium search did not converge");
    }
  }
  g.ratio_force = g.fast_stall_force > 0 ? g.stall_force / g.fast_stall_force : 0;
  if (g.k_a > 0 && g.k_input > 0) g.ratio_stiffness = std::sqrt(g.k_input / g.k_a);
  if (g.k_a_effective > 0 && g.k_input > 0) g.ratio_stiffness_effective = std::sqrt(g.k_input / g.k_a_effective);
  if (g.k_a > 0) g.natural_frequency = std::sqrt(g.k_a / g.masses.fast) / (2 * kPi);
  if (g.k_a_effective > 0) g.natural_frequency_effective = std::sqrt(g.k_a_effective / g.masses.fast) / (2 * kPi);
  g.unknowns = std::max(in.unknowns(), fs.unknowns());
  g.solves = in.solves() + fs.solves();
  g.analyses = in.analyses() + fs.analyses();
  g.positions = opt.input_steps + 8 + nf;

  // Stall force over temperature: Br(T) in the magnets, the same search at each temperature.
  if (opt.temperature_sweep && opt.temperature_points >= 2) {
    for (int k = 0; k < opt.temperature_points; ++k) {
      GearDesign dt = d;
      dt.temperature_C = d.T_lo_C + (d.T_hi_C - d.T_lo_C) * k / (opt.temperature_points - 1);
      say(fmt::format("stall force at {:.0f} C", dt.temperature_C));
      study::SlidingStudy st(expand_gear(dt, Scope::Cell), so, "input");
      st.setup();
      double xs;
      const double f = refine_peak([&](double s) { return per_device * std::abs(st.solve_at(s)[i_in]); },
                                   g.stall_shift - h, g.stall_shift + h, xs, 6);
      g.temperatures_C.push_back(dt.temperature_C);
      g.stall_vs_T.push_back(f);
      g.solves += st.solves();
    }
    // Least-squares slope.
    double mt = 0, mf = 0, stt = 0, stf = 0;
    const int n = static_cast<int>(g.temperatures_C.size());
    for (int k = 0; k < n; ++k) mt += g.temperatures_C[k] / n, mf += g.stall_vs_T[k] / n;
    for (int k = 0; k < n; ++k) {
      stt += (g.temperatures_C[k] - mt) * (g.temperatures_C[k] - mt);
      stf += (g.temperatures_C[k] - mt) * (g.stall_vs_T[k] - mf);
    }
    g.stall_slope_N_per_C = stt > 0 ? stf / stt : 0;
  }
  g.notes.push_back("demagnetisation margins not computed yet");
  g.notes.push_back("cell scope: device forces are the periodic cell's times the common lengths in the device (no end effects)");
  g.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return g;
}

}  // namespace zg::gear
