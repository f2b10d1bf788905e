#include "biped/walker/walk_output.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "bipedgen/common/atomic_file.hpp"

namespace biped {

namespace {
// Shortest round-trip decimal: the same solution writes the same bytes.
std::string number(double v) { return fmt::format("{}", v); }
}  // namespace

std::string walk_csv(const WalkSolution& s) {
  std::string out = "t";
  for (const std::string& c : s.coordinates) out += "," + c;
  for (const std::string& c : s.coordinates) out += "," + c + "_dot";
  for (const std::string& c : s.coordinates) out += "," + c + "_ddot";
  for (const std::string& m : s.motors) out += ",u_" + m;
  out += ",Fx,Fy,swing_x,swing_y\n";
  for (size_t k = 0; k < s.time.size(); ++k) {
    out += number(s.time[k]);
    for (const auto* column : {&s.q, &s.qd, &s.qdd, &s.u})
      for (Eigen::Index i = 0; i < (*column)[k].size(); ++i) out += "," + number((*column)[k](i));
    out += "," + number(s.reaction[k](0)) + "," + number(s.reaction[k](1)) + "," + number(s.swing_foot[k](0)) + "," +
           number(s.swing_foot[k](1)) + "\n";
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
