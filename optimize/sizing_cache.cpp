#include "sizing_cache.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <fmt/core.h>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "candidate.hpp"
#include "report/atomic_file.hpp"
#include "report/content_hash.hpp"

namespace zg::opt {
namespace {

// The spec as parsed (comments and layout do not count) without the search settings that
// choose which points are analysed but not what an analysis gives (lanes, budgets), then the
// base design's bytes, and the cache's version: raised whenever a cached figure's definition
// changes (v5: the demagnetisation margin read at quadrature points; v6: the magnets' corners
// meshed for it, which moves every figure a little), so that an earlier
// build's figures are never mixed with this one's.
std::string spec_key(const SizingSpec& s) {
  YAML::Node spec = YAML::Load(report::file_bytes(s.file));
  if (YAML::Node search = spec["search"]; search && search.IsMap())
    for (const char* k : {"parallel_starts", "max_evaluations", "max_time_s"}) search.remove(k);
  YAML::Emitter out;
  out << spec;
  return report::fnv1a_hex(std::string(out.c_str()) + "\n--base--\n" + report::file_bytes(s.base_file) +
                           "\n--zgear sizing cache v6--\n");
}

// What assess() and the reports read of an evaluation; the design and its document are rebuilt
// from the point (deterministic).
nlohmann::json to_json(const Evaluation& e) {
  const gear::GearFigures& g = e.figures;
  return {{"combo", e.combo}, {"x", e.x}, {"ok", e.ok}, {"reason", e.reason}, {"stall_hot", e.stall_hot},
          {"stall_ref", e.stall_ref}, {"f_n", e.f_n}, {"k_a", e.k_a}, {"m_a", e.m_a}, {"m_total", e.m_total},
          {"magnet_volume", e.magnet_volume}, {"od", e.od}, {"length", e.length}, {"time_s", e.time_s}, {"notes", e.notes},
          {"demag_min_margin", std::isfinite(g.demag_min_margin) ? nlohmann::json(g.demag_min_margin) : nlohmann::json(nullptr)},
          {"demag_worst", g.demag_worst}, {"working_amplitude", g.working_amplitude}, {"k_a_effective", g.k_a_effective},
          {"fast_curve_shift", g.fast_curve.shift}, {"fast_curve_force", g.fast_curve.force}, {"scope", g.scope},
          {"unknowns", g.unknowns}, {"zeta_a", g.zeta_a}, {"demag_past_knee", [&] {
             nlohmann::json o = nlohmann::json::object();
             for (const auto& [stack, k] : g.demag_past_knee) o[stack] = {{"share", k.share}, {"where", k.where}};
             return o;
           }()}};
}

Evaluation from_json(const SizingSpec& s, const nlohmann::json& j) {
  Evaluation e;
  e.combo = j.at("combo").get<int>();
  e.x = j.at("x").get<std::vector<double>>();
  e.values = parameter_values(s, e.x);
  e.ok = j.at("ok").get<bool>(), e.reason = j.at("reason").get<std::string>();
  e.stall_hot = j.at("stall_hot"), e.stall_ref = j.at("stall_ref"), e.f_n = j.at("f_n"), e.k_a = j.at("k_a");
  e.m_a = j.at("m_a"), e.m_total = j.at("m_total"), e.magnet_volume = j.at("magnet_volume"), e.od = j.at("od");
  e.length = j.at("length"), e.time_s = j.at("time_s");
  e.notes = j.at("notes").get<std::vector<std::string>>();
  gear::GearFigures& g = e.figures;
  if (!j.at("demag_min_margin").is_null()) g.demag_min_margin = j.at("demag_min_margin");
  g.demag_worst = j.at("demag_worst"), g.working_amplitude = j.at("working_amplitude"), g.k_a_effective = j.at("k_a_effective");
  g.fast_curve.shift = j.at("fast_curve_shift").get<std::vector<double>>();
  g.fast_curve.force = j.at("fast_curve_force").get<std::vector<double>>();
  g.scope = j.at("scope"), g.unknowns = j.at("unknowns"), g.zeta_a = j.at("zeta_a");
  for (const auto& [stack, k] : j.at("demag_past_knee").items())
    g.demag_past_knee[stack] = {k.at("share").get<double>(), k.at("where").get<std::string>()};
  e.document = candidate_document(s, s.combinations.at(e.combo), e.values);
  if (e.ok) e.design = parse_candidate(s, e.document), g.masses = gear::gear_masses(e.design);
  e.from_cache = true;
  assess(s, Calibration{}, e);
  return e;
}

}  // namespace

SizingCache::SizingCache(const SizingSpec& spec, const std::string& dir, int rank)
    : spec_(spec), key_(spec_key(spec)), dir_(dir),
      path_(dir + (rank == 0 ? std::string("/cache.jsonl") : "/cache.rank-" + std::to_string(rank) + ".jsonl")) {
  int taken = 0, bad = 0;
  const bool exists = std::ifstream(path_).good();
  const bool matches = read(path_, taken, bad);
  if (matches) {
    note_ = "resumed from " + path_ + ": " + std::to_string(entries_.size()) + " analysed points" +
            (calibration_ ? " and the base calibration" : "") + (bad ? ", " + std::to_string(bad) + " unreadable line(s) skipped" : "");
  } else {
    if (exists) note_ = path_ + " belongs to another spec or an edited one: started afresh";
    report::ensure_directory(dir);
    std::ofstream(path_, std::ios::trunc) << nlohmann::json{{"key", key_}, {"spec", spec.file}}.dump() << "\n";
  }
  if (rank > 0) {
    read(dir + "/cache.jsonl", taken, bad);  // rank 0's points: read here, written there
  } else if (const int n = absorb_rank_files(); n > 0) {
    note_ += (note_.empty() ? "" : "; ") + fmt::format("{} analysed points taken from the ranks' files of a run under mpirun", n);
  }
}

bool SizingCache::read(const std::string& path, int& taken, int& bad, std::vector<std::string>* new_lines) {
  std::ifstream in(path);
  std::string line;
  bool matches = false;
  if (in && std::getline(in, line)) {
    try {
      matches = nlohmann::json::parse(line).at("key").get<std::string>() == key_;
    } catch (const std::exception&) {
    }
  }
  if (!matches) return false;
  while (std::getline(in, line)) {
    try {  // a line cut short by a kill is skipped: that point is analysed again
      const auto j = nlohmann::json::parse(line);
      if (j.contains("calibration")) {
        Calibration c;
        c.stall = j["calibration"].at("stall"), c.f_n = j["calibration"].at("f_n"), c.basis = j["calibration"].at("basis");
        c.demag_margin = j["calibration"].value("demag_margin", 0.0);  // absent: a cache from before the offset
        // (the quantile factor is recomputed by the run: it is not read back)
        if (!calibration_) calibration_ = c;
      } else if (entries_.emplace(std::pair{j.at("combo").get<int>(), j.at("x").get<std::vector<double>>()}, line).second) {
        ++taken;
        if (new_lines) new_lines->push_back(line);
      }
    } catch (const std::exception&) {
      ++bad;
    }
  }
  return true;
}

int SizingCache::absorb_rank_files() {
  int taken = 0, bad = 0;
  std::error_code ec;
  for (const auto& f : std::filesystem::directory_iterator(dir_, ec)) {
    const std::string name = f.path().filename().string();
    if (name.rfind("cache.rank-", 0) != 0 || f.path().extension() != ".jsonl") continue;
    std::vector<std::string> lines;
    if (read(f.path().string(), taken, bad, &lines)) {
      for (const std::string& l : lines) append(l);  // in cache.jsonl before the rank's file goes
    }
    std::filesystem::remove(f.path(), ec);
  }
  return taken;
}

std::optional<Evaluation> SizingCache::find(int combo, const std::vector<double>& x) const {
  const auto it = entries_.find({combo, x});
  if (it == entries_.end()) return std::nullopt;
  try {
    return from_json(spec_, nlohmann::json::parse(it->second));
  } catch (const std::exception&) {
    return std::nullopt;  // an entry that no longer parses (edited by hand) is analysed again
  }
}

void SizingCache::append(const std::string& line) {
  // Appended and flushed to disk at once: a kill leaves at most the line being written cut.
  const int fd = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0644);
  if (fd < 0) return;  // the cache is an aid: a run goes on without it
  const std::string l = line + "\n";
  if (::write(fd, l.data(), l.size()) == static_cast<ssize_t>(l.size())) ::fsync(fd);
  ::close(fd);
}

void SizingCache::add(const Evaluation& e) {
  const std::string line = to_json(e).dump();
  entries_[{e.combo, e.x}] = line;
  append(line);
}

void SizingCache::add_base_calibration(const Calibration& c) {
  calibration_ = c;
  append(nlohmann::json{{"calibration", {{"stall", c.stall}, {"f_n", c.f_n}, {"demag_margin", c.demag_margin}, {"basis", c.basis}}}}
             .dump());
}

}  // namespace zg::opt
