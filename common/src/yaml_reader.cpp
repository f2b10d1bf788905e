#include "bipedgen/common/yaml_reader.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bipedgen/common/input_error.hpp"

namespace bipedgen {

std::string read_text_file(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", 0, "cannot open the " + what);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

YAML::Node parse_yaml(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(name, "", e.mark.line >= 0 ? e.mark.line + 1 : 0, "malformed YAML: " + e.msg);
  }
}

InputError yaml_input_error(const std::string& name, const YAML::Exception& e) {
  return {name, "", e.mark.line >= 0 ? e.mark.line + 1 : 0, e.msg};
}

NumberReading read_number(const std::string& text) {
  const std::string quoted = "'" + text + "'";
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front())) != 0)
    return {std::nullopt, "expected a number, got " + quoted};
  std::string word;  // YAML's infinities and nan (.inf, -.Inf, .NaN) and C's (inf, nan)
  for (const char c : text.substr(text[0] == '-' || text[0] == '+' ? 1 : 0))
    word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (word == ".inf" || word == ".nan" || word == "inf" || word == "infinity" || word == "nan") {
    return {std::nullopt, "expected a finite number, got " + quoted};
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  const bool whole = end == text.c_str() + text.size();
  if (!whole) return {std::nullopt, "expected a number, got " + quoted};
  if (std::isnan(v) || (std::isinf(v) && errno != ERANGE)) return {std::nullopt, "expected a finite number, got " + quoted};
  if (errno == ERANGE && std::isinf(v)) {
    return {std::nullopt, quoted + " is out of range: its magnitude exceeds the largest double (1.8e308)"};
  }
  if (errno == ERANGE || (v != 0 && std::fpclassify(v) == FP_SUBNORMAL)) {
    return {std::nullopt, quoted + " is out of range: a nonzero magnitude below the smallest normal double (2.2e-308)"};
  }
  return {v, ""};
}

int line_of(const YAML::Node& node) { return node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }

void YamlReader::fail(const std::string& key, const YAML::Node& node, const std::string& problem) const {
  throw InputError(file_, key, line_of(node), problem);
}

std::string YamlReader::join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

YAML::Node YamlReader::required(const YAML::Node& parent, const std::string& key, const std::string& path) const {
  YAML::Node n = parent[key];
  if (!n) fail(join(path, key), parent, "missing required key");
  return n;
}

std::string YamlReader::scalar(const YAML::Node& parent, const std::string& key, const std::string& path) const {
  const YAML::Node n = required(parent, key, path);
  if (!n.IsScalar()) fail(join(path, key), n, "expected a single value");
  return n.as<std::string>();
}

double YamlReader::number(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) fail(key, node, "expected a number");
  const NumberReading reading = read_number(node.as<std::string>());
  if (!reading.value) fail(key, node, reading.problem);
  return *reading.value;
}

double YamlReader::number(const YAML::Node& parent, const std::string& key, const std::string& path) const {
  return number(required(parent, key, path), join(path, key));
}

double YamlReader::positive(const YAML::Node& parent, const std::string& key, const std::string& path) const {
  const double v = number(parent, key, path);
  if (!(v > 0)) fail(join(path, key), parent[key], "must be positive");
  return v;
}

void YamlReader::only_keys(const YAML::Node& mapping, const std::set<std::string>& known, const std::string& path) const {
  for (const auto& kv : mapping) {
    const auto key = kv.first.as<std::string>();
    if (!known.contains(key)) fail(join(path, key), kv.first, "unknown key");
  }
}

}  // namespace bipedgen
