#pragma once
// The files of a generic walker's MuJoCo replay: simulation.csv (one row per sample: t, the step,
// the floating view's coordinates, the phase, the largest output error, the motors' torques) and
// simulation_summary.json, to temporaries renamed into the directory together.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "biped/walker/walker_replay_result.hpp"

namespace biped {

nlohmann::ordered_json walker_replay_summary_json(const WalkerReplay& r, const WalkerReplayOptions& o);
// The paths written.
std::vector<std::string> write_walker_replay(const WalkerReplay& r, const WalkerReplayOptions& o, const std::string& directory);

}  // namespace biped
