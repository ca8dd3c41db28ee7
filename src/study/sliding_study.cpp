#include "study/sliding_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "solver/body_forces.hpp"
#include "solver/magnet_working_points.hpp"
#include "solver/newton_solver.hpp"

namespace zg::study {
namespace {

struct Interval {
  double lo, hi;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool is_periodic(const model::RegionsModel& m) {
  return m.boundary.type == model::Boundary::Type::Periodic || m.boundary.type == model::Boundary::Type::AntiPeriodic;
}

// The band's own (mid-edge) unknowns come after the common ones, in the order the zip made
// them, which starts at a moving node when a moving strip lies below the band. Numbered
// instead by place (radius, then z within the period), each sits at about the same place at
// every position, so that one position's factorisation is a close Jacobian for the next.
// Returns a signature of the numbering (equal connectivity may still number differently).
std::string number_band_nodes_by_place(solver::FeSpace& space, int common, double z0, double L) {
  std::vector<int> band;
  for (int i = space.num_vertices; i < static_cast<int>(space.nodes.size()); ++i)
    if (space.dof[i] >= common) band.push_back(i);
  std::vector<int> created = band;
  auto key = [&](int i) {
    const auto& p = space.nodes[i];
    double z = std::fmod(p.z - z0, L);
    if (z < 0) z += L;
    return std::pair<double, double>{std::round(p.r * 1e7), z};
  };
  std::sort(band.begin(), band.end(), [&](int a, int b) { return key(a) < key(b); });
  for (size_t k = 0; k < band.size(); ++k) space.dof[band[k]] = common + static_cast<int>(k);
  size_t h = band.size();
  for (int i : created) h = h * 1000003u ^ static_cast<size_t>(space.dof[i]);
  return std::to_string(h);
}

}  // namespace

solver::FeSpace SlidingStudy::fe_space_of(const mesh::SlidingMesh& sm) const {
  const int nv = static_cast<int>(sm.vertices.size());
  const double R = model_.boundary.r_max, tol = 1e-9 * R;
  solver::ExplicitConstraints ec;
  ec.fixed.assign(nv, 0);
  ec.outer.assign(nv, 0);
  ec.master = sm.master;
  ec.antiperiodic = model_.boundary.type == model::Boundary::Type::AntiPeriodic;
  for (int i = 0; i < nv; ++i) {
    const double r = sm.vertices[i].r;
    ec.outer[i] = std::abs(r - R) < tol;
    ec.fixed[i] = r < tol || ec.outer[i];
  }
  const int order = opt_.order > 0 ? opt_.order : model_.mesh.order;
  return solver::build_fe_space(sm.vertices, sm.triangles, sm.corners, sm.wraps, ec, order);
}

// Unknowns that exist at every position: vertices and the strips' own mid nodes, numbered
// before the bands' (the same numbers at every position).
int SlidingStudy::common_unknowns(const solver::FeSpace& space, int strip_triangles) {
  int first_band_node = space.num_vertices;
  for (int e = 0; e < strip_triangles; ++e)
    for (int k = 3; k < 6; ++k) first_band_node = std::max(first_band_node, space.elements[e][k] + 1);
  int common = 0;
  for (int i = 0; i < first_band_node; ++i) common = std::max(common, space.dof[i] + 1);
  return common;
}

SlidingStudy::SlidingStudy(model::RegionsModel model, StudyOptions options, const std::string& moving)
    : model_(std::move(model)), opt_(options), moving_(moving) {
  if (model_.body_index(moving_) < 0) throw std::invalid_argument("no body named '" + moving_ + "'");
  if (!is_periodic(model_)) throw std::invalid_argument("the model is not periodic (open boundary)");
  // The moving body's radial extent, and everything else's, must leave an air gap between.
  Interval mv{1e300, -1e300};
  for (const auto& r : model_.regions)
    if (r.body == moving_) mv.lo = std::min(mv.lo, r.r0), mv.hi = std::max(mv.hi, r.r1);
  double below = 0, above = model_.boundary.r_max;  // nearest other material below / above
  // Passive regions (air without a body, e.g. mesh-size aids in a gap) do not obstruct a
  // band: they only lend their mesh size to the strips they overlap.
  auto passive = [&](const model::Region& r) { return r.body.empty(); };
  for (const auto& r : model_.regions) {
    if (r.body == moving_ || passive(r)) continue;
    if (r.r1 <= mv.lo) below = std::max(below, r.r1);
    else if (r.r0 >= mv.hi) above = std::min(above, r.r0);
    else
      throw std::invalid_argument("region '" + r.name + "' overlaps the radial extent of body '" + moving_ +
                                  "': no clean band around it");
  }
  // Bands in the middle third of each gap (none below a body that starts at the axis, none
  // above one that reaches r_max).
  const double R = model_.boundary.r_max;
  std::vector<Interval> strips;
  double lo = 0;
  const double gap_lo = mv.lo - below, gap_hi = above - mv.hi;
  if (mv.lo > 0) {
    if (!(gap_lo > 0)) throw std::invalid_argument("body '" + moving_ + "' touches the material below it");
    strips.push_back({0, below + gap_lo / 3});
    lo = mv.lo - gap_lo / 3;
  }
  if (mv.hi < R) {
    if (!(gap_hi > 0)) throw std::invalid_argument("body '" + moving_ + "' touches the material above it");
    strips.push_back({lo, mv.hi + gap_hi / 3});
    moving_strip_ = static_cast<int>(strips.size()) - 1;
    strips.push_back({above - gap_hi / 3, R});
  } else {
    strips.push_back({lo, R});
    moving_strip_ = static_cast<int>(strips.size()) - 1;
  }
  band_thickness_ = std::min(mv.lo > 0 ? gap_lo / 3 : 1e300, mv.hi < R ? gap_hi / 3 : 1e300);
  const mesh::MeshSpec base = mesh_spec(model_, opt_);
  const double h_band = std::min(base.size, band_thickness_);
  for (const auto& iv : strips) {
    mesh::MeshSpec s = base;
    s.domain.r_min = iv.lo, s.domain.r_max = iv.hi;
    s.rects.clear();
    for (size_t i = 0; i < base.rects.size(); ++i) {
      const auto& q = base.rects[i];
      if (q.r0 >= iv.lo - 1e-12 && q.r1 <= iv.hi + 1e-12) {
        s.rects.push_back(q);
      } else if (passive(model_.regions[i]) && q.r1 > iv.lo && q.r0 < iv.hi) {
        const double h = q.size > 0 ? q.size : base.size;
        s.size_boxes.push_back({std::max(q.r0, iv.lo), std::min(q.r1, iv.hi), q.z0, q.z1, -1, h});
      }
    }
    for (double r : {iv.lo, iv.hi})
      if (r > 0 && r < R) s.size_boxes.push_back({r, r, base.domain.z_min, base.domain.z_max, -1, h_band});
    strip_specs_.push_back(s);
    std::vector<std::string> bodies;
    for (const auto& q : s.rects) {
      const std::string& b = model_.regions[q.label].body;
      if (!b.empty() && std::find(bodies.begin(), bodies.end(), b) == bodies.end()) bodies.push_back(b);
    }
    strip_bodies_.push_back(bodies);
  }
  body_of_label_.assign(model_.regions.size() + 1, -1);
  for (size_t i = 0; i < model_.regions.size(); ++i)
    body_of_label_[i + 1] = model_.body_index(model_.regions[i].body);
}

void SlidingStudy::setup() {
  strips_.clear();
  for (const auto& s : strip_specs_) strips_.push_back(mesh::mesh_strip(s));
}

void SlidingStudy::set_uniform_band_lines(bool on) {
  const double R = model_.boundary.r_max;
  for (auto& s : strip_specs_)
    s.domain.uniform_bottom = on && s.domain.r_min > 0, s.domain.uniform_top = on && s.domain.r_max < R;
}

std::unique_ptr<SlidingStudy> SlidingStudy::twin() const {
  auto t = std::make_unique<SlidingStudy>(model_, opt_, moving_);
  t->strips_ = strips_;
  t->kept_bytes_budget_ = kept_bytes_budget_;
  return t;
}

void SlidingStudy::set_materials(std::vector<model::Material> materials) {
  if (materials.size() != model_.materials.size())
    throw std::invalid_argument("set_materials: the material list must match the model's");
  model_.materials = std::move(materials);
  element_cache_->reset();
}

std::vector<double> SlidingStudy::solve_at(double shift) { return solve_at({{moving_, shift}}); }

std::vector<double> SlidingStudy::solve_at(const std::map<std::string, double>& body_shifts) {
  std::vector<double> shifts(strips_.size(), 0.0);
  for (size_t k = 0; k < strips_.size(); ++k) {
    bool first = true;
    for (const auto& b : strip_bodies_[k]) {
      const auto it = body_shifts.find(b);
      const double v = it == body_shifts.end() ? 0.0 : it->second;
      if (!first && v != shifts[k])
        throw std::invalid_argument("bodies sharing a strip must move together (" + b + ")");
      shifts[k] = v, first = false;
    }
  }
  const double shift = body_shifts.count(moving_) ? body_shifts.at(moving_) : 0.0;
  auto t_stage = std::chrono::steady_clock::now();
  const mesh::SlidingMesh sm = mesh::join_strips(strips_, shifts, -1);
  solver::FeSpace space = fe_space_of(sm);
  const int common = common_unknowns(space, sm.strip_triangles);
  // The pattern depends on the connectivity and on this numbering: both make the key.
  const std::string topology =
      sm.topology + "#" + number_band_nodes_by_place(space, common, model_.boundary.z0, model_.boundary.z1 - model_.boundary.z0);
  // The strips' elements and unknowns are the same at every position: their pattern is
  // kept, and only the band's entries are merged into it (solver/sparsity_pattern.hpp).
  if (!strip_pattern_ || strip_pattern_->signature != solver::leading_signature(space, sm.strip_triangles))
    strip_pattern_ = std::make_shared<const solver::LeadingPattern>(solver::leading_pattern(space, sm.strip_triangles));
  solver::MagnetostaticSystem sys(std::move(space), sm.labels, region_physics(model_), strip_pattern_.get());
  sys.use_element_cache(element_cache_, sm.strip_triangles);
  times_.build += seconds_since(t_stage);
  t_stage = std::chrono::steady_clock::now();
  const solver::ForceMasks masks(sys, body_of_label_, static_cast<int>(model_.bodies.size()));
  times_.masks += seconds_since(t_stage);
  // Warm start: the previous position's values where the unknown still exists.
  Eigen::VectorXd x = Eigen::VectorXd::Zero(sys.num_dofs());
  int keep = std::min<int>({common, common_dofs_ > 0 ? common_dofs_ : common, static_cast<int>(x_.size())});
  if (keep > 0) x.head(keep) = x_.head(keep);
  // Along a sweep (the same strips moving on, a step at most twice the last one) the common
  // unknowns are extrapolated linearly from the two previous positions: the start is then
  // second-order close instead of first-order.
  const bool given_start = warm_start_.size() > 0 && warm_start_.size() >= keep;
  // One for every shared unknown (another study's field carried here: solution_transfer.cpp)
  // is taken whole, at a study's first position too.
  if (given_start && warm_start_.size() >= common) keep = common;
  // A jump (the last position farther away than one solved before, e.g. back to the stall
  // after a curve): start from the nearest solved position instead.
  const Solved* nearest = given_start || keep == 0 ? nullptr : nearest_solved(shifts, keep);
  // The start's band unknowns too when it had this band connectivity (they are numbered by place).
  const Eigen::VectorXd* band_from = nullptr;
  if (given_start) {
    x.head(keep) = warm_start_.head(keep);
  } else if (nearest) {
    x.head(keep) = nearest->x.head(keep);
    if (nearest->topology == topology && nearest->x.size() == x.size()) band_from = &nearest->x;
  } else if (keep > 0 && x_prev_.size() >= keep && shifts_prev_.size() == shifts.size()) {
    double step = 0, last = 0;
    bool line = true;
    for (size_t k = 0; k < shifts.size(); ++k) {
      const double a = shifts[k] - shifts_last_[k], b = shifts_last_[k] - shifts_prev_[k];
      if (a == 0 && b == 0) continue;
      if (step == 0 && last == 0) step = a, last = b;
      else line = line && std::abs(a - step) < 1e-12 && std::abs(b - last) < 1e-12;
    }
    if (line && last != 0 && step * last > 0 && std::abs(step) <= 2 * std::abs(last))
      x.head(keep) += (step / last) * (x_.head(keep) - x_prev_.head(keep));
  }
  if (!given_start && !nearest && keep > 0 && !solved_.empty() && solved_.back().topology == topology &&
      x_.size() == x.size())
    band_from = &x_;  // the last position, of this connectivity
  // The band's own mid-edge unknowns are new at every re-connection: start them at the mean
  // of their edge's ends (exact for a field linear along the edge) rather than at zero,
  // which would make the first residual larger than a cold start's.
  const solver::FeSpace& fe = sys.space();
  if (band_from) {
    x.tail(x.size() - keep) = band_from->tail(x.size() - keep);
  } else if (keep > 0 && fe.order == 2) {
    static constexpr int kEnds[3][2] = {{0, 1}, {1, 2}, {2, 0}};
    for (size_t e = sm.strip_triangles; e < fe.elements.size(); ++e) {
      const auto& el = fe.elements[e];
      const auto& sg = fe.local_sign[e];
      for (int k = 0; k < 3; ++k) {
        const int dm = fe.dof[el[3 + k]];
        if (dm < keep) continue;  // kept, or A = 0
        const int a = kEnds[k][0], b = kEnds[k][1], da = fe.dof[el[a]], db = fe.dof[el[b]];
        const double va = da >= 0 ? sg[a] * x[da] : 0.0, vb = db >= 0 ? sg[b] * x[db] : 0.0;
        x[dm] = sg[3 + k] * 0.5 * (va + vb);
      }
    }
  }
  const auto forces = [&](const Eigen::VectorXd& v) { return solver::maxwell_stress_forces(sys, masks, v); };
  solver::NewtonOptions o = opt_.newton;
  o.chord_steps = true;
  solver::NewtonReport rep;
  auto run = [&](solver::NewtonSolver& newton) {
    t_stage = std::chrono::steady_clock::now();
    const solver::NewtonReport r = newton.solve(x, forces);
    const double t_newton = seconds_since(t_stage);
    times_.assemble += r.time_assemble, times_.factorize += r.time_factorize, times_.solve += r.time_solve;
    times_.local += r.time_local;
    times_.forces += std::max(0.0, t_newton - r.time_assemble - r.time_factorize - r.time_solve - r.time_local - r.time_analyze);
    const int its = rep.iterations + r.iterations, sol = rep.solves + r.solves;
    const int fac = rep.factorizations + r.factorizations, loc = rep.local_corrections + r.local_corrections;
    rep = r;
    rep.iterations = its, rep.solves = sol, rep.factorizations = fac, rep.local_corrections = loc;
  };
  auto it = analysed_.find(topology);
  if (o.krylov) {
    // Krylov steps after the first, on this position's factorisation (the chord attempt on
    // the last position's below gives way: CG on the own factorisation does what it did).
    // The first steps too, on a kept factorisation taken within a band's thickness of here:
    // this connectivity's (the same place at another temperature, the last steps of an
    // equilibrium search: the band's elements barely sheared, only the steel's working points
    // moved), else the last position's (a small step that re-connected a few band
    // triangles). Prototype cell, one thread: 177 -> 152 factorisations with this
    // connectivity's alone, 147 with the last position's too (at two band thicknesses 138,
    // but more CG iterations and no faster); CG that does not converge factorises after all.
    auto distance = [&](const std::vector<double>& at) {
      double d = std::numeric_limits<double>::infinity();
      if (at.size() != shifts.size()) return d;
      d = 0;
      for (size_t k = 0; k < shifts.size(); ++k) d = std::max(d, std::abs(shifts[k] - at[k]));
      return d;
    };
    std::shared_ptr<const solver::SymmetricSolver> held;
    if (it != analysed_.end() && distance(it->second.factorised_at) <= band_thickness_) held = it->second.solver;
    if (!held && !solved_.empty())
      if (const auto last = analysed_.find(solved_.back().topology);
          last != analysed_.end() && last->second.dofs == sys.num_dofs() && distance(last->second.factorised_at) <= band_thickness_)
        held = last->second.solver;
    solver::NewtonSolver newton(sys, o, it == analysed_.end() ? nullptr : it->second.solver);
    newton.precondition_with(held);
    run(newton);
    times_.analyze += rep.time_analyze;
    if (it == analysed_.end() && newton.analysed()) {
      keep_analysis(topology, newton.linear_solver());
      analyses_++;
    }
    if (rep.factorizations > 0)
      if (const auto kept = analysed_.find(topology); kept != analysed_.end())
        kept->second.factorised_at = shifts, kept->second.dofs = sys.num_dofs();
  } else {
    // A new band connectivity: chord steps on the last position's factorisation first (its
    // band unknowns are numbered by place, so it is a close Jacobian); only if they stall is
    // the new pattern analysed and factorised.
    if (it == analysed_.end() && last_solver_ && last_solver_->factorized() && last_dofs_ == sys.num_dofs()) {
      solver::NewtonOptions oc = o;
      oc.chord_only = true;
      solver::NewtonSolver chord(sys, oc, last_solver_);
      run(chord);
      if (rep.converged) foreign_chords_++;
    }
    if (!rep.converged) {
      t_stage = std::chrono::steady_clock::now();
      std::unique_ptr<solver::NewtonSolver> newton;
      if (it == analysed_.end()) {
        newton = std::make_unique<solver::NewtonSolver>(sys, o);
        keep_analysis(topology, newton->linear_solver());
        analyses_++;
      } else {
        newton = std::make_unique<solver::NewtonSolver>(sys, o, it->second.solver);
      }
      times_.analyze += seconds_since(t_stage);
      run(*newton);
      last_solver_ = newton->linear_solver();
      last_dofs_ = sys.num_dofs();
    }
  }
  if (!rep.converged) throw std::runtime_error(model_.file + ": at shift " + std::to_string(shift * 1e3) + " mm: " + rep.message);
  t_stage = std::chrono::steady_clock::now();
  record_magnet_margins(sys, x, shift);
  times_.demag += seconds_since(t_stage);
  if (visitor_) visitor_(sys, x, sm.strip_triangles);
  if (x_.size() >= common) x_prev_ = x_.head(common);
  else x_prev_.resize(0);
  shifts_prev_ = shifts_last_;
  shifts_last_ = shifts;
  if (given_start || nearest) shifts_prev_.clear();  // no extrapolation across a jump
  warm_start_.resize(0);
  solved_.push_back({shifts, topology, x});
  while (solved_.size() > kKeptSolutions || solved_.size() * x.size() * sizeof(double) > kKeptSolutionBytes)
    solved_.pop_front();
  x_ = x;
  common_dofs_ = common;
  unknowns_ = sys.num_dofs();
  iterations_ += rep.iterations;
  last_iterations_ = rep.iterations;
  last_report_ = rep;
  solves_ += rep.solves;
  factorizations_ += rep.factorizations;
  krylov_iterations_ += rep.krylov_iterations;
  krylov_on_held_ += rep.krylov_on_held;
  local_corrections_ += rep.local_corrections;
  positions_++;
  t_stage = std::chrono::steady_clock::now();
  auto f = solver::maxwell_stress_forces(sys, masks, x);
  times_.forces += seconds_since(t_stage);
  return f;
}

const SlidingStudy::Solved* SlidingStudy::nearest_solved(const std::vector<double>& shifts, int keep) const {
  auto distance = [&](const std::vector<double>& other) {
    double d = 0;
    for (size_t k = 0; k < shifts.size(); ++k) d = std::max(d, std::abs(shifts[k] - other[k]));
    return d;
  };
  if (shifts_last_.size() != shifts.size()) return nullptr;
  double best = distance(shifts_last_);
  const Solved* out = nullptr;
  for (const auto& s : solved_)
    if (s.shifts.size() == shifts.size() && s.x.size() >= keep && distance(s.shifts) < best) best = distance(s.shifts), out = &s;
  return out;
}

// Each kept analysis holds a factorisation (tens of MB at 10^5 unknowns): keep the most
// recent few, which is what a sweep back and forth over a period revisits, and no more than
// the byte budget holds (the newest, not factorised yet, counted as the one before it: a
// neighbouring connectivity's fill). gear-n11 (factors of 77-108 MB, six kept in each of its
// studies): resident 3.66 -> 2.3 GB, system time 11.8-13.0 -> 7.9-8.4 s, the same 129
// analyses and 1 331 solves (bench_analyze - 2); the other shipped cells keep six as before
// (their reports identical bit for bit).
size_t SlidingStudy::kept_factor_bytes() const {
  size_t bytes = 0, last = 0;
  for (const auto& t : analysed_order_) {
    const size_t f = analysed_.at(t).solver->factor_bytes();
    bytes += f > 0 ? f : last;
    if (f > 0) last = f;
  }
  return bytes;
}

void SlidingStudy::keep_analysis(const std::string& topology, std::shared_ptr<solver::SymmetricSolver> s) {
  analysed_[topology] = Analysis{std::move(s), {}};
  analysed_order_.push_back(topology);
  while (analysed_order_.size() > kKeptAnalyses ||
         (analysed_order_.size() > 1 && static_cast<double>(kept_factor_bytes()) > kept_bytes_budget_)) {
    analysed_.erase(analysed_order_.front());
    analysed_order_.pop_front();
  }
}

void SlidingStudy::record_magnet_margins(const solver::MagnetostaticSystem& sys, const Eigen::VectorXd& x,
                                         double shift) {
  std::map<int, double> knee_by_label;
  for (size_t l = 0; l < model_.regions.size(); ++l) {
    const model::Material& mat = model_.material_of(model_.regions[l]);
    if (mat.type == model::Material::Type::Magnet && mat.Hcj > 0) knee_by_label[static_cast<int>(l)] = -mat.knee();
  }
  MagnetMargin here;
  for (const auto& w : solver::magnet_working_points(sys, x, kDemagVolumeFraction, knee_by_label)) {
    if (w.label < 0 || !knee_by_label.count(w.label)) continue;
    const model::Region& reg = model_.regions[w.label];
    const double margin = w.field - knee_by_label[w.label];
    if (margin < here.margin) here.margin = margin, here.field = w.field, here.region = reg.name, here.shift = shift;
    MagnetMargin::PastKnee& k = here.past_knee[reg.body];
    if (k.region.empty() || w.share_past_knee > k.share) k = {w.share_past_knee, reg.name, shift};
  }
  worst_margin_.merge(here);
}

void SlidingStudy::MagnetMargin::merge(const MagnetMargin& o) {
  if (o.margin < margin) margin = o.margin, field = o.field, region = o.region, shift = o.shift;
  for (const auto& [body, k] : o.past_knee) {
    PastKnee& mine = past_knee[body];
    if (mine.region.empty() || k.share > mine.share) mine = k;
  }
}

model::RegionsModel shifted_model(const model::RegionsModel& m, const std::string& body, double shift) {
  model::RegionsModel out = m;
  for (auto& r : out.regions)
    if (r.body == body) r.z0 += shift, r.z1 += shift;
  return out;
}

SweepResult sweep(const model::RegionsModel& m, const StudyOptions& opt, const std::string& moving, double from,
                  double to, int steps, const std::function<void(int, int)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  SweepResult res;
  res.bodies = m.bodies;
  for (int k = 0; k <= steps; ++k) res.shifts.push_back(from + (to - from) * k / std::max(steps, 1));
  std::unique_ptr<SlidingStudy> sliding;
  try {
    sliding = std::make_unique<SlidingStudy>(m, opt, moving);
  } catch (const std::invalid_argument& e) {
    res.fallback_reason = e.what();
  }
  if (sliding) {
    res.method = "sliding band";
    sliding->setup();
    for (size_t k = 0; k < res.shifts.size(); ++k) {
      res.forces.push_back(sliding->solve_at(res.shifts[k]));
      if (progress) progress(static_cast<int>(k) + 1, static_cast<int>(res.shifts.size()));
    }
    res.unknowns = sliding->unknowns();
    res.analyses = sliding->analyses();
    res.solves = sliding->solves();
    res.newton_iterations = sliding->newton_iterations();
  } else {
    res.method = "re-meshed at every position";
    StudyOptions o = opt;
    o.force_check = false;
    for (size_t k = 0; k < res.shifts.size(); ++k) {
      MagnetostaticStudy s(shifted_model(m, moving, res.shifts[k]), o);
      s.run();
      std::vector<double> f;
      for (const auto& b : s.result().bodies) f.push_back(b.fz);
      res.forces.push_back(f);
      res.unknowns = s.result().unknowns;
      res.analyses++;
      res.solves += s.result().newton.solves;
      res.newton_iterations += s.result().newton.iterations;
      if (progress) progress(static_cast<int>(k) + 1, static_cast<int>(res.shifts.size()));
    }
  }
  res.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace zg::study
