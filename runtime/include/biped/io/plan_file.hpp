#pragma once
// A planned step read back from a gait.csv, as `biped simulate --plan DIR`
// replays it: the file `biped gait` or `biped optimize` wrote (the columns of
// io/gait_columns.hpp, in that order). Its first step (step 0) is the step; the
// step ends where the next begins: at the first row of step 1 if the file has
// one, else at its last row, which must then be the first row with the legs
// swapped (biped optimize writes that closing node). Every row it reads must keep
// the robot's limits (planning/plan_limits.hpp), and so must the motion between them.
#include <string>

#include "biped/planning/plan_limits.hpp"
#include "biped/planning/planned_walk.hpp"

namespace biped {

// The step in `csv_file`, within `limits`; an InputError naming the file, the line, the column
// and the problem otherwise.
PlannedStep read_planned_step(const std::string& csv_file, const PlanLimits& limits);
// The same from the file's text (`file` names it in messages).
PlannedStep parse_planned_step(const std::string& text, const std::string& file, const PlanLimits& limits);

}  // namespace biped
