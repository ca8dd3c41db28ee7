#include "sizing_report.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

#include "report/atomic_file.hpp"
#include "report/line_plot.hpp"
#include "candidate.hpp"

namespace zg::opt {
namespace {

// A constraint side within 2 % (of its scale) of its bound counts as active.
constexpr double kActive = 0.02;

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json constraints_json(const Evaluation& e) {
  nlohmann::json a = nlohmann::json::array();
  for (const Constraint& c : e.constraints) {
    a.push_back({{"name", c.name},
                 {"unit", c.unit},
                 {"value", c.known ? finite_or_null(c.value * c.to_unit) : nlohmann::json(nullptr)},
                 {"min", finite_or_null(c.lo * c.to_unit)},
                 {"max", finite_or_null(c.hi * c.to_unit)},
                 {"met", c.known && c.violation() == 0},
                 {"binds_within_2_percent", c.known && c.violation() == 0 && c.slack() < kActive},
                 {"violation_rel", c.violation()}});
  }
  return a;
}

nlohmann::json evaluation_json(const SizingSpec& s, const Evaluation& e) {
  nlohmann::json p;
  for (size_t i = 0; i < e.values.size(); ++i) p[s.parameters[i].key] = e.values[i];
  const CountCombination& c = s.combinations[e.combo];
  nlohmann::json choices = nlohmann::json::object();
  for (const auto& [k, v] : c.choices) choices[k] = v;
  nlohmann::json j{{"counts", {{"teeth", c.teeth}, {"stator_poles", c.stator_poles}, {"fast_poles", c.fast_poles},
                              {"periods", c.periods > 0 ? c.periods : s.base_design.periods}}},
                   {"choices", choices},
                   {"parameters", p},
                   {"analysis_ok", e.ok},
                   {"feasible", e.feasible},
                   {"max_violation_rel", e.max_violation},
                   {"objective", {{"value", e.objective_value}, {"unit", e.objective_unit}}},
                   {"constraints", constraints_json(e)},
                   {"time_s", e.time_s},
                   {"notes", [&] { auto n = e.notes; n.insert(n.end(), e.assess_notes.begin(), e.assess_notes.end()); return n; }()},
                   {"from_cache", e.from_cache}};
  if (!e.ok) j["failure"] = e.reason;
  if (e.ok) {
    j["calibration"] = {{"stall_force_factor", e.calibration.stall},
                        {"natural_frequency_factor", e.calibration.f_n},
                        {"demagnetisation_margin_offset_kA_per_m", e.calibration.demag_margin * 1e-3}};
    j["figures"] = {{"stall_force_hot_N", e.stall_hot},         {"natural_frequency_Hz", e.f_n},
                    {"stall_force_hot_calibrated_N", e.stall_hot * e.calibration.stall},
                    {"natural_frequency_calibrated_Hz", e.f_n * e.calibration.f_n},
                    {"k_a_N_per_mm", e.k_a * 1e-3},             {"fast_mass_kg", e.m_a},
                    {"total_mass_kg", e.m_total},               {"magnet_volume_cm3", e.magnet_volume * 1e6},
                    {"outer_diameter_mm", e.od * 1e3},          {"length_mm", e.length * 1e3},
                    {"scope", e.figures.scope},                 {"unknowns", e.figures.unknowns}};
    j["mass_vs_prototype"] = {{"total_mass_kg", e.m_total},
                              {"prototype_total_mass_kg", kPrototypeTotalMass},
                              {"difference_kg", e.m_total - kPrototypeTotalMass}};
  }
  return j;
}

std::string constraint_table(const Evaluation& e) {
  std::string s = "| constraint | achieved | required | met | binds (within 2 % of its bound) |\n|---|---|---|---|---|\n";
  for (const Constraint& c : e.constraints) {
    std::string req;
    if (std::isfinite(c.lo) && std::isfinite(c.hi)) req = fmt::format("{:.4g} .. {:.4g}", c.lo * c.to_unit, c.hi * c.to_unit);
    else if (std::isfinite(c.lo)) req = fmt::format(">= {:.4g}", c.lo * c.to_unit);
    else if (std::isfinite(c.hi)) req = fmt::format("<= {:.4g}", c.hi * c.to_unit);
    else req = "(not checked)";
    const bool met = c.known && c.violation() == 0;
    s += fmt::format("| {} [{}] | {} | {} | {} | {} |\n", c.name, c.unit,
                     c.known ? fmt::format("{:.4g}", c.value * c.to_unit) : "?", req,
                     met ? "yes" : fmt::format("**no** (by {:.3g} rel.)", c.violation()), met && c.slack() < kActive ? "yes" : "");
  }
  return s;
}

// Which constraints hold a feasible design where it is: those met within 2 % of their bound.
std::string binding_summary(const Evaluation& e) {
  std::string names;
  for (const Constraint& c : e.constraints)
    if (c.known && c.violation() == 0 && c.slack() < kActive) names += (names.empty() ? "" : ", ") + c.name;
  if (names.empty()) return "No constraint binds: the objective itself (or the search's budget) stopped it there.\n";
  return "Held by: " + names + " — relaxing one of these (or freeing a dimension that moves it) is what would improve "
         "the objective; the other constraints have room.\n";
}

std::string parameter_list(const SizingSpec& s, const Evaluation& e) {
  const CountCombination& c = s.combinations[e.combo];
  std::string t = fmt::format("- counts: {} teeth, {} stator poles, {} fast poles (n = {:.4g}), {} periods\n", c.teeth,
                              c.stator_poles, c.fast_poles, c.ratio(), c.periods > 0 ? c.periods : s.base_design.periods);
  for (const auto& [k, v] : c.choices) t += fmt::format("- {} = {} (a choice)\n", k, v);
  for (size_t i = 0; i < e.values.size(); ++i) t += fmt::format("- {} = {:.4g}\n", s.parameters[i].key, e.values[i]);
  return t;
}

// The starts side by side: where each began, what it spent, what it found.
std::string starts_table(const SizingSpec& s, const SizingRun& r) {
  std::string t = "| round | start | counts | from | analyses | best feasible | stop |\n|---|---|---|---|---|---|---|\n";
  for (const StartRecord& st : r.starts) {
    const CountCombination& c = s.combinations[st.combo];
    std::string from;
    const auto v = parameter_values(s, st.x0);
    for (size_t i = 0; i < v.size(); ++i) from += fmt::format("{}{:.4g}", i ? ", " : "", v[i]);
    const std::string best =
        st.best ? fmt::format("{:.4g} {}", r.history[*st.best].objective_value, r.history[*st.best].objective_unit) : "none";
    const std::string chosen = c.choices.empty() ? "" : " (" + c.choices_text() + ")";
    t += fmt::format("| {} | {} | {}/{}/{}{} | {} | {} | {} | {} |\n", st.round, st.round == 0 && st.start == 0 ? "base" :
                     st.round == 0 ? std::to_string(st.start + 1) : "winner", c.teeth, c.stator_poles, c.fast_poles, chosen, from,
                     st.evaluations, best, st.stop);
  }
  // Convergence across starts: the best two starts' objectives (round 0, distinct starts).
  std::vector<double> bests;
  for (const StartRecord& st : r.starts)
    if (st.round == 0 && st.best) bests.push_back(r.history[*st.best].objective_value);
  std::sort(bests.begin(), bests.end());
  if (s.objective == Objective::MaxStallForce) std::reverse(bests.begin(), bests.end());
  if (bests.size() >= 2)
    t += fmt::format("\nThe best two starts differ by {:.2f} % in the objective ({:.4g} and {:.4g}).\n",
                     100 * std::abs(bests[1] / bests[0] - 1), bests[0], bests[1]);
  else
    t += fmt::format("\n{} start(s) found a feasible design: no convergence evidence across starts.\n", bests.size());
  return t;
}

std::string calibration_lines(const SizingRun& r) {
  std::string t;
  for (size_t i = 0; i < r.calibrations.size(); ++i) {
    const Calibration& c = r.calibrations[i];
    t += fmt::format("- {}. the search's stall force x {:.4f}, f_n x {:.4f}{}, measured on {}{}{}\n", i + 1, c.stall, c.f_n,
                     c.demag_margin != 0 ? fmt::format(", demagnetisation margin {:+.1f} kA/m", c.demag_margin * 1e-3) : "",
                     c.basis,
                     c.stall_quantile != 1 ? fmt::format("; the stall force's quantile factor x {:.4f}", c.stall_quantile) : "",
                     c.demag_headroom != 0 || c.stall_headroom != 0
                         ? fmt::format("; headroom asked of the search (the calibrations' spread): stall force {:.2f} %, "
                                       "demagnetisation margin {:.1f} kA/m",
                                       100 * c.stall_headroom, c.demag_headroom * 1e-3)
                         : "");
  }
  return t;
}

}  // namespace

nlohmann::json sizing_report_json(const SizingSpec& s, const SizingRun& r) {
  nlohmann::json j;
  j["spec"] = s.file;
  j["base_design"] = s.base_file;
  j["objective"] = objective_name(s.objective);
  j["status"] = r.feasible() ? "feasible" : r.best ? "infeasible: the winner failed its confirmation" : "infeasible";
  // The search's verdict is on the lean analysis; the confirmation repeats it with the full one.
  j["confirmed"] = r.confirmed ? nlohmann::json(r.confirmed->feasible) : nlohmann::json(nullptr);
  j["count_combinations"] = nlohmann::json::array();
  for (const auto& c : s.combinations) {
    nlohmann::json choices = nlohmann::json::object();
    for (const auto& [k, v] : c.choices) choices[k] = v;
    j["count_combinations"].push_back({{"teeth", c.teeth}, {"stator_poles", c.stator_poles}, {"fast_poles", c.fast_poles},
                                       {"periods", c.periods > 0 ? c.periods : s.base_design.periods}, {"ratio", c.ratio()},
                                       {"choices", choices}});
  }
  j["count_combinations_note"] = s.combinations_note;
  j["hot_temperature_C"] = s.T_hot_C;
  j["evaluations"] = r.history.size();
  j["cache_hits"] = r.cache_hits;
  j["nlopt_calls"] = r.nlopt_calls;
  j["starts"] = r.starts_run;
  j["time_s"] = r.time_s;
  j["time_to_feasible_s"] = r.time_to_feasible_s >= 0 ? nlohmann::json(r.time_to_feasible_s) : nlohmann::json(nullptr);
  j["time_to_best_s"] = r.time_to_best_s >= 0 ? nlohmann::json(r.time_to_best_s) : nlohmann::json(nullptr);
  j["evaluations_per_minute"] = r.time_s > 0 ? 60.0 * r.history.size() / r.time_s : 0.0;
  j["stop_reason"] = r.stop_reason;
  j["notes"] = r.notes;
  if (r.best) j["best"] = evaluation_json(s, r.history[*r.best]);
  if (r.confirmed) j["confirmation"] = evaluation_json(s, *r.confirmed);
  j["confirmations"] = nlohmann::json::array();
  for (const Evaluation& c : r.confirmations) j["confirmations"].push_back(evaluation_json(s, c));
  j["calibrations"] = nlohmann::json::array();
  for (const Calibration& c : r.calibrations)
    j["calibrations"].push_back({{"stall_force_factor", c.stall},
                                 {"natural_frequency_factor", c.f_n},
                                 {"demagnetisation_margin_offset_kA_per_m", c.demag_margin * 1e-3},
                                 {"stall_force_headroom_fraction", c.stall_headroom},
                                 {"demagnetisation_margin_headroom_kA_per_m", c.demag_headroom * 1e-3},
                                 {"basis", c.basis}});
  j["starts_detail"] = nlohmann::json::array();
  for (const StartRecord& st : r.starts) {
    nlohmann::json x0;
    const auto v = parameter_values(s, st.x0);
    for (size_t i = 0; i < v.size(); ++i) x0[s.parameters[i].key] = v[i];
    j["starts_detail"].push_back({{"round", st.round}, {"start_index", st.start}, {"combination_index", st.combo},
                                  {"from", x0}, {"analyses_count", st.evaluations}, {"stop", st.stop},
                                  {"best_feasible", st.best ? nlohmann::json(r.history[*st.best].objective_value) : nlohmann::json(nullptr)}});
  }
  if (!r.best && !r.history.empty()) j["least_violating"] = evaluation_json(s, r.history[r.least_violating]);
  return j;
}

std::string sizing_report_markdown(const SizingSpec& s, const SizingRun& r) {
  std::string m = fmt::format("# Gear sizing: {}\n\nBase design: {}  \nObjective: {}  \n", s.file, s.base_file, objective_name(s.objective));
  m += fmt::format("Count combinations ({}): {}  \n", s.combinations_note, s.combinations.size());
  m += fmt::format("Designs analysed: {} in {:.1f} s, from {} start(s) of the search (NLopt asked {} times, for the "
                   "objective and the constraints separately; {} were answered from designs already analysed); the "
                   "search stopped: {}.  \n",
                   r.history.size(), r.time_s, r.starts_run, r.nlopt_calls, r.cache_hits, r.stop_reason);
  m += fmt::format("Stall force checked at {:.0f} C (the hottest temperature honoured).\n\n", s.T_hot_C);
  if (r.best) {
    const Evaluation& b = r.history[*r.best];
    m += r.feasible() ? "## Result: feasible\n\n"
                      : "## Result: infeasible — the search's winner failed its confirmation (no best.yaml)\n\n";
    m += fmt::format("First feasible (search) after {:.1f} s; best found after {:.1f} s.\n\n", r.time_to_feasible_s,
                     r.time_to_best_s);
    m += parameter_list(s, b) + "\n### Search evaluation (" + gear::to_string(s.search.mesh) + " mesh, periodic cell" +
         (b.calibration.none() ? std::string("")
                               : fmt::format("; stall force x {:.4f}, f_n x {:.4f}{} by calibration", b.calibration.stall,
                                             b.calibration.f_n,
                                             b.calibration.demag_margin != 0
                                                 ? fmt::format(", demagnetisation margin {:+.1f} kA/m", b.calibration.demag_margin * 1e-3)
                                                 : "")) +
         ")\n\n" + constraint_table(b);
    m += "\n" + binding_summary(b);
    m += fmt::format("\nObjective: {:.4g} {}. Total mass {:.3f} kg vs the 9.3 kg prototype: {:+.3f} kg ({:+.1f} %).\n",
                     b.objective_value, b.objective_unit, b.m_total, b.m_total - kPrototypeTotalMass,
                     100 * (b.m_total / kPrototypeTotalMass - 1));
    if (r.confirmed) {
      const Evaluation& c = *r.confirmed;
      m += "\n### Confirmation (full analysis, " + (c.ok ? c.figures.scope : std::string("?")) + " scope)\n\n";
      if (c.ok) m += constraint_table(c) + fmt::format("\nConfirmed: {}.\n", c.feasible ? "every constraint met" : "**not every constraint met**");
      else m += "The confirming analysis failed: " + c.reason + "\n";
      if (r.confirmations.size() > 1 || !r.calibrations.empty())
        m += fmt::format("\n{} confirmation(s). The search's figures were calibrated to the full analysis (the last "
                         "calibration holds for the winner):\n\n", r.confirmations.size()) +
             calibration_lines(r);
    } else {
      m += "\nNo confirming analysis (search.confirm: false).\n";
    }
  } else {
    m += "## Result: infeasible — no evaluated design meets every constraint\n\n";
    if (s.combinations.empty()) {
      m += "No count combination realises the target ratio (" + s.combinations_note + "): unmet constraint **gear ratio**.\n";
    } else if (!r.history.empty()) {
      const Evaluation& e = r.history[r.least_violating];
      m += "Least-violating point:\n\n" + parameter_list(s, e) + "\n";
      if (!e.ok) m += "Its analysis failed: " + e.reason + "\n\n";
      m += constraint_table(e) + "\nUnmet: ";
      bool first = true;
      for (const Constraint& c : e.constraints)
        if (c.violation() > 0) m += (first ? "" : ", ") + c.name, first = false;
      m += ".\n";
    }
  }
  if (!r.starts.empty()) m += "\n## Starts\n\n" + starts_table(s, r);
  if (!r.notes.empty()) m += "\nNotes:\n";
  for (const auto& n : r.notes) m += "- " + n + "\n";
  return m;
}

void write_history_csv(const SizingSpec& s, const SizingRun& r, const std::string& path) {
  // A unit or what a pure number counts in every column name.
  report::write_atomically(path, [&](std::ostream& o) {
    // The choices' column only when the spec has `choices:` (the column set stays for the others).
    const bool choices = !s.combinations.empty() && !s.combinations.front().choices.empty();
    o << "evaluation_index,time_s,teeth_count,stator_poles_count,fast_poles_count,periods_count";
    if (choices) o << ",choices_text";
    for (const auto& p : s.parameters) o << "," << p.key << (p.integer ? "_count" : "");
    o << ",feasible_0_or_1,max_violation_relative,objective_" << (r.history.empty() ? "1" : r.history[0].objective_unit)
      << ",best_feasible_objective_" << (r.history.empty() ? "1" : r.history[0].objective_unit)
      << ",stall_force_hot_N,natural_frequency_Hz,stall_force_hot_calibrated_N,natural_frequency_calibrated_Hz"
         ",fast_mass_kg,total_mass_kg,outer_diameter_mm,length_mm,failure_text\n";
    double best = NAN;
    for (size_t i = 0; i < r.history.size(); ++i) {
      const Evaluation& e = r.history[i];
      if (e.feasible && (std::isnan(best) || (s.objective == Objective::MaxStallForce ? e.objective_value > best : e.objective_value < best)))
        best = e.objective_value;
      const auto& c = s.combinations[e.combo];
      o << fmt::format("{},{:.3f},{},{},{},{}", i + 1, r.history_time[i], c.teeth, c.stator_poles, c.fast_poles,
                       c.periods > 0 ? c.periods : s.base_design.periods);
      if (choices) o << "," << c.choices_text();
      for (double v : e.values) o << fmt::format(",{:.6g}", v);
      std::string why = e.reason;
      for (char& ch : why) if (ch == ',' || ch == '\n' || ch == '"') ch = ' ';
      o << fmt::format(",{},{:.6g},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{}\n", e.feasible ? 1 : 0,
                       e.max_violation, e.ok ? fmt::format("{:.6g}", e.objective_value) : "",
                       std::isnan(best) ? "" : fmt::format("{:.6g}", best), e.stall_hot, e.f_n, e.stall_hot * e.calibration.stall,
                       e.f_n * e.calibration.f_n, e.m_a, e.m_total, e.od * 1e3, e.length * 1e3, why);
    }
  });
}

void write_sizing_outputs(const SizingSpec& s, const SizingRun& r, const std::string& dir) {
  report::ensure_directory(dir);
  if (r.feasible()) {
    const Evaluation& b = r.history[*r.best];
    YAML::Emitter em;
    em << b.document;
    report::write_atomically(dir + "/best.yaml", [&](std::ostream& o) {
      o << "# Written by `zgear optimize " << s.file << "`: the best feasible design (objective " << objective_name(s.objective)
        << ", " << fmt::format("{:.4g} {}", b.objective_value, b.objective_unit) << ").\n# Base design: " << s.base_file
        << "\n" << em.c_str() << "\n";
    });
  }
  write_history_csv(s, r, dir + "/history.csv");
  if (!r.history.empty()) {
    report::LinePlot p;
    p.title = "Sizing history";
    p.x_label = "evaluation [-]";
    p.y_label = fmt::format("objective: {} [{}]", objective_name(s.objective), r.history[0].objective_unit);
    report::PlotSeries all{"feasible evaluations", {}, {}, true}, inf{"infeasible (analysed)", {}, {}, true},
        best{"best feasible so far", {}, {}, false};
    double b = NAN;
    for (size_t i = 0; i < r.history.size(); ++i) {
      const Evaluation& e = r.history[i];
      if (!e.ok) continue;
      (e.feasible ? all : inf).x.push_back(i + 1.0), (e.feasible ? all : inf).y.push_back(e.objective_value);
      if (e.feasible && (std::isnan(b) || (s.objective == Objective::MaxStallForce ? e.objective_value > b : e.objective_value < b)))
        b = e.objective_value;
      if (!std::isnan(b)) best.x.push_back(i + 1.0), best.y.push_back(b);
    }
    for (auto* ser : {&all, &inf, &best})
      if (!ser->x.empty()) p.series.push_back(*ser);
    if (!p.series.empty()) report::write_line_plot_png(p, dir + "/history.png");
  }
  const auto j = sizing_report_json(s, r);
  report::write_atomically(dir + "/report.md", [&](std::ostream& o) { o << sizing_report_markdown(s, r); });
  report::write_atomically(dir + "/report.json", [&](std::ostream& o) { o << j.dump(2) << "\n"; });
}

}  // namespace zg::opt
