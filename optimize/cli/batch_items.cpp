#include "cli/batch_items.hpp"
#include "cli/mpi_ranks.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <fstream>
#include <map>

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include "common/version.hpp"
#include "model/yaml_access.hpp"
#include "report/atomic_file.hpp"
#include "report/content_hash.hpp"
#include "sizing_spec.hpp"

namespace zg::cli::batch {
namespace fs = std::filesystem;

namespace {

std::string kind_of(const std::string& file) {
  try {
    return opt::is_sizing_spec(YAML::LoadFile(file)) ? "optimize" : "analyze";
  } catch (const std::exception&) {
    return "analyze";  // unreadable: the child says why, in the usual words
  }
}

std::string last_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    const auto p = line.find_last_of('\r');  // progress lines overwritten in place
    if (p != std::string::npos) line = line.substr(p + 1);
    if (line.find_first_not_of(" \t\033[K") != std::string::npos) last = line;
  }
  return last;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
}

// Key figures from the item's report.json (an analysis or a sizing report).
nlohmann::json key_figures(const Item& it, const fs::path& dir) {
  const nlohmann::json r = read_json(dir / "report.json");
  nlohmann::json f = nlohmann::json::object();
  if (!r.is_object()) return f;
  if (it.kind == "analyze") {
    f["stall_force_N"] = r.value("stall_force_N", 0.0);
    f["natural_frequency_Hz"] = r.value("natural_frequency_effective_Hz", 0.0);
    if (r.contains("mass_kg")) f["total_mass_kg"] = r["mass_kg"].value("total", 0.0), f["fast_mass_kg"] = r["mass_kg"].value("fast", 0.0);
  } else if (r.contains("best") && r["best"].contains("figures")) {
    const auto& b = r["best"]["figures"];
    f["stall_force_N"] = b.value("stall_force_hot_calibrated_N", b.value("stall_force_hot_N", 0.0));
    f["natural_frequency_Hz"] = b.value("natural_frequency_Hz", 0.0);
    f["total_mass_kg"] = b.value("total_mass_kg", 0.0), f["fast_mass_kg"] = b.value("fast_mass_kg", 0.0);
  }
  return f;
}

// Every `file:` a design document names (B-H tables), resolved against its directory.
void referenced_files(const YAML::Node& n, const fs::path& dir, std::vector<fs::path>& out) {
  if (n.IsMap()) {
    for (const auto& kv : n) {
      if (kv.first.as<std::string>() == "file" && kv.second.IsScalar()) out.push_back(dir / kv.second.as<std::string>());
      else referenced_files(kv.second, dir, out);
    }
  } else if (n.IsSequence()) {
    for (const auto& v : n) referenced_files(v, dir, out);
  }
}

// What decides an item's result: its file's bytes, a spec's base design's, the files either
// reads, the options batch passes on and zgear's version. An unreadable file hashes as its
// bytes alone (the child then says what is wrong).
std::string inputs_key(const Item& it, const std::vector<std::string>& extra) {
  std::string text = std::string("zgear ") + kVersion + "\nkind=" + it.kind;
  for (const std::string& e : extra) text += "\noption=" + e;
  std::vector<fs::path> files{it.file};
  try {
    for (size_t i = 0; i < files.size(); ++i) {
      const YAML::Node doc = YAML::LoadFile(files[i].string());
      model::check_walkable(doc, files[i].string());  // throws on a cycle: the bytes alone are hashed
      const fs::path dir = files[i].parent_path();
      if (i == 0 && it.kind == "optimize" && doc["base"] && doc["base"].IsScalar())
        files.push_back(dir / doc["base"].as<std::string>());
      std::vector<fs::path> refs;
      referenced_files(doc, dir, refs);
      for (const fs::path& r : refs)
        if (r.extension() != ".yaml" && r.extension() != ".yml") text += "\n--" + r.string() + "--\n" + report::file_bytes(r.string());
    }
  } catch (const std::exception&) {
  }
  for (const fs::path& f : files) text += "\n--" + f.string() + "--\n" + report::file_bytes(f.string());
  return report::fnv1a_hex(text);
}

// A sizing run that finished without a feasible design (exit 1 with its report written).
bool infeasible_sizing(const Item& it, const fs::path& dir) {
  if (it.kind != "optimize" || it.exit_code != 1) return false;
  const nlohmann::json r = read_json(dir / "report.json");
  return r.is_object() && r.value("status", std::string()).rfind("infeasible", 0) == 0;
}

}  // namespace

std::vector<Item> make_items(const std::vector<std::string>& files, const std::vector<std::string>& extra) {
  std::vector<Item> items;
  std::map<std::string, int> names;
  for (const std::string& f : files) {
    Item it;
    it.file = fs::absolute(f).lexically_normal().string();
    const std::string stem = fs::path(f).stem().string();
    const int k = ++names[stem];
    it.name = k == 1 ? stem : fmt::format("{}-{}", stem, k);
    it.kind = kind_of(it.file);
    it.key = inputs_key(it, extra);
    items.push_back(it);
  }
  return items;
}

bool skip_if_done(Item& it, const fs::path& dir) {
  if (fs::exists(dir / "done")) {
    const nlohmann::json d = read_json(dir / "done");
    if (d.is_object() && d.value("inputs_fnv1a", std::string()) == it.key) {
      it.status = "skipped", it.time_s = d.value("time_s", 0.0), it.result = d.value("result", std::string("ok"));
      it.figures = key_figures(it, dir);
      return true;
    }
    it.rerun_note = "inputs changed since the last run (file, the files it reads, options or zgear's version): re-run";
    fs::remove(dir / "done");
  }
  report::ensure_directory(dir.string());
  return false;
}

pid_t launch(Item& it, const fs::path& dir, const std::vector<std::string>& extra) {
  it.started = std::chrono::steady_clock::now();
  std::vector<std::string> args{"zgear", it.kind, it.file, "--out", dir.string()};
  if (it.kind == "analyze") args.insert(args.end(), extra.begin(), extra.end());
  // Built before the fork (the child only execs): under mpirun the item is a plain zgear, not
  // one more rank of the job (an `optimize` item would otherwise try to join it).
  std::vector<std::string> env = environment_without_launcher();
  std::vector<char*> envp;
  for (auto& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid != 0) return pid;  // parent (or -1)
  // Child: die with the batch (a killed batch leaves no orphan solving on), log everything.
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  const int fd = open((dir / "log.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) dup2(fd, 1), dup2(fd, 2), close(fd);
  execve("/proc/self/exe", argv.data(), envp.data());
  _exit(127);
}

void write_summary(const std::vector<Item>& items, const std::string& out) {
  auto csv_text = [](std::string s) {
    for (char& c : s) if (c == ',' || c == '\n' || c == '"') c = ' ';
    return s;
  };
  auto num = [](const nlohmann::json& f, const char* k) { return f.contains(k) ? fmt::format("{:.6g}", f[k].get<double>()) : ""; };
  report::write_atomically(out + "/summary.csv", [&](std::ostream& o) {
    o << "item,file,kind,status,result,exit_code,time_s,stall_force_N,natural_frequency_Hz,total_mass_kg,fast_mass_kg,error,note\n";
    for (const Item& it : items)
      o << fmt::format("{},{},{},{},{},{},{:.2f},{},{},{},{},{},{}\n", csv_text(it.name), csv_text(it.file), it.kind, it.status,
                       it.result, it.exit_code, it.time_s, num(it.figures, "stall_force_N"), num(it.figures, "natural_frequency_Hz"),
                       num(it.figures, "total_mass_kg"), num(it.figures, "fast_mass_kg"), csv_text(it.error), csv_text(it.rerun_note));
  });
  nlohmann::json j = nlohmann::json::array();
  for (const Item& it : items)
    j.push_back({{"item", it.name}, {"file", it.file}, {"kind", it.kind}, {"status", it.status}, {"result", it.result},
                 {"exit_code", it.exit_code}, {"time_s", it.time_s}, {"figures", it.figures}, {"error", it.error},
                 {"note", it.rerun_note}});
  report::write_atomically(out + "/summary.json", [&](std::ostream& o) { o << nlohmann::json{{"items", j}}.dump(2) << "\n"; });
}

void finish(Item& it, const fs::path& dir, int st) {
  it.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - it.started).count();
  it.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  if (it.exit_code == 0 || infeasible_sizing(it, dir)) {
    it.status = it.exit_code == 0 ? "ok" : "infeasible";
    it.result = it.status;
    it.figures = key_figures(it, dir);
    report::write_atomically((dir / "done").string(), [&](std::ostream& o) {
      o << nlohmann::json{{"kind", it.kind}, {"file", it.file}, {"time_s", it.time_s}, {"result", it.result},
                          {"inputs_fnv1a", it.key}, {"zgear_version", kVersion}}
               .dump()
        << "\n";
    });
  } else {
    it.status = "failed";
    it.error = last_line(dir / "log.txt");
    if (WIFSIGNALED(st)) {
      // Killed (the OOM killer, a user, a crash): say so; its last line is only where it was.
      const int sig = WTERMSIG(st);
      const char* name = strsignal(sig);
      it.error = fmt::format("killed by signal {} ({}){}", sig, name ? name : "?", it.error.empty() ? "" : "; last output: " + it.error);
    }
    if (it.error.empty()) it.error = fmt::format("exit status {}", it.exit_code);
    it.figures = key_figures(it, dir);
  }
}

nlohmann::json to_json(const Item& it) {
  return {{"status", it.status}, {"error", it.error},   {"exit_code", it.exit_code}, {"time_s", it.time_s},
          {"figures", it.figures}, {"result", it.result}, {"note", it.rerun_note}};
}

void from_json(const nlohmann::json& j, Item& it) {
  it.status = j.value("status", std::string("failed")), it.error = j.value("error", std::string());
  it.exit_code = j.value("exit_code", 0), it.time_s = j.value("time_s", 0.0);
  it.figures = j.value("figures", nlohmann::json::object());
  it.result = j.value("result", std::string()), it.rerun_note = j.value("note", std::string());
}

}  // namespace zg::cli::batch
