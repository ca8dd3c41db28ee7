#include "pareto.hpp"

#include <algorithm>
#include <chrono>

#include <fmt/core.h>

#include "report/atomic_file.hpp"
#include "report/line_plot.hpp"
#include "sizing_report.hpp"

namespace zg::opt {

namespace {

// The lightest design among everything analysed so far that meets level spec `s` (every
// analysis of every level is a candidate for every level: the front costs no more for it).
std::optional<Evaluation> lightest(const std::vector<Evaluation>& pool, const SizingSpec& s, const Calibration& cal) {
  std::optional<Evaluation> best;
  for (const Evaluation& e : pool) {
    if (!e.ok) continue;
    Evaluation c = e;
    assess(s, cal, c);
    if (c.feasible && (!best || c.objective < best->objective)) best = std::move(c);
  }
  return best;
}

const char* axis_unit(ParetoAxis a) { return a == ParetoAxis::StallForce ? "N" : "kg"; }

// The level's figure of a design, calibrated as the level's constraint sees it.
double axis_value(const SizingSpec& spec, ParetoAxis a, const Evaluation& e) {
  const double n = spec.combinations[e.combo].ratio();
  return a == ParetoAxis::StallForce ? e.stall_hot * e.calibration.stall : n * n * e.m_a;
}

}  // namespace

SizingSpec pareto_level_spec(const SizingSpec& spec, ParetoAxis axis, double level, int evaluations) {
  SizingSpec s = spec;
  if (axis == ParetoAxis::StallForce) {
    s.stall_min = level;
  } else {
    // A lower bound only: the range [level, level + 2H] with H far above any gear's n^2 m_a.
    constexpr double kOpenAbove = 1e6;  // kg
    s.m_eff = level + kOpenAbove, s.m_eff_tol = kOpenAbove;
    s.m_a.reset(), s.m_a_tol.reset();
  }
  s.search.starts = 1, s.search.max_evaluations = evaluations;
  s.search.confirm_rounds = 0;  // the base calibration only (first level), no confirmations
  return s;
}

ParetoFront pareto_front(const SizingSpec& spec, double from, double to, int points, int evaluations,
                         const Progress& progress, ParetoAxis axis) {
  if (points < 2 || !(to > from) || !(from > 0) || evaluations < 1)
    throw std::invalid_argument("pareto_front: 2+ levels over an increasing positive range and 1+ evaluations");
  const auto t0 = std::chrono::steady_clock::now();
  ParetoFront f;
  f.axis = axis;
  RunFrom start;  // the first level from the base point; each next one from the lightest design meeting it so far
  std::vector<Evaluation> pool;
  const auto level_at = [&](int i) { return from + (to - from) * i / (points - 1); };
  const auto level_spec = [&](int i) { return pareto_level_spec(spec, axis, level_at(i), evaluations); };
  for (int i = 0; i < points; ++i) {
    const SizingSpec s = level_spec(i);
    if (i > 0)
      if (const auto b = lightest(pool, s, *start.calibration)) start.x0 = b->x, start.combo = b->combo;
    const auto say = [&](const std::string& m) {
      if (progress) progress(fmt::format("level {}/{} ({:.1f} {}): {}", i + 1, points, level_at(i), axis_unit(axis), m));
    };
    const SizingRun r = run_sizing(s, say, {}, start);
    // The first level's calibration (the base's, or just the quantile factor when the spec
    // confirms on the cell) holds for the others; its evaluations carry it.
    if (i == 0) {
      f.calibration = !r.calibrations.empty() ? r.calibrations.front()
                      : !r.history.empty()    ? r.history.front().calibration
                                              : Calibration{};
      start.calibration = f.calibration;
    }
    ParetoLevel l;
    l.level = level_at(i), l.evaluations = static_cast<int>(r.history.size()), l.stop = r.stop_reason;
    if (r.best) start.x0 = r.history[*r.best].x, start.combo = r.history[*r.best].combo;
    pool.insert(pool.end(), r.history.begin(), r.history.end());
    f.evaluations += l.evaluations;
    f.levels.push_back(std::move(l));
  }
  // Each level's answer: the lightest of all analyses that meets it (its own search's best, or
  // a point another level's search found).
  for (int i = 0; i < points; ++i) f.levels[i].best = lightest(pool, level_spec(i), f.calibration);
  f.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return f;
}

void write_pareto_outputs(const SizingSpec& spec, const ParetoFront& f, const std::string& dir) {
  const bool force = f.axis == ParetoAxis::StallForce;
  // The built prototype's figure on this axis (measured stall force; n^2 m_a from Table 2).
  const double proto = force ? 4670.0 : 161.7;
  report::ensure_directory(dir);
  report::write_atomically(dir + "/pareto.csv", [&](std::ostream& o) {
    o << (force ? "stall_force_min_N" : "effective_mass_min_kg")
      << ",feasible_0_or_1,stall_force_N,total_mass_kg,fast_mass_kg,effective_mass_kg,"
         "natural_frequency_Hz,outer_diameter_mm,length_mm,gear_ratio,evaluations_count";
    for (const auto& p : spec.parameters) o << "," << p.key;
    o << "\n";
    for (const ParetoLevel& l : f.levels) {
      o << fmt::format("{:.6g},{}", l.level, l.best ? 1 : 0);
      if (l.best) {
        const Evaluation& e = *l.best;
        const double n = spec.combinations[e.combo].ratio();
        o << fmt::format(",{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}", e.stall_hot * e.calibration.stall, e.m_total,
                         e.m_a, n * n * e.m_a, e.f_n * e.calibration.f_n, e.od * 1e3, e.length * 1e3, n);
      } else {
        o << ",,,,,,,,";
      }
      o << "," << l.evaluations;
      for (size_t i = 0; i < spec.parameters.size(); ++i) o << (l.best ? fmt::format(",{:.6g}", l.best->values[i]) : ",");
      o << "\n";
    }
  });
  const std::string what = force ? "stall force" : "effective mass n^2 m_a";
  report::LinePlot p;
  p.title = "Lightest design against the " + std::string(force ? "stall-force" : "effective-mass") + " minimum (calibrated cell figures)";
  p.x_label = force ? "stall force [N]" : "effective mass n^2 m_a [kg]";
  p.y_label = "total mass [kg]";
  report::PlotSeries front{"lightest feasible design at each level", {}, {}, false};
  for (const ParetoLevel& l : f.levels)
    if (l.best) front.x.push_back(axis_value(spec, f.axis, *l.best)), front.y.push_back(l.best->m_total);
  if (!front.x.empty()) p.series.push_back(front);
  // The built prototype as a cross (one polyline: left, right, centre, up, down).
  const double dx = 0.012 * (f.levels.back().level - f.levels.front().level), dy = 0.04, m0 = kPrototypeTotalMass;
  p.series.push_back({force ? "built prototype (4670 N measured, 9.3 kg)" : "built prototype (n^2 m_a 161.7 kg, 9.3 kg)",
                      {proto - dx, proto + dx, proto, proto, proto},
                      {m0, m0, m0, m0 + dy, m0 - dy},
                      false});
  p.markers.push_back({proto, "prototype"});
  // The whole span of levels, the empty ones marked: where no design was found is the front's
  // answer too. The legend goes low, under the front's light end, clear of the prototype.
  double x0 = std::min(f.levels.front().level, proto), x1 = std::max(f.levels.back().level, proto);
  double y0 = m0 - dy, y1 = m0 + dy;
  for (const ParetoLevel& l : f.levels) {
    if (!l.best) p.markers.push_back({l.level, "none found"});
    else y0 = std::min(y0, l.best->m_total), y1 = std::max(y1, l.best->m_total);
  }
  const double px = 0.04 * (x1 - x0), py = y1 - y0;
  p.x_range = std::pair{x0 - px, x1 + px};
  p.y_range = std::pair{y0 - 0.25 * py, y1 + 0.08 * py};
  p.legend_bottom_left = true;
  report::write_line_plot_png(p, dir + "/pareto.png");
  std::string m = fmt::format("# Mass against {}: {}\n\n{} levels, {} analyses in {:.0f} s. Each level is the "
                              "search with the {} minimum set there and every other constraint of the spec "
                              "kept{}, warm-started from the level before.",
                              what, spec.file, f.levels.size(), f.evaluations, f.time_s, what,
                              force || !spec.m_a ? "" : " (but the fast-stage mass m_a, which would pin n^2 m_a)");
  m += f.calibration.none() ? " The figures are the periodic cell's (uncalibrated).\n\n"
                            : fmt::format(" The cell's stall force is scaled by {:.4f} and f_n by {:.4f}{}, measured on {}; "
                                          "the levels' designs are not confirmed one by one.\n\n",
                                          f.calibration.stall, f.calibration.f_n,
                                          f.calibration.demag_margin != 0
                                              ? fmt::format(", its demagnetisation margin offset by {:+.1f} kA/m",
                                                            f.calibration.demag_margin * 1e-3)
                                              : "",
                                          f.calibration.basis);
  m += "Each level's design is the lightest of all the front's analyses that meets it.\n\n";
  m += fmt::format("| {} min [{}] | lightest feasible [kg] | its stall force [N] | f_n [Hz] | m_a [kg] | n^2 m_a [kg] | analyses |\n"
                   "|---|---|---|---|---|---|---|\n",
                   what, axis_unit(f.axis));
  for (const ParetoLevel& l : f.levels) {
    if (l.best) {
      const double n = spec.combinations[l.best->combo].ratio();
      m += fmt::format("| {:.1f} | {:.3f} | {:.0f} | {:.2f} | {:.3f} | {:.1f} | {} |\n", l.level, l.best->m_total,
                       l.best->stall_hot * l.best->calibration.stall, l.best->f_n * l.best->calibration.f_n, l.best->m_a,
                       n * n * l.best->m_a, l.evaluations);
    } else {
      m += fmt::format("| {:.1f} | none found | | | | | {} |\n", l.level, l.evaluations);
    }
  }
  m += fmt::format("\nThe built prototype: 4670 N (measured), n^2 m_a = 49 x 3.3 = 161.7 kg, {:.1f} kg.\n", kPrototypeTotalMass);
  report::write_atomically(dir + "/pareto.md", [&](std::ostream& o) { o << m; });
}

}  // namespace zg::opt
