// The discrete axisymmetric magnetostatic problem (GetDP's "formulation"): unknown the
// azimuthal vector potential A(r, z), with B_r = -dA/dz and B_z = dA/dr + A/r.
// The FE solution minimises
//     Pi(A) = 2 pi int [ psi(B) - J A ] r dr dz  (+ the open-boundary term),
// so the residual is dPi/dA and the Jacobian its symmetric second derivative. Every
// element integral carries the weight 2 pi r: energies and forces are for the whole ring.
//
// Element geometry is recomputed from node positions on every pass (it is cheap), so a
// mesh whose nodes move with fixed topology — a virtual displacement, a sliding stage —
// keeps its sparsity pattern and its symbolic factorisation.
#pragma once
#include <Eigen/Sparse>
#include <memory>
#include <vector>

#include "solver/fe_space.hpp"
#include "solver/material_law.hpp"
#include "solver/sparsity_pattern.hpp"

namespace zg::solver {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

struct RegionPhysics {
  MaterialLaw law = MaterialLaw::air();
  double current_density = 0;  // azimuthal J (A/m^2)
};

// The terms of elements whose shape, material and sources stay the same from one system to
// the next (a sliding study's strips translate rigidly along z; the axisymmetric weight
// depends on r only): a linear element's matrix and its residual at zero, computed once.
// Clear it (reset()) when the materials change.
struct ElementCache {
  int npe = 0;
  std::vector<char> ready;
  std::vector<double> matrix, offset;  // per element npe x npe (lower triangle used), npe
  void reset() { ready.assign(ready.size(), 0); }
};

class MagnetostaticSystem {
 public:
  // physics[label + 1] describes the triangles of that label (label -1: background air).
  MagnetostaticSystem(const mesh::TriMesh& mesh, const mesh::Domain& domain,
                      const BoundarySpec& bc, int order, std::vector<RegionPhysics> physics);
  // From a prepared space (e.g. sliding strips joined by a band); no open boundary. With
  // `leading` (the pattern of this space's first elements, e.g. the strips' at another
  // position: solver/sparsity_pattern.hpp), only the other elements' entries are sorted in.
  MagnetostaticSystem(FeSpace space, std::vector<int> labels, std::vector<RegionPhysics> physics,
                      const LeadingPattern* leading = nullptr);

  const FeSpace& space() const { return space_; }
  int num_dofs() const { return space_.num_dofs; }
  bool is_linear() const { return linear_; }
  const std::vector<int>& labels() const { return labels_; }
  const RegionPhysics& physics_of_element(int e) const { return physics_[labels_[e] + 1]; }
  const std::vector<RegionPhysics>& physics() const { return physics_; }
  void set_physics(std::vector<RegionPhysics> physics);

  // The lower triangle of the Jacobian's sparsity pattern (values zero).
  const SparseMatrix& pattern() const { return pattern_; }

  // R = dPi/dx and, if K is given, the Jacobian (lower triangle) into the fixed pattern.
  void assemble(const Eigen::VectorXd& x, Eigen::VectorXd& R, SparseMatrix* K) const;
  double energy(const Eigen::VectorXd& x) const;
  // R and K (as assemble gave them at x_old) brought to x_new, which differs from x_old
  // only on unknowns of `elements` (elements_touching): a local step's re-assembly.
  void update(const Eigen::VectorXd& x_old, const Eigen::VectorXd& x_new, const std::vector<int>& elements,
              Eigen::VectorXd& R, SparseMatrix* K) const;
  std::vector<int> elements_touching(const std::vector<int>& dofs) const;
  // Adds the terms of `elements` at x to R (sized) and K (the pattern's), zeroing nothing.
  void assemble_elements(const Eigen::VectorXd& x, const std::vector<int>& elements, Eigen::VectorXd& R,
                         SparseMatrix* K) const;

  // Nodal A (Wb/m) from the unknowns, applying constraints and anti-periodic signs (for
  // output: what each node's own position sees).
  std::vector<double> node_values(const Eigen::VectorXd& x) const;
  // The values elements are evaluated from: per node the value of its unknown, unsigned
  // (an element applies its own local signs).
  std::vector<double> field_values(const Eigen::VectorXd& x) const;

  // Flux density at reference point (xi, eta) of element e, given field_values(); also
  // returns the point's (r, z) in the element's own frame.
  void flux_density(int e, const std::vector<double>& A, double xi, double eta, double& Br,
                    double& Bz, double& r, double& z) const;

  // Keep the linear terms of elements 0 .. elements-1 in `cache` (shared by the systems of
  // one sliding study, whose first elements are its strips' at every position).
  void use_element_cache(std::shared_ptr<ElementCache> cache, int elements);

  // New vertex positions, same topology (mid nodes follow).
  void move_vertices(const std::vector<mesh::Point>& vertices);

 private:
  struct ElementGeometry {
    double r[3], z[3];
    double jinv[2][2];  // d(xi, eta)/d(r, z)
    double detj;
  };
  ElementGeometry geometry(int e) const;
  void init(std::vector<RegionPhysics> physics, const LeadingPattern* leading = nullptr);
  // Element e's local residual (and lower-triangle Jacobian, if ke) at local values al.
  void element_terms(int e, const double* al, double* re, double* ke) const;
  // Element e's residual (and Jacobian) at nodal values A, times sign, into R (and K).
  void add_element(int e, const std::vector<double>& A, double sign, Eigen::VectorXd& R, SparseMatrix* K) const;

  FeSpace space_;
  std::vector<int> labels_;
  std::vector<RegionPhysics> physics_;
  bool linear_ = true;
  SparseMatrix pattern_;
  std::vector<int> scatter_;  // per element, npe*npe slots: index into values or -1
  int npe_ = 3;
  double z_centre_ = 0;  // centre of the open boundary's sphere
  std::shared_ptr<ElementCache> cache_;
  int cached_ = 0;
  // The linear elements' terms summed once per system (assemble): their Jacobian's values on
  // the pattern, their residual at A = 0; assemble adds the nonlinear elements to them.
  // Filled at the first assembly, cleared when the physics or the vertices change.
  struct LinearPart {
    bool ready = false;
    SparseMatrix K;
    Eigen::VectorXd offset;
    std::vector<int> nonlinear_elements;
  };
  mutable LinearPart linear_part_;
  void sum_linear_part() const;
  // Reference shape tables at the quadrature points.
  std::vector<double> refN_, refdx_, refde_;
};

}  // namespace zg::solver
