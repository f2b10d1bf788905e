#pragma once
// Writes a speed sweep (optimize/speed_sweep.hpp): sweep.csv (one row per
// speed), sweep_summary.json (the fastest feasible speed, the scripted gait's
// point, every speed's result), every feasible speed's step as `biped optimize`
// writes one (speed_<v>/gait.csv and summary.json, replayable by
// `biped simulate --plan`), all renamed into DIR together; then the figure
// sweep_cost (SVG, PNG) of cost against speed.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "biped/optimize/speed_sweep.hpp"

namespace biped {

// The scripted gait's point on the figure: its speed, step length and scripted_step_cost.
struct ScriptedPoint {
  double speed = 0, step_length = 0, cost = 0;
  Objective objective = Objective::torque_squared;  // what cost measures: the sweep's objective
};

std::string sweep_csv(const std::vector<SweepPoint>& points);
nlohmann::ordered_json sweep_summary_json(const std::vector<SweepPoint>& points, const ScriptedPoint& scripted);
std::vector<std::string> write_sweep(const std::vector<SweepPoint>& points, const ScriptedPoint& scripted, const std::string& directory);

}  // namespace biped
