#include "bipedgen/mjcf_file.hpp"

#include <nlohmann/json.hpp>
#include <vector>

#include "bipedgen/common/number_format.hpp"
#include "bipedgen/common/parameter_values.hpp"
#include "bipedgen/common/yaml_reader.hpp"
#include "bipedgen/expression_text.hpp"

namespace bipedgen {
namespace {

GiNaC::exmap substitution(const RobotDescription& robot, const std::map<std::string, double>& values) {
  GiNaC::exmap map;
  for (const Parameter& p : robot.parameters) map[p.symbol] = GiNaC::numeric(values.at(p.name));
  return map;
}

double evaluate(const GiNaC::ex& e, const GiNaC::exmap& values) {
  const GiNaC::ex v = GiNaC::evalf(e.subs(values));
  if (!GiNaC::is_a<GiNaC::numeric>(v)) throw std::logic_error("mjcf: a number expected, got " + to_text(v));
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

}  // namespace

std::map<std::string, double> load_parameter_values(const std::string& path, const RobotDescription& robot) {
  return read_yaml(read_text_file(path, "parameter file"), path, [&](const YAML::Node& root) {
    const YamlReader in(path);
    std::vector<DeclaredParameter> declared;
    for (const Parameter& p : robot.parameters) declared.push_back({p.name, to_string(p.kind)});
    std::map<std::string, double> values = read_parameter_values(in, root, declared, "not in " + robot.file);
    const GiNaC::exmap map = substitution(robot, values);
    for (const Inequality& c : robot.parameter_constraints) {
      const double v = evaluate(c.value, map);
      if (v < 0) in.fail(c.name, root[c.name], parameter_constraint_problem(c.text, c.doc, v));
    }
    return values;
  });
}

std::string mjcf_text(const MjcfTree& tree, const RobotDescription& robot, const std::map<std::string, double>& values) {
  const GiNaC::exmap map = substitution(robot, values);
  std::string out;
  for (const MjcfPiece& piece : mjcf_document(tree)) out += piece.is_number ? round_trip(evaluate(piece.number, map)) : piece.text;
  return out;
}

std::string qpos_json(const MjcfTree& tree, const RobotDescription& robot, const std::map<std::string, double>& values) {
  const GiNaC::exmap map = substitution(robot, values);
  nlohmann::ordered_json out;
  out["qpos_names"] = tree.qpos_names;
  nlohmann::json A = nlohmann::json::array(), b = nlohmann::json::array();
  for (unsigned r = 0; r < tree.A.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (unsigned i = 0; i < tree.A.cols(); ++i) row.push_back(evaluate(tree.A(r, i), map));
    A.push_back(row);
    b.push_back(evaluate(tree.b[r], map));
  }
  out["A"] = A;
  out["b"] = b;
  return out.dump(2) + "\n";
}

}  // namespace bipedgen
