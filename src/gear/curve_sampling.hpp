// One period of a stage's force curve through a sliding study, sampled to a measured
// interpolation error: n uniform positions, doubled (new positions between the old ones,
// each started from the mean of its two solved neighbours) while the trigonometric
// interpolant of every other sample misses the skipped ones by more than the tolerance
// (a fraction of the curve's peak). On a mirror-symmetric cell (odd forces, see
// mirror_symmetry.hpp) only the first half-period is solved: F(P - x) = F(-x) = -F(x), and
// F(0) = F(P/2) = 0 (the odd projection).
#pragma once
#include <Eigen/Dense>
#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gear/force_curve.hpp"
#include "study/sliding_study.hpp"

namespace zg::gear {

struct CurveSampling {
  int body = -1;                 // the stage's force index in the study
  int other_body = -1;           // >= 0: also record this body's forces (e.g. the locked stage's)
  double period = 0;             // m
  double scale = 1;              // cell -> device forces
  int n = 0;                     // first positions (made even when odd)
  int max_doublings = 0;
  double tolerance = 2e-3;       // interpolation error, fraction of the peak
  // Each sample's forces are settled to this fraction of their largest (Newton's force
  // tolerance) when it is looser than the study's: a twentieth of the interpolation
  // tolerance, so the samples' own error stays well inside the curve's.
  double sample_tolerance_share = 1.0 / 20;
  // The samples' force tolerance on a study whose own is `study_tolerance` (never tighter).
  double sample_force_tolerance(double study_tolerance) const {
    return std::max(study_tolerance, sample_tolerance_share * tolerance);
  }
  bool odd = false;              // mirror-symmetric cell
  // On a mirror-symmetric cell the samples on the mirror planes (x = 0, P/2) carry zero force
  // by symmetry: solved only for their solutions (warm starts and the magnets' working points
  // there), when this is set.
  bool solve_mirror_planes = true;
  bool keep_solutions = false;   // each sample's shared unknowns, for later warm starts
  std::string what;              // "input", "fast": for progress lines
  std::function<void(const std::string&)> say;
};

struct SampledCurve {
  ForceCurve curve, other;                  // the stage's forces; the other body's
  double error = 0, slope_change = 0;       // see interpolation_error
  std::vector<Eigen::VectorXd> solutions;   // per sample (empty where mirrored), if kept
};

SampledCurve sample_curve(study::SlidingStudy& st, const CurveSampling& s);

// One uniform pass (no refinement) solved in parts, each part a sweep of its own on its own
// study of the same strips (SlidingStudy::twin), so that parts may run on different threads:
// part [first, last) of the to_solve() positions, ascending. Which study solves which
// positions is the caller's fixed choice, so the result does not depend on the threads.
class SplitCurve {
 public:
  explicit SplitCurve(const CurveSampling& s);
  ~SplitCurve();
  int to_solve() const;
  void solve(study::SlidingStudy& st, int first, int last);  // disjoint ranges: thread-safe
  SampledCurve finish();                                     // every part solved

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Interpolation error of a uniformly sampled periodic curve (even count): the interpolant of
// the even samples against the odd ones (fraction of the peak), and the largest change of
// slope between that interpolant and the full one (fraction of the largest slope).
void interpolation_error(const ForceCurve& c, double period, double& value_error, double& slope_change);

}  // namespace zg::gear
