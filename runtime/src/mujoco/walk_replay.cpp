#include "biped/mujoco/walk_replay.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "bipedgen/common/input_error.hpp"

namespace biped {

WalkReplay replay_walk(const ParameterSet& robot, GaitSpec gait, int steps, const SimulationOptions& options) {
  gait.steps = steps;
  return replay_planned_walk(robot, plan_walk(robot, gait), options);
}

WalkReplay replay_planned_walk(const ParameterSet& robot, Walk walk, const SimulationOptions& options) {
  WalkReplay replay{std::move(walk), {}, {}};
  SimulationOptions tracked = options;
  tracked.torso_fixed = false;
  replay.tracked = simulate_walk(robot, replay.walk, tracked);
  SimulationOptions fixed = options;
  fixed.torso_fixed = true;
  replay.torso_fixed = simulate_walk(robot, replay.walk, fixed);
  return replay;
}

SimulationOptions options_for_plan(SimulationOptions options, bool split_given) {
  if (!split_given && options.controller == ControllerKind::mujoco_inverse_dynamics) options.split = DoubleSupportSplit::plan;
  return options;
}

SimulationOptions::Push push_from(const std::vector<double>& values, int steps, double step_period, const char* option) {
  const double walk_time = steps * step_period;
  const bool finite = std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
  if (values.size() < 2 || values.size() > 3 || !finite || values[0] < 0 || values[0] >= walk_time ||
      (values.size() == 3 && !(values[2] > 0))) {
    throw bipedgen::InputError(
        fmt::format("{}: the time must be within the walk (0 to {:g} s), the force finite and the duration positive", option, walk_time));
  }
  return {values[0], values[1], values.size() == 3 ? values[2] : 0.1};
}

}  // namespace biped
