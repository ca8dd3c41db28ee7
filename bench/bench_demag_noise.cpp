// Benchmark: how much of the demagnetisation margin is re-meshing noise, per estimator.
// A sizing search re-meshes every candidate; a margin read from the worst few elements of a
// magnet jumps with the mesh while the design barely moves. This perturbs one radius of the
// design: each KEY:STEP given moves KEY by k STEP (keys and units as `zgear analyze --set`),
// k = 0..N-1, by default the stator magnets' outer radius with the housing by k um: changes of
// no physical consequence. On each new mesh it solves the input stage at a few positions
// of its tooth pitch and reads each magnet's working point by several estimators:
//   elem-step   the volume quantile of element means, the first element past it (zgear's);
//   elem-interp the same quantile interpolated in cumulative volume;
//   quad-interp the quantile over quadrature points (each its share of the element);
//   elem-cvar   the mean of the worst `fraction` of the volume (element means);
//   quad-cvar   the same over quadrature points;
//   share       the volume share past the knee (element means; quad: quadrature points).
// It prints, per estimator, the least margin over magnets and positions for every k, then
// its mean and standard deviation: the noise a search reads. Each k's line names the magnet and
// position (index) of the quadrature-point quantile's least margin.
// BENCH_STAGE=fast: the fast stage's positions instead of the input's; BENCH_RESIDUAL_TOL:
// Newton's relative residual (the gear analysis's 1e-4 by default).
// Usage: bench_demag_noise [design.yaml (prototype)] [mesh preset (coarse)] [N (12)] [fraction (0.005)]
//        [KEY:STEP ...]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "common/allocator_policy.hpp"
#include "gear/gear_analysis.hpp"
#include "gear/design_overrides.hpp"
#include "gear/gear_design.hpp"
#include "solver/reference_element.hpp"
#include "study/sliding_study.hpp"

namespace {

using Samples = std::vector<std::pair<double, double>>;  // (H.M_hat A/m, volume m^3), sorted

double quantile_step(const Samples& v, double f, double total) {
  double acc = 0;
  for (const auto& p : v)
    if ((acc += p.second) >= f * total) return p.first;
  return v.back().first;
}
double quantile_interp(const Samples& v, double f, double total) {
  // Each sample's value at the middle of its cumulative-volume interval, linear between.
  const double t = f * total;
  double acc = 0, prev_mid = 0, prev_val = v.front().first;
  for (size_t i = 0; i < v.size(); ++i) {
    const double mid = acc + 0.5 * v[i].second;
    if (mid >= t) {
      if (i == 0) return v[0].first;
      return prev_val + (v[i].first - prev_val) * (t - prev_mid) / (mid - prev_mid);
    }
    acc += v[i].second, prev_mid = mid, prev_val = v[i].first;
  }
  return v.back().first;
}
double cvar(const Samples& v, double f, double total) {
  const double t = f * total;
  double acc = 0, sum = 0;
  for (const auto& p : v) {
    const double take = std::min(p.second, t - acc);
    sum += take * p.first, acc += take;
    if (acc >= t) break;
  }
  return sum / t;
}
double share_below(const Samples& v, double knee, double total) {
  double below = 0;
  for (const auto& p : v) {
    if (!(p.first < knee)) break;
    below += p.second;
  }
  return below / total;
}

constexpr int kEst = 7;
const char* kNames[kEst] = {"elem-step", "elem-interp", "quad-interp", "elem-cvar", "quad-cvar", "share-elem%", "share-quad%"};

}  // namespace

int main(int argc, char** argv) {
  zg::keep_freed_memory_in_the_heap();  // as zgear does (common/allocator_policy.hpp)
  using namespace zg;
  const std::string file = argc > 1 ? argv[1] : std::string(ZGEAR_DATA_DIR) + "/../designs/ztva-prototype.yaml";
  const std::string preset = argc > 2 ? argv[2] : "coarse";
  const int N = argc > 3 ? std::atoi(argv[3]) : 12;
  const double fraction = argc > 4 ? std::atof(argv[4]) : 0.005;
  std::vector<std::pair<std::string, double>> steps;  // key, step in its unit
  for (int i = 5; i < argc; ++i) {
    const std::string a = argv[i];
    const auto colon = a.find(':');
    steps.push_back({a.substr(0, colon), std::atof(a.substr(colon + 1).c_str())});
  }
  if (steps.empty()) steps = {{"stator.r_outer_mm", 1e-3}, {"stator.housing.r_outer_mm", 1e-3}};
  std::vector<double> base_values;
  std::printf("%s, mesh %s, fraction %.4f, moving", file.c_str(), preset.c_str(), fraction);
  for (const auto& [key, step] : steps) {
    base_values.push_back(gear::design_number(file, {}, key, "bench_demag_noise"));
    std::printf(" %s by k x %g", key.c_str(), step);
  }
  std::printf("\n");
  std::vector<std::vector<double>> results(kEst);
  for (int k = 0; k < N; ++k) {
    std::vector<std::string> set;
    for (size_t i = 0; i < steps.size(); ++i)
    {
      char v[64];
      std::snprintf(v, sizeof v, "%.12g", base_values[i] + k * steps[i].second);
      set.push_back(steps[i].first + "=" + v);
    }
    gear::GearDesign d = gear::load_gear_design_with(file, set);
    gear::set_mesh_preset(d, gear::parse_mesh_preset(preset));
    const model::RegionsModel cell = gear::expand_gear(d, gear::Scope::Cell);
    std::map<int, double> knee;  // label -> H.M_hat at the knee (negative)
    for (size_t l = 0; l < cell.regions.size(); ++l) {
      const model::Material& m = cell.material_of(cell.regions[l]);
      if (m.type == model::Material::Type::Magnet && m.Hcj > 0) knee[static_cast<int>(l)] = -m.knee();
    }
    std::vector<double> worst(kEst, 1e300);
    std::string worst_where;
    int pos_now = 0;
    study::StudyOptions so;
    so.force_check = false;
    so.newton = gear::gear_newton_options();
    if (const char* t = std::getenv("BENCH_RESIDUAL_TOL")) so.newton.residual_tol = std::atof(t);
    const std::string stage = std::getenv("BENCH_STAGE") ? std::getenv("BENCH_STAGE") : "input";
    study::SlidingStudy st(cell, so, stage);
    st.set_visitor([&](const solver::MagnetostaticSystem& sys, const Eigen::VectorXd& x, int) {
      const std::vector<double> A = sys.field_values(x);
      std::map<int, Samples> elem, quad;
      const auto& corners = sys.space().corners;
      for (size_t e = 0; e < sys.labels().size(); ++e) {
        const int label = sys.labels()[e];
        if (!knee.count(label)) continue;
        const solver::MaterialLaw& law = sys.physics_of_element(static_cast<int>(e)).law;
        const double br = std::hypot(law.br_r, law.br_z);
        const auto& c = corners[e];
        const double area = 0.5 * std::abs((c[1].r - c[0].r) * (c[2].z - c[0].z) - (c[2].r - c[0].r) * (c[1].z - c[0].z));
        double sum = 0, wsum = 0;
        for (const solver::QuadPoint& q : solver::triangle_rule()) {
          double Br, Bz, r, z;
          sys.flux_density(static_cast<int>(e), A, q.xi, q.eta, Br, Bz, r, z);
          const solver::MaterialPoint p = solver::evaluate(law, Br, Bz);
          const double h = (p.Hr * law.br_r + p.Hz * law.br_z) / br;
          const double vol = 2 * M_PI * r * 2 * q.weight * area;
          quad[label].push_back({h, vol});
          sum += h * vol, wsum += vol;
        }
        elem[label].push_back({sum / wsum, wsum});
      }
      for (auto& [label, ve] : elem) {
        Samples& vq = quad[label];
        std::sort(ve.begin(), ve.end()), std::sort(vq.begin(), vq.end());
        double te = 0, tq = 0;
        for (const auto& p : ve) te += p.second;
        for (const auto& p : vq) tq += p.second;
        const double kn = knee[label];
        const double est[kEst] = {quantile_step(ve, fraction, te) - kn, quantile_interp(ve, fraction, te) - kn,
                                  quantile_interp(vq, fraction, tq) - kn, cvar(ve, fraction, te) - kn,
                                  cvar(vq, fraction, tq) - kn, -100 * share_below(ve, kn, te), -100 * share_below(vq, kn, tq)};
        if (est[2] < worst[2]) worst_where = cell.regions[label].name + "@" + std::to_string(pos_now);
        for (int i = 0; i < kEst; ++i) worst[i] = std::min(worst[i], est[i]);
      }
    });
    st.setup();
    // The input over a tooth pitch in 4 positions, or the fast stage over its pole-pair
    // pitch in 8 (as a sizing search samples its curve).
    const double pitch = stage == "input" ? d.tooth_pitch() : 2 * d.L / d.fast.poles;
    const int positions = stage == "input" ? 4 : 8;
    for (int p = 0; p < positions; ++p) pos_now = p, st.solve_at(pitch * p / positions);
    std::printf("k %2d  unknowns %6d (quad worst %s):", k, st.unknowns(), worst_where.c_str());
    for (int i = 0; i < kEst; ++i) {
      const double v = i < 5 ? worst[i] * 1e-3 : -worst[i];
      results[i].push_back(v);
      std::printf(" %s %.2f", kNames[i], v);
    }
    std::printf("\n");
    std::fflush(stdout);
  }
  std::printf("%-12s %10s %10s  (margins kA/m, shares %% of a magnet's volume)\n", "estimator", "mean", "std");
  for (int i = 0; i < kEst; ++i) {
    double m = 0, s = 0;
    for (double v : results[i]) m += v;
    m /= N;
    for (double v : results[i]) s += (v - m) * (v - m);
    std::printf("%-12s %10.3f %10.3f\n", kNames[i], m, std::sqrt(s / std::max(1, N - 1)));
  }
  return 0;
}
