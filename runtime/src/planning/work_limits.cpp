#include "biped/planning/work_limits.hpp"

#include <fmt/format.h>

#include "bipedgen/common/input_error.hpp"

namespace biped {

std::optional<SizeProblem> walk_size_problem(const GaitSpec& g) {
  const double per_step = g.step_period / g.sample_period;
  if (!(per_step <= kMaxSamplesPerStep)) {
    return SizeProblem{"step_period",
                       fmt::format("a step of {:g} s sampled every {:g} s needs {:.3g} samples; the limit is {:.0f} per step "
                                   "(a period in milliseconds, not seconds?)",
                                   g.step_period, g.sample_period, per_step, kMaxSamplesPerStep)};
  }
  const double total = per_step * g.steps;
  if (!(total <= kMaxWalkSamples)) {
    return SizeProblem{"steps", fmt::format("{} steps of {:.0f} samples need {:.3g} samples; the limit is {:.0f} for a walk", g.steps,
                                            per_step, total, kMaxWalkSamples)};
  }
  return std::nullopt;
}

void check_walk_size(const GaitSpec& g) {
  if (const auto p = walk_size_problem(g)) throw bipedgen::InputError(g.file, p->key, 0, p->problem);
}

void check_replay_size(double duration, double timestep) {
  const double timesteps = duration / timestep;
  if (!(timesteps <= kMaxReplayTimesteps)) {
    throw bipedgen::InputError(
        fmt::format("the replay of {:g} s at a timestep of {:g} s needs {:.3g} MuJoCo timesteps; the limit is {:.0f} "
                    "(fewer --steps or a larger --timestep)",
                    duration, timestep, timesteps, kMaxReplayTimesteps));
  }
}

}  // namespace biped
