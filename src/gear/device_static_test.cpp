#include "gear/device_static_test.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/Splines>

#include "gear/curve_sampling.hpp"
#include "gear/local_stiffness.hpp"
#include "gear/mirror_symmetry.hpp"

namespace zg::gear {
namespace {

constexpr int kStepsPerPitch = 24;
// The same value as describing_stiffness_by_solves's, so that the nodes placed here are the
// ones it asks for, bit for bit.
constexpr double kPi = 3.14159265358979323846;

// An interpolating cubic spline through (x_k, y_k), x ascending and uniform (Eigen's
// B-spline interpolation; clamped to the samples' range).
class SampleSpline {
 public:
  SampleSpline(const std::vector<double>& x, const std::vector<double>& y) : x0_(x.front()), span_(x.back() - x.front()) {
    const int n = static_cast<int>(x.size());
    Eigen::RowVectorXd pts(n), u(n);
    for (int k = 0; k < n; ++k) pts[k] = y[k], u[k] = (x[k] - x0_) / span_;
    s_ = Eigen::SplineFitting<Spline>::Interpolate(pts, std::min(3, n - 1), u);
  }
  double value(double x) const { return s_(param(x))(0); }
  double slope(double x) const { return s_.derivatives(param(x), 1)(0, 1) / span_; }

 private:
  using Spline = Eigen::Spline<double, 1>;
  double param(double x) const { return std::clamp((x - x0_) / span_, 0.0, 1.0); }
  double x0_, span_;
  Spline s_;
};

// A device curve: the cell's interpolant (when given) plus a spline of the samples' difference
// from the cell: from the interpolant itself, or from the paired cell's samples `pair` when
// given (the end effects on the pair's mesh).
class DeviceCurve {
 public:
  DeviceCurve(const std::vector<double>& x, const std::vector<double>& f, const TrigInterpolant* cell,
              const std::vector<double>* pair = nullptr)
      : cell_(cell), diff_(x, difference(x, f, cell, pair)) {}
  double value(double x) const { return (cell_ ? cell_->value(x) : 0.0) + diff_.value(x); }
  double slope(double x) const { return (cell_ ? cell_->slope(x) : 0.0) + diff_.slope(x); }

 private:
  static std::vector<double> difference(const std::vector<double>& x, std::vector<double> f, const TrigInterpolant* c,
                                        const std::vector<double>* pair) {
    for (size_t k = 0; k < x.size(); ++k) f[k] -= pair ? (*pair)[k] : c ? c->value(x[k]) : 0.0;
    return f;
  }
  const TrigInterpolant* cell_;
  SampleSpline diff_;
};

struct Figures {
  double stall = 0, stall_at = 0, eq = 0, k_in = 0, k_in_test = 0, k_a_test = 0, k_a_test_at = 0, force_ratio = 0;
};

// The figures of one pair of curves. The equilibrium: F_in's zero nearest the cell's, by
// bisection on the bracket found within one sample step; the stall: the largest |F_in| on a
// grid of step / 100 about the cell's stall shift, refined by a parabola; the test's
// stiffnesses: the largest slopes over +-half_range about the device's equilibrium, at 1/100
// of the range (as the cell's static test reads its curves). `slope_offset`, `fast_offset`
// (N/m): what the cell's direct solves add to its interpolants' slopes of F_in and F_fast at
// the equilibrium, added to F_in's slope for k_in, and for k_in,test and k_a,test where the
// largest slope is the equilibrium's (largest_slope: the shipped mirror-symmetric designs).
Figures read(const DeviceCurve& fin, const DeviceCurve& ffast, const CellInputCurves& cell, double step, double H,
             double slope_offset, double fast_offset) {
  Figures r;
  r.eq = cell.equilibrium;
  {
    double a = cell.equilibrium - step, b = cell.equilibrium + step;
    if (fin.value(a) * fin.value(b) < 0) {
      for (int it = 0; it < 60; ++it) {
        const double m = 0.5 * (a + b);
        (fin.value(a) * fin.value(m) <= 0 ? b : a) = m;
      }
      r.eq = 0.5 * (a + b);
    }
  }
  r.k_in = -(fin.slope(r.eq) + slope_offset);
  {
    const double d = step / 100;
    int best = 0;
    double fb = -1;
    for (int k = -100; k <= 100; ++k) {
      const double f = std::abs(fin.value(cell.stall_shift + k * d));
      if (f > fb) fb = f, best = k;
    }
    const double x = cell.stall_shift + best * d;
    const double fm = std::abs(fin.value(x - d)), f0 = fb, fp = std::abs(fin.value(x + d));
    const double curv = fm - 2 * f0 + fp;
    const double t = curv < 0 ? std::clamp(0.5 * (fm - fp) / curv, -1.0, 1.0) : 0.0;
    r.stall_at = x + t * d;
    r.stall = f0 + 0.25 * (fp - fm) * t;
    const double ff = std::abs(ffast.value(r.stall_at));
    if (ff > 0) r.force_ratio = std::abs(fin.value(r.stall_at)) / ff;
  }
  r.k_in_test = largest_slope([&](double x) { return fin.slope(x); }, r.eq, H, slope_offset).slope;
  const LargestSlope kf = largest_slope([&](double x) { return ffast.slope(x); }, r.eq, H, fast_offset);
  r.k_a_test = kf.slope, r.k_a_test_at = kf.x;
  if (cell.ratio != 0) r.k_a_test /= std::abs(cell.ratio);
  return r;
}

}  // namespace

PairedCell PairedCell::of(const GearDesign& d, bool on) {
  PairedCell p;
  if (!on) return p;
  p.on = true;
  p.model = expand_gear(d, Scope::Cell);
  p.scale = d.periods * d.L / (p.model.boundary.z1 - p.model.boundary.z0);
  return p;
}

DeviceStaticTestSweep::DeviceStaticTestSweep(const GearDesign& d, const study::StudyOptions& so,
                                             const CellInputCurves& cell, double half_range, bool paired)
    : box_(expand_device_in_box(d)), so_(so), cell_(cell), half_range_(half_range), pair_(PairedCell::of(d, paired)) {
  mesh_ = d.mesh_quality;
  if (!cell.input || !cell.fast || !(cell.period > 0) || !(half_range > 0))
    throw std::invalid_argument("device static test: needs the cell's input curves and a positive range");
  // Samples every tooth pitch / 24 (0.58 mm on the prototype; at / 12 the n = 4 gear's
  // k_a,test was 0.8 % off direct solves), over the range and one step past the stall shift,
  // an even number of steps either side (every other sample then covers the same range: the
  // interpolation check).
  const double step = cell.period / kStepsPerPitch;
  const double reach = std::max(half_range, std::abs(cell.stall_shift - cell.equilibrium) + step);
  split_ = static_cast<int>(std::ceil(reach / step - 1e-9));
  split_ += split_ % 2;
  // A device mirror-symmetric at zero shifts (found, never assumed) has odd forces about
  // x = 0: only the positive shifts are solved, and the equilibrium is x = 0 exactly.
  odd_ = find_mirror_plane(box_).has_value();
  const double x0 = odd_ ? 0.0 : cell.equilibrium;
  for (int k = -split_; k <= split_; ++k) x_.push_back(x0 + k * step);
  f_in_.assign(x_.size(), 0.0);
  f_fast_.assign(x_.size(), 0.0);
  p_in_.assign(x_.size(), 0.0);
  p_fast_.assign(x_.size(), 0.0);
}

int DeviceStaticTestSweep::positions() const { return odd_ ? split_ : static_cast<int>(x_.size()); }

void DeviceStaticTestSweep::solve_part(int part) {
  study::SlidingStudy st(box_, so_, "input");
  st.setup();
  // The device's samples are read as a curve (the cell's interpolant plus a spline of the
  // difference): settled as the cell curve's samples are.
  const double sample_tol = CurveSampling{}.sample_force_tolerance(st.force_tolerance());
  st.set_force_tolerance(sample_tol);
  const int i_in = box_.body_index("input"), i_fast = box_.body_index("fast");
  // Part 0 ascends from the equilibrium, part 1 descends below it; with odd forces both
  // take positive shifts: part 0 the nearer half ascending, part 1 the farther half descending
  // from the far end, each negative shift the mirror image of its positive one.
  const int n = static_cast<int>(x_.size()), half = split_ / 2;
  int first, last;
  if (odd_) first = part == 0 ? split_ + 1 : n - 1, last = part == 0 ? split_ + half : split_ + half + 1;
  else first = part == 0 ? split_ : split_ - 1, last = part == 0 ? n - 1 : 0;
  const int dir = last >= first ? 1 : -1;
  // The pair's cell at the same shifts (its own study, in the same order: warm starts alike);
  // when the device is odd but that cell is not mirror-symmetric, its mirrored shifts too.
  std::unique_ptr<study::SlidingStudy> pc;
  bool pair_odd = false;
  if (pair_.on) {
    pc = std::make_unique<study::SlidingStudy>(pair_.model, so_, "input");
    pc->setup();
    pc->set_force_tolerance(sample_tol);
    pair_odd = find_mirror_plane(pair_.model).has_value();
  }
  const int c_in = pair_.model.body_index("input"), c_fast = pair_.model.body_index("fast");
  for (int k = first; dir > 0 ? k <= last : k >= last; k += dir) {
    const std::vector<double> f = st.solve_at(x_[k]);
    f_in_[k] = f[i_in], f_fast_[k] = f[i_fast];
    if (odd_) f_in_[2 * split_ - k] = -f[i_in], f_fast_[2 * split_ - k] = -f[i_fast];
    if (!pc) continue;
    const std::vector<double> p = pc->solve_at(x_[k]);
    p_in_[k] = pair_.scale * p[c_in], p_fast_[k] = pair_.scale * p[c_fast];
    if (odd_ && pair_odd) p_in_[2 * split_ - k] = -p_in_[k], p_fast_[2 * split_ - k] = -p_fast_[k];
    if (odd_ && !pair_odd) {
      const std::vector<double> q = pc->solve_at(x_[2 * split_ - k]);
      p_in_[2 * split_ - k] = pair_.scale * q[c_in], p_fast_[2 * split_ - k] = pair_.scale * q[c_fast];
    }
  }
  unknowns_[part] = st.unknowns(), newton_[part] = st.newton_iterations(), analyses_[part] = st.analyses();
  margin_[part] = st.worst_magnet_margin();
}

DeviceStaticTest DeviceStaticTestSweep::figures(double cell_k_input, std::optional<double> cell_fast_slope) const {
  DeviceStaticTest t;
  t.shift = x_, t.f_input = f_in_, t.f_fast = f_fast_;
  t.half_range = half_range_;
  t.box_length = box_.boundary.z1 - box_.boundary.z0;
  t.box_radius = box_.boundary.r_max;
  t.unknowns = std::max(unknowns_[0], unknowns_[1]);
  t.positions = positions();
  t.mirror_symmetric = odd_;
  t.mesh = mesh_, t.paired = pair_.on;
  t.worst_margin = margin_[0];
  t.worst_margin.merge(margin_[1]);
  t.newton_iterations = newton_[0] + newton_[1];
  t.analyses = analyses_[0] + analyses_[1];
  const double step = cell_.period / kStepsPerPitch;
  const TrigInterpolant cin(*cell_.input, cell_.period), cfast(*cell_.fast, cell_.period);
  const double offset = cell_k_input > 0 ? -cell_k_input - cin.slope(cell_.equilibrium) : 0.0;
  const double fast_offset = cell_fast_slope ? *cell_fast_slope - cfast.slope(cell_.equilibrium) : 0.0;
  const auto* pin = pair_.on ? &p_in_ : nullptr;
  const auto* pfast = pair_.on ? &p_fast_ : nullptr;
  const Figures a = read(DeviceCurve(x_, f_in_, &cin, pin), DeviceCurve(x_, f_fast_, &cfast, pfast), cell_, step, half_range_,
                       offset, fast_offset);
  std::vector<double> xh, fih, ffh, pih, pfh;  // every other sample, the equilibrium's included
  for (size_t k = 0; k < x_.size(); k += 2)
    xh.push_back(x_[k]), fih.push_back(f_in_[k]), ffh.push_back(f_fast_[k]), pih.push_back(p_in_[k]), pfh.push_back(p_fast_[k]);
  const Figures b = read(DeviceCurve(xh, fih, &cin, pair_.on ? &pih : nullptr), DeviceCurve(xh, ffh, &cfast, pair_.on ? &pfh : nullptr),
                         cell_, step, half_range_, offset, fast_offset);
  t.stall_force = a.stall, t.stall_shift = a.stall_at, t.force_ratio = a.force_ratio;
  t.equilibrium = a.eq, t.k_input = a.k_in;
  t.k_input_test = a.k_in_test, t.k_a_test = a.k_a_test, t.k_a_test_shift = a.k_a_test_at;
  if (t.k_a_test > 0) t.ratio_test = std::sqrt(t.k_input_test / t.k_a_test);
  auto rel = [](double p, double q) { return q != 0 ? std::abs(p / q - 1) : 0.0; };
  t.interpolation_change = std::max({rel(b.stall, a.stall), rel(b.k_in, a.k_in), rel(b.k_in_test, a.k_in_test),
                                     rel(b.k_a_test, a.k_a_test)});
  t.done = true;
  return t;
}

namespace {
constexpr int kDescribingPoints = 16;  // the difference's quadrature (checked against half)
}  // namespace

DeviceFastStiffnessSweep::DeviceFastStiffnessSweep(const GearDesign& d, const study::StudyOptions& so, double x_eq,
                                                   double X, bool paired)
    : box_(expand_device_in_box(d)), so_(so), x_eq_(x_eq), X_(X), pair_(PairedCell::of(d, paired)) {
  if (!(X > 0)) throw std::invalid_argument("device fast-stage stiffness: a positive amplitude is required");
  // Odd forces about x_eq = 0: the positive nodes only (the pair's cell must be odd too).
  odd_ = x_eq == 0 && find_mirror_plane(box_).has_value() && (!pair_.on || find_mirror_plane(pair_.model).has_value());
  // The nodes as describing_stiffness_by_solves forms them, ascending.
  const int M = kDescribingPoints;
  for (int j = odd_ ? 1 : -M / 4; j <= M / 4; ++j)
    if (j != 0) x_.push_back(X * std::sin(2 * kPi * j / M));
  f_.assign(x_.size(), 0.0);
  p_.assign(x_.size(), 0.0);
}

void DeviceFastStiffnessSweep::solve_part(int part) {
  study::SlidingStudy st(box_, so_, "fast");
  st.setup();
  std::unique_ptr<study::SlidingStudy> pc;
  if (pair_.on) {
    pc = std::make_unique<study::SlidingStudy>(pair_.model, so_, "fast");
    pc->setup();
  }
  const int i_fast = box_.body_index("fast"), c_fast = pair_.model.body_index("fast");
  const int n = static_cast<int>(x_.size()), half = (n + 1) / 2;
  const auto solve = [&](int k) {
    f_[k] = st.solve_at(x_eq_ + x_[k])[i_fast];
    if (pc) p_[k] = pair_.scale * pc->solve_at(x_eq_ + x_[k])[c_fast];
  };
  // Part 0 the lower half ascending, part 1 the upper half descending from the far end.
  if (part == 0)
    for (int k = 0; k < half; ++k) solve(k);
  else
    for (int k = n - 1; k >= half; --k) solve(k);
  margin_[part] = st.worst_magnet_margin();
}

study::EddyDamping device_fast_damping(const GearDesign& d, const study::StudyOptions& so, double x_eq, double step) {
  study::SlidingStudy st(expand_device_in_box(d), so, "fast");
  st.setup();
  return study::eddy_damping(st, {{"fast", x_eq}}, {"fast"}, step);
}

DeviceFastStiffness DeviceFastStiffnessSweep::figures(double k_cell, const std::function<double(double)>& cell_force) const {
  DeviceFastStiffness r;
  r.amplitude = X_;
  r.positions = static_cast<int>(x_.size());
  // The difference at a node (odd: the negative nodes mirror the positive ones).
  auto diff = [&](double x) {
    const double s = odd_ && x < 0 ? -1.0 : 1.0, xs = s * x;
    for (size_t k = 0; k < x_.size(); ++k)
      if (std::abs(x_[k] - xs) <= 1e-12 * X_) return s * (f_[k] - (pair_.on ? p_[k] : cell_force(x_eq_ + x_[k])));
    throw std::logic_error("device fast-stage stiffness: a quadrature node was not solved");
  };
  const DescribingStiffness ds =
      describing_stiffness_by_solves([&](double x) { return diff(x); }, 0.0, X_, kDescribingPoints / 2, 0.0, 1);
  r.difference = ds.k;
  r.worst_margin = margin_[0];
  r.worst_margin.merge(margin_[1]);
  r.k_effective = k_cell + ds.k;
  r.change = r.k_effective != 0 ? std::abs(ds.change * ds.k / r.k_effective) : 0.0;
  r.done = true;
  return r;
}

}  // namespace zg::gear
