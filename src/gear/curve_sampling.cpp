#include "gear/curve_sampling.hpp"

#include <cmath>
#include <stdexcept>
#include <tuple>

#include <fmt/core.h>

namespace zg::gear {

// Interpolation error of a uniformly sampled periodic curve (even count): the interpolant
// of the even samples against the odd ones (fraction of the peak), and the largest change
// of slope between that interpolant and the full one (fraction of the largest slope).
void interpolation_error(const ForceCurve& c, double period, double& value_error, double& slope_change) {
  const int n = static_cast<int>(c.force.size());
  ForceCurve half;
  for (int i = 0; i < n; i += 2) half.shift.push_back(c.shift[i]), half.force.push_back(c.force[i]);
  const TrigInterpolant full(c, period), coarse(half, period);
  double peak = 0, err = 0, smax = 0, sdiff = 0;
  for (int i = 0; i < n; ++i) {
    peak = std::max(peak, std::abs(c.force[i]));
    if (i % 2) err = std::max(err, std::abs(coarse.value(c.shift[i]) - c.force[i]));
    const double s = full.slope(c.shift[i]);
    smax = std::max(smax, std::abs(s));
    sdiff = std::max(sdiff, std::abs(s - coarse.slope(c.shift[i])));
  }
  value_error = peak > 0 ? err / peak : 0;
  slope_change = smax > 0 ? sdiff / smax : 0;
}


SampledCurve sample_curve(study::SlidingStudy& st, const CurveSampling& s) {
  const double period = s.period, per_device = s.scale;
  const int body = s.body, other_body = s.other_body, max_doublings = s.max_doublings;
  const bool odd = s.odd, other = s.other_body >= 0;
  const auto say = [&](const std::string& m) {
    if (s.say) s.say(m);
  };
  const char* what = s.what.c_str();
  int n = s.n;
  SampledCurve out;
  if (odd) n += n % 2;
  std::vector<double> x, f, fo;
  std::vector<Eigen::VectorXd> sol;  // each sample's shared unknowns (empty: mirrored)
  const bool refinable = max_doublings > 0 || s.keep_solutions;
  const auto solve = [&](double at, double& fb, double& fob) {
    const std::vector<double> forces = st.solve_at(at);
    fb = per_device * forces[body];
    if (other) fob = per_device * forces[other_body];
  };
  // The samples of one pass at x_k (k = 0..m-1), each solved unless mirrored; `start`
  // gives a sample's warm start (or none).
  const auto pass = [&](const std::vector<double>& xs, const char* label,
                        const std::function<void(size_t)>& start) {
    const size_t m = xs.size();
    std::vector<double> fb(m, 0.0), fob(m, 0.0);
    std::vector<Eigen::VectorXd> sb(m);
    std::vector<bool> solved(m, false);
    for (size_t k = 0; k < m; ++k) {
      if (odd && xs[k] > 0.5 * period + 1e-12 * period) continue;
      say(fmt::format("{} curve{} {}/{}", what, label, k + 1, m));
      if (start) start(k);
      solve(xs[k], fb[k], fob[k]);
      solved[k] = true;
      if (refinable) sb[k] = st.common_solution();
    }
    if (odd)
      for (size_t k = 0; k < m; ++k) {
        const double xm = period - xs[k];
        const bool on_plane = std::abs(xs[k]) < 1e-12 * period || std::abs(xm - xs[k]) < 1e-12 * period;
        if (on_plane) {
          fb[k] = fob[k] = 0;
        } else if (!solved[k]) {
          // The mirror sample: at period - x, among this pass's positions.
          size_t j = 0;
          while (j < m && std::abs(xs[j] - xm) > 1e-9 * period) ++j;
          if (j == m || !solved[j]) throw std::logic_error("sample_curve: no mirror sample");
          fb[k] = -fb[j], fob[k] = -fob[j];
        }
      }
    return std::make_tuple(fb, fob, sb);
  };
  for (int k = 0; k < n; ++k) x.push_back(period * k / n);
  std::tie(f, fo, sol) = pass(x, "", {});
  for (int doubling = 0;; ++doubling) {
    ForceCurve c;
    c.shift = x, c.force = f;
    interpolation_error(c, period, out.error, out.slope_change);
    // Values decide (peaks, harmonics, describing stiffnesses); the slope change is
    // reported: a local slope resolves the shortest cogging ripple, which the values may
    // resolve long before.
    if (out.error <= s.tolerance || doubling == max_doublings) {
      if (s.keep_solutions) out.solutions = std::move(sol);
      if (other) out.other.shift = x, out.other.force = fo;
      out.curve = std::move(c);
      return out;
    }
    // Each new sample starts from the mean of its two solved neighbours (second-order
    // close: a fine sweep's start, not a coarse one's). (The last one lies between the
    // period's end and its start: a different frame of the moving strip; it starts from its
    // predecessor as in a sweep.)
    const int m = static_cast<int>(x.size());
    std::vector<double> xm;
    for (int k = 0; k < m; ++k) xm.push_back(period * (k + 0.5) / m);
    auto [fm, fom, sm] = pass(xm, ", refining", [&](size_t k) {
      if (k + 1 < sol.size() && sol[k].size() == sol[k + 1].size() && sol[k].size() > 0)
        st.set_warm_start(0.5 * (sol[k] + sol[k + 1]));
    });
    std::vector<double> xn, fn, fon;
    std::vector<Eigen::VectorXd> soln;
    for (int k = 0; k < m; ++k) {
      xn.push_back(x[k]), fn.push_back(f[k]), fon.push_back(fo[k]);
      xn.push_back(xm[k]), fn.push_back(fm[k]), fon.push_back(fom[k]);
      soln.push_back(std::move(sol[k])), soln.push_back(std::move(sm[k]));
    }
    x = std::move(xn), f = std::move(fn), fo = std::move(fon), sol = std::move(soln);
  }
}

}  // namespace zg::gear
