// Errors in what a user gave us: they name the file, the key and what is wrong.
#pragma once
#include <stdexcept>
#include <string>

namespace zg {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& key, const std::string& what)
      : std::runtime_error(compose(file, key, what)), file_(file), key_(key), detail_(what) {}
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& detail() const { return detail_; }  // what is wrong, without file and key

 private:
  static std::string compose(const std::string& file, const std::string& key,
                             const std::string& what) {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (!key.empty()) s += ": key '" + key + "'";
    return s + ": " + what;
  }
  std::string file_, key_, detail_;
};

}  // namespace zg
