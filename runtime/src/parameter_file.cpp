#include "biped/parameter_file.hpp"

#include <yaml-cpp/yaml.h>

#include <string_view>

#include "biped/yaml_input.hpp"
#include "stance_torso.hpp"  // the parameter names and kinds, as the generator emitted them

namespace biped {
namespace {

namespace model = bipedgen::stance_torso;

[[noreturn]] void fail(const std::string& file, const std::string& key, const YAML::Node& node, const std::string& problem) {
  throw ParameterError(input_location(file, key, node) + ": " + problem);
}

int parameter_index(const std::string& name) {
  for (int i = 0; i < model::kParameters; ++i) {
    if (name == model::kParameterNames[i]) return i;
  }
  return -1;
}

double number(const std::string& file, const std::string& key, const YAML::Node& node) {
  if (!node.IsScalar()) fail(file, key, node, "expected a number");
  const std::string text = node.as<std::string>();
  if (const auto v = finite_number(text)) return *v;
  fail(file, key, node, "expected a finite number, got '" + text + "'");
}

}  // namespace

ParameterSet parse_parameters(const std::string& yaml_text, const std::string& name) {
  const YAML::Node root = parse_input_yaml<ParameterError>(yaml_text, name);
  if (!root.IsMap()) fail(name, "", root, "expected a mapping of parameter: value");
  ParameterSet set{name, {}};
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const int index = parameter_index(key);
    if (index < 0) fail(name, key, kv.first, "unknown parameter (expected the paper's symbols)");
    const double v = number(name, key, kv.second);
    if (std::string_view(model::kParameterKinds[index]) != "angle" && !(v > 0)) {
      fail(name, key, kv.second, std::string("a ") + model::kParameterKinds[index] + " must be positive, got " + kv.second.as<std::string>());
    }
    set.values[key] = v;
  }
  for (int i = 0; i < model::kParameters; ++i) {
    if (!set.values.count(model::kParameterNames[i])) fail(name, model::kParameterNames[i], YAML::Node(), "missing parameter");
  }
  return set;
}

ParameterSet load_parameters(const std::string& path) {
  return parse_parameters(read_input_file<ParameterError>(path, "parameter file"), path);
}

}  // namespace biped
