#include "biped/yaml_input.hpp"

#include <cmath>
#include <stdexcept>

namespace biped {

std::string input_location(const std::string& file, const std::string& key, const YAML::Node& node) {
  std::string where = file;
  if (node.IsDefined() && node.Mark().line >= 0) where += ":" + std::to_string(node.Mark().line + 1);
  if (!key.empty()) where += ": key '" + key + "'";
  return where;
}

std::optional<double> finite_number(const std::string& text) {
  try {
    size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size() && std::isfinite(v)) return v;
  } catch (const std::logic_error&) {
  }
  return std::nullopt;
}

}  // namespace biped
