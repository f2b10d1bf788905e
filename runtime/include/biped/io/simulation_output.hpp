#pragma once
// Outputs of `biped simulate`: simulation.csv, simulation_summary.json and two
// figures (the COP against the planned ZMP and the sole edges; a stick-figure
// strip from MuJoCo's body positions), written atomically.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "biped/mujoco/walking_simulation.hpp"

namespace biped {

nlohmann::ordered_json simulation_summary(const SimulationResult& tracked, const SimulationResult& torso_fixed);
std::vector<std::string> write_simulation(const Walk& walk, const SimulationResult& tracked, const SimulationResult& torso_fixed,
                                          const std::string& directory);

}  // namespace biped
