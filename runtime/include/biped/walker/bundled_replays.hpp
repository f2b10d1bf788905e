#pragma once
// The MuJoCo replay of a bundled generic walker's step (`biped optimize --robot NAME --replay N`):
// the robot's pinned and floating views bound together, for the CLI.
#include <string>

#include "biped/walker/walk_solution.hpp"
#include "biped/walker/walker_replay_result.hpp"

namespace biped {

// Throws bipedgen::InputError when no bundled walker has that name.
WalkerReplay replay_bundled_walker(const std::string& robot, const std::string& parameters, const WalkSolution& plan,
                                   const WalkerReplayOptions& options);

}  // namespace biped
