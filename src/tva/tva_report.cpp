#include "tva/tva_report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "report/atomic_file.hpp"
#include "report/line_plot.hpp"

namespace zg::tva {
namespace {
using nlohmann::json;

json optional_json(const std::optional<double>& v, double scale = 1.0) {
  return v ? json(*v * scale) : json(nullptr);
}

json tuning_json(const Tuning& t, const HostStructure& h) {
  return {{"frequency_ratio", t.frequency_ratio},
          {"damping_ratio", t.damping_ratio},
          {"absorber_frequency_Hz", t.frequency_ratio * h.natural_frequency_Hz()}};
}

json numeric_json(const NumericOptimum& o, const HostStructure& h) {
  json j = tuning_json(o.tuning, h);
  j["peak_host_displacement"] = o.peak;
  json peaks = json::array();
  for (const auto& p : o.peaks)
    peaks.push_back({{"frequency_ratio", p.x}, {"frequency_Hz", p.x * h.natural_frequency_Hz()}, {"value", p.value}});
  j["local_peaks"] = peaks;
  j["evaluations"] = o.evaluations;
  j["algorithm"] = o.algorithm;
  j["structural_damping_included"] = true;
  return j;
}

json peak_json(const Peak& p, const HostStructure& h) {
  return {{"value", p.value}, {"frequency_ratio", p.x}, {"frequency_Hz", p.x * h.natural_frequency_Hz()}};
}

json loads_json(const PeakLoads& l, const ForceLimits& f, const HostStructure& h) {
  json j = {{"peak_input_force_per_excitation_force", l.input_force},
            {"peak_input_displacement_mm_per_N", l.input_displacement * 1e3},
            {"peak_fast_stage_displacement_mm_per_N", l.fast_displacement * 1e3},
            {"peak_transmissibility", l.transmitted},
            {"max_excitation_force_N",
             {{"by_stall_force", optional_json(f.by_stall_force)},
              {"by_input_stroke", optional_json(f.by_input_stroke)},
              {"by_fast_stroke", optional_json(f.by_fast_stroke)},
              {"governing", optional_json(f.governing())}}}};
  if (h.excitation_force) {
    j["at_excitation_force"] = {{"excitation_force_N", *h.excitation_force},
                                {"input_force_N", l.input_force * *h.excitation_force},
                                {"input_displacement_mm", l.input_displacement * *h.excitation_force * 1e3},
                                {"fast_stage_displacement_mm", l.fast_displacement * *h.excitation_force * 1e3},
                                {"within_limits", f.governing() ? json(*f.governing() >= *h.excitation_force) : json(nullptr)}};
  }
  return j;
}

void write_csv(const std::string& path, const std::vector<std::string>& header,
               const std::vector<const std::vector<double>*>& columns) {
  report::write_atomically(path, [&](std::ostream& out) {
    for (size_t c = 0; c < header.size(); ++c) out << (c ? "," : "") << header[c];
    out << "\n";
    for (size_t i = 0; i < columns.front()->size(); ++i) {
      for (size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << fmt::format("{:.10g}", (*columns[c])[i]);
      out << "\n";
    }
  });
}

report::PlotSeries series(const std::string& name, const std::vector<double>& x,
                          const std::vector<double>& y, bool dashed = false) {
  return report::PlotSeries{name, x, y, dashed};
}

}  // namespace

json study_to_json(const TvaStudy& s) {
  const HostStructure& h = s.host;
  json j;
  j["absorber"] = ztva_parameters_to_json(s.absorber);
  j["absorber"]["natural_frequency_Hz"] = s.absorber.natural_frequency_Hz();
  j["host"] = {{"name", h.name}, {"m_kg", h.m}, {"k_N_per_m", h.k}, {"zeta", h.zeta},
               {"natural_frequency_Hz", h.natural_frequency_Hz()},
               {"excitation_force_N", optional_json(h.excitation_force)}};
  j["mass_ratio"] = {{"mu", s.mu}, {"mu_e", s.mu_e}};
  json classic_cf = tuning_json(s.classic_closed_form, h);
  classic_cf["damping_ratio_host_referenced"] = s.classic_closed_form_host_referenced_zeta;
  classic_cf["formula"] = "Den Hartog: f = 1/(1+mu), zeta = sqrt(3 mu / (8 (1+mu))) (own frequency)";
  json ztva_cf = tuning_json(s.ztva_closed_form, h);
  ztva_cf["formula"] = "grounded damper: f = 1/sqrt(1-mu_e), zeta = sqrt(3 mu_e / (8 (1 - mu_e/2)))";
  j["optimum"] = {
      {"classic", {{"absorber_mass_kg", s.classic_optimum.mass}, {"closed_form", classic_cf},
                   {"numeric", numeric_json(s.classic_numeric, h)},
                   {"stiffness_N_per_mm", s.classic_optimum.stiffness * 1e-3},
                   {"damping_N_s_per_m", s.classic_optimum.damping}}},
      {"ztva", {{"closed_form", ztva_cf}, {"numeric", numeric_json(s.ztva_numeric, h)},
                {"k_a_N_per_mm", s.ztva_optimum.k_a * 1e-3}, {"c_a_N_s_per_m", s.ztva_optimum.c_a},
                {"k_in_N_per_mm", s.ztva_optimum.n * s.ztva_optimum.n * s.ztva_optimum.k_a * 1e-3}}}};
  j["peak_host_displacement"] = {{"none", s.none.host.value}, {"classic", s.classic.host.value},
                                 {"ztva", s.ztva.host.value}, {"ztva_as_given", s.ztva_as_given.host.value}};
  j["peak_transmissibility"] = {{"none", s.none.transmissibility.value},
                                {"classic", s.classic.transmissibility.value},
                                {"ztva", s.ztva.transmissibility.value},
                                {"ztva_as_given", s.ztva_as_given.transmissibility.value}};
  j["peaks_detail"] = {{"none", {{"host", peak_json(s.none.host, h)}, {"transmissibility", peak_json(s.none.transmissibility, h)}}},
                       {"classic", {{"host", peak_json(s.classic.host, h)}, {"transmissibility", peak_json(s.classic.transmissibility, h)}}},
                       {"ztva", {{"host", peak_json(s.ztva.host, h)}, {"transmissibility", peak_json(s.ztva.transmissibility, h)}}},
                       {"ztva_as_given", {{"host", peak_json(s.ztva_as_given.host, h)},
                                          {"transmissibility", peak_json(s.ztva_as_given.transmissibility, h)}}}};
  j["larger_peak_transmitted_force"] =
      s.ztva.transmissibility.value > s.classic.transmissibility.value ? "ztva" : "classic";
  j["mass_kg"] = {{"classic", s.classic_optimum.mass}, {"ztva", s.absorber.total_mass()},
                  {"ztva_inertial", s.absorber.m_a}, {"ztva_structural", s.absorber.structural_mass}};
  j["ztva_loads"] = {{"at_optimum", loads_json(s.loads_optimum, s.limits_optimum, h)},
                     {"as_given", loads_json(s.loads_given, s.limits_given, h)},
                     {"stall_force_at_temperature_N", optional_json(s.absorber.stall_force_at_temperature())},
                     {"input_stroke_mm", optional_json(s.absorber.input_stroke, 1e3)},
                     {"fast_stroke_limit_mm", optional_json(s.absorber.fast_stroke_limit(), 1e3)}};
  const ZtvaSizing& z = s.sizing;
  j["sizing"] = {{"mu_e", z.mu_e}, {"n", z.n}, {"m_a_kg", z.m_a}, {"k_a_N_per_mm", z.k_a * 1e-3},
                 {"zeta", z.tuning.damping_ratio}, {"c_a_N_s_per_m", z.c_a},
                 {"frequency_ratio", z.tuning.frequency_ratio}, {"absorber_frequency_Hz", z.absorber_frequency_Hz},
                 {"k_in_N_per_mm", z.k_in * 1e-3}, {"classic_equivalent_mass_kg", z.classic_equivalent_mass},
                 {"host_peak", z.host_peak},
                 {"required_stall_force_N_per_N_excitation", z.loads.input_force},
                 {"input_displacement_mm_per_N", z.loads.input_displacement * 1e3},
                 {"fast_stage_displacement_mm_per_N", z.loads.fast_displacement * 1e3}};
  j["forced_input_sweep"] = {{"input_amplitude_mm", s.options.input_amplitude * 1e3},
                             {"friction_N", s.absorber.friction_force},
                             {"damped_frequency_Hz", s.absorber.natural_frequency_Hz() * std::sqrt(1 - s.absorber.zeta * s.absorber.zeta)}};
  j["frequency_grid"] = {{"f_min_Hz", s.curves.f_Hz.front()}, {"f_max_Hz", s.curves.f_Hz.back()},
                         {"points", s.curves.f_Hz.size()}};
  j["notes"] = {"Coupled responses are linear: the Coulomb friction of the input bearings enters only the forced-input sweep (eq. 15).",
                "Transmissibility is |F - m x'' - m_a x_a''| / |F| (momentum balance; the Z-TVA stator is grounded)."};
  return j;
}

std::vector<std::string> write_tva_report(const TvaStudy& s, const std::string& dir) {
  namespace fs = std::filesystem;
  report::ensure_directory(dir);
  std::vector<std::string> written;
  auto path = [&](const std::string& name) { written.push_back((fs::path(dir) / name).string()); return written.back(); };
  const Curves& c = s.curves;
  const double fn = s.host.natural_frequency_Hz(), fa = s.absorber.natural_frequency_Hz();
  std::vector<double> g, r;
  for (double f : c.f_Hz) { g.push_back(f / fn); r.push_back(f / fa); }

  const std::string json_text = study_to_json(s).dump(2) + "\n";
  report::write_atomically(path("tva.json"), [&](std::ostream& out) { out << json_text; });

  write_csv(path("host_response.csv"),
            {"frequency_Hz", "frequency_ratio_to_host_fn_nondim", "host_Xk_over_F_none_nondim", "host_Xk_over_F_classic_nondim",
             "host_Xk_over_F_ztva_nondim", "host_Xk_over_F_ztva_as_given_nondim", "transmissibility_FT_over_F_none_nondim",
             "transmissibility_FT_over_F_classic_nondim", "transmissibility_FT_over_F_ztva_nondim",
             "transmissibility_FT_over_F_ztva_as_given_nondim", "ztva_fast_stage_displacement_m_per_N",
             "ztva_input_force_N_per_N", "classic_relative_displacement_m_per_N"},
            {&c.f_Hz, &g, &c.host_none, &c.host_classic, &c.host_ztva, &c.host_ztva_given, &c.trans_none,
             &c.trans_classic, &c.trans_ztva, &c.trans_ztva_given, &c.ztva_fast_per_N,
             &c.ztva_input_force_per_N, &c.classic_relative_per_N});
  write_csv(path("ztva_forced_input.csv"),
            {"frequency_Hz", "frequency_ratio_to_fa_nondim", "fast_stage_Xa_over_nX_nondim", "fast_stage_phase_deg",
             "fast_stage_force_N", "input_force_N", "input_force_with_friction_N"},
            {&c.f_Hz, &r, &c.alone_ratio, &c.alone_phase_deg, &c.alone_fast_force_N, &c.alone_input_force_N,
             &c.alone_input_force_with_friction_N});

  using report::AxisScale;
  const std::vector<report::MarkerLine> host_marks{
      {fn, fmt::format("host f_n {:.2f} Hz", fn)},
      {s.ztva_numeric.tuning.frequency_ratio * fn, fmt::format("Z-TVA opt. {:.2f} Hz", s.ztva_numeric.tuning.frequency_ratio * fn)}};
  report::LinePlot hp;
  hp.title = "Host displacement (paper Fig. 4)";
  hp.x_label = "frequency [Hz]";
  hp.y_label = "normalised host displacement |X k / F| [-]";
  hp.y_scale = AxisScale::log;
  hp.series = {series("no absorber", c.f_Hz, c.host_none),
               series(fmt::format("classic TVA {:.1f} kg, optimum", s.classic_optimum.mass), c.f_Hz, c.host_classic),
               series(fmt::format("Z-TVA n={:g} m_a={:g} kg, optimum", s.absorber.n, s.absorber.m_a), c.f_Hz, c.host_ztva),
               series("Z-TVA as given (file k_a, zeta)", c.f_Hz, c.host_ztva_given, true)};
  hp.markers = host_marks;
  report::write_line_plot_png(hp, path("host_displacement.png"));

  report::LinePlot tp = hp;
  tp.title = "Force transmitted to the ground (paper Fig. 5)";
  tp.y_label = "transmissibility |F_T / F| [-]";
  tp.series = {series("no absorber", c.f_Hz, c.trans_none), series("classic TVA, optimum", c.f_Hz, c.trans_classic),
               series("Z-TVA, optimum", c.f_Hz, c.trans_ztva),
               series("Z-TVA as given", c.f_Hz, c.trans_ztva_given, true)};
  report::write_line_plot_png(tp, path("transmissibility.png"));

  const std::vector<report::MarkerLine> alone_marks{{fa, fmt::format("f_a {:.2f} Hz", fa)}};
  report::LinePlot dp;
  dp.title = fmt::format("Z-TVA fast stage, input driven (paper Fig. 15), zeta = {:g}", s.absorber.zeta);
  dp.x_label = "frequency [Hz]";
  dp.y_label = "normalised fast-stage displacement |X_a / (n X)| [-]";
  dp.series = {series("|X_a / (n X)|", c.f_Hz, c.alone_ratio)};
  dp.markers = alone_marks;
  report::write_line_plot_png(dp, path("ztva_fast_stage_displacement.png"));

  report::LinePlot fp;
  fp.title = fmt::format("Z-TVA input force at {:g} mm input amplitude (paper Fig. 17)", s.options.input_amplitude * 1e3);
  fp.x_label = "frequency [Hz]";
  fp.y_label = "input force amplitude |F_in| [N]";
  fp.series = {series("gear term (eq. 14)", c.f_Hz, c.alone_input_force_N),
               series(fmt::format("with Coulomb friction {:g} N (eq. 15)", s.absorber.friction_force), c.f_Hz,
                      c.alone_input_force_with_friction_N, true),
               series("fast-stage force |F_fast|", c.f_Hz, c.alone_fast_force_N)};
  // The stall force: above it the gear slips (the input force the curves may not exceed).
  if (const auto stall = s.absorber.stall_force_at_temperature())
    fp.series.push_back(series(fmt::format("stall force {:.0f} N", *stall), c.f_Hz, std::vector<double>(c.f_Hz.size(), *stall), true));
  fp.markers = alone_marks;
  report::write_line_plot_png(fp, path("ztva_input_force.png"));
  return written;
}

std::string summarise_study(const TvaStudy& s) {
  const HostStructure& h = s.host;
  std::string o;
  o += fmt::format("host '{}': m = {:g} kg, k = {:g} N/m, zeta = {:g}: natural frequency {:.2f} Hz\n", h.name, h.m,
                   h.k, h.zeta, h.natural_frequency_Hz());
  o += fmt::format("absorber '{}': n = {:g}, m_a = {:g} kg, k_a = {:g} N/mm (f_a = {:.2f} Hz), zeta = {:g}\n",
                   s.absorber.name, s.absorber.n, s.absorber.m_a, s.absorber.k_a * 1e-3,
                   s.absorber.natural_frequency_Hz(), s.absorber.zeta);
  o += fmt::format("mass ratios: mu = m_a/m = {:.5f}, mu_e = n^2 m_a/m = {:.5f}\n", s.mu, s.mu_e);
  auto line = [&](const char* name, const Tuning& cf, const NumericOptimum& nu, double mass) {
    o += fmt::format("{:8} closed form f = {:.4f}, zeta = {:.4f} | numeric f = {:.4f}, zeta = {:.4f} "
                     "({:.2f} Hz) | absorber mass {:.1f} kg\n", name, cf.frequency_ratio, cf.damping_ratio,
                     nu.tuning.frequency_ratio, nu.tuning.damping_ratio,
                     nu.tuning.frequency_ratio * h.natural_frequency_Hz(), mass);
  };
  line("classic:", s.classic_closed_form, s.classic_numeric, s.classic_optimum.mass);
  line("Z-TVA:", s.ztva_closed_form, s.ztva_numeric, s.absorber.total_mass());
  o += fmt::format("peak |X k/F|: none {:.2f}, classic {:.3f}, Z-TVA {:.3f} (as given in the file: {:.2f})\n",
                   s.none.host.value, s.classic.host.value, s.ztva.host.value, s.ztva_as_given.host.value);
  o += fmt::format("peak |F_T/F|: none {:.2f}, classic {:.3f}, Z-TVA {:.3f} (as given: {:.2f}); larger: {}\n",
                   s.none.transmissibility.value, s.classic.transmissibility.value, s.ztva.transmissibility.value,
                   s.ztva_as_given.transmissibility.value,
                   s.ztva.transmissibility.value > s.classic.transmissibility.value ? "Z-TVA" : "classic TVA");
  if (const auto lim = s.limits_optimum.governing())
    o += fmt::format("optimally tuned Z-TVA: input force peaks at {:.2f} x F; it stays within its stall force "
                     "and strokes up to F = {:.0f} N\n", s.loads_optimum.input_force, *lim);
  return o;
}

}  // namespace zg::tva
