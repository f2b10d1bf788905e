#pragma once
// The most work an input may ask for. Every amount of work set by an input
// (samples of a step, of a walk, timesteps of a replay) is checked against
// these before anything is allocated; the sizes are computed in floating
// point, so a huge input cannot overflow an integer on the way. Too much is
// bad input (exit 2), with the number it would need and the limit.
#include <optional>
#include <string>

#include "biped/planning/gait_spec.hpp"

namespace biped {

inline constexpr double kMaxSamplesPerStep = 100'000;     // step_period / sample_period (100 s at 1 ms)
inline constexpr double kMaxWalkSamples = 2'000'000;      // samples of a whole walk (about 0.5 GB of samples)
inline constexpr double kMaxReplayTimesteps = 4'000'000;  // MuJoCo timesteps of one replay (about 0.2 GB of samples)

// What is too much in the walk `gait` describes: the gait file's key and the problem.
struct SizeProblem {
  std::string key, problem;
};
std::optional<SizeProblem> walk_size_problem(const GaitSpec& gait);
// The walk fits the limits, else an InputError naming the gait file and key.
void check_walk_size(const GaitSpec& gait);
// A replay of `duration` seconds at `timestep` fits the limit, else an InputError.
void check_replay_size(double duration, double timestep);

}  // namespace biped
