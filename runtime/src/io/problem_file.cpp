#include "biped/io/problem_file.hpp"

#include <cmath>

#include "biped/io/paper_gait_keys.hpp"
#include "bipedgen/common/yaml_reader.hpp"
#include "bipedgen/paper_biped/full_ss.hpp"

namespace biped {
namespace {

constexpr const auto& kJoints = bipedgen::paper_biped::full_ss::kCoordinateNames;

class ProblemReader : bipedgen::YamlReader {
 public:
  using YamlReader::YamlReader;

  [[nodiscard]] ProblemSpec read(const YAML::Node& root) const {
    if (!root.IsMap()) fail("", root, "expected a mapping of problem keys");
    only_keys(root, {"speed", "step_length", "sole_length", "cop_margin", "swing_clearance", "clearance_window", "friction",
                     "normal_force_min", "torque_limit", "rate_limit", "nodes", "objective", "double_support_fraction", "paper_constraints",
                     "alpha_deg", "zmp_reference", "paper_lower_body"});
    ProblemSpec p;
    p.file = file();
    p.speed = positive(root, "speed");
    p.step_length = positive(root, "step_length");
    if (p.step_length > 2) fail("step_length", root["step_length"], "must be at most 2 m");
    if (p.step_period() > 10 || p.step_period() < 0.05) fail("speed", root["speed"], "gives a step period outside 0.05 to 10 s");
    p.sole_length = positive(root, "sole_length");
    p.cop_margin = number(root, "cop_margin", "");
    if (p.cop_margin < 0 || 2 * p.cop_margin >= p.sole_length)
      fail("cop_margin", root["cop_margin"], "must be >= 0 and less than half the sole");
    p.swing_clearance = number(root, "swing_clearance", "");
    if (p.swing_clearance < 0 || p.swing_clearance > 0.5) fail("swing_clearance", root["swing_clearance"], "must be from 0 to 0.5 m");
    if (root["clearance_window"]) {
      p.clearance_window = number(root, "clearance_window", "");
      if (!(p.clearance_window > 0 && p.clearance_window < 1))
        fail("clearance_window", root["clearance_window"], "must be between 0 and 1");
    }
    p.friction = positive(root, "friction");
    if (root["normal_force_min"]) {
      p.normal_force_min = number(root, "normal_force_min", "");
      if (p.normal_force_min < 0) fail("normal_force_min", root["normal_force_min"], "must be >= 0");
    }
    p.torque_limit = per_joint(root, "torque_limit");
    p.rate_limit = per_joint(root, "rate_limit");
    const double nodes = number(root, "nodes", "");
    if (nodes < 4 || nodes > 400 || nodes != std::floor(nodes)) fail("nodes", root["nodes"], "must be a whole number from 4 to 400");
    p.nodes = static_cast<int>(nodes);
    if (root["objective"]) p.objective = objective(root);
    if (root["double_support_fraction"]) double_support(root, p);
    paper_constraints(root, p);
    return p;
  }

 private:
  [[nodiscard]] Objective objective(const YAML::Node& root) const {
    const std::string name = scalar(root, "objective");
    if (name == "torque_squared") return Objective::torque_squared;
    if (name == "cost_of_transport") return Objective::cost_of_transport;
    if (name == "zmp_margin") return Objective::zmp_margin;
    fail("objective", root["objective"], "expected torque_squared, cost_of_transport or zmp_margin, got '" + name + "'");
  }

  // A number, or {min: a, max: b} for a free fraction (0 < a < b). At least two intervals when there
  // is double support at all, and single support left for the swing.
  void double_support(const YAML::Node& root, ProblemSpec& p) const {
    const YAML::Node n = root["double_support_fraction"];
    if (n.IsMap()) {
      only_keys(n, {"min", "max"}, "double_support_fraction");
      p.double_support_min = number(n, "min", "double_support_fraction");
      p.double_support_max = number(n, "max", "double_support_fraction");
      if (!(p.double_support_min > 0 && p.double_support_max > p.double_support_min && p.double_support_max <= 0.5))
        fail("double_support_fraction", n, "needs 0 < min < max <= 0.5");
      p.double_support_fraction = (p.double_support_min + p.double_support_max) / 2;
    } else {
      p.double_support_fraction = p.double_support_min = p.double_support_max = number(root, "double_support_fraction", "");
    }
    if (!(p.double_support_fraction >= 0 && p.double_support_fraction <= 0.5))
      fail("double_support_fraction", root["double_support_fraction"], "must be from 0 to 0.5");
    const int intervals = p.double_support_intervals();
    if (p.double_support_fraction > 0 && intervals < 2)
      fail("double_support_fraction", root["double_support_fraction"],
           "gives fewer than 2 of the " + std::to_string(p.nodes) + " intervals (more nodes, or 0 for none)");
  }

  // The paper's gait has double support (its ZMP reference passes from sole to sole there) and
  // needs alpha and the reference only when it is asked for.
  void paper_constraints(const YAML::Node& root, ProblemSpec& p) const {
    if (root["paper_constraints"]) p.paper.on = flag(root, "paper_constraints");
    for (const char* key : {"alpha_deg", "zmp_reference", "paper_lower_body"})
      if (root[key] && !p.paper.on) fail(key, root[key], "is read only with paper_constraints: true");
    if (!p.paper.on) return;
    if (p.double_support_intervals() == 0)
      fail("paper_constraints", root["paper_constraints"], "needs double support (double_support_fraction > 0), as the paper's gait has");
    if (p.double_support_free())
      fail("paper_constraints", root["paper_constraints"], "needs a fixed double_support_fraction: the paper's reference is timed by it");
    p.paper.alpha = read_alpha(*this, root);
    if (root["paper_lower_body"]) p.paper.lower_body = flag(root, "paper_lower_body");
    if (root["zmp_reference"]) {
      const ZmpReferenceKeys zmp = read_zmp_reference(*this, root["zmp_reference"], p.sole_length);
      p.paper.zmp_shape = zmp.shape;
      p.paper.zmp_single_support_travel = zmp.single_support_travel;
    }
  }

  // key: true | false
  [[nodiscard]] bool flag(const YAML::Node& root, const char* key) const {
    const std::string on = scalar(root, key);
    if (on != "true" && on != "false") fail(key, root[key], "expected true or false, got '" + on + "'");
    return on == "true";
  }

  // {d1L: v, th2L: v, ...} with every full_ss coordinate, each > 0.
  [[nodiscard]] std::array<double, 5> per_joint(const YAML::Node& root, const std::string& key) const {
    const YAML::Node n = required(root, key);
    if (!n.IsMap()) fail(key, n, "expected a mapping of the joints d1L th2L th3 d1R th2R");
    only_keys(n, {std::begin(kJoints), std::end(kJoints)}, key);
    std::array<double, 5> out{};
    for (size_t i = 0; i < out.size(); ++i) out[i] = positive(n, kJoints[i], key);
    return out;
  }
};

}  // namespace

ProblemSpec parse_problem(const std::string& yaml_text, const std::string& name) {
  return bipedgen::read_yaml(yaml_text, name, [&](const YAML::Node& root) { return ProblemReader(name).read(root); });
}

ProblemSpec load_problem(const std::string& path) { return parse_problem(bipedgen::read_text_file(path, "problem file"), path); }

}  // namespace biped
