#include "cli/optimize_ranks.hpp"

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cli/mpi_ranks.hpp"
#include "sizing_cache.hpp"

namespace zg::cli {

namespace {
std::string to_text(const opt::Calibration& c) {
  return nlohmann::json{{"stall", c.stall},
                        {"f_n", c.f_n},
                        {"demag_margin", c.demag_margin},
                        {"basis", c.basis},
                        {"stall_quantile", c.stall_quantile},
                        {"x", c.x},
                        {"combo", c.combo}}
      .dump();
}
opt::Calibration from_text(const std::string& s) {
  const auto j = nlohmann::json::parse(s);
  opt::Calibration c;
  c.stall = j.at("stall"), c.f_n = j.at("f_n"), c.demag_margin = j.at("demag_margin"), c.basis = j.at("basis");
  c.stall_quantile = j.at("stall_quantile");
  c.x = j.at("x").get<std::vector<double>>(), c.combo = j.at("combo");
  return c;
}
constexpr int kSpreadResults = 3;  // rank > 0 -> rank 0: its points' results
}  // namespace

std::optional<opt::ToleranceSpread> tolerance_spread_on_ranks(const opt::SizingSpec& spec, const YAML::Node& design_doc,
                                                              const std::string& design_name, int samples, unsigned seed,
                                                              Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  MpiSession mpi;  // throws when built without MPI
  // Every rank plans the same points (the draws are reproducible from the seed).
  const opt::TolerancePlan plan = opt::plan_tolerance_spread(spec, design_doc, design_name, samples, seed);
  nlohmann::json mine = nlohmann::json::array();
  for (size_t i = static_cast<size_t>(mpi.rank()); i < plan.points.size(); i += static_cast<size_t>(mpi.size())) {
    if (mpi.rank() == 0)
      progress(fmt::format("{} (on rank 0 of {}: point i runs on rank i mod {})", opt::tolerance_point_label(plan, i),
                           mpi.size(), mpi.size()));
    opt::TolerancePoint r;
    try {
      r = opt::analyse_tolerance_point(plan, i);
    } catch (const std::exception& e) {  // rank 0 must still hear from this rank
      r.ok = false, r.reason = e.what();
    }
    // Figures as hexadecimal floats: exact, and a NaN survives (JSON has none).
    std::vector<std::string> figures;
    for (double v : r.figures) figures.push_back(fmt::format("{:a}", v));
    mine.push_back({{"index", i}, {"ok", r.ok}, {"reason", r.reason}, {"figures", figures}});
  }
  if (mpi.rank() != 0) {
    mpi.send(mine.dump(), 0, kSpreadResults);
    return std::nullopt;
  }
  std::vector<opt::TolerancePoint> all(plan.points.size());
  const auto take = [&](const nlohmann::json& results) {
    for (const auto& r : results) {
      opt::TolerancePoint& p = all.at(r.at("index").get<size_t>());
      p.ok = r.at("ok"), p.reason = r.at("reason");
      for (const auto& v : r.at("figures")) p.figures.push_back(std::strtod(v.get<std::string>().c_str(), nullptr));
    }
  };
  take(mine);
  for (int from = 1; from < mpi.size(); ++from) take(nlohmann::json::parse(mpi.receive(from, kSpreadResults, nullptr)));
  progress.note(fmt::format("the spread's {} analyses ran on {} ranks", plan.points.size(), mpi.size()));
  return opt::assemble_tolerance_spread(plan, all, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

std::optional<opt::SizingRun> run_sizing_on_ranks(const opt::SizingSpec& spec, const std::string& out, Progress& progress,
                                                  const std::function<void(const opt::SizingRun&)>& after) {
  int ranks = 1, gathered = 0;
  double first_round_s = 0;
  std::unique_ptr<opt::SizingCache> cache;
  {
    MpiSession mpi;  // throws when built without MPI; finalized before rank 0's whole run
    ranks = mpi.size();
    // Rank 0 opens (and may reset) DIR/cache.jsonl before any other rank reads it.
    if (mpi.rank() == 0) cache = std::make_unique<opt::SizingCache>(spec, out, 0);
    mpi.barrier();
    if (mpi.rank() > 0) cache = std::make_unique<opt::SizingCache>(spec, out, mpi.rank());
    opt::RankSlice slice;
    slice.rank = mpi.rank(), slice.ranks = mpi.size();
    slice.share_calibration = [&](const opt::Calibration& c) { return from_text(mpi.broadcast(to_text(c))); };
    const opt::Progress quiet;
    try {
      const opt::SizingRun part =
          opt::run_sizing(spec, mpi.rank() == 0 ? opt::Progress([&](const std::string& s) { progress(s); }) : quiet, {}, {},
                          cache.get(), &slice);
      first_round_s = part.time_s;
    } catch (const std::exception& e) {  // the others may wait for this rank in a collective
      std::cerr << "zgear optimize: rank " << mpi.rank() << " of " << mpi.size() << " failed: " << e.what() << "\n";
      mpi.abort(1);
    }
    mpi.barrier();  // every rank's analyses are in its file
    if (mpi.rank() != 0) return std::nullopt;
  }
  gathered = cache->absorb_rank_files();
  progress.note(fmt::format("the first round's starts ran on {} ranks in {:.0f} s ({} analyses from the other ranks); "
                            "rank 0 now runs the whole search from the caches",
                            ranks, first_round_s, gathered));
  opt::SizingRun run = opt::run_sizing(spec, [&](const std::string& s) { progress(s); }, after, {}, cache.get());
  int first_round = 0;
  for (const opt::StartRecord& st : run.starts) first_round += st.round == 0;
  run.notes.push_back(fmt::format(
      "under mpirun: the first round's {} starts ran on {} ranks ({:.0f} s); the whole run then took their analyses "
      "from the caches on rank 0 (its evaluation times say so), where the confirmations ran; the run's time includes both",
      first_round, ranks, first_round_s));
  run.time_s += first_round_s;
  return run;
}

}  // namespace zg::cli
