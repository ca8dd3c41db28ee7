#include "gear/curve_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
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


namespace {

bool mirrored(const CurveSampling& s, double x) { return s.odd && x > 0.5 * s.period + 1e-12 * s.period; }
bool on_mirror_plane(const CurveSampling& s, double x) {
  return s.odd && (std::abs(x) < 1e-12 * s.period || std::abs(x - 0.5 * s.period) < 1e-12 * s.period);
}

// The samples of one pass at x_k: the stage's forces, the other body's, each solved
// sample's shared unknowns (when kept), and which were solved.
struct Pass {
  std::vector<double> x, f, fo;
  std::vector<Eigen::VectorXd> sol;
  std::vector<bool> solved;
  explicit Pass(std::vector<double> xs)
      : x(std::move(xs)), f(x.size(), 0.0), fo(x.size(), 0.0), sol(x.size()), solved(x.size(), false) {}
};

std::vector<size_t> solved_indices(const CurveSampling& s, const Pass& p) {
  std::vector<size_t> idx;
  for (size_t k = 0; k < p.x.size(); ++k)
    if (!mirrored(s, p.x[k]) && (s.solve_mirror_planes || !on_mirror_plane(s, p.x[k]))) idx.push_back(k);
  return idx;
}

// The samples' force tolerance on st while in scope (the study's own again after).
class SampleTolerance {
 public:
  SampleTolerance(study::SlidingStudy& st, const CurveSampling& s) : st_(st), before_(st.force_tolerance()) {
    st_.set_force_tolerance(s.sample_force_tolerance(before_));
  }
  ~SampleTolerance() { st_.set_force_tolerance(before_); }
  SampleTolerance(const SampleTolerance&) = delete;
  SampleTolerance& operator=(const SampleTolerance&) = delete;

 private:
  study::SlidingStudy& st_;
  double before_;
};

// Solves the pass's samples idx[first..last) on st, in that order; `start` gives a
// sample's warm start (or none).
void solve_samples(study::SlidingStudy& st, const CurveSampling& s, const char* label, Pass& p,
                   const std::vector<size_t>& idx, size_t first, size_t last,
                   const std::function<void(size_t)>& start) {
  const bool keep = s.max_doublings > 0 || s.keep_solutions;
  const SampleTolerance tolerance(st, s);
  for (size_t i = first; i < last; ++i) {
    const size_t k = idx[i];
    if (s.say) s.say(fmt::format("{} curve{} {}/{}", s.what, label, k + 1, p.x.size()));
    if (start) start(k);
    const std::vector<double> forces = st.solve_at(p.x[k]);
    p.f[k] = s.scale * forces[s.body];
    if (s.other_body >= 0) p.fo[k] = s.scale * forces[s.other_body];
    p.solved[k] = true;
    if (keep) p.sol[k] = st.common_solution();
  }
}

// On a mirror-symmetric cell: the samples of the second half-period from their mirror
// images at P - x (zero on the planes).
void fill_mirrored(const CurveSampling& s, Pass& p) {
  if (!s.odd) return;
  const double period = s.period;
  const size_t m = p.x.size();
  for (size_t k = 0; k < m; ++k) {
    const double xm = period - p.x[k];
    const bool on_plane = std::abs(p.x[k]) < 1e-12 * period || std::abs(xm - p.x[k]) < 1e-12 * period;
    if (on_plane) {
      p.f[k] = p.fo[k] = 0;
    } else if (!p.solved[k]) {
      size_t j = 0;
      while (j < m && std::abs(p.x[j] - xm) > 1e-9 * period) ++j;
      if (j == m || !p.solved[j]) throw std::logic_error("sample_curve: no mirror sample");
      p.f[k] = -p.f[j], p.fo[k] = -p.fo[j];
    }
  }
}

std::vector<double> uniform_positions(const CurveSampling& s) {
  const int n = s.odd ? s.n + s.n % 2 : s.n;
  std::vector<double> x;
  for (int k = 0; k < n; ++k) x.push_back(s.period * k / n);
  return x;
}

// The sampled curve of a finished pass, with its interpolation error.
SampledCurve curve_of(const CurveSampling& s, Pass& p) {
  SampledCurve out;
  out.curve.shift = p.x, out.curve.force = p.f;
  interpolation_error(out.curve, s.period, out.error, out.slope_change);
  if (s.keep_solutions) out.solutions = p.sol;
  if (s.other_body >= 0) out.other.shift = p.x, out.other.force = p.fo;
  return out;
}

}  // namespace

SampledCurve sample_curve(study::SlidingStudy& st, const CurveSampling& s) {
  Pass p(uniform_positions(s));
  const std::vector<size_t> idx = solved_indices(s, p);
  solve_samples(st, s, "", p, idx, 0, idx.size(), {});
  fill_mirrored(s, p);
  for (int doubling = 0;; ++doubling) {
    SampledCurve out = curve_of(s, p);
    // Values decide (peaks, harmonics, describing stiffnesses); the slope change is
    // reported: a local slope resolves the shortest cogging ripple, which the values may
    // resolve long before.
    if (out.error <= s.tolerance || doubling == s.max_doublings) return out;
    // Each new sample starts from the mean of its two solved neighbours (second-order
    // close: a fine sweep's start, not a coarse one's). (The last one lies between the
    // period's end and its start: a different frame of the moving strip; it starts from its
    // predecessor as in a sweep.)
    const size_t m = p.x.size();
    std::vector<double> xm;
    for (size_t k = 0; k < m; ++k) xm.push_back(s.period * (k + 0.5) / m);
    Pass q(xm);
    const std::vector<size_t> iq = solved_indices(s, q);
    solve_samples(st, s, ", refining", q, iq, 0, iq.size(), [&](size_t k) {
      if (k + 1 < m && p.sol[k].size() == p.sol[k + 1].size() && p.sol[k].size() > 0)
        st.set_warm_start(0.5 * (p.sol[k] + p.sol[k + 1]));
    });
    fill_mirrored(s, q);
    Pass merged({});
    for (size_t k = 0; k < m; ++k)
      for (Pass* a : {&p, &q}) {
        merged.x.push_back(a->x[k]), merged.f.push_back(a->f[k]), merged.fo.push_back(a->fo[k]);
        merged.sol.push_back(std::move(a->sol[k])), merged.solved.push_back(a->solved[k]);
      }
    p = std::move(merged);
  }
}

struct SplitCurve::State {
  CurveSampling s;
  Pass p;
  std::vector<size_t> idx;
  explicit State(const CurveSampling& cs) : s(cs), p(uniform_positions(cs)), idx(solved_indices(cs, p)) {}
};

SplitCurve::SplitCurve(const CurveSampling& s) : state_(std::make_unique<State>(s)) {}
SplitCurve::~SplitCurve() = default;
int SplitCurve::to_solve() const { return static_cast<int>(state_->idx.size()); }
void SplitCurve::solve(study::SlidingStudy& st, int first, int last) {
  first = std::clamp(first, 0, to_solve()), last = std::clamp(last, first, to_solve());
  solve_samples(st, state_->s, "", state_->p, state_->idx, first, last, {});
}
SampledCurve SplitCurve::finish() {
  for (size_t k : state_->idx)
    if (!state_->p.solved[k]) throw std::logic_error("SplitCurve::finish: a part was not solved");
  fill_mirrored(state_->s, state_->p);
  return curve_of(state_->s, state_->p);
}

}  // namespace zg::gear
