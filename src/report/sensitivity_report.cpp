#include "report/sensitivity_report.hpp"

#include <cmath>
#include <fmt/core.h>
#include <sstream>

namespace zg::report {
namespace {

// d(figure)/d(key) x value / figure: % per %; NaN where the base figure is zero.
double elasticity(const gear::SensitivityRow& r, size_t k, const std::vector<double>& base) {
  return base[k] != 0 ? r.derivative[k] * r.value / base[k] : std::nan("");
}

const char* kShort[] = {"stall force", "k_in", "k_a", "k_a eff.", "f_n (eff.)", "m_a", "total mass"};

}  // namespace

nlohmann::json sensitivity_json(const std::vector<gear::SensitivityRow>& rows, const gear::SensitivityFigures& base,
                                double relative_step) {
  const auto names = gear::SensitivityFigures::names();
  const auto b = base.values();
  nlohmann::json j;
  j["relative_step"] = relative_step;
  j["method"] = "central differences: each key at value (1 -+ relative_step), every other key held; periodic cell, "
                "no temperature sweep; elasticity = d(figure)/d(key) x value / figure (% per %)";
  for (const auto& r : rows) {
    nlohmann::json e{{"key", r.key}, {"value", r.value}, {"step", r.step}, {"ok", r.ok}};
    if (!r.ok) {
      e["error"] = r.error;
    } else {
      for (size_t k = 0; k < names.size(); ++k) {
        e["derivative_per_key_unit"][names[k]] = r.derivative[k];
        const double el = elasticity(r, k, b);
        e["elasticity"][names[k]] = std::isfinite(el) ? nlohmann::json(el) : nlohmann::json(nullptr);
      }
    }
    j["keys"].push_back(e);
  }
  return j;
}

std::string sensitivity_csv(const std::vector<gear::SensitivityRow>& rows, const gear::SensitivityFigures& base) {
  const auto names = gear::SensitivityFigures::names();
  const auto b = base.values();
  std::ostringstream o;
  o << "key,value_key_unit,step_key_unit";
  for (const auto& n : names) o << ",d_" << n << "_per_key_unit";
  for (const auto& n : names) o << ",elasticity_" << n.substr(0, n.rfind('_')) << "_pct_per_pct";
  o << "\n";
  for (const auto& r : rows) {
    if (!r.ok) continue;
    o << r.key << ',' << fmt::format("{:.9g},{:.9g}", r.value, r.step);
    for (double d : r.derivative) o << ',' << fmt::format("{:.9g}", d);
    for (size_t k = 0; k < names.size(); ++k) o << ',' << fmt::format("{:.6g}", elasticity(r, k, b));
    o << "\n";
  }
  return o.str();
}

std::string sensitivity_markdown(const std::vector<gear::SensitivityRow>& rows, const gear::SensitivityFigures& base,
                                 double relative_step, const std::string& mesh) {
  const auto b = base.values();
  std::ostringstream o;
  o << "## Sensitivity: % change of each figure per +1 % of the dimension\n\n";
  o << fmt::format("Central differences at ±{:.3g} % of each value (two analyses per key, the periodic cell on "
                   "the {} mesh, no temperature sweep), every other key held.\n\n",
                   relative_step * 100, mesh);
  o << "| key | value |";
  for (const char* s : kShort) o << ' ' << s << " |";
  o << "\n|---|---|";
  for (size_t k = 0; k < std::size(kShort); ++k) o << "---|";
  o << "\n";
  for (const auto& r : rows) {
    o << "| `" << r.key << "` | " << fmt::format("{:.6g}", r.value) << " |";
    if (!r.ok) {
      o << " not computed: " << r.error << " |\n";
      continue;
    }
    for (size_t k = 0; k < std::size(kShort); ++k) {
      const double el = elasticity(r, k, b);
      o << (std::isfinite(el) ? fmt::format(" {:+.3f} |", el) : std::string(" - |"));
    }
    o << "\n";
  }
  return o.str();
}

}  // namespace zg::report
