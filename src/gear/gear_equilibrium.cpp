#include "gear/gear_equilibrium.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace zg::gear {

double stable_root(const std::function<double(double)>& F, double x0, double k, double max_step, double ftol,
                   double xtol, bool& ok) {
  ok = false;
  double a = x0, fa = F(a);
  if (std::abs(fa) < ftol) return ok = true, a;
  double b = a, fb = fa, slope = k;
  bool secant = false;
  for (int it = 0; it < 200; ++it) {
    const double dir = fb > 0 ? 1 : -1;
    const double step = std::min(max_step, std::abs(fb) / std::max(slope, 1e-30));
    a = b, fa = fb;
    b = a + dir * step, fb = F(b);
    if (std::abs(fb) < ftol) return ok = true, b;
    if ((fa > 0) != (fb > 0)) break;
    // Still on one side: the two solves' secant slope replaces k while F falls along the
    // step (a stable zero ahead). With k alone the approach is linear at 1 - k_true / k
    // (the prototype's displacement ratio: 12 solves at a ratio of 0.42); the secant's is
    // superlinear, and its step then bounds the distance left.
    const double s = -(fb - fa) / (b - a);
    secant = s > 0;
    if (secant) slope = s;
    if (secant && std::abs(fb) / slope < xtol) return ok = true, b + dir * std::abs(fb) / slope;
    if (it == 199) return b;
  }
  double last = b;  // the last point solved
  if (fa < 0) std::swap(a, b), std::swap(fa, fb);  // now F(a) > 0 > F(b)
  int kept = 0;
  double x = 0.5 * (a + b);
  for (int it = 0; it < 60; ++it) {
    x = (a * fb - b * fa) / (fb - fa);
    // An estimate within xtol of the last solved point: the iteration has converged to
    // within its step (superlinearly: the prototype's displacement ratio took two more
    // solves to change x by 5e-5 mm, its forces then at the Newton tolerance's noise).
    if (std::abs(x - last) < xtol) return ok = true, x;
    const double f = F(x);
    last = x;
    if (std::abs(f) < ftol || std::abs(b - a) < xtol) return ok = true, x;
    if (f > 0) {
      a = x, fa = f;
      if (kept == -1) fb *= 0.5;
      kept = -1;
    } else {
      b = x, fb = f;
      if (kept == 1) fa *= 0.5;
      kept = 1;
    }
  }
  return x;
}


FastEquilibria fast_equilibria(study::SlidingStudy& st, int i_fast, double n, double x_ref, double a, double k_cell,
                               double max_step, double ftol, double xtol, bool odd) {
  FastEquilibria out;
  const int before = st.positions();
  // The mirror takes (s, x) to (-s, -x): the release at -a from x_ref - n a to the release at
  // +a from -x_ref + n a, which is +a's own only where x_ref = -x_ref, on the plane x_ref = 0.
  // Elsewhere (a stable point the cogging moved off it; half a period away, where the release
  // is the same one period on) both sides are solved: the shortcut there reported other
  // wells' ratio (gear-n11, x_ref 2.74 mm: 12.14, or 10.77 from its image at -2.74 mm).
  const bool mirrored = odd && std::abs(x_ref) <= xtol;
  double x[2];
  bool ok[2];
  for (int side = mirrored ? 1 : 0; side < 2; ++side) {
    const double s = side == 0 ? -a : a;
    auto F = [&](double xf) { return st.solve_at(std::map<std::string, double>{{"input", s}, {"fast", xf}})[i_fast]; };
    x[side] = stable_root(F, x_ref + n * s, k_cell, max_step, ftol, xtol, ok[side]);
  }
  if (mirrored) x[0] = -x[1], ok[0] = ok[1];
  out.ok = ok[0] && ok[1];
  out.x_minus = x[0], out.x_plus = x[1];
  out.ratio = (x[1] - x[0]) / (2 * a);
  out.positions = st.positions() - before;
  return out;
}

FastEquilibria displacement_ratio(const GearDesign& d, double a) {
  const model::RegionsModel cell = expand_gear(d, Scope::Cell);
  study::StudyOptions so;
  so.force_check = false;
  study::SlidingStudy st(cell, so, "input");
  st.setup();
  const int i_fast = cell.body_index("fast");
  const double lf = 2 * d.L / d.fast.poles, h = lf / 200;
  auto F = [&](double xf) { return st.solve_at(std::map<std::string, double>{{"input", 0.0}, {"fast", xf}})[i_fast]; };
  const double k = -(F(h) - F(-h)) / (2 * h), f_quarter = std::abs(F(lf / 4));
  if (!(k > 0)) return FastEquilibria{};
  const double n = kinematic_ratio(d);
  return fast_equilibria(st, i_fast, n, 0.0, a, k, lf / 16, 1e-6 * f_quarter, 1e-5 * std::abs(n) * a);
}

}  // namespace zg::gear
