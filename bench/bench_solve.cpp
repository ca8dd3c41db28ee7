// Benchmark of one whole magnetostatic study (mesh, discrete system, Newton, forces) on a
// three-body nonlinear model — two N48H-like magnet rings and an AISI 1010 washer — at
// about 5 k, 20 k, 80 k and 200 k unknowns, with each linear solver (CHOLMOD supernodal and
// Eigen SimplicialLDLT), so that cholmod_crossover (solver/linear_solver.cpp) can be set
// from measurement. Also: the same model with linear materials at ~20 k, and the cost of
// the energy-difference force check once at ~20 k.
//
// Run single-threaded, as the targets are stated:
//   OMP_THREAD_LIMIT=1 OMP_WAIT_POLICY=passive OPENBLAS_NUM_THREADS=1 ./bench_solve [order]
//
// Columns: mesh (mesher), setup (FE space, pattern, force masks incl. their Laplace solve),
// assemble / analyse / factorise / solve (Newton's), forces (final Maxwell stress and
// co-energy), wall (the whole study by the clock: it also holds what the study's own
// t_total does not count, e.g. the force evaluations of Newton's force criterion and the
// line-search energies), cpu (its process CPU time), wall/(f+s) = wall / (factorise + solve).
// Each row is the least-wall-time run of 3 (the machine is shared). Then the linear algebra
// alone (CPU time, least of 5), per factorisation, for the crossover.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "common/allocator_policy.hpp"
#include "solver/linear_solver.hpp"

#include "model/material_library.hpp"
#include "model/regions_model.hpp"
#include "study/magnetostatic_study.hpp"

using namespace zg;

namespace {

constexpr double mm = 1e-3;

model::Region ring(const std::string& name, const std::string& material, double r0, double r1, double z0, double z1,
                   double angle_deg, bool magnetised) {
  model::Region g;
  g.name = name, g.body = name, g.material = material;
  g.r0 = r0, g.r1 = r1, g.z0 = z0, g.z1 = z1;
  g.has_magnetization = magnetised;
  g.magnetization_angle = angle_deg * M_PI / 180;
  return g;
}

// Two attracting rings 2 mm apart and a 2 mm washer 1 mm beyond the second (it saturates
// to ~1.9 T); open boundary at 150 mm. `linear`: the washer is mu_r = 1000 instead.
model::RegionsModel three_body_model(bool linear) {
  model::RegionsModel m;
  m.file = "<bench>";
  model::Material pm;
  pm.name = "pm", pm.type = model::Material::Type::Magnet, pm.Br = 1.39, pm.mu_rec = 1.05;
  model::Material steel;
  steel.name = "steel";
  if (linear) {
    steel.type = model::Material::Type::Linear, steel.mu_r = 1000;
  } else {
    steel.type = model::Material::Type::BHTable, steel.curve = model::shipped_bh_table("aisi1010");
  }
  m.materials = {pm, steel};
  m.regions.push_back(ring("A", "pm", 10 * mm, 20 * mm, 0, 10 * mm, 90, true));
  m.regions.push_back(ring("B", "pm", 10 * mm, 20 * mm, 12 * mm, 22 * mm, 90, true));
  m.regions.push_back(ring("C", "steel", 8 * mm, 22 * mm, 23 * mm, 25 * mm, 0, false));
  m.bodies = {"A", "B", "C"};
  m.boundary.type = model::Boundary::Type::Open;
  m.boundary.radius = 150 * mm;
  m.boundary.z_centre = 12.5 * mm;
  m.mesh.size = 2 * mm;
  m.mesh.min_size = 2 * mm / 8;
  return m;
}

// Unknowns of an order-p space on the mesh for global size h (min size h / 8), counted
// from the mesh alone: P2 nodes = V + E, E = V + T - 1 (Euler, a simply connected domain),
// less the ~sqrt-many boundary nodes (ignored: "about").
double estimated_unknowns(const model::RegionsModel& base, double h, int order) {
  model::RegionsModel m = base;
  m.mesh.size = h, m.mesh.min_size = h / 8;
  const mesh::TriMesh t = mesh::generate_mesh(study::mesh_spec(m, study::StudyOptions{}));
  const double V = static_cast<double>(t.nodes.size()), T = static_cast<double>(t.triangles.size());
  return order == 2 ? 2 * V + T - 1 : V;
}

// The global mesh size that gives about `target` unknowns: secant steps on log N(log h).
double size_for(const model::RegionsModel& base, double target, int order) {
  double h0 = 2 * mm, n0 = estimated_unknowns(base, h0, order);
  double h1 = h0 * std::sqrt(n0 / target), n1 = estimated_unknowns(base, h1, order);
  for (int it = 0; it < 8 && std::abs(n1 / target - 1) > 0.03; ++it) {
    const double slope = std::log(n1 / n0) / std::log(h1 / h0);
    const double h2 = h1 * std::exp(std::log(target / n1) / (std::abs(slope) > 0.2 ? slope : -2.0));
    h0 = h1, n0 = n1;
    h1 = std::clamp(h2, h1 / 8, h1 * 8);
    n1 = estimated_unknowns(base, h1, order);
  }
  return h1;
}

struct Row {
  study::StudyResult r;
  double wall = 0, cpu = 0;
};

int g_repeat = 3;

double cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}
double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The best (least wall time) of g_repeat runs: the machine is shared, other jobs only ever
// add wall time, and the phases (timed by the study's wall clock) of the least disturbed
// run are printed. Its process CPU time is printed too: cpu ~ wall means undisturbed.
Row run(model::RegionsModel m, double h, int order, solver::SolverChoice choice, bool force_check) {
  m.mesh.size = h, m.mesh.min_size = h / 8, m.mesh.order = order;
  study::StudyOptions opt;
  opt.force_check = force_check;
  opt.newton.linear_solver = choice;
  Row best;
  for (int k = 0; k < g_repeat; ++k) {
    const double w0 = wall_seconds(), c0 = cpu_seconds();
    study::MagnetostaticStudy s(m, opt);
    s.run();
    Row row;
    row.wall = wall_seconds() - w0, row.cpu = cpu_seconds() - c0;
    row.r = s.result();
    if (k == 0 || row.wall < best.wall) best = row;
  }
  return best;
}

// The linear algebra alone, for the crossover: the Jacobian at the solution of a study,
// factorised `reps` times by each solver (after its one symbolic analysis), the least CPU
// time kept; and one solve.
struct Factor {
  double analyse = 0, factorise = 0, solve = 0;
};
Factor time_linear_solver(const study::MagnetostaticStudy& s, solver::SolverChoice choice, int reps) {
  const auto& sys = s.system();
  Eigen::VectorXd R;
  solver::SparseMatrix K = sys.pattern();
  sys.assemble(s.solution(), R, &K);
  Factor f;
  auto lin = solver::make_symmetric_solver(choice, sys.num_dofs(), sys.space().order);
  double c0 = cpu_seconds();
  lin->analyze(K);
  f.analyse = cpu_seconds() - c0;
  f.factorise = 1e300, f.solve = 1e300;
  for (int k = 0; k < reps; ++k) {
    c0 = cpu_seconds();
    lin->factorize(K);
    f.factorise = std::min(f.factorise, cpu_seconds() - c0);
    c0 = cpu_seconds();
    const Eigen::VectorXd x = lin->solve(R);
    f.solve = std::min(f.solve, cpu_seconds() - c0);
    if (!std::isfinite(x.norm())) std::printf("  (non-finite solve)\n");
  }
  return f;
}

void header() {
  std::printf("%-10s %9s %7s %7s %8s %8s %9s %7s %7s %6s %7s %7s %7s %9s  %s\n", "case", "unknowns", "mesh s",
              "setup s", "assem s", "analys s", "factor s", "solve s", "force s", "Newton", "total s", "wall s",
              "cpu s", "wall/(f+s)", "linear solver");
}

void print(const char* name, const Row& w) {
  const auto& r = w.r;
  const auto& n = r.newton;
  std::printf("%-10s %9d %7.3f %7.3f %8.3f %8.3f %9.3f %7.3f %7.3f %6d %7.3f %7.3f %7.3f %9.2f  %s\n", name,
              r.unknowns, r.t_mesh, r.t_setup, n.time_assemble, r.t_analyze, n.time_factorize, n.time_solve,
              r.t_forces, n.iterations, r.t_total, w.wall, w.cpu, w.wall / (n.time_factorize + n.time_solve),
              n.linear_solver.c_str());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  zg::keep_freed_memory_in_the_heap();  // as zgear does (common/allocator_policy.hpp)
  const int order = argc > 1 ? std::atoi(argv[1]) : 2;
  if (argc > 2) g_repeat = std::max(1, std::atoi(argv[2]));
  if (order != 1 && order != 2) {
    std::fprintf(stderr, "usage: bench_solve [order 1|2] [repeats, default 3]\n");
    return 2;
  }
  for (const char* v : {"OMP_THREAD_LIMIT", "OMP_WAIT_POLICY", "OPENBLAS_NUM_THREADS"}) {
    const char* e = std::getenv(v);
    std::printf("%s=%s ", v, e ? e : "(unset)");
  }
  std::printf("\nbest of %d runs per row; order %d; three-body nonlinear model (2 magnet rings + AISI 1010 washer), "
              "open boundary\n", g_repeat, order);
  std::printf("cholmod_crossover(%d) = %d unknowns (Auto uses CHOLMOD at and above it)\n\n", order,
              solver::cholmod_crossover(order));
  const model::RegionsModel nonlinear = three_body_model(false);
  // 40 k is not asked for by the task: it brackets the crossover.
  constexpr int kSizes = 5;
  const double targets[kSizes] = {5e3, 20e3, 40e3, 80e3, 200e3};
  double h_at[kSizes], n_at[kSizes], chol_at[kSizes], ldlt_at[kSizes];
  for (int i = 0; i < kSizes; ++i) h_at[i] = size_for(nonlinear, targets[i], order);
  // Warm-up (page faults, first-touch allocations, lazily loaded libraries) off the record.
  (void)run(nonlinear, h_at[0], order, solver::SolverChoice::EigenLDLT, false);
  header();
  for (int i = 0; i < kSizes; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "nl %.0fk", targets[i] / 1e3);
    std::printf("%-10s (global mesh size %.3f mm)\n", "", h_at[i] / mm);
    print(name, run(nonlinear, h_at[i], order, solver::SolverChoice::Cholmod, false));
    print(name, run(nonlinear, h_at[i], order, solver::SolverChoice::EigenLDLT, false));
  }
  std::printf("\nlinear algebra alone (Jacobian at the solution; CPU ms, least of 5 factorisations):\n");
  std::printf("  %9s %12s %12s %12s %12s %12s %12s %7s\n", "unknowns", "chol analyse", "chol factor", "chol solve",
              "ldlt analyse", "ldlt factor", "ldlt solve", "ratio");
  for (int i = 0; i < kSizes; ++i) {
    model::RegionsModel m = nonlinear;
    m.mesh.size = h_at[i], m.mesh.min_size = h_at[i] / 8, m.mesh.order = order;
    study::StudyOptions opt;
    opt.force_check = false;
    study::MagnetostaticStudy s(m, opt);
    s.setup();
    s.solve();
    const Factor c = time_linear_solver(s, solver::SolverChoice::Cholmod, 5);
    const Factor l = time_linear_solver(s, solver::SolverChoice::EigenLDLT, 5);
    n_at[i] = s.result().unknowns, chol_at[i] = c.factorise, ldlt_at[i] = l.factorise;
    std::printf("  %9.0f %12.1f %12.1f %12.2f %12.1f %12.1f %12.2f %7.2f\n", n_at[i], 1e3 * c.analyse, 1e3 * c.factorise,
                1e3 * c.solve, 1e3 * l.analyse, 1e3 * l.factorise, 1e3 * l.solve, c.factorise / l.factorise);
    std::fflush(stdout);
  }
  // Where CHOLMOD becomes faster: log-log interpolation of the factorisation-time ratio
  // between the two sizes where it first crosses 1.
  bool found = false;
  for (int i = 0; i + 1 < kSizes && !found; ++i) {
    const double q0 = std::log(chol_at[i] / ldlt_at[i]), q1 = std::log(chol_at[i + 1] / ldlt_at[i + 1]);
    if (q0 > 0 && q1 <= 0) {
      const double t = q0 / (q0 - q1);
      std::printf("measured crossover: CHOLMOD factorises faster from ~%.0f unknowns (order %d)\n",
                  std::exp(std::log(n_at[i]) + t * (std::log(n_at[i + 1]) - std::log(n_at[i]))), order);
      found = true;
    }
  }
  if (!found) std::printf("measured crossover: not bracketed by these sizes\n");
  std::printf("\nall-linear materials (washer mu_r = 1000), ~20k:\n");
  header();
  const model::RegionsModel linear = three_body_model(true);
  const double h_lin = size_for(linear, 20e3, order);
  print("lin 20k", run(linear, h_lin, order, solver::SolverChoice::Cholmod, false));
  print("lin 20k", run(linear, h_lin, order, solver::SolverChoice::EigenLDLT, false));
  std::printf("\nforce check (energy differences, 2 solves per body), nonlinear ~20k, Auto solver:\n");
  const Row c = run(nonlinear, h_at[1], order, solver::SolverChoice::Auto, true);
  header();
  print("nl+check", c);
  std::printf("force check: %.3f s, %d Newton steps over %zu bodies x 2 displaced solves\n", c.r.t_check,
              c.r.check_solves, c.r.bodies.size());
  for (const auto& b : c.r.bodies)
    std::printf("  body %s: fz %+.6f N, fz_check %+.6f N (%+.1e)\n", b.name.c_str(), b.fz, b.fz_check,
                b.fz_check / b.fz - 1);
  return 0;
}
