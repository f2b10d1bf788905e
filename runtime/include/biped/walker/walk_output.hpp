#pragma once
// The files of `biped optimize --robot NAME`: gait.csv (one row per node: t, then each
// coordinate, its rate and acceleration, each motor's torque, the floor's force on the stance
// foot and the swing foot's position, columns named by the robot's own coordinates) and
// summary.json, both to temporaries renamed into the directory together.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "biped/walker/walk_solution.hpp"

namespace biped {

struct WalkColumn {
  std::string name;
  std::vector<double> values;  // one per node
};
// gait.csv's columns, in its order.
std::vector<WalkColumn> walk_columns(const WalkSolution& s);
std::string walk_csv(const WalkSolution& s);
nlohmann::ordered_json walk_summary_json(const WalkSolution& s);
// gait.csv and summary (walk_summary_json, perhaps with more keys); the paths written.
std::vector<std::string> write_walk_solution(const WalkSolution& s, const nlohmann::ordered_json& summary, const std::string& directory);

}  // namespace biped
