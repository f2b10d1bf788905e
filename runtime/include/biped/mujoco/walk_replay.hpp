#pragma once
// What `biped simulate` does, as a library call: plan the walk for a number of
// steps, replay it in MuJoCo with the torso balancing and again with the torso
// held fixed (the ablation). Shared by the CLI and the Python module.
#include <vector>

#include "biped/mujoco/walking_simulation.hpp"

namespace biped {

struct WalkReplay {
  Walk walk;
  SimulationResult tracked, torso_fixed;
};

// gait.steps is replaced by steps; options.torso_fixed is ignored (both runs are made).
WalkReplay replay_walk(const ParameterSet& robot, GaitSpec gait, int steps, const SimulationOptions& options);
// The same for a walk planned elsewhere (planning/planned_walk.hpp: a gait.csv read back).
WalkReplay replay_planned_walk(const ParameterSet& robot, Walk walk, const SimulationOptions& options);

// The options of a replay of a planned step (--plan): unless a split is asked for (split_given),
// the mujoco controller splits double support as the plan's kappa says (DoubleSupportSplit::plan).
SimulationOptions options_for_plan(SimulationOptions options, bool split_given);

// A push from its values (time s, force N, duration s; 0.1 s if two are given), checked against a
// walk of `steps` steps of `step_period`: an InputError naming `option` otherwise.
SimulationOptions::Push push_from(const std::vector<double>& values, int steps, double step_period, const char* option);

}  // namespace biped
