#include "gear/gear_analysis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <fmt/core.h>

#include "study/magnetostatic_study.hpp"
#include "gear/gear_equilibrium.hpp"
#include "study/sliding_study.hpp"

namespace zg::gear {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Sample counts per curve from the counts. Cogging between two toothed/poled parts with
// a and b features per common length L has period L / lcm(a, b) (the energy sees |B|^2
// and the permeance, whose harmonics are multiples of the pole and tooth counts). Three
// samples per shortest predicted period keep that harmonic inside the interpolant's
// exact band (N/2 - 1), with room for the one above.
int samples_for(int harmonic, int minimum) {
  int n = std::max(minimum, 3 * harmonic + 2);
  return (n + 3) / 4 * 4;
}

// The three-point parabola through F(x0 - d), F(x0), F(x0 + d): its vertex and value.
double parabola_peak(double fm, double f0, double fp, double x0, double d, double& x_at) {
  const double curv = fm - 2 * f0 + fp;
  if (!(std::abs(curv) > 0)) return x_at = x0, f0;
  const double t = std::clamp(0.5 * (fm - fp) / curv, -1.0, 1.0);
  x_at = x0 + t * d;
  return f0 + 0.25 * (fp - fm) * t;
}


// The worst magnet working point seen by a study, kept with where it happened.
struct DemagRecord {
  double margin = std::numeric_limits<double>::infinity();
  std::string where;
  void take(const study::SlidingStudy& s, const std::string& stage, double T_C) {
    const auto& w = s.worst_magnet_margin();
    if (w.margin < margin)
      margin = w.margin, where = fmt::format("{} with the {} stage at {:.3f} mm, {:.0f} C (H.M = {:.0f} kA/m)", w.region,
                                             stage, w.shift * 1e3, T_C, w.field * 1e-3);
  }
};

}  // namespace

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
  DemagRecord demag;

  // --- Input curve over one tooth pitch, the fast stage locked.
  const double ls = d.tooth_pitch();
  const int n_in = opt.input_steps > 0 ? opt.input_steps
                                       : samples_for(std::lcm(d.teeth, d.stator.poles) / d.teeth, 24);
  // One period of a stage's curve in n uniform positions (device forces on that stage).
  auto sample_curve = [&](study::SlidingStudy& st, int body, double period, int n, const char* what) {
    ForceCurve c;
    for (int k = 0; k < n; ++k) {
      const double x = period * k / n;
      say(fmt::format("{} curve {}/{}", what, k + 1, n));
      c.shift.push_back(x);
      c.force.push_back(per_device * st.solve_at(x)[body]);
    }
    return c;
  };
  study::SlidingStudy in(cell, so, "input");
  in.setup();
  g.input_curve = sample_curve(in, i_in, ls, n_in, "input");
  const TrigInterpolant fin(g.input_curve, ls);
  g.gearing_force_input = fin.harmonic_amplitude(1);
  g.cogging_input = fin.ripple_without(1);
  // Stall: the interpolant's peak, confirmed by solves: a parabola through three solves
  // a small step apart (its vertex error is O(step^4)), then one solve at the vertex.
  say("stall force search");
  double s_peak = 0;
  peak_abs(fin, s_peak);
  const double dstep = ls / 48;
  auto stall_near = [&](study::SlidingStudy& st, double s0, double& s_at) {
    const double fm = std::abs(st.solve_at(s0 - dstep)[i_in]), f0 = std::abs(st.solve_at(s0)[i_in]),
                 fp = std::abs(st.solve_at(s0 + dstep)[i_in]);
    return per_device * parabola_peak(fm, f0, fp, s0, dstep, s_at);
  };
  stall_near(in, s_peak, g.stall_shift);
  const std::vector<double> f_stall = in.solve_at(g.stall_shift);
  g.stall_force = per_device * std::abs(f_stall[i_in]);
  // Force ratio at stall, as a bench holding both stages measures it: the input's force
  // over the force the fast stage's lock carries, in the same configuration.
  if (std::abs(f_stall[i_fast]) > 0) g.ratio_force = std::abs(f_stall[i_in] / f_stall[i_fast]);
  const auto eq_in = stable_points(fin);
  if (!eq_in.empty()) {
    const Equilibrium e = nearest(eq_in, 0.0, ls);
    g.input_equilibrium = e.x, g.k_input = -e.slope;
  } else {
    g.notes.push_back("the input curve has no stable equilibrium");
  }
  demag.take(in, "input", d.temperature_C);

  // --- Fast curve over one fast pole-pair pitch, the input locked.
  const double lf = 2 * d.L / d.fast.poles;
  const int h_fast = 2 * std::max(std::lcm(d.fast.poles, d.teeth), std::lcm(d.fast.poles, d.stator.poles)) / d.fast.poles;
  const int nf = opt.fast_step > 0 ? std::max(16, static_cast<int>(std::ceil(lf / opt.fast_step))) : samples_for(h_fast, 24);
  study::SlidingStudy fs(cell, so, "fast");
  fs.setup();
  g.fast_curve = sample_curve(fs, i_fast, lf, nf, "fast");
  const TrigInterpolant ffast(g.fast_curve, lf);
  double x_fast_peak = 0;
  g.fast_stall_force = peak_abs(ffast, x_fast_peak);
  g.gearing_force_fast = ffast.harmonic_amplitude(1);
  g.k_a_gearing = 2 * kPi / lf * g.gearing_force_fast;
  g.cogging_fast = ffast.ripple_without(1);
  // Periods of the largest ripple harmonics.
  auto dominant_period = [](const TrigInterpolant& f) {
    int best = 0;
    for (int k = 2; k <= f.max_harmonic(); ++k)
      if (best == 0 || f.harmonic_amplitude(k) > f.harmonic_amplitude(best)) best = k;
    return best > 0 ? f.period() / best : 0.0;
  };
  g.cogging_period_input = dominant_period(fin);
  g.cogging_period_fast = dominant_period(ffast);
  const auto eq_fast = stable_points(ffast);
  if (!eq_fast.empty()) {
    const Equilibrium e = nearest(eq_fast, 0.0, lf);
    g.fast_equilibrium = e.x, g.k_a = -e.slope;
    g.working_amplitude = std::abs(g.ratio_kinematic) * opt.input_amplitude;
    g.k_a_effective = describing_stiffness(ffast, e.x, g.working_amplitude);
  } else {
    g.notes.push_back("the fast-stage curve has no stable equilibrium");
  }
  demag.take(fs, "fast", d.temperature_C);

  // --- Displacement ratio (the paper's Fig. 12): hold the input at -S and +S (the stroke),
  // find the fast stage's stable equilibrium near the kinematic prediction x*(0) + n s, and
  // take the slope. Over a stroke the fast stage's residual cogging wobble averages out.
  // The stage is released at the prediction and settles along its force (stable_root).
  const int before_displacement = in.positions();
  int displacement_positions = 0;
  if (!eq_fast.empty()) {
    // Tolerances: 1e-6 of the fast stall force, and 1e-5 of the fast stage's travel.
    const double a = opt.displacement_span > 0 ? opt.displacement_span : d.stroke > 0 ? d.stroke : 5e-3;
    g.displacement_span = a;
    const double ftol = 1e-6 * std::max(1.0, g.fast_stall_force) / per_device;
    const double xtol = 1e-5 * std::abs(g.ratio_kinematic) * a;
    say(fmt::format("fast-stage equilibria with the input at -/+ {:.2f} mm", a * 1e3));
    const FastEquilibria fe =
        fast_equilibria(in, i_fast, g.ratio_kinematic, g.fast_equilibrium, a, std::max(g.k_a, g.k_a_gearing) / per_device,
                        g.cogging_period_fast > 0 ? g.cogging_period_fast / 4 : lf / 16, ftol, xtol);
    if (fe.ok) {
      g.ratio_displacement = fe.ratio;
      g.fast_equilibrium_at_input = {fe.x_minus, fe.x_plus};
    } else {
      g.notes.push_back("displacement ratio: the fast-stage equilibrium search did not converge");
    }
  }
  displacement_positions = in.positions() - before_displacement;
  g.ratio_force_gearing = g.gearing_force_fast > 0 ? g.gearing_force_input / g.gearing_force_fast : 0;
  g.ratio_force_peaks = g.fast_stall_force > 0 ? g.stall_force / g.fast_stall_force : 0;
  if (g.k_a > 0 && g.k_input > 0) g.ratio_stiffness = std::sqrt(g.k_input / g.k_a);
  if (g.k_a_effective > 0 && g.k_input > 0) g.ratio_stiffness_effective = std::sqrt(g.k_input / g.k_a_effective);
  if (g.k_a_gearing > 0 && g.k_input > 0) g.ratio_stiffness_gearing = std::sqrt(g.k_input / g.k_a_gearing);
  if (g.k_a > 0) g.natural_frequency = std::sqrt(g.k_a / g.masses.fast) / (2 * kPi);
  if (g.k_a_effective > 0) g.natural_frequency_effective = std::sqrt(g.k_a_effective / g.masses.fast) / (2 * kPi);

  // --- Stall force over temperature: the magnets' Br(T), Hcj(T) on the same meshes (the
  // analyses stay valid), a parabola of solves around the stall shift at each temperature;
  // the fast stage at its own force peak too, for the magnets' working points.
  if (opt.temperature_sweep && opt.temperature_points >= 2) {
    for (int k = 0; k < opt.temperature_points; ++k) {
      GearDesign dt = d;
      dt.temperature_C = d.T_lo_C + (d.T_hi_C - d.T_lo_C) * k / (opt.temperature_points - 1);
      say(fmt::format("stall force at {:.0f} C", dt.temperature_C));
      const auto materials = expand_gear(dt, Scope::Cell).materials;
      in.set_materials(materials), fs.set_materials(materials);
      in.reset_magnet_margin(), fs.reset_magnet_margin();
      double s_at = 0;
      g.temperatures_C.push_back(dt.temperature_C);
      g.stall_vs_T.push_back(stall_near(in, g.stall_shift, s_at));
      fs.solve_at(x_fast_peak);
      demag.take(in, "input", dt.temperature_C), demag.take(fs, "fast", dt.temperature_C);
    }
    double mt = 0, mf = 0, stt = 0, stf = 0;
    const int n = static_cast<int>(g.temperatures_C.size());
    for (int k = 0; k < n; ++k) mt += g.temperatures_C[k] / n, mf += g.stall_vs_T[k] / n;
    for (int k = 0; k < n; ++k) {
      stt += (g.temperatures_C[k] - mt) * (g.temperatures_C[k] - mt);
      stf += (g.temperatures_C[k] - mt) * (g.stall_vs_T[k] - mf);
    }
    g.stall_slope_N_per_C = stt > 0 ? stf / stt : 0;
  } else {
    g.notes.push_back("stall force over temperature not computed (--no-temperature); demagnetisation margins at " +
                      fmt::format("{:.0f} C only", d.temperature_C));
  }
  if (std::isfinite(demag.margin)) {
    g.demag_min_margin = demag.margin;
    g.demag_ok = demag.margin >= 0;
    g.demag_worst = demag.where;
    if (!g.demag_ok) g.notes.push_back("WARNING: a magnet is driven past its knee (-Hcj): " + demag.where);
  } else {
    g.notes.push_back("demagnetisation margins not computed: no magnet material gives Hcj");
  }
  g.notes.push_back(fmt::format("positions solved: input curve {}, stall search 4, fast curve {}, displacement ratio {}, "
                                "temperatures {}", n_in, nf, displacement_positions,
                                in.positions() + fs.positions() - n_in - 4 - nf - displacement_positions));
  g.unknowns = std::max(in.unknowns(), fs.unknowns());
  g.solves = in.solves() + fs.solves();
  g.analyses = in.analyses() + fs.analyses();
  g.positions = in.positions() + fs.positions();
  g.newton_iterations = in.newton_iterations() + fs.newton_iterations();
  if (opt.device) {
    // The finite device in its open boundary, re-meshed per position (no sliding band: the
    // boundary is not periodic). Three solves around the cell's stall shift, a parabola.
    say("device: stall force (re-meshed solves)");
    const auto td = std::chrono::steady_clock::now();
    const double dd = ls / 24;
    double f[3];
    for (int k = 0; k < 3; ++k) {
      say(fmt::format("device: stall force, solve {}/3", k + 1));
      study::MagnetostaticStudy dev(expand_gear(d, Scope::Device, g.stall_shift + (k - 1) * dd, 0), so);
      dev.run();
      const auto& r = dev.result();
      f[k] = 0;
      for (const auto& b : r.bodies)
        if (b.name == "input") f[k] = std::abs(b.fz);
      g.device_unknowns = r.unknowns;
      g.device_solves += r.newton.solves;
    }
    g.device_stall_force = parabola_peak(f[0], f[1], f[2], g.stall_shift, dd, g.device_stall_shift);
    // k_in of the device: two solves at -/+ dd about the input's stable point, scaled against
    // the cell's interpolant over the same interval (which cancels the curvature error of the
    // central difference, leaving the device-to-cell ratio).
    if (g.k_input > 0) {
      double fk[2] = {0, 0};
      for (int k = 0; k < 2; ++k) {
        say(fmt::format("device: input stiffness, solve {}/2", k + 1));
        study::MagnetostaticStudy dev(expand_gear(d, Scope::Device, g.input_equilibrium + (2 * k - 1) * dd, 0), so);
        dev.run();
        for (const auto& b : dev.result().bodies)
          if (b.name == "input") fk[k] = b.fz;
        g.device_solves += dev.result().newton.solves;
      }
      const double cell_diff = fin.value(g.input_equilibrium + dd) - fin.value(g.input_equilibrium - dd);
      if (cell_diff != 0) g.device_k_input = g.k_input * (fk[1] - fk[0]) / cell_diff;
    }
    g.device_done = true;
    g.device_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - td).count();
    g.scope = "cell + device";
    g.notes.push_back(fmt::format("device stall force {:.1f} N vs cell-based {:.1f} N: the cell is {:+.2f} % off "
                                  "(end effects); device k_in {:.1f} N/mm; every other figure is the cell's",
                                  g.device_stall_force, g.stall_force,
                                  100 * (g.stall_force - g.device_stall_force) / g.device_stall_force,
                                  g.device_k_input * 1e-3));
  } else {
    g.notes.push_back(
        "cell scope: device forces are the periodic cell's times the common lengths in the device (no end effects)");
  }
  g.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return g;
}

}  // namespace zg::gear
