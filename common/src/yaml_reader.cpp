#include "bipedgen/common/yaml_reader.hpp"

#include <cmath>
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

std::optional<double> finite_number(const std::string& text) {
  try {
    size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size() && std::isfinite(v)) return v;
  } catch (const std::logic_error&) {
  }
  return std::nullopt;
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
  const std::string text = node.as<std::string>();
  if (const auto v = finite_number(text)) return *v;
  fail(key, node, "expected a finite number, got '" + text + "'");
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
    const std::string key = kv.first.as<std::string>();
    if (!known.count(key)) fail(join(path, key), kv.first, "unknown key");
  }
}

}  // namespace bipedgen
