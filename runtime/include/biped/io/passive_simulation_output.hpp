#pragma once
// Outputs of biped simulate --passive (docs/passive.md#the-mujoco-replay): simulation.csv (the
// replay every sample period) and simulation_summary.json (the steps walked, each step's period,
// length and post-impact state against the fixed point's), written atomically.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "biped/io/passive_plan_file.hpp"
#include "biped/mujoco/passive_replay.hpp"

namespace biped::passive {

nlohmann::ordered_json passive_simulation_summary(const PassivePlan& plan, const ReplayOptions& options, const PassiveReplay& replay);
std::string passive_simulation_csv(const PassiveReplay& replay);
std::vector<std::string> write_passive_simulation(const PassivePlan& plan, const ReplayOptions& options, const PassiveReplay& replay,
                                                  const std::string& directory);

}  // namespace biped::passive
