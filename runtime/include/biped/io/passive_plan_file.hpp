#pragma once
// The plan of biped simulate --passive: DIR/summary.json as biped passive writes it
// (docs/passive.md#outputs): the fixed point just after heel strike, the slope, the step's period
// and length. InputError naming the file and key when it is not a passive gait's summary.
#include <string>

#include "biped/passive/passive_walk.hpp"

namespace biped::passive {

struct PassivePlan {
  std::string file;  // DIR/summary.json
  double slope_deg = 0;
  State fixed_point;
  double step_period = 0, step_length = 0;
  bool stable = false;
};

PassivePlan load_passive_plan(const std::string& dir);

// The plan's gait must be this robot's: one step of biped passive's stride map from the fixed
// point, on the plan's slope, must take the plan's period (to 1e-6 relative). InputError naming
// the plan and the parameter file otherwise.
void check_plan_matches_robot(const PassivePlan& plan, const Params& p, const std::string& params_file);

}  // namespace biped::passive
