#include "study/eddy_damping.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "solver/constants.hpp"
#include "solver/field_gram.hpp"

namespace zg::study {
namespace {

// The largest secant permeability B / (mu0 H) of a material (the skin depth's worst case).
double largest_mu_r(const model::Material& m) {
  if (m.type == model::Material::Type::Linear) return m.mu_r;
  if (m.type == model::Material::Type::Magnet) return m.mu_rec;
  double best = 1;
  if (m.curve)
    for (size_t i = 1; i < m.curve->B_table().size(); ++i)
      best = std::max(best, m.curve->B_table()[i] / (solver::kMu0 * m.curve->H_table()[i]));
  return best;
}

}  // namespace

double skin_depth(double conductivity, double mu_r, double frequency_Hz) {
  if (!(conductivity > 0) || !(frequency_Hz > 0)) return std::numeric_limits<double>::infinity();
  return std::sqrt(2 / (2 * solver::kPi * frequency_Hz * solver::kMu0 * mu_r * conductivity));
}

EddyDamping eddy_damping(SlidingStudy& st, const std::map<std::string, double>& at,
                         const std::vector<std::string>& stages, double step) {
  const model::RegionsModel& m = st.model();
  if (!(step > 0)) throw std::invalid_argument("eddy_damping: the step must be positive");
  for (const auto& s : stages)
    if (m.body_index(s) < 0) throw std::invalid_argument("eddy_damping: no body named '" + s + "'");
  EddyDamping out;
  out.stages = stages, out.step = step;
  const int ns = static_cast<int>(stages.size());
  // The conductors: regions of a body whose material conducts and is not laminated.
  std::map<int, double> sigma_of_label;
  std::vector<int> labels;
  for (size_t i = 0; i < m.regions.size(); ++i) {
    const auto& g = m.regions[i];
    const auto mat = std::find_if(m.materials.begin(), m.materials.end(), [&](const auto& x) { return x.name == g.material; });
    if (g.body.empty() || mat == m.materials.end() || !(mat->conductivity > 0) || mat->laminated) continue;
    sigma_of_label[static_cast<int>(i)] = mat->conductivity;
    labels.push_back(static_cast<int>(i));
    ConductorDamping c;
    c.region = g.name, c.body = g.body, c.material = g.material, c.conductivity = mat->conductivity;
    c.mu_r = largest_mu_r(*mat);
    c.thickness = std::min(g.r1 - g.r0, g.z1 - g.z0);
    out.conductors.push_back(c);
  }
  // D_j A on the unknowns every position shares, by central differences.
  std::vector<Eigen::VectorXd> D;
  for (const auto& s : stages) {
    std::map<std::string, double> p = at, q = at;
    p[s] += step, q[s] -= step;
    st.solve_at(q);
    const Eigen::VectorXd a = st.common_solution();
    st.solve_at(p);
    const Eigen::VectorXd b = st.common_solution();
    if (a.size() != b.size()) throw std::logic_error("eddy_damping: the shared unknowns changed between positions");
    D.push_back((b - a) / (2 * step));
  }
  std::map<int, Eigen::MatrixXd> G;
  st.set_visitor([&](const solver::MagnetostaticSystem& sys, const Eigen::VectorXd&, int strip_elements) {
    G = solver::weighted_gram(sys, D, sigma_of_label, strip_elements);
  });
  try {
    st.solve_at(at);
  } catch (...) {
    st.set_visitor({});
    throw;
  }
  st.set_visitor({});
  out.C = Eigen::MatrixXd::Zero(ns, ns);
  for (size_t k = 0; k < labels.size(); ++k) {
    const auto it = G.find(labels[k]);
    out.conductors[k].C = it == G.end() ? Eigen::MatrixXd::Zero(ns, ns) : it->second;
    out.C += out.conductors[k].C;
  }
  return out;
}

}  // namespace zg::study
