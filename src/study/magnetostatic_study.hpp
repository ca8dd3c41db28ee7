// One magnetostatic solve of a regions model, as a study with named steps (in the manner
// of deal.II's tutorial programs): setup (geometry -> mesh -> discrete system), solve
// (Newton), compute_forces (weighted Maxwell stress, checked by energy differences).
#pragma once
#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "mesh/tri_mesh.hpp"
#include "model/regions_model.hpp"
#include "solver/body_forces.hpp"
#include "solver/magnetostatic_system.hpp"
#include "solver/newton_solver.hpp"

namespace zg::study {

struct StudyOptions {
  double mesh_size = 0;     // m; > 0 overrides the model's global size
  int refine = 0;           // halves every mesh size this many times
  int order = 0;            // element order; 0: the model's
  bool force_check = true;  // also the energy-difference force (2 extra solves per body)
  solver::NewtonOptions newton;
};

struct BodyForce {
  std::string name;
  double fz = 0;        // weighted Maxwell stress tensor (N)
  double fz_check = 0;  // energy difference under a virtual displacement (N); NaN if skipped
};

struct StudyResult {
  std::vector<BodyForce> bodies;
  double coenergy = 0;  // J
  int nodes = 0, triangles = 0, unknowns = 0, order = 0;
  solver::NewtonReport newton;
  int check_solves = 0;
  double t_mesh = 0, t_setup = 0, t_analyze = 0, t_forces = 0, t_check = 0, t_total = 0;
  std::vector<std::string> warnings;
};

// Region labels -> solver physics; shared by every study that solves a regions model.
std::vector<solver::RegionPhysics> region_physics(const model::RegionsModel& m);
mesh::MeshSpec mesh_spec(const model::RegionsModel& m, const StudyOptions& opt);
solver::BoundarySpec boundary_spec(const model::RegionsModel& m);

class MagnetostaticStudy {
 public:
  MagnetostaticStudy(model::RegionsModel model, StudyOptions options);
  void setup();
  void solve();
  void compute_forces();
  void run() { setup(), solve(), compute_forces(); }

  const StudyResult& result() const { return result_; }
  const model::RegionsModel& model() const { return model_; }
  const mesh::TriMesh& mesh() const { return mesh_; }
  const solver::MagnetostaticSystem& system() const { return *system_; }
  const Eigen::VectorXd& solution() const { return x_; }
  // Body index per label + 1 (-1: vacuum), the bookkeeping forces need.
  const std::vector<int>& body_of_label() const { return body_of_label_; }

 private:
  double energy_difference_force(int body);

  model::RegionsModel model_;
  StudyOptions opt_;
  mesh::MeshSpec spec_;
  mesh::TriMesh mesh_;
  std::unique_ptr<solver::MagnetostaticSystem> system_;
  std::unique_ptr<solver::NewtonSolver> newton_;
  std::unique_ptr<solver::ForceMasks> masks_;
  std::vector<int> body_of_label_;
  Eigen::VectorXd x_;
  StudyResult result_;
};

// Co-energy int (B.H - psi) dV (J).
double coenergy(const solver::MagnetostaticSystem& system, const Eigen::VectorXd& x);

}  // namespace zg::study
