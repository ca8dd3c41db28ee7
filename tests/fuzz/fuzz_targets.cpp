#include "fuzz_targets.hpp"

#include <unistd.h>

#include <chrono>
#include <fstream>
#include <random>
#include <sstream>
#include <vector>

#include <fmt/core.h>

#include "gear/gear_design.hpp"
#include "model/material_library.hpp"
#include "model/regions_model.hpp"
#include "sizing_spec.hpp"
#include "tva/host.hpp"
#include "tva/ztva_parameters.hpp"

namespace zg::fuzz {
namespace fs = std::filesystem;

namespace {

struct Seed {
  std::string reader, file;  // file relative to the source tree
};

// One shipped input per reader and shape (the spec reads its base design: it stays intact).
const std::vector<Seed>& seeds() {
  static const std::vector<Seed> s{
      {"regions", "designs/examples/two-rings.yaml"},         {"regions", "designs/examples/sliding-teeth-cell.yaml"},
      {"gear", "designs/ztva-prototype.yaml"},                {"gear", "designs/gear-n4-compact.yaml"},
      {"gear", "designs/gear-n11-high-ratio.yaml"},           {"spec", "designs/ztva-prototype-spec.yaml"},
      {"spec", "designs/ztva-prototype-spec-95C.yaml"},       {"host", "designs/host-cror-engine.yaml"},
      {"absorber", "designs/ztva-prototype-absorber.yaml"},   {"bh", "data/bh/aisi1010.csv"}};
  return s;
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<std::string> lines_of(const std::string& t) {
  std::vector<std::string> v;
  std::stringstream ss(t);
  for (std::string l; std::getline(ss, l);) v.push_back(l);
  return v;
}

std::string joined(const std::vector<std::string>& v) {
  std::string t;
  for (const auto& l : v) t += l + "\n";
  return t;
}

// One mutation of text t, drawn from g.
std::string mutate(std::string t, std::mt19937_64& g) {
  auto pick = [&](size_t n) { return n == 0 ? size_t{0} : static_cast<size_t>(g() % n); };
  static const std::vector<std::string> numbers{"0", "-0", "-1", "1e308", "-1e308", "1e-320", "nan", ".nan", "inf", "-.inf",
                                                "99999999999999999999", "0x10", "1,5", "", "~", "[]", "{}", "true"};
  static const std::vector<std::string> syntax{"[", "]", "{", "}", ":", ": ", "- ", "&a ", "*a", "!!binary ", "\t", "'", "\"",
                                               "#", "? ", "|", ">", "%YAML 1.2\n", "---\n", "...\n", "<<: *a\n", "\\x00"};
  std::vector<std::string> L = lines_of(t);
  switch (g() % 9) {
    case 0:  // flip a byte
      if (!t.empty()) t[pick(t.size())] ^= static_cast<char>(1 << (g() % 7));
      return t;
    case 1:  // delete a line
      if (!L.empty()) L.erase(L.begin() + static_cast<long>(pick(L.size())));
      return joined(L);
    case 2:  // duplicate a line (duplicate keys)
      if (!L.empty()) {
        const size_t i = pick(L.size());
        L.insert(L.begin() + static_cast<long>(i), L[i]);
      }
      return joined(L);
    case 3:  // swap two lines
      if (L.size() > 1) std::swap(L[pick(L.size())], L[pick(L.size())]);
      return joined(L);
    case 4: {  // a number replaced
      std::vector<size_t> at;
      for (size_t i = 0; i < t.size(); ++i)
        if (std::isdigit(static_cast<unsigned char>(t[i])) && (i == 0 || !std::isalnum(static_cast<unsigned char>(t[i - 1])))) at.push_back(i);
      if (at.empty()) return t;
      const size_t i = at[pick(at.size())];
      size_t j = i;
      while (j < t.size() && (std::isalnum(static_cast<unsigned char>(t[j])) || t[j] == '.' || t[j] == '-' || t[j] == '+')) ++j;
      return t.substr(0, i) + numbers[pick(numbers.size())] + t.substr(j);
    }
    case 5:  // stray syntax
      return t.insert(pick(t.size() + 1), syntax[pick(syntax.size())]);
    case 6:  // truncated
      return t.substr(0, pick(t.size() + 1));
    case 7:  // re-indented line
      if (!L.empty()) {
        std::string& l = L[pick(L.size())];
        l = (g() % 2 ? "  " + l : l.substr(std::min<size_t>(2, l.size())));
      }
      return joined(L);
    default: {  // a line of another seed spliced in
      const std::vector<std::string> other = lines_of(read_all(fs::path(ZGEAR_SOURCE_DIR) / seeds()[pick(seeds().size())].file));
      if (!other.empty()) L.insert(L.begin() + static_cast<long>(pick(L.size() + 1)), other[pick(other.size())]);
      return joined(L);
    }
  }
}

bool read_with(const std::string& reader, const std::string& path) { return refusal(reader, path).empty(); }

}  // namespace

std::string refusal(const std::string& reader, const std::string& path) {
  try {
    if (reader == "regions") model::load_regions_model(path);
    else if (reader == "gear") gear::load_gear_design(path);
    else if (reader == "spec") opt::load_sizing_spec(path);
    else if (reader == "host") tva::read_host(path);
    else if (reader == "absorber") tva::read_ztva_parameters(path);
    else model::load_bh_table(path);
    return "";
  } catch (const std::exception& e) {
    return std::string(e.what()).empty() ? "refused" : e.what();
  }
}

std::string Campaign::summary() const {
  std::string s = fmt::format("{} inputs in {:.1f} s ({:.0f}/s), no crash or hang;", rounds, seconds, rounds / std::max(seconds, 1e-9));
  for (const auto& [r, n] : read_per_reader)
    s += fmt::format(" {} {} ({} refused)", r, n, refused_per_reader.count(r) ? refused_per_reader.at(r) : 0);
  return s;
}

Campaign run_campaign(const fs::path& source, const fs::path& dir, unsigned seed, long rounds, double seconds,
                      const std::function<void(const std::string&)>& progress) {
  fs::create_directories(dir / "data" / "bh");
  fs::create_directories(dir / "designs" / "examples");
  // The files the seeds refer to (a spec's base design, B-H tables) next to the mutated input.
  for (const char* f : {"designs/ztva-prototype.yaml", "data/bh/aisi1010.csv"})
    fs::copy_file(source / f, dir / f, fs::copy_options::overwrite_existing);
  std::mt19937_64 g(seed);
  std::vector<std::string> texts;
  for (const Seed& s : seeds()) texts.push_back(read_all(source / s.file));
  Campaign c;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  for (long k = 0; (rounds <= 0 || k < rounds) && (seconds <= 0 || elapsed() < seconds); ++k) {
    const size_t i = static_cast<size_t>(g() % seeds().size());
    std::string t = texts[i];
    for (int m = 0, n = 1 + static_cast<int>(g() % 4); m < n; ++m) t = mutate(t, g);
    const Seed& s = seeds()[i];
    const fs::path p = dir / fs::path(s.file).parent_path() / ("current" + fs::path(s.file).extension().string());
    std::ofstream(p, std::ios::binary) << t;
    alarm(10);  // a hang is a finding: SIGALRM ends the process with the input in place
    const bool accepted = read_with(s.reader, p.string());
    alarm(0);
    ++c.read_per_reader[s.reader];
    if (!accepted) ++c.refused_per_reader[s.reader];
    ++c.rounds;
    if (progress && k % 5000 == 4999) progress(fmt::format("{} inputs, {:.0f} s", k + 1, elapsed()));
  }
  c.seconds = elapsed();
  return c;
}

}  // namespace zg::fuzz
