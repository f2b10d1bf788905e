#include "biped/walker/walk_output.hpp"

#include <fmt/format.h>

#include <array>
#include <filesystem>
#include <utility>

#include "bipedgen/common/atomic_file.hpp"

namespace biped {

namespace {
// Shortest round-trip decimal: the same solution writes the same bytes.
std::string number(double v) { return fmt::format("{}", v); }
}  // namespace

std::vector<WalkColumn> walk_columns(const WalkSolution& s) {
  std::vector<WalkColumn> out = {{"t", s.time}};
  const auto add = [&](const std::string& name, const auto& value_at) {
    WalkColumn c{name, {}};
    for (size_t k = 0; k < s.time.size(); ++k) c.values.push_back(value_at(k));
    out.push_back(std::move(c));
  };
  const std::array<std::pair<const std::vector<Eigen::VectorXd>*, const char*>, 3> states = {
      {{&s.q, ""}, {&s.qd, "_dot"}, {&s.qdd, "_ddot"}}};
  for (const auto& [column, suffix] : states)
    for (size_t i = 0; i < s.coordinates.size(); ++i)
      add(s.coordinates[i] + suffix, [&, column = column](size_t k) { return (*column)[k](static_cast<Eigen::Index>(i)); });
  for (size_t j = 0; j < s.motors.size(); ++j) add("u_" + s.motors[j], [&](size_t k) { return s.u[k](static_cast<Eigen::Index>(j)); });
  add("Fx", [&](size_t k) { return s.reaction[k](0); });
  add("Fy", [&](size_t k) { return s.reaction[k](1); });
  add("swing_x", [&](size_t k) { return s.swing_foot[k](0); });
  add("swing_y", [&](size_t k) { return s.swing_foot[k](1); });
  return out;
}

std::string walk_csv(const WalkSolution& s) {
  const std::vector<WalkColumn> columns = walk_columns(s);
  std::string out;
  for (size_t c = 0; c < columns.size(); ++c) out += (c > 0 ? "," : "") + columns[c].name;
  out += "\n";
  for (size_t k = 0; k < s.time.size(); ++k) {
    for (size_t c = 0; c < columns.size(); ++c) out += (c > 0 ? "," : "") + number(columns[c].values[k]);
    out += "\n";
  }
  return out;
}

nlohmann::ordered_json walk_summary_json(const WalkSolution& s) {
  nlohmann::ordered_json j;
  j["robot"] = s.robot;
  j["model"] = s.model;
  j["problem"] = s.problem_file;
  j["parameters"] = s.parameter_file;
  j["speed"] = s.speed;
  j["step_length"] = s.step_length;
  j["step_period"] = s.step_period;
  j["friction"] = s.friction;
  j["torque_limit"] = s.torque_limit;
  j["nodes"] = s.time.size();
  j["objective"] = "integral of |u|^2 over the step";
  j["cost"] = s.cost;
  j["torque_max"] = s.torque_max;
  j["friction_needed"] = s.friction_needed;
  j["normal_force_min"] = s.normal_force_min;
  j["swing_height_mid"] = s.swing_height_mid;
  j["worst_violation"] = s.worst_violation;
  j["worst_constraint"] = s.worst_constraint;
  j["iterations"] = s.iterations;
  j["solve_time_s"] = s.solve_time_s;
  return j;
}

std::vector<std::string> write_walk_solution(const WalkSolution& s, const nlohmann::ordered_json& summary, const std::string& directory) {
  const std::filesystem::path dir(directory);
  const std::vector<bipedgen::FileContent> files = {{dir / "gait.csv", walk_csv(s)}, {dir / "summary.json", summary.dump(2) + "\n"}};
  bipedgen::write_files_atomically(files);
  std::vector<std::string> names;
  for (const auto& f : files) names.push_back(f.path.string());
  return names;
}

}  // namespace biped
