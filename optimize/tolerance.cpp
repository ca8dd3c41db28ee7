#include "tolerance.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "candidate.hpp"
#include "report/atomic_file.hpp"

namespace zg::opt {
namespace {

// The spec as seen from the assessed design: its own counts, its document as the base, no
// derived lengths (a tolerance moves one dimension, not the parts around it).
SizingSpec spec_for(const SizingSpec& spec, const YAML::Node& doc) {
  SizingSpec s = spec;
  s.base = YAML::Clone(doc);
  s.base_design = parse_candidate(spec, doc);
  s.combinations = {{s.base_design.teeth, s.base_design.stator.poles, s.base_design.fast.poles, 0, {}}};
  s.parameters.clear();
  s.derive_lengths = false;
  return s;
}

// The design with every tolerance at `u` half-widths (u in [-1, 1]).
Evaluation perturbed(const SizingSpec& s, const std::vector<double>& u) {
  YAML::Node doc = YAML::Clone(s.base);
  Remanence br;
  for (size_t i = 0; i < s.tolerances.size(); ++i) {
    const ToleranceItem& t = s.tolerances[i];
    if (t.kind == ToleranceItem::Kind::StatorBr) br.stator = 1 + 0.01 * t.half_width * u[i];
    else if (t.kind == ToleranceItem::Kind::FastBr) br.fast = 1 + 0.01 * t.half_width * u[i];
    else node_at(doc, t.key) = fmt::format("{:.10g}", node_at(s.base, t.key).as<double>() + t.half_width * u[i]);
  }
  return evaluate_document(s, 0, doc, EvalMode::Search, {}, br);
}

std::vector<double> figures_of(const Evaluation& e, bool fast) {
  if (!fast) return {e.stall_hot};
  return {e.stall_hot, e.k_a * 1e-3, e.f_n};
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const size_t i = static_cast<size_t>(pos);
  return i + 1 < v.size() ? v[i] + (pos - i) * (v[i + 1] - v[i]) : v.back();
}

}  // namespace

TolerancePlan plan_tolerance_spread(const SizingSpec& spec, const YAML::Node& design_doc, const std::string& design_name,
                                    int samples, unsigned seed) {
  if (spec.tolerances.empty()) throw std::invalid_argument("tolerance_spread: the spec gives no tolerances");
  TolerancePlan p;
  p.spec = spec_for(spec, design_doc);
  p.design = design_name, p.seed = seed;
  p.fast = needs_fast_stage(p.spec);
  const size_t k = p.spec.tolerances.size();
  p.points.assign(1, std::vector<double>(k, 0.0));
  for (size_t i = 0; i < k; ++i) {  // first order: each tolerance alone at +1 half-width
    p.points.emplace_back(k, 0.0);
    p.points.back()[i] = 1;
  }
  // Monte-Carlo: every tolerance uniform in [-1, 1] half-widths, drawn from `seed` (mt19937_64
  // is specified bit for bit, and the conversion below is exact: reproducible anywhere, on
  // any rank).
  std::mt19937_64 gen(seed);
  const auto uniform = [&] { return 2 * (static_cast<double>(gen() >> 11) * 0x1.0p-53) - 1; };
  for (int n = 0; n < samples; ++n) {
    std::vector<double> u(k);
    for (double& x : u) x = uniform();
    p.points.push_back(std::move(u));
  }
  return p;
}

std::string tolerance_point_label(const TolerancePlan& plan, size_t i) {
  const size_t k = plan.spec.tolerances.size();
  if (i == 0) return "nominal design";
  if (i <= k) return fmt::format("sensitivity {}/{}: {}", i, k, plan.spec.tolerances[i - 1].key);
  return fmt::format("Monte-Carlo sample {}/{}", i - k, plan.points.size() - 1 - k);
}

TolerancePoint analyse_tolerance_point(const TolerancePlan& plan, size_t i) {
  const Evaluation e = perturbed(plan.spec, plan.points.at(i));
  TolerancePoint r;
  r.ok = e.ok, r.reason = e.reason;
  if (e.ok) r.figures = figures_of(e, plan.fast);
  return r;
}

namespace {
void stop_if_failed(const TolerancePlan& plan, const TolerancePoint& r, size_t i) {
  if (r.ok || i > plan.spec.tolerances.size()) return;
  if (i == 0) throw std::runtime_error("the nominal design's analysis failed: " + r.reason);
  throw std::runtime_error("the analysis at +" + plan.spec.tolerances[i - 1].key + " failed: " + r.reason);
}
}  // namespace

ToleranceSpread assemble_tolerance_spread(const TolerancePlan& plan, const std::vector<TolerancePoint>& points, double time_s) {
  if (points.size() != plan.points.size()) throw std::invalid_argument("assemble_tolerance_spread: one result per point");
  for (size_t i = 0; i < points.size(); ++i) stop_if_failed(plan, points[i], i);
  const size_t k = plan.spec.tolerances.size();
  ToleranceSpread t;
  t.design = plan.design, t.items = plan.spec.tolerances, t.seed = plan.seed;
  const std::vector<double>& f0 = points[0].figures;
  const std::vector<std::pair<const char*, const char*>> names{
      {"stall force", "N"}, {"fast-stage stiffness k_a (effective)", "N/mm"}, {"natural frequency (effective)", "Hz"}};
  for (size_t j = 0; j < f0.size(); ++j) {
    ToleranceFigure f;
    f.name = names[j].first, f.unit = names[j].second, f.nominal = f0[j];
    for (size_t i = 1; i <= k; ++i) f.effect.push_back(points[i].figures[j] - f0[j]);
    double v = 0;
    for (double d : f.effect) v += d * d / 3;
    f.linear_std = std::sqrt(v);
    t.figures.push_back(f);
  }
  for (size_t i = k + 1; i < points.size(); ++i) {
    if (!points[i].ok) {
      ++t.failed;
      continue;
    }
    t.draws.push_back(plan.points[i]);
    for (size_t j = 0; j < t.figures.size(); ++j) t.figures[j].samples.push_back(points[i].figures[j]);
  }
  for (ToleranceFigure& f : t.figures) {
    if (f.samples.empty()) continue;
    double m = 0, v = 0;
    for (double x : f.samples) m += x;
    m /= f.samples.size();
    for (double x : f.samples) v += (x - m) * (x - m);
    f.mean = m, f.std = f.samples.size() > 1 ? std::sqrt(v / (f.samples.size() - 1)) : 0;
    f.p05 = quantile(f.samples, 0.05), f.p95 = quantile(f.samples, 0.95);
    f.min = *std::min_element(f.samples.begin(), f.samples.end());
    f.max = *std::max_element(f.samples.begin(), f.samples.end());
  }
  t.time_s = time_s;
  return t;
}

ToleranceSpread tolerance_spread(const SizingSpec& spec, const YAML::Node& design_doc, const std::string& design_name,
                                 int samples, unsigned seed, const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const TolerancePlan plan = plan_tolerance_spread(spec, design_doc, design_name, samples, seed);
  std::vector<TolerancePoint> points;
  for (size_t i = 0; i < plan.points.size(); ++i) {
    if (progress) progress(tolerance_point_label(plan, i));
    points.push_back(analyse_tolerance_point(plan, i));
    stop_if_failed(plan, points.back(), i);  // no draws after a failed nominal or sensitivity
  }
  return assemble_tolerance_spread(plan, points, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

void write_tolerance_outputs(const ToleranceSpread& t, const std::string& dir) {
  report::ensure_directory(dir);
  const auto unit_name = [](const std::string& u) { return u == "N/mm" ? std::string("N_per_mm") : u; };
  const auto column = [&](const ToleranceFigure& f) {
    std::string c = f.name;
    for (char& ch : c) if (ch == ' ' || ch == '(' || ch == ')' || ch == '-') ch = '_';
    return c + "_" + unit_name(f.unit);
  };
  report::write_atomically(dir + "/tolerance.csv", [&](std::ostream& o) {
    o << "sample_index";
    for (const ToleranceItem& it : t.items) o << "," << it.key << "_offset_half_widths";
    for (const ToleranceFigure& f : t.figures) o << "," << column(f);
    o << "\n";
    for (size_t n = 0; n < t.draws.size(); ++n) {
      o << n + 1;
      for (double u : t.draws[n]) o << fmt::format(",{:.6f}", u);
      for (const ToleranceFigure& f : t.figures) o << fmt::format(",{:.8g}", f.samples[n]);
      o << "\n";
    }
  });
  nlohmann::json j{{"design", t.design}, {"seed", t.seed}, {"samples", t.draws.size()}, {"failed_analyses", t.failed},
                   {"time_s", t.time_s}};
  for (const ToleranceItem& it : t.items) j["tolerances"][it.key] = it.half_width;
  for (const ToleranceFigure& f : t.figures) {
    nlohmann::json e;
    for (size_t i = 0; i < t.items.size(); ++i) e[t.items[i].key] = f.effect[i];
    j["figures"][column(f)] = {{"nominal", f.nominal}, {"first_order_std", f.linear_std}, {"monte_carlo_mean", f.mean},
                               {"monte_carlo_std", f.std}, {"p05", f.p05}, {"p95", f.p95}, {"min", f.min}, {"max", f.max},
                               {"effect_at_plus_half_width", e}};
  }
  report::write_atomically(dir + "/tolerance.json", [&](std::ostream& o) { o << j.dump(2) << "\n"; });
  std::string m = fmt::format("# Tolerance spread: {}\n\n{} tolerances, uniform within their half-widths; first order from one "
                              "analysis per tolerance, Monte-Carlo of {} draws (seed {}, {} failed), on the search's engine "
                              "(periodic cell, search mesh; uncalibrated: the spread, not the level, is the point). {:.0f} s.\n\n",
                              t.design, t.items.size(), t.draws.size(), t.seed, t.failed, t.time_s);
  m += "| tolerance | half-width |";
  for (const ToleranceFigure& f : t.figures) m += " " + f.name + " [" + f.unit + "] at +half-width |";
  m += "\n|---|---|";
  for (size_t i = 0; i < t.figures.size(); ++i) m += "---|";
  m += "\n";
  for (size_t i = 0; i < t.items.size(); ++i) {
    const ToleranceItem& it = t.items[i];
    m += fmt::format("| {} | {:.4g}{} |", it.key, it.half_width, it.kind == ToleranceItem::Kind::Dimension ? "" : " %");
    for (const ToleranceFigure& f : t.figures) m += fmt::format(" {:+.4g} |", f.effect[i]);
    m += "\n";
  }
  m += "\n| figure | nominal | first-order std | Monte-Carlo std | 5 % .. 95 % | min .. max |\n|---|---|---|---|---|---|\n";
  for (const ToleranceFigure& f : t.figures)
    m += fmt::format("| {} [{}] | {:.5g} | {:.3g} | {:.3g} | {:.5g} .. {:.5g} | {:.5g} .. {:.5g} |\n", f.name, f.unit, f.nominal,
                     f.linear_std, f.std, f.p05, f.p95, f.min, f.max);
  report::write_atomically(dir + "/tolerance.md", [&](std::ostream& o) { o << m; });
}

}  // namespace zg::opt
