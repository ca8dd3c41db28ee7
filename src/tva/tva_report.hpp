// Writes a TvaStudy for people and programs: DIR/tva.json, CSV curves with the unit in every
// column name, PNG plots (the paper's Figs. 4, 5, 15, 17), and a short text summary. Every file
// goes through report::write_atomically*, so an interrupted run leaves no partial file.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "tva/tva_study.hpp"

namespace zg::tva {

nlohmann::json study_to_json(const TvaStudy& s);

// Writes tva.json, host_response.csv, ztva_forced_input.csv and the PNGs into `dir` (created if
// needed); returns the paths written.
std::vector<std::string> write_tva_report(const TvaStudy& s, const std::string& dir);

// A dozen lines: host natural frequency, optima, peaks, masses, the governing load limit.
std::string summarise_study(const TvaStudy& s);

}  // namespace zg::tva
