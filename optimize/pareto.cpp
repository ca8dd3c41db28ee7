#include "pareto.hpp"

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

}  // namespace

ParetoFront pareto_front(const SizingSpec& spec, double from, double to, int points, int evaluations,
                         const Progress& progress) {
  if (points < 2 || !(to > from) || !(from > 0) || evaluations < 1)
    throw std::invalid_argument("pareto_front: 2+ levels over an increasing positive force range and 1+ evaluations");
  const auto t0 = std::chrono::steady_clock::now();
  ParetoFront f;
  RunFrom start;  // the first level from the base point; each next one from the lightest design meeting it so far
  std::vector<Evaluation> pool;
  const auto level_spec = [&](int i) {
    SizingSpec s = spec;
    s.stall_min = from + (to - from) * i / (points - 1);
    s.search.starts = 1, s.search.max_evaluations = evaluations;
    s.search.confirm_rounds = 0;  // the base calibration only (first level), no confirmations
    return s;
  };
  for (int i = 0; i < points; ++i) {
    const SizingSpec s = level_spec(i);
    if (i > 0)
      if (const auto b = lightest(pool, s, *start.calibration)) start.x0 = b->x, start.combo = b->combo;
    const auto say = [&](const std::string& m) {
      if (progress) progress(fmt::format("level {}/{} ({:.0f} N): {}", i + 1, points, *s.stall_min, m));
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
    l.stall_min = *s.stall_min, l.evaluations = static_cast<int>(r.history.size()), l.stop = r.stop_reason;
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
  report::ensure_directory(dir);
  report::write_atomically(dir + "/pareto.csv", [&](std::ostream& o) {
    o << "stall_force_min_N,feasible_0_or_1,stall_force_N,total_mass_kg,fast_mass_kg,effective_mass_kg,"
         "natural_frequency_Hz,outer_diameter_mm,length_mm,evaluations_count";
    for (const auto& p : spec.parameters) o << "," << p.key;
    o << "\n";
    for (const ParetoLevel& l : f.levels) {
      o << fmt::format("{:.6g},{}", l.stall_min, l.best ? 1 : 0);
      if (l.best) {
        const Evaluation& e = *l.best;
        const double n = spec.combinations[e.combo].ratio();
        o << fmt::format(",{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}", e.stall_hot * e.calibration.stall, e.m_total, e.m_a,
                         n * n * e.m_a, e.f_n * e.calibration.f_n, e.od * 1e3, e.length * 1e3);
      } else {
        o << ",,,,,,,";
      }
      o << "," << l.evaluations;
      for (size_t i = 0; i < spec.parameters.size(); ++i) o << (l.best ? fmt::format(",{:.6g}", l.best->values[i]) : ",");
      o << "\n";
    }
  });
  report::LinePlot p;
  p.title = "Lightest design against the stall-force minimum (calibrated cell figures)";
  p.x_label = "stall force [N]";
  p.y_label = "total mass [kg]";
  report::PlotSeries front{"lightest feasible design at each level", {}, {}, false};
  for (const ParetoLevel& l : f.levels)
    if (l.best) front.x.push_back(l.best->stall_hot * l.best->calibration.stall), front.y.push_back(l.best->m_total);
  if (!front.x.empty()) p.series.push_back(front);
  // The built prototype as a cross (one polyline: left, right, centre, up, down).
  const double dx = 0.012 * (f.levels.back().stall_min - f.levels.front().stall_min), dy = 0.04;
  p.series.push_back({"built prototype (4670 N measured, 9.3 kg)",
                      {4670 - dx, 4670 + dx, 4670, 4670, 4670},
                      {kPrototypeTotalMass, kPrototypeTotalMass, kPrototypeTotalMass, kPrototypeTotalMass + dy, kPrototypeTotalMass - dy},
                      false});
  p.markers.push_back({4670, "prototype"});
  report::write_line_plot_png(p, dir + "/pareto.png");
  std::string m = fmt::format("# Mass against stall force: {}\n\n{} levels, {} analyses in {:.0f} s. Each level is the "
                              "search with the stall-force minimum set there and every other constraint of the spec "
                              "kept, warm-started from the level before.",
                              spec.file, f.levels.size(), f.evaluations, f.time_s);
  m += f.calibration.none() ? " The figures are the periodic cell's (uncalibrated).\n\n"
                            : fmt::format(" The cell's stall force is scaled by {:.4f} and f_n by {:.4f}, measured on {}; "
                                          "the levels' designs are not confirmed one by one.\n\n",
                                          f.calibration.stall, f.calibration.f_n, f.calibration.basis);
  m += "Each level's design is the lightest of all the front's analyses that meets it.\n\n";
  m += "| stall force min [N] | lightest feasible [kg] | its stall force [N] | f_n [Hz] | m_a [kg] | analyses |\n|---|---|---|---|---|---|\n";
  for (const ParetoLevel& l : f.levels) {
    if (l.best)
      m += fmt::format("| {:.0f} | {:.3f} | {:.0f} | {:.2f} | {:.3f} | {} |\n", l.stall_min, l.best->m_total,
                       l.best->stall_hot * l.best->calibration.stall, l.best->f_n * l.best->calibration.f_n, l.best->m_a,
                       l.evaluations);
    else
      m += fmt::format("| {:.0f} | none found | | | | {} |\n", l.stall_min, l.evaluations);
  }
  m += fmt::format("\nThe built prototype: 4670 N (measured), {:.1f} kg.\n", kPrototypeTotalMass);
  report::write_atomically(dir + "/pareto.md", [&](std::ostream& o) { o << m; });
}

}  // namespace zg::opt
