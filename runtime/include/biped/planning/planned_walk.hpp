#pragma once
// A walk from one planned step (read back from a gait.csv by io/plan_file.hpp):
// the step resampled at about the gait's sample period (a whole number of
// samples per step) by quintic Hermite interpolation of its nodes, then
// repeated with the legs swapped on odd steps and shifted one step length
// forward each time, as plan_walk does; and, unlike plan_walk's, ending with
// the closing state of the last step (its landing is part of the walk).
#include <string>
#include <vector>

#include "biped/planning/walk.hpp"

namespace biped {

struct PlannedStep {
  std::string file;                // where it was read (named in messages)
  std::vector<WalkSample> nodes;   // in time order, the last at step_period: the state the next step starts in
  double step_length = 0;          // m: the rear sole, where the swing leg lifts off, is at -step_length
  double step_period = 0;          // s
  double double_support_time = 0;  // s, at the start of the step (0: single support only)
  double swing_clearance = 0;      // m, highest swing sole over the step
};

// feet: the sole length and the sample period (the rest of the gait comes from the step).
Walk walk_from_step(const PlannedStep& step, const GaitSpec& feet, int steps);

}  // namespace biped
