// The gear analysis's fast-stage steps at the working amplitude: k_a effective (the describing
// function's quadrature, as a control variate on the fast curve's mesh), the working amplitude,
// and k_a against amplitude.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "gear/gear_analysis_impl.hpp"

namespace zg::gear::detail {

// k_a effective, the describing function's quadrature over the working stroke. Where the
// fast curve has a mesh of its own, as a control variate: the quadrature of the force on the
// curve's mesh (study C: cheap, its points doubled there until half the tolerance holds;
// effective_stiffness_on_curve_mesh) plus that of the difference between the cell's mesh and
// it, which is small (the prototype 0.05 of 44.3 N/mm, n4 -0.06 of 44.8, n9 0.01 of 19.4) and
// so needs fewer points for the same error: half of them, from the direct solves studies A and
// B made (their halves), doubled (each round's new points on A and B at once) while its
// change, against the whole figure, exceeds a quarter of the tolerance (at half of it n9's 16-point correction, changing by
// 9.3e-4 from 8 points, passed with an error of ~1.1e-3). Measured (bench_analyze, the whole
// 64-point quadrature on the cell's mesh as the reference; nineteenth pass of the README):
// the difference's 32-point rule within 1.2e-4 of it on every shipped design but n9 (2.7e-4:
// it doubles).
void GearAnalysis::fast_effective_stiffness() {
  if (!(g_.working_amplitude > 0)) return;
  say(fmt::format("fast-stage effective stiffness at {:.2f} mm", g_.working_amplitude * 1e3));
  const ForceAt on_b = quadrature_sweep(fb_);
  const auto on_cell_mesh = [&](double x) {
    // A force study A has already solved (its nearer half of the first round, run).
    const double xs = odd_ && x < 0 ? -x : x;
    if (const auto it = fa_.memo.find(xs); it != fa_.memo.end()) return x < 0 && odd_ ? -it->second : it->second;
    return on_b(x);
  };
  const double tol = opt_.curve_tolerance;
  // A doubling's new points are solved first on studies A and B at once (nearer and farther
  // halves, as the first round), so that it is not one thread's sweep; the quadrature then
  // reads them (gear-n9 with its fast stage on coarse: the 64 -> 128 round 3.1 s on B alone).
  const auto presolve_doubling = [&](int M) {
    std::vector<double> xs;
    for (double x : describing_points_by_distance(M))
      if (!fa_.memo.count(x) && !fb_.memo.count(x)) xs.push_back(x);
    const int a0 = fa_.st->positions(), b0 = fb_.st->positions();
    in_parallel([&] { presolve_describing_points(fa_, xs, 0, xs.size() / 2); },
                [&] { presolve_describing_points(fb_, xs, xs.size() / 2, xs.size()); });
    count_fast_stiffness_positions(fa_.st->positions() - a0 + fb_.st->positions() - b0);
  };
  if (!fast_curve_apart_) {
    int M = describing_points_first_round();
    DescribingStiffness ds;
    for (int round = 0;; ++round) {
      // One rule at M, its change against its M/2 subset: the doubling's own test.
      ds = describing_stiffness_by_solves(on_cell_mesh, g_.fast_equilibrium, g_.working_amplitude, M, tol, 0);
      if (ds.converged || round == opt_.max_doublings) break;
      M *= 2;
      presolve_doubling(M);
    }
    g_.k_a_effective = ds.k;
    g_.k_a_effective_change = ds.change;
    g_.describing_points = ds.points;
    return;
  }
  const DescribingStiffness& dc = k_eff_curve_mesh_;
  // The difference's points lie on the curve mesh's quadrature (its M divides dc's points),
  // so the curve mesh's forces there are already solved (fc_'s memo).
  const auto difference = [&](double x) { return on_cell_mesh(x) - fast_force(fc_, x); };
  int M = describing_points_cell_round();
  DescribingStiffness dd;
  for (int round = 0;; ++round) {
    dd = describing_stiffness_by_solves(difference, g_.fast_equilibrium, g_.working_amplitude, M, tol / 4, 0,
                                        std::abs(dc.k));
    if (dd.converged || round == opt_.max_doublings) break;
    M *= 2;
    presolve_doubling(M);
  }
  g_.k_a_effective = dc.k + dd.k;
  // The two measured changes in N/m, summed, as a fraction of the figure.
  const double change = dc.change * std::abs(dc.k) + dd.change * std::max(std::abs(dd.k), std::abs(dc.k));
  g_.k_a_effective_change = g_.k_a_effective != 0 ? change / std::abs(g_.k_a_effective) : change;
  g_.describing_points = dc.points;
  g_.describing_correction_points = dd.points;
}

// Study C: the describing function of the force on the fast curve's mesh, doubled until its
// change is within half the tolerance (the difference's quadrature has the other half).
void GearAnalysis::effective_stiffness_on_curve_mesh() {
  k_eff_curve_mesh_ =
      describing_stiffness_by_solves(quadrature_sweep(fc_), g_.fast_equilibrium, g_.working_amplitude,
                                     describing_points_first_round(), opt_.curve_tolerance / 2, opt_.max_doublings);
}

// One study's forces along the quadrature's rounds: each round starts a sweep at the stroke's
// far end, a jump (its start from the curve's samples), and then follows it.
ForceAt GearAnalysis::quadrature_sweep(FastSide& side) {
  auto last = std::make_shared<double>(std::numeric_limits<double>::infinity());
  return [this, &side, last](double x) {
    const double f = std::abs(x - *last) > g_.working_amplitude / 2 ? fast_force_jump(side, x) : fast_force(side, x);
    *last = x;
    return f;
  };
}

int GearAnalysis::describing_points_first_round() const {
  // Start where the curve's resolved harmonics (up to nf / 2) are integrated exactly.
  const double phase = 2 * kPi * (nf_ / 2) / lf_ * g_.working_amplitude;
  // At least 64: one ascending sweep at ~X/10 steps whose 32-point subset already tells
  // whether it has converged (two rounds of 16 would cost more, each a coarser sweep).
  return opt_.describing_points > 0 ? 4 * ((opt_.describing_points + 3) / 4)
                                    : std::max(64, 4 * static_cast<int>(std::ceil((2 * phase + 8) / 4)));
}

int GearAnalysis::describing_points_cell_round() const {
  // The control variate's difference: half the points (at least 8) that study C's quadrature
  // ended with, on the same grid. Where C doubled, its force carries a ripple its first round
  // missed, and so does the difference (smaller, the same phases): gear-n9, C 64 -> 128 points,
  // the difference then doubled 32 -> 64 in a round of its own after the other steps (8
  // positions on the cell's mesh, 3.1 s of thread time); it starts at 64, inside the graph.
  const int m = fast_curve_apart_ && k_eff_curve_mesh_.points > 0 ? k_eff_curve_mesh_.points : describing_points_first_round();
  return fast_curve_apart_ ? std::max(8, m / 2 - (m / 2) % 4) : m;
}

// A round's M points on the cell's mesh as they are solved (on a mirror-symmetric cell a
// negative shift as its mirror image, fast_force: the same position when the stable point is
// at 0, another one otherwise), nearest the stable point first: study A solves the nearer
// half, study B the rest (run); fast_effective_stiffness then reads their forces.
std::vector<double> GearAnalysis::describing_points_by_distance(int M) const {
  std::vector<double> xs;
  for (int j = -M / 4; j <= M / 4; ++j) {
    if (j == 0) continue;
    const double x = g_.fast_equilibrium + g_.working_amplitude * std::sin(2 * kPi * j / M);
    const double solved = odd_ && x < 0 ? -x : x;
    if (std::find(xs.begin(), xs.end(), solved) == xs.end()) xs.push_back(solved);
  }
  std::sort(xs.begin(), xs.end(), [&](double a, double b) {
    return std::abs(a - g_.fast_equilibrium) < std::abs(b - g_.fast_equilibrium);
  });
  return xs;
}

// Points [first, last) of xs as an ascending sweep on one study (its first a jump).
void GearAnalysis::presolve_describing_points(FastSide& side, const std::vector<double>& xs, size_t first, size_t last) {
  last = std::min(last, xs.size());
  if (first >= last) return;
  std::vector<double> sweep(xs.begin() + first, xs.begin() + last);
  std::sort(sweep.begin(), sweep.end());
  for (size_t i = 0; i < sweep.size(); ++i) {
    // Study C's solution at the same position, where it solved one (its quadrature's points
    // include these), carried onto this mesh: a nearer start than the curve's samples or the
    // sweep's last point.
    if (const auto c = fc_.solutions.find(sweep[i]); &side != &fc_ && c != fc_.solutions.end() && !side.memo.count(sweep[i])) {
      side.st->set_warm_start(fc_.st->field_at(c->second, side.st->common_places()));
      fast_force(side, sweep[i]);
      continue;
    }
    i == 0 ? fast_force_jump(side, sweep[i]) : fast_force(side, sweep[i]);
  }
}

// The fast stage's working amplitude and, once, a note saying where it comes from.
double GearAnalysis::working_amplitude() {
  const double n = std::abs(g_.ratio_kinematic);
  if (opt_.input_amplitude > 0) {
    note(fmt::format("working amplitude {:.2f} mm = n x {:.2f} mm of input amplitude (given to the analysis)",
                     n * opt_.input_amplitude * 1e3, opt_.input_amplitude * 1e3));
    return n * opt_.input_amplitude;
  }
  if (d_.operating_fast_amplitude > 0) {
    note(fmt::format("working amplitude {:.2f} mm: the design's operating case ({})", d_.operating_fast_amplitude * 1e3,
                     d_.operating_source));
    return d_.operating_fast_amplitude;
  }
  if (d_.operating_input_amplitude > 0) {
    note(fmt::format("working amplitude {:.2f} mm = n x {:.2f} mm of input: the design's operating case ({})",
                     n * d_.operating_input_amplitude * 1e3, d_.operating_input_amplitude * 1e3, d_.operating_source));
    return n * d_.operating_input_amplitude;
  }
  note(fmt::format("working amplitude {:.2f} mm = n x 1 mm of input: a default, the design states no operating_case",
                   n));
  return n * 1e-3;
}

// --- k_a effective against amplitude: a grid of direct solves from the stable point to the
// slip amplitude (the fast stall's shift; on a mirror-symmetric cell one side only), its
// describing functions for 0.1 mm up to there (log-spaced, the working amplitude and the
// tests' amplitudes included), checked at the working amplitude against the quadrature.
void GearAnalysis::amplitude_figures() {
  const double h = h_fast_;
  say("fast-stage stiffness against amplitude");
  const double x0 = g_.fast_equilibrium;
  const double slip = std::abs(nearest_image(x_fast_peak_ - x0, lf_));
  const double step = h * opt_.amplitude_grid_fraction;
  const int n = static_cast<int>(std::ceil(slip / step));
  if (n < 4 || !(slip > 1e-4)) {
    note(fmt::format("amplitude curve not computed: the slip amplitude ({:.3f} mm) spans fewer than 4 grid steps "
                     "of {:.3f} mm",
                     slip * 1e3, step * 1e3));
    return;
  }
  // One side only where the stable point is on a mirror plane (F odd about x0 too); a point
  // the cogging moved off it (gear-n11's 2.74 mm) has both sides solved.
  const bool mirrored = on_fast_mirror_plane(x0);
  std::vector<double> xs, fs;
  for (int k = mirrored ? 0 : -n; k <= n; ++k) xs.push_back(x0 + k * step);
  for (size_t i = 0; i < xs.size(); ++i)
    fs.push_back(i == 0 || std::abs(xs[i] - xs[i - 1]) > 2 * step ? fast_force_jump(fa_, xs[i]) : fast_force(fa_, xs[i]));
  std::vector<double> X;
  const double lo = 1e-4, hi = std::min(slip, n * step);
  for (int k = 0; k <= 40; ++k) X.push_back(lo * std::pow(hi / lo, k / 40.0));
  if (g_.working_amplitude > 0 && g_.working_amplitude <= hi) X.push_back(g_.working_amplitude);
  std::sort(X.begin(), X.end());
  g_.amplitude_curve = amplitude_curve(xs, fs, x0, X, mirrored);
  g_.amplitude_grid_step = step;
  for (size_t i = 0; i < X.size(); ++i)
    if (X[i] == g_.working_amplitude && g_.k_a_effective != 0)
      g_.amplitude_curve_check = std::abs(g_.amplitude_curve.k_effective[i] / g_.k_a_effective - 1);
}

}  // namespace zg::gear::detail
