// Benchmark: fill-reducing orderings and factorisations on the Jacobians that zgear factorises,
// and whether an ordering can be reused from one band connectivity to the next.
//
// The gear cell's fast-stage study (as the analysis's direct solves mesh it: uniform band
// lines) is solved at a few shifts; at each converged position its Newton Jacobian (lower
// triangle) is assembled and factorised by
//   - Eigen SimplicialLDLT with its own AMD (what zgear uses below solver::cholmod_crossover),
//   - CHOLMOD supernodal LL' and simplicial LDL' with CHOLMOD's default ordering choice,
//   - Eigen SimplicialLDLT on the matrix permuted by a METIS nested dissection (CHOLMOD's),
// and then with orderings computed elsewhere: the first position's AMD and METIS orderings,
// and a METIS ordering of the union of the first and the second-to-last positions' patterns
// (a "window" of shifts). Every band connectivity is a new pattern (the sliding band re-zips):
// a reused ordering saves the ordering's time if its factorisation stays cheap.
// Times are the least of 3 (ordering once), milliseconds, one thread.
// Usage: bench_orderings [design.yaml (prototype)] [shift mm ...] (default shifts: 0, one band
//        lattice step, 0.7, 1.4, 2.0, 3.3)
//   OMP_THREAD_LIMIT=1 OMP_WAIT_POLICY=passive OPENBLAS_NUM_THREADS=1 ./bench_orderings
#include <Eigen/CholmodSupport>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/allocator_policy.hpp"
#include "gear/gear_analysis.hpp"
#include "gear/gear_design.hpp"
#include "study/sliding_study.hpp"

using namespace zg;
using SpMat = Eigen::SparseMatrix<double>;
using Perm = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

struct Timing {
  double order = 0, analyse = 0, factor = 1e30, solve = 1e30;
};

template <class Factor>
Timing time_factor(Factor& f, const SpMat& lower, const Eigen::VectorXd& b) {
  Timing t;
  double t0 = now();
  f.analyzePattern(lower);
  t.analyse = now() - t0;
  for (int i = 0; i < 3; ++i) {
    t0 = now();
    f.factorize(lower);
    t.factor = std::min(t.factor, now() - t0);
  }
  for (int i = 0; i < 3; ++i) {
    t0 = now();
    const Eigen::VectorXd x = f.solve(b);
    t.solve = std::min(t.solve, now() - t0);
  }
  return t;
}

// CHOLMOD's METIS ordering of a symmetric pattern (lower triangle), as an Eigen permutation
// (old index -> new index).
Perm metis_ordering(const SpMat& lower) {
  cholmod_common c;
  cholmod_start(&c);
  c.nmethods = 1;
  c.method[0].ordering = CHOLMOD_METIS;
  c.supernodal = CHOLMOD_SIMPLICIAL;
  SpMat a = lower;
  cholmod_sparse s = Eigen::viewAsCholmod(a);
  s.stype = -1;
  cholmod_factor* L = cholmod_analyze(&s, &c);
  Perm P(lower.rows());
  const int* p = static_cast<const int*>(L->Perm);
  for (int k = 0; k < lower.rows(); ++k) P.indices()[p[k]] = k;
  cholmod_free_factor(&L, &c);
  cholmod_finish(&c);
  return P;
}

Perm amd_ordering(const SpMat& lower) {
  const SpMat full = lower.selfadjointView<Eigen::Lower>();
  Perm inverse;
  Eigen::AMDOrdering<int>()(full, inverse);
  return inverse.inverse();
}

// Eigen's LDL' without its own ordering, on the matrix permuted by P (the permutation's copy
// counted with the analysis, as a solver doing this would pay it).
Timing time_with_ordering(const SpMat& lower, const Perm& P, const Eigen::VectorXd& b) {
  const double t0 = now();
  SpMat permuted;
  permuted.selfadjointView<Eigen::Lower>() = lower.selfadjointView<Eigen::Lower>().twistedBy(P);
  const double t_perm = now() - t0;
  Eigen::SimplicialLDLT<SpMat, Eigen::Lower, Eigen::NaturalOrdering<int>> f;
  Timing t = time_factor(f, permuted, P * b);
  t.analyse += t_perm;
  return t;
}

void row(const char* what, const Timing& t) {
  std::printf("    %-44s order %7.1f  analyse %6.1f  factor %7.1f  solve %6.2f\n", what, t.order * 1e3, t.analyse * 1e3,
              t.factor * 1e3, t.solve * 1e3);
}

}  // namespace

int main(int argc, char** argv) {
  keep_freed_memory_in_the_heap();
  const std::string file = argc > 1 ? argv[1] : std::string(ZGEAR_DATA_DIR) + "/../designs/ztva-prototype.yaml";
  const gear::GearDesign d = gear::load_gear_design(file);
  const model::RegionsModel cell = gear::expand_gear(d, gear::Scope::Cell);
  study::StudyOptions so;
  so.force_check = false;
  so.newton = gear::gear_newton_options();
  study::SlidingStudy st(cell, so, "fast");
  st.set_uniform_band_lines(true);
  st.setup();
  std::vector<double> shifts;
  for (int i = 2; i < argc; ++i) shifts.push_back(std::atof(argv[i]) * 1e-3);
  if (shifts.empty()) shifts = {0.0, st.band_lattice(), 0.7e-3, 1.4e-3, 2.0e-3, 3.3e-3};
  std::vector<SpMat> jacobians;
  st.set_visitor([&](const solver::MagnetostaticSystem& sys, const Eigen::VectorXd& x, int) {
    SpMat K = sys.pattern();
    Eigen::VectorXd R;
    sys.assemble(x, R, &K);
    jacobians.push_back(K);
  });
  for (double s : shifts) st.solve_at(s);
  std::printf("%s, mesh %s: the fast stage's direct-solve study, %d unknowns, band lattice %.4f mm\n", file.c_str(),
              gear::to_string(d.mesh_quality).c_str(), st.unknowns(), st.band_lattice() * 1e3);

  const Eigen::VectorXd b = Eigen::VectorXd::Ones(jacobians[0].rows());
  double t0 = now();
  const Perm amd0 = amd_ordering(jacobians[0]);
  const double t_amd0 = now() - t0;
  t0 = now();
  const Perm metis0 = metis_ordering(jacobians[0]);
  const double t_metis0 = now() - t0;
  const size_t w = jacobians.size() >= 3 ? jacobians.size() - 2 : jacobians.size() - 1;
  const SpMat window = SpMat(jacobians[0]) + SpMat(jacobians[w]);
  t0 = now();
  const Perm metis_window = metis_ordering(window);
  const double t_window = now() - t0;
  std::printf("orderings computed once: AMD (Eigen) %.1f ms, METIS %.1f ms, METIS of the window %.2f..%.2f mm %.1f ms\n",
              t_amd0 * 1e3, t_metis0 * 1e3, shifts[0] * 1e3, shifts[w] * 1e3, t_window * 1e3);
  for (size_t k = 0; k < jacobians.size(); ++k) {
    const SpMat& A = jacobians[k];
    std::printf("  shift %.4f mm (nnz of the lower triangle %ld)\n", shifts[k] * 1e3, static_cast<long>(A.nonZeros()));
    {
      Eigen::SimplicialLDLT<SpMat, Eigen::Lower> f;
      row("Eigen LDL' + its AMD (zgear's choice)", time_factor(f, A, b));
    }
    for (const int super : {CHOLMOD_SUPERNODAL, CHOLMOD_SIMPLICIAL}) {
      Eigen::CholmodDecomposition<SpMat, Eigen::Lower> f;
      f.setMode(super == CHOLMOD_SUPERNODAL ? Eigen::CholmodSupernodalLLt : Eigen::CholmodLDLt);
      row(super == CHOLMOD_SUPERNODAL ? "CHOLMOD supernodal LL' (its ordering)" : "CHOLMOD simplicial LDL' (its ordering)",
          time_factor(f, A, b));
    }
    t0 = now();
    const Perm own_metis = metis_ordering(A);
    const double t_order = now() - t0;
    Timing t = time_with_ordering(A, own_metis, b);
    t.order = t_order;
    row("Eigen LDL' on its own METIS ordering", t);
    if (k == 0) continue;
    row("... on the first position's AMD ordering", time_with_ordering(A, amd0, b));
    row("... on the first position's METIS ordering", time_with_ordering(A, metis0, b));
    row(k <= w ? "... on the window's METIS ordering (inside)" : "... on the window's METIS ordering (outside)",
        time_with_ordering(A, metis_window, b));
  }
  return 0;
}
