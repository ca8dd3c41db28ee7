// Running the zgear executable from tests: exit status (128 + signal when killed), output to a log.
#pragma once
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace zg::testing {

inline int run_zgear(const std::string& args, const std::filesystem::path& log) {
  const std::string cmd = "timeout 300 " + std::string(ZGEAR_EXE) + " " + args + " > " + log.string() + " 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace zg::testing
