#pragma once
// One error type for every bad input: it names the file, the key (a dotted
// path such as "bodies.torso.mass"), the line where known, and the problem.
#include <sstream>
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
    std::ostringstream out;
    out << file;
    if (line > 0) out << ':' << line;
    if (!key.empty()) out << ": key '" << key << '\'';
    out << ": " << problem;
    return out.str();
  }
};

}  // namespace bipedgen
