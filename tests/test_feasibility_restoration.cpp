// The feasibility restoration's bracketing (optimize/feasibility_restoration.hpp) on
// constraints whose bound is known in closed form: it ends on the feasible side, within its
// aim (1e-5 normalised) of the bound or the point cache's resolution of it, in a few calls.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "feasibility_restoration.hpp"

using zg::opt::search::bracket_bound;

namespace {
double dist(const std::vector<double>& a, const std::vector<double>& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }
}  // namespace

TEST(FeasibilityRestoration, LinearBoundInOneCall) {
  // g = x + y - 1: the secant is exact, so one call lands 1e-5 inside.
  const auto g = [](const std::vector<double>& x) { return x[0] + x[1] - 1; };
  const std::vector<double> xf{0.2, 0.3}, xc{0.6, 0.5};
  const auto r = bracket_bound(g, xf, xc, g(xf), g(xc), 8);
  EXPECT_EQ(r.evaluations, 1);
  EXPECT_LE(r.g, 0);
  EXPECT_NEAR(r.g, -1e-5, 1e-12);
}

TEST(FeasibilityRestoration, CurvedBoundConvergesFromTheFeasibleSide) {
  // g = |x|^2 / 0.25 - 1 (a circle of radius 0.5 about the origin); the segment from the
  // centre-ish feasible point to an outside one crosses it where |xf + t d| = 0.5.
  const auto g = [](const std::vector<double>& x) { return (x[0] * x[0] + x[1] * x[1]) / 0.25 - 1; };
  const std::vector<double> xf{0.1, 0.05}, xc{0.6, 0.2};
  const double dx = xc[0] - xf[0], dy = xc[1] - xf[1];
  const double a = dx * dx + dy * dy, b = 2 * (xf[0] * dx + xf[1] * dy), c = xf[0] * xf[0] + xf[1] * xf[1] - 0.25;
  const double t_star = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
  const std::vector<double> x_star{xf[0] + t_star * dx, xf[1] + t_star * dy};
  int calls = 0;
  const auto counted = [&](const std::vector<double>& x) { return ++calls, g(x); };
  const auto r = bracket_bound(counted, xf, xc, g(xf), g(xc), 8);
  EXPECT_EQ(r.evaluations, calls);
  EXPECT_LE(calls, 8);
  EXPECT_LE(r.g, 0) << "the end is feasible";
  EXPECT_LE(g(r.x), 0);
  // Within its aim of the bound (g = -1e-5 is 2.5e-6 inside the radius) or the resolution.
  EXPECT_LT(dist(r.x, x_star), 2e-5) << "t " << r.t << " against " << t_star << " after " << calls << " calls";
}

TEST(FeasibilityRestoration, NoCallsLeftKeepsTheFeasibleEnd) {
  const auto g = [](const std::vector<double>& x) { return x[0] - 0.5; };
  const std::vector<double> xf{0.1, 0.0}, xc{0.9, 0.0};
  const auto r = bracket_bound(g, xf, xc, g(xf), g(xc), 0);
  EXPECT_EQ(r.evaluations, 0);
  EXPECT_EQ(r.x, xf);
  // A budget used on the way (what ctx.eval throws) passes through.
  const auto failing = [](const std::vector<double>&) -> double { throw std::runtime_error("budget used"); };
  EXPECT_THROW(bracket_bound(failing, xf, xc, g(xf), g(xc), 4), std::runtime_error);
}
