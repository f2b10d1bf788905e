#include "bipedgen/common/input_error.hpp"

namespace bipedgen {

std::string input_location(const std::string& file, const std::string& key, int line) {
  std::string where = file;
  if (line > 0) where += ":" + std::to_string(line);
  if (!key.empty()) where += ": key '" + key + "'";
  return where;
}

InputError::InputError(const std::string& file, const std::string& key, int line, const std::string& problem)
    : std::runtime_error(input_location(file, key, line) + ": " + problem) {}

InputError::InputError(const std::string& message) : std::runtime_error(message) {}

}  // namespace bipedgen
