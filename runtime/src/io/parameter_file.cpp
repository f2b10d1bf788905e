#include "biped/io/parameter_file.hpp"

#include <string_view>

#include "bipedgen/common/yaml_reader.hpp"

namespace biped {
namespace {

int parameter_index(const std::string& name) {
  for (int i = 0; i < robot_model::kParameters; ++i) {
    if (name == robot_model::kParameterNames[i]) return i;
  }
  return -1;
}

class ParameterReader : bipedgen::YamlReader {
 public:
  using YamlReader::YamlReader;

  ParameterSet read(const YAML::Node& root) const {
    if (!root.IsMap()) fail("", root, "expected a mapping of parameter: value");
    ParameterSet set{file(), {}};
    for (const auto& kv : root) {
      const std::string key = kv.first.as<std::string>();
      const int index = parameter_index(key);
      if (index < 0) fail(key, kv.first, "unknown parameter (expected the paper's symbols)");
      const double v = number(kv.second, key);
      const std::string_view kind = robot_model::kParameterKinds[index];
      if (kind != "angle" && !(v > 0)) {
        fail(key, kv.second, "a " + std::string(kind) + " must be positive, got " + kv.second.as<std::string>());
      }
      set.values[key] = v;
    }
    for (const char* name : robot_model::kParameterNames) {
      if (!set.values.count(name)) fail(name, YAML::Node(), "missing parameter");
    }
    return set;
  }
};

}  // namespace

ParameterSet parse_parameters(const std::string& yaml_text, const std::string& name) {
  return ParameterReader(name).read(bipedgen::parse_yaml(yaml_text, name));
}

ParameterSet load_parameters(const std::string& path) {
  return parse_parameters(bipedgen::read_text_file(path, "parameter file"), path);
}

}  // namespace biped
