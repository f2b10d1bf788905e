#include "biped/walker/walk_problem.hpp"

#include <fmt/format.h>

#include <set>

#include "bipedgen/common/yaml_reader.hpp"

namespace biped {

namespace {

class WalkProblemReader : bipedgen::YamlReader {
 public:
  WalkProblemReader(std::string file, const std::vector<std::string>& coordinates)
      : YamlReader(std::move(file)), coordinates_(coordinates) {}

  [[nodiscard]] WalkProblem read(const YAML::Node& root) const {
    if (!root.IsMap()) fail("", root, "expected a mapping of problem keys");
    only_keys(root, {"speed", "step_length", "intervals", "friction", "normal_force_min", "swing_clearance", "torque_limit", "rate_limit",
                     "start_pose"});
    WalkProblem p;
    p.file = file();
    p.speed = positive(root, "speed");
    p.step_length = positive(root, "step_length");
    const double intervals = positive(root, "intervals");
    if (intervals != static_cast<int>(intervals) || intervals < 4 || intervals > 200)
      fail("intervals", root["intervals"], "expected a whole number of collocation intervals from 4 to 200");
    p.intervals = static_cast<int>(intervals);
    p.friction = positive(root, "friction");
    p.normal_force_min = number(root, "normal_force_min", "");
    if (p.normal_force_min < 0) fail("normal_force_min", root["normal_force_min"], "expected a force >= 0 (N)");
    p.swing_clearance = number(root, "swing_clearance", "");
    if (p.swing_clearance < 0) fail("swing_clearance", root["swing_clearance"], "expected a height >= 0 (m)");
    p.torque_limit = positive(root, "torque_limit");
    p.rate_limit = positive(root, "rate_limit");
    const YAML::Node pose = required(root, "start_pose");
    if (!pose.IsMap())
      fail("start_pose", pose,
           "expected a mapping of coordinate: value, one for each of " + fmt::format("{}", fmt::join(coordinates_, ", ")));
    only_keys(pose, std::set<std::string>(coordinates_.begin(), coordinates_.end()), "start_pose");
    for (const std::string& c : coordinates_) p.start_pose.push_back(number(pose, c, "start_pose"));
    return p;
  }

 private:
  std::vector<std::string> coordinates_;
};

}  // namespace

WalkProblem load_walk_problem(const std::string& path, const std::vector<std::string>& coordinates) {
  return parse_walk_problem(bipedgen::read_text_file(path, "problem file"), path, coordinates);
}

WalkProblem parse_walk_problem(const std::string& text, const std::string& name, const std::vector<std::string>& coordinates) {
  return bipedgen::read_yaml(text, name, [&](const YAML::Node& root) { return WalkProblemReader(name, coordinates).read(root); });
}

}  // namespace biped
