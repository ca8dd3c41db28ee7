// Force-shift sweeps without re-meshing noise (the motion study).
//
// A periodic regions model is cut, inside the air gaps between bodies, into annular
// strips (mesh/sliding_band.hpp); each strip is meshed once and translated; a thin band in
// each gap is re-zipped per position. Between positions that keep the band's connectivity
// the symbolic factorisation is reused, and every position warm-starts Newton from the
// previous one. Models without such clean gaps (or open boundaries) are swept by
// re-meshing at every position, and the result says so.
#pragma once
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "mesh/sliding_band.hpp"
#include "model/regions_model.hpp"
#include "solver/linear_solver.hpp"
#include "solver/newton_solver.hpp"
#include "study/magnetostatic_study.hpp"

namespace zg::study {

class SlidingStudy {
 public:
  // Throws std::invalid_argument with the reason when the model has no clean band around
  // `moving` (a body) — callers fall back to re-meshing.
  SlidingStudy(model::RegionsModel model, StudyOptions options, const std::string& moving);
  void setup();
  // A second study of the same strips (meshes copied, nothing shared: no factorisation,
  // element cache, warm start or counter), for another part of a sweep on another thread.
  // Its results are those of a study set up anew on the same model.
  std::unique_ptr<SlidingStudy> twin() const;
  // Forces (N, per body in model order) with the moving body shifted by `shift` (m).
  std::vector<double> solve_at(double shift);
  // Several bodies shifted (m): each strip moves with the bodies in it, so a body may be
  // shifted if every body sharing its strip gets the same shift (std::invalid_argument if not).
  std::vector<double> solve_at(const std::map<std::string, double>& shifts);

  // The unknowns every position shares (vertices and the strips' own mid nodes) of the last
  // solution, and a start for the next solve_at in their place (instead of the last
  // solution extrapolated along the sweep): e.g. the mean of two solved neighbours, for a
  // position between them.
  Eigen::VectorXd common_solution() const { return x_.head(std::min<Eigen::Index>(common_dofs_, x_.size())); }
  void set_warm_start(Eigen::VectorXd common) { warm_start_ = std::move(common); }
  // A start from another study of the same strips meshed otherwise (another preset, a finer
  // gap; study/solution_transfer.cpp): where each shared unknown lies, as a strip and a point
  // in the strip's own frame (the frame it moves in), and the field of a shared-unknown vector
  // (e.g. another study's common_solution()) at such places, from its strips' elements (times
  // each place's sign: the unknowns' values there). Own
  // frames make it the field at the same material points whatever shifts either study is at:
  // a start for a position near the one the values were solved at, through set_warm_start.
  struct Place {
    int strip = 0;
    mesh::Point at;
    double sign = 1;  // the unknown's value is sign x the field at `at` (-1: an anti-periodic image)
  };
  const std::vector<Place>& common_places() const;
  Eigen::VectorXd field_at(const Eigen::VectorXd& common, const std::vector<Place>& places) const;

  // Called after each solved position with its system, its solution and how many of its
  // first elements are the strips' (the same elements, moved, at every position): for
  // integrals over the bodies, e.g. study/eddy_damping.hpp. Empty: none.
  using PositionVisitor = std::function<void(const solver::MagnetostaticSystem&, const Eigen::VectorXd&, int)>;
  void set_visitor(PositionVisitor v) { visitor_ = std::move(v); }

  // New material data for the same regions (e.g. magnets at another temperature): the
  // meshes, band topologies and their analyses stay valid.
  void set_materials(std::vector<model::Material> materials);
  // Newton's force tolerance (solver::NewtonOptions::force_tol) for the next positions: a
  // curve sampled to a stated interpolation error needs its samples' forces less tightly
  // settled than a stencil's small differences do (gear/curve_sampling.hpp).
  void set_force_tolerance(double tol) { opt_.newton.force_tol = tol; }
  double force_tolerance() const { return opt_.newton.force_tol; }
  void reset_magnet_margin() { worst_margin_ = MagnetMargin{}; }

  const model::RegionsModel& model() const { return model_; }
  int unknowns() const { return unknowns_; }
  int analyses() const { return analyses_; }       // symbolic analyses (one per band topology)
  // The analyses kept for revisits, one factorisation each, the oldest dropped first: at
  // most kKeptAnalyses, within a budget of bytes of factorisations (default kKeptBytes).
  void set_kept_bytes_budget(double bytes) { kept_bytes_budget_ = bytes; }
  size_t kept_analyses() const { return analysed_order_.size(); }
  size_t kept_factor_bytes() const;
  int newton_iterations() const { return iterations_; }
  int last_iterations() const { return last_iterations_; }
  const solver::NewtonReport& last_report() const { return last_report_; }
  int solves() const { return solves_; }
  int factorizations() const { return factorizations_; }        // numeric factorisations
  int krylov_iterations() const { return krylov_iterations_; }  // CG iterations of Krylov Newton steps
  int krylov_on_held() const { return krylov_on_held_; }  // of those steps, on a factorisation kept from before
  int local_corrections() const { return local_corrections_; }  // Newton's local steps
  // Positions of a new band connectivity solved by chord steps on the previous position's
  // factorisation alone (no analysis, no factorisation).
  int foreign_chords() const { return foreign_chords_; }
  int positions() const { return positions_; }
  double band_thickness() const { return band_thickness_; }
  // Before setup: mesh the band lines uniform (mesh::Domain::uniform_bottom / top), each with
  // the segments its finest part needs (a few more nodes where the mesher would have spaced
  // them wider), so that band_lattice is not 0.
  void set_uniform_band_lines(bool on);
  // After setup: the spacing of the moving body's band lattice (m), mesh::band_lattice; 0 if
  // the lines are not uniform. Forces solved at shifts a multiple of it apart carry the same
  // band error.
  double band_lattice() const { return strips_.empty() ? 0 : mesh::band_lattice(strips_, moving_strip_); }
  // Wall time per stage of solve_at, summed over positions (s): what a benchmark prints.
  struct StageTimes {
    double build = 0;     // band zip, FE space, system pattern
    double masks = 0;     // force masks
    double analyze = 0;   // symbolic analyses
    double assemble = 0, factorize = 0, solve = 0;  // inside Newton
    double local = 0;                               // its local corrections (solver/local_correction.hpp)
    double forces = 0, demag = 0;
    double total() const { return build + masks + analyze + assemble + factorize + solve + local + forces + demag; }
  };
  const StageTimes& times() const { return times_; }

  // The worst magnet working point over every position solved so far: the least
  // H . M_hat + knee (A/m; knee = knee_fraction Hcj, model::Material) over magnets whose
  // material gives Hcj (margin +inf if none),
  // H . M_hat taken where all but kDemagVolumeFraction of each magnet's volume stays above
  // (solver::magnet_working_points: corner singularities do not count as a lost magnet).
  static constexpr double kDemagVolumeFraction = model::Material::kDemagVolumeFraction;
  struct MagnetMargin {
    double margin = std::numeric_limits<double>::infinity();  // A/m, negative: demagnetised
    double field = 0;                                          // H . M_hat there (A/m)
    std::string region;
    double shift = 0;  // m, of the moving body
    // By body holding magnets: the largest share of one magnet region's volume past its
    // knee at any position solved (0..1), and which region and shift gave it.
    struct PastKnee {
      double share = 0;
      std::string region;
      double shift = 0;
    };
    std::map<std::string, PastKnee> past_knee;
    // The lesser margin of the two and the larger share per body.
    void merge(const MagnetMargin& o);
  };
  const MagnetMargin& worst_magnet_margin() const { return worst_margin_; }

 private:
  void record_magnet_margins(const solver::MagnetostaticSystem& sys, const Eigen::VectorXd& x, double shift);
  solver::FeSpace fe_space_of(const mesh::SlidingMesh& sm) const;
  static int common_unknowns(const solver::FeSpace& space, int strip_triangles);
  // The strips at zero shifts as a function space, and where its shared unknowns lie: built
  // once, when a transfer first asks (solution_transfer.cpp).
  struct TransferIndex;
  const TransferIndex& transfer_index() const;
  mutable std::mutex transfer_mutex_;
  mutable std::shared_ptr<const TransferIndex> transfer_;
  static constexpr size_t kKeptAnalyses = 6;
  static constexpr double kKeptBytes = 256e6;
  double kept_bytes_budget_ = kKeptBytes;

  model::RegionsModel model_;
  StudyOptions opt_;
  std::string moving_;
  int moving_strip_ = -1;
  std::vector<mesh::MeshSpec> strip_specs_;
  std::vector<mesh::StripMesh> strips_;
  std::vector<std::vector<std::string>> strip_bodies_;
  std::vector<int> body_of_label_;
  // By band topology: the analysed linear solver, and the shifts (per strip) of the position
  // whose Jacobian it last factorised.
  struct Analysis {
    std::shared_ptr<solver::SymmetricSolver> solver;
    std::vector<double> factorised_at;
    int dofs = 0;
  };
  std::shared_ptr<const solver::LeadingPattern> strip_pattern_;  // the strips' elements' pattern
  std::map<std::string, Analysis> analysed_;
  std::deque<std::string> analysed_order_;                                      // oldest first
  MagnetMargin worst_margin_;
  StageTimes times_;
  void keep_analysis(const std::string& topology, std::shared_ptr<solver::SymmetricSolver> s);
  std::shared_ptr<solver::SymmetricSolver> last_solver_;  // the last position's factorisation (chord steps)
  // The strips' linear elements translate rigidly: their terms are computed once.
  std::shared_ptr<solver::ElementCache> element_cache_ = std::make_shared<solver::ElementCache>();
  int last_dofs_ = 0, foreign_chords_ = 0, krylov_iterations_ = 0, krylov_on_held_ = 0;
  solver::NewtonReport last_report_;
  PositionVisitor visitor_;
  Eigen::VectorXd x_, x_prev_, warm_start_;                    // last solution; common part of the one before
  std::vector<double> shifts_last_, shifts_prev_; // per strip, of those two positions
  // The last positions solved (shifts per strip, band connectivity, solution): warm starts
  // after a jump. 64 keep an analysis's early positions within reach (the prototype cell's
  // eddy damping near the input curve's first positions, ~40 positions later: a cold start
  // there, a first residual of 0.17 from them).
  struct Solved {
    std::vector<double> shifts;
    std::string topology;
    Eigen::VectorXd x;
  };
  // At most 64, and at most 32 MB of them (a device study's 1.2e5 unknowns: 34).
  static constexpr size_t kKeptSolutions = 64, kKeptSolutionBytes = size_t{32} << 20;
  std::deque<Solved> solved_;
  const Solved* nearest_solved(const std::vector<double>& shifts, int keep) const;
  int common_dofs_ = 0;
  int positions_ = 0, unknowns_ = 0, analyses_ = 0, iterations_ = 0, last_iterations_ = 0, solves_ = 0;
  int factorizations_ = 0, local_corrections_ = 0;
  double band_thickness_ = 0;
};

struct SweepResult {
  std::vector<std::string> bodies;
  std::vector<double> shifts;               // m
  std::vector<std::vector<double>> forces;  // [position][body], N
  std::string method;                       // "sliding band" or "re-meshed at every position"
  std::string fallback_reason;              // why re-meshing was needed
  int unknowns = 0, analyses = 0, solves = 0, newton_iterations = 0;
  double time_s = 0;
};

// Sweeps `moving` from `from` to `to` (m) in `steps` intervals (steps + 1 positions).
// `progress` is called after each position with (done, total).
SweepResult sweep(const model::RegionsModel& m, const StudyOptions& opt, const std::string& moving, double from,
                  double to, int steps, const std::function<void(int, int)>& progress = {});

// The model with every region of `body` moved by `shift` along z (for re-meshed sweeps).
model::RegionsModel shifted_model(const model::RegionsModel& m, const std::string& body, double shift);

}  // namespace zg::study
