#include "solver/magnetostatic_system.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solver/constants.hpp"
#include "solver/reference_element.hpp"

namespace zg::solver {
namespace {
constexpr int kMaxNpe = 6;
// Three-point Gauss-Legendre on [0, 1] for boundary edges.
constexpr double kGl3x[3] = {0.1127016653792583, 0.5, 0.8872983346207417};
constexpr double kGl3w[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};

// Edge shape functions at parameter t in [0, 1]: end a, end b, mid.
void edge_shapes(int order, double t, double* N) {
  if (order == 1) {
    N[0] = 1 - t, N[1] = t, N[2] = 0;
  } else {
    N[0] = (1 - t) * (1 - 2 * t), N[1] = t * (2 * t - 1), N[2] = 4 * t * (1 - t);
  }
}
}  // namespace

MagnetostaticSystem::MagnetostaticSystem(const mesh::TriMesh& mesh, const mesh::Domain& domain,
                                         const BoundarySpec& bc, int order,
                                         std::vector<RegionPhysics> physics)
    : space_(build_fe_space(mesh, domain, bc, order)), labels_(mesh.labels) {
  if (bc.outer == BoundarySpec::Outer::Asymptotic && domain.kind != mesh::Domain::Kind::HalfDisk)
    throw std::invalid_argument("the open-boundary condition needs a half-disk domain");
  if (bc.outer != BoundarySpec::Outer::Asymptotic) space_.outer_edges.clear();
  z_centre_ = domain.z_centre;
  init(std::move(physics));
}

MagnetostaticSystem::MagnetostaticSystem(FeSpace space, std::vector<int> labels, std::vector<RegionPhysics> physics,
                                         const LeadingPattern* leading)
    : space_(std::move(space)), labels_(std::move(labels)) {
  space_.outer_edges.clear();
  init(std::move(physics), leading);
}

void MagnetostaticSystem::init(std::vector<RegionPhysics> physics, const LeadingPattern* leading) {
  const int order = space_.order;
  npe_ = nodes_per_triangle(order);
  for (int l : labels_)
    if (l + 1 < 0 || l + 1 >= static_cast<int>(physics.size()))
      throw std::invalid_argument("no physics given for mesh label " + std::to_string(l));
  set_physics(std::move(physics));
  const auto& rule = triangle_rule();
  for (const auto& q : rule) {
    double N[kMaxNpe], dx[kMaxNpe], de[kMaxNpe];
    shape_functions(order, q.xi, q.eta, N, dx, de);
    for (int i = 0; i < npe_; ++i) {
      refN_.push_back(N[i]);
      refdx_.push_back(dx[i]);
      refde_.push_back(de[i]);
    }
  }
  ElementPattern p = leading ? element_pattern(space_, *leading) : element_pattern(space_);
  pattern_ = std::move(p.pattern);
  scatter_ = std::move(p.scatter);
}

void MagnetostaticSystem::set_physics(std::vector<RegionPhysics> physics) {
  physics_ = std::move(physics);
  linear_part_ = {};
  linear_ = std::none_of(physics_.begin(), physics_.end(), [](const RegionPhysics& p) {
    return p.law.kind == MaterialLaw::Kind::Nonlinear;
  });
}

MagnetostaticSystem::ElementGeometry MagnetostaticSystem::geometry(int e) const {
  ElementGeometry g;
  for (int k = 0; k < 3; ++k) g.r[k] = space_.corners[e][k].r, g.z[k] = space_.corners[e][k].z;
  const double a = g.r[1] - g.r[0], b = g.r[2] - g.r[0];  // dr/dxi, dr/deta
  const double c = g.z[1] - g.z[0], d = g.z[2] - g.z[0];  // dz/dxi, dz/deta
  g.detj = a * d - b * c;
  g.jinv[0][0] = d / g.detj, g.jinv[0][1] = -b / g.detj;  // dxi/dr, dxi/dz
  g.jinv[1][0] = -c / g.detj, g.jinv[1][1] = a / g.detj;  // deta/dr, deta/dz
  return g;
}


std::vector<double> MagnetostaticSystem::field_values(const Eigen::VectorXd& x) const {
  std::vector<double> A(space_.nodes.size(), 0.0);
  for (size_t i = 0; i < A.size(); ++i)
    if (space_.dof[i] >= 0) A[i] = x[space_.dof[i]];
  return A;
}

std::vector<double> MagnetostaticSystem::node_values(const Eigen::VectorXd& x) const {
  std::vector<double> A(space_.nodes.size(), 0.0);
  for (size_t i = 0; i < A.size(); ++i)
    if (space_.dof[i] >= 0) A[i] = space_.sign[i] * x[space_.dof[i]];
  return A;
}

void MagnetostaticSystem::flux_density(int e, const std::vector<double>& A, double xi, double eta,
                                       double& Br, double& Bz, double& r, double& z) const {
  const ElementGeometry g = geometry(e);
  double N[kMaxNpe], dx[kMaxNpe], de[kMaxNpe];
  shape_functions(space_.order, xi, eta, N, dx, de);
  r = g.r[0] + (g.r[1] - g.r[0]) * xi + (g.r[2] - g.r[0]) * eta;
  z = g.z[0] + (g.z[1] - g.z[0]) * xi + (g.z[2] - g.z[0]) * eta;
  const auto& el = space_.elements[e];
  const auto& sg = space_.local_sign[e];
  double a = 0, dadr = 0, dadz = 0;
  for (int i = 0; i < npe_; ++i) {
    const double v = sg[i] * A[el[i]];
    a += v * N[i];
    dadr += v * (dx[i] * g.jinv[0][0] + de[i] * g.jinv[1][0]);
    dadz += v * (dx[i] * g.jinv[0][1] + de[i] * g.jinv[1][1]);
  }
  Br = -dadz;
  Bz = dadr + (r > 1e-12 ? a / r : dadr);  // on the axis A/r -> dA/dr
}

void MagnetostaticSystem::element_terms(int e, const double* al, double* re, double* ke) const {
  const auto& rule = triangle_rule();
  const int nq = static_cast<int>(rule.size());
  double cr[kMaxNpe], cz[kMaxNpe];
  const ElementGeometry g = geometry(e);
  const RegionPhysics& ph = physics_[labels_[e] + 1];
  std::fill(re, re + npe_, 0.0);
  if (ke) std::fill(ke, ke + npe_ * npe_, 0.0);
  for (int q = 0; q < nq; ++q) {
    const double* N = &refN_[q * npe_];
    const double* dx = &refdx_[q * npe_];
    const double* de = &refde_[q * npe_];
    const double r = g.r[0] + (g.r[1] - g.r[0]) * rule[q].xi + (g.r[2] - g.r[0]) * rule[q].eta;
    const double w = 2 * kPi * r * std::abs(g.detj) * rule[q].weight;
    double Br = 0, Bz = 0;
    for (int i = 0; i < npe_; ++i) {
      const double dr = dx[i] * g.jinv[0][0] + de[i] * g.jinv[1][0];
      const double dz = dx[i] * g.jinv[0][1] + de[i] * g.jinv[1][1];
      cr[i] = -dz;
      cz[i] = dr + N[i] / r;
      Br += al[i] * cr[i];
      Bz += al[i] * cz[i];
    }
    const MaterialPoint mp = evaluate(ph.law, Br, Bz, false);
    for (int i = 0; i < npe_; ++i) re[i] += w * (mp.Hr * cr[i] + mp.Hz * cz[i] - ph.current_density * N[i]);
    if (!ke) continue;
    for (int i = 0; i < npe_; ++i) {
      const double tr = mp.Krr * cr[i] + mp.Krz * cz[i];
      const double tz = mp.Krz * cr[i] + mp.Kzz * cz[i];
      for (int j = 0; j <= i; ++j) ke[i * npe_ + j] += w * (tr * cr[j] + tz * cz[j]);
    }
  }
}

void MagnetostaticSystem::add_element(int e, const std::vector<double>& A, double sign, Eigen::VectorXd& R,
                                      SparseMatrix* K) const {
  double re[kMaxNpe], ke_own[kMaxNpe * kMaxNpe];
  const double* ke = ke_own;
  const auto& el = space_.elements[e];
  const auto& sg = space_.local_sign[e];
  double al[kMaxNpe];
  for (int i = 0; i < npe_; ++i) al[i] = sg[i] * A[el[i]];
  if (e < cached_ && physics_[labels_[e] + 1].law.kind != MaterialLaw::Kind::Nonlinear) {
    // A linear element's terms are affine in its values: R_e = K_e a + R_e(0), both kept.
    ElementCache& c = *cache_;
    double* kc = &c.matrix[static_cast<size_t>(e) * npe_ * npe_];
    double* r0 = &c.offset[static_cast<size_t>(e) * npe_];
    if (!c.ready[e]) {
      const double zero[kMaxNpe] = {};
      element_terms(e, zero, r0, kc);
      c.ready[e] = 1;
    }
    for (int i = 0; i < npe_; ++i) {
      double v = r0[i];
      for (int j = 0; j < npe_; ++j) v += (i >= j ? kc[i * npe_ + j] : kc[j * npe_ + i]) * al[j];
      re[i] = v;
    }
    ke = kc;
  } else {
    element_terms(e, al, re, K ? ke_own : nullptr);
  }
  for (int i = 0; i < npe_; ++i) {
    const int di = space_.dof[el[i]];
    if (di < 0) continue;
    R[di] += sign * sg[i] * re[i];
    if (!K) continue;
    for (int j = 0; j < npe_; ++j) {
      const int slot = scatter_[(e * npe_ + i) * npe_ + j];
      if (slot < 0) continue;
      const double kij = i >= j ? ke[i * npe_ + j] : ke[j * npe_ + i];
      K->valuePtr()[slot] += sign * sg[i] * sg[j] * kij;
    }
  }
}

void MagnetostaticSystem::use_element_cache(std::shared_ptr<ElementCache> cache, int elements) {
  cache_ = std::move(cache);
  cached_ = cache_ ? std::min(elements, static_cast<int>(space_.elements.size())) : 0;
  if (!cache_) return;
  const size_t n = static_cast<size_t>(cached_);
  if (cache_->ready.size() != n || cache_->npe != npe_) {
    cache_->npe = npe_;
    cache_->ready.assign(n, 0);
    cache_->matrix.assign(n * npe_ * npe_, 0.0);
    cache_->offset.assign(n * npe_, 0.0);
  }
}

std::vector<int> MagnetostaticSystem::elements_touching(const std::vector<int>& dofs) const {
  std::vector<char> in_set(space_.num_dofs, 0), taken(space_.elements.size(), 0);
  for (int d : dofs) in_set[d] = 1;
  std::vector<int> out;
  for (size_t e = 0; e < space_.elements.size(); ++e)
    for (int i = 0; i < npe_ && !taken[e]; ++i) {
      const int d = space_.dof[space_.elements[e][i]];
      if (d >= 0 && in_set[d]) taken[e] = 1, out.push_back(static_cast<int>(e));
    }
  return out;
}

void MagnetostaticSystem::update(const Eigen::VectorXd& x_old, const Eigen::VectorXd& x_new,
                                 const std::vector<int>& elements, Eigen::VectorXd& R, SparseMatrix* K) const {
  if (!space_.outer_edges.empty()) {  // the open boundary's terms are not split by element
    assemble(x_new, R, K);
    return;
  }
  const std::vector<double> a_old = field_values(x_old), a_new = field_values(x_new);
  for (int e : elements) add_element(e, a_old, -1.0, R, K), add_element(e, a_new, 1.0, R, K);
}

void MagnetostaticSystem::assemble_elements(const Eigen::VectorXd& x, const std::vector<int>& elements,
                                            Eigen::VectorXd& R, SparseMatrix* K) const {
  const std::vector<double> A = field_values(x);
  for (int e : elements) add_element(e, A, 1.0, R, K);
}

// A linear element's residual is affine in its values, R_e = K_e a + R_e(0): summed over the
// linear elements (air, magnets, the band: most of a gear cell's), R = K_lin x + R_lin(0) and
// the Jacobian's share K_lin are the same at every Newton step of a position, so they are
// summed once (at A = 0) and each assembly adds the nonlinear elements to them. The prototype
// cell on one thread: the input curve's assemblies 0.70 -> 0.61 s, the fast curve's 0.55 ->
// 0.43 s (~2.8 assemblies a position; the first pays the sum).
void MagnetostaticSystem::sum_linear_part() const {
  LinearPart& lp = linear_part_;
  lp.K = pattern_;
  std::fill(lp.K.valuePtr(), lp.K.valuePtr() + lp.K.nonZeros(), 0.0);
  lp.offset.setZero(space_.num_dofs);
  lp.nonlinear_elements.clear();
  const std::vector<double> zero(space_.nodes.size(), 0.0);
  for (size_t e = 0; e < space_.elements.size(); ++e) {
    if (physics_[labels_[e] + 1].law.kind == MaterialLaw::Kind::Nonlinear)
      lp.nonlinear_elements.push_back(static_cast<int>(e));
    else
      add_element(static_cast<int>(e), zero, 1.0, lp.offset, &lp.K);
  }
  lp.ready = true;
}

void MagnetostaticSystem::assemble(const Eigen::VectorXd& x, Eigen::VectorXd& R, SparseMatrix* K) const {
  if (!linear_part_.ready) sum_linear_part();
  const LinearPart& lp = linear_part_;
  R = lp.offset;
  R.noalias() += lp.K.selfadjointView<Eigen::Lower>() * x;
  if (K) {
    if (K->nonZeros() != pattern_.nonZeros()) *K = pattern_;
    std::copy(lp.K.valuePtr(), lp.K.valuePtr() + lp.K.nonZeros(), K->valuePtr());
  }
  const std::vector<double> A = field_values(x);
  for (int e : lp.nonlinear_elements) add_element(e, A, 1.0, R, K);
  // Open boundary (dipole order): on a sphere of radius rho a dipole field has
  // H_theta = nu0 A / rho, which enters the weak form as int (nu0/rho) A v dS.
  for (const auto& be : space_.outer_edges) {
    const auto& pa = space_.nodes[be.a];
    const auto& pb = space_.nodes[be.b];
    const int nd[3] = {be.a, be.b, be.mid};
    const double len = std::hypot(pb.r - pa.r, pb.z - pa.z);
    double ee[3][3] = {}, rv[3] = {};
    for (int q = 0; q < 3; ++q) {
      const double t = kGl3x[q];
      const double r = pa.r + t * (pb.r - pa.r), z = pa.z + t * (pb.z - pa.z);
      (void)z;
      const double rho = std::hypot(0.5 * (pa.r + pb.r), 0.5 * (pa.z + pb.z) - z_centre_);
      double N[3];
      edge_shapes(space_.order, t, N);
      const double w = 2 * kPi * r * len * kGl3w[q] * kNu0 / rho;
      double a = 0;
      for (int i = 0; i < 3; ++i)
        if (nd[i] >= 0) a += A[nd[i]] * N[i];
      for (int i = 0; i < 3; ++i) {
        rv[i] += w * a * N[i];
        for (int j = 0; j < 3; ++j) ee[i][j] += w * N[i] * N[j];
      }
    }
    for (int i = 0; i < 3; ++i) {
      if (nd[i] < 0 || space_.dof[nd[i]] < 0) continue;
      const int di = space_.dof[nd[i]];
      R[di] += rv[i];
      if (!K) continue;
      for (int j = 0; j < 3; ++j) {
        if (nd[j] < 0 || space_.dof[nd[j]] < 0) continue;
        const int dj = space_.dof[nd[j]];
        if (dj > di) continue;
        const int* beg = K->innerIndexPtr() + K->outerIndexPtr()[dj];
        const int* end = K->innerIndexPtr() + K->outerIndexPtr()[dj + 1];
        const int slot = static_cast<int>(std::lower_bound(beg, end, di) - K->innerIndexPtr());
        K->valuePtr()[slot] += ee[i][j];
      }
    }
  }
}

double MagnetostaticSystem::energy(const Eigen::VectorXd& x) const {
  const std::vector<double> A = field_values(x);
  const auto& rule = triangle_rule();
  double total = 0;
  for (size_t e = 0; e < space_.elements.size(); ++e) {
    const ElementGeometry g = geometry(static_cast<int>(e));
    const auto& el = space_.elements[e];
    const auto& sg = space_.local_sign[e];
    const RegionPhysics& ph = physics_[labels_[e] + 1];
    for (size_t q = 0; q < rule.size(); ++q) {
      const double* N = &refN_[q * npe_];
      const double* dx = &refdx_[q * npe_];
      const double* de = &refde_[q * npe_];
      const double r = g.r[0] + (g.r[1] - g.r[0]) * rule[q].xi + (g.r[2] - g.r[0]) * rule[q].eta;
      const double w = 2 * kPi * r * std::abs(g.detj) * rule[q].weight;
      double Br = 0, Bz = 0, a = 0;
      for (int i = 0; i < npe_; ++i) {
        const double dr = dx[i] * g.jinv[0][0] + de[i] * g.jinv[1][0];
        const double dz = dx[i] * g.jinv[0][1] + de[i] * g.jinv[1][1];
        const double v = sg[i] * A[el[i]];
        Br -= v * dz;
        Bz += v * (dr + N[i] / r);
        a += v * N[i];
      }
      total += w * (evaluate(ph.law, Br, Bz).psi - ph.current_density * a);
    }
  }
  for (const auto& be : space_.outer_edges) {
    const auto& pa = space_.nodes[be.a];
    const auto& pb = space_.nodes[be.b];
    const int nd[3] = {be.a, be.b, be.mid};
    const double len = std::hypot(pb.r - pa.r, pb.z - pa.z);
    const double rho = std::hypot(0.5 * (pa.r + pb.r), 0.5 * (pa.z + pb.z) - z_centre_);
    for (int q = 0; q < 3; ++q) {
      const double t = kGl3x[q];
      const double r = pa.r + t * (pb.r - pa.r);
      double N[3];
      edge_shapes(space_.order, t, N);
      double a = 0;
      for (int i = 0; i < 3; ++i)
        if (nd[i] >= 0) a += A[nd[i]] * N[i];
      total += 0.5 * 2 * kPi * r * len * kGl3w[q] * kNu0 / rho * a * a;
    }
  }
  return total;
}

void MagnetostaticSystem::move_vertices(const std::vector<mesh::Point>& vertices) {
  move_fe_nodes(space_, vertices);
  linear_part_ = {};
}

}  // namespace zg::solver
