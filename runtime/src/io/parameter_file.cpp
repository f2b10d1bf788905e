#include "biped/io/parameter_file.hpp"

#include <vector>

#include "bipedgen/common/parameter_values.hpp"

namespace biped {
namespace {

// The declared parameters: the generated parameters.hpp's names and kinds.
std::vector<bipedgen::DeclaredParameter> declared_parameters() {
  std::vector<bipedgen::DeclaredParameter> out;
  for (int i = 0; i < robot_model::kParameters; ++i) out.push_back({robot_model::kParameterNames[i], robot_model::kParameterKinds[i]});
  return out;
}

class ParameterReader : bipedgen::YamlReader {
 public:
  using YamlReader::YamlReader;

  [[nodiscard]] ParameterSet read(const YAML::Node& root) const {
    const ParameterSet set{file(), bipedgen::read_parameter_values(*this, root, declared_parameters(), "expected the paper's symbols")};
    // the model file's parameter constraints (e.g. a link's centre of mass lies on the link)
    const auto values = robot_model::parameter_constraint_values(params_of(set));
    for (size_t i = 0; i < values.size(); ++i) {
      if (values[i] >= 0) continue;
      const std::string key = robot_model::kParameterConstraintNames[i];
      fail(key, root[key],
           bipedgen::parameter_constraint_problem(robot_model::kParameterConstraintTexts[i], robot_model::kParameterConstraintDocs[i],
                                                  values[i]));
    }
    return set;
  }
};

}  // namespace

ParameterSet parse_parameters(const std::string& yaml_text, const std::string& name) {
  return bipedgen::read_yaml(yaml_text, name, [&](const YAML::Node& root) { return ParameterReader(name).read(root); });
}

ParameterSet load_parameters(const std::string& path) { return parse_parameters(bipedgen::read_text_file(path, "parameter file"), path); }

}  // namespace biped
