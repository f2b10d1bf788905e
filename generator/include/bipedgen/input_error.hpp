#pragma once
// One error type for every bad input: it names the file, the key (a dotted
// path such as "bodies.torso.mass"), the line where known, and the problem.
#include <stdexcept>
#include <string>

namespace bipedgen {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& key, int line,
             const std::string& problem)
      : std::runtime_error(format(file, key, line, problem)) {}

 private:
  static std::string format(const std::string& file, const std::string& key,
                            int line, const std::string& problem) {
    std::string where = file;
    if (line > 0) where += ":" + std::to_string(line);
    if (!key.empty()) where += ": key '" + key + "'";
    return where + ": " + problem;
  }
};

}  // namespace bipedgen
