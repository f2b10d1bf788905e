#pragma once
// A robot for the generic runtime: one generated view of it (its Traits: the model pinned at the
// stance contact, with its contacts, motors, limits and leg swap) and a parameter set in that
// robot's own typed Params. Generic algorithms take a Robot<View> and call the view's functions
// by argument-dependent lookup on its Constants; none names a coordinate or a parameter.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "bipedgen/common/parameter_values.hpp"
#include "bipedgen/common/yaml_reader.hpp"

namespace biped {

template <class View>
struct Robot {
  using Params = typename View::template Parameters<double>;
  using Constants = typename View::template Constants<double>;
  using Vector = typename View::template Vector<double>;
  static constexpr int dof = View::dof;
  static constexpr int actuated = View::actuated;

  std::string file;  // the parameter file it was read from
  Params p;
  Constants k;
  Eigen::Matrix<double, dof, actuated> B;  // the actuation matrix: generalised forces B u
  double weight = 0;                       // sum of m g: the vertical ground reaction at rest
};

template <class View>
Robot<View> make_robot(std::string file, const typename View::template Parameters<double>& p) {
  Robot<View> r{std::move(file), p, View::constants(p), View::template actuation_matrix<double>(), 0};
  const typename Robot<View>::Vector zero = Robot<View>::Vector::Zero();
  r.weight = ground_reaction(r.k, zero, zero, zero)(1);
  return r;
}

// The robot's parameter file, read strictly against its declared names and kinds, and its model
// file's parameter constraints checked (bipedgen::InputError naming the file, key and problem).
template <class View>
class RobotParameterReader : bipedgen::YamlReader {
 public:
  using YamlReader::YamlReader;
  [[nodiscard]] Robot<View> read(const YAML::Node& root) const {
    std::vector<bipedgen::DeclaredParameter> declared;
    for (int i = 0; i < View::parameter_count; ++i) declared.push_back({View::parameter_names[i], View::parameter_kinds[i]});
    const auto values = bipedgen::read_parameter_values(*this, root, declared, std::string("expected the parameters of ") + View::robot);
    const auto p = View::template make_parameters<double>([&](const char* name) { return values.at(name); });
    const auto constraints = View::parameter_constraint_values(p);
    for (int i = 0; i < View::parameter_constraint_count; ++i) {
      if (constraints[static_cast<size_t>(i)] >= 0) continue;
      const std::string key = View::parameter_constraint_names[i];
      fail(key, root[key],
           bipedgen::parameter_constraint_problem(View::parameter_constraint_texts[i], View::parameter_constraint_docs[i],
                                                  constraints[static_cast<size_t>(i)]));
    }
    return make_robot<View>(file(), p);
  }
};

// The text of a parameter file (name: the file's, or what it came from).
template <class View>
Robot<View> parse_robot(const std::string& text, const std::string& name) {
  return bipedgen::read_yaml(text, name, [&](const YAML::Node& root) { return RobotParameterReader<View>(name).read(root); });
}

template <class View>
Robot<View> load_robot(const std::string& path) {
  return parse_robot<View>(bipedgen::read_text_file(path, "parameter file"), path);
}

}  // namespace biped
