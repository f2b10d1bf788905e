#pragma once
// The scripted gait (`biped gait`'s walk) as a start for the optimiser: its first step at
// the nodes' times, the joint state interpolated between the walk's samples (the last node the
// first one with the legs swapped: the walk is periodic), the rear sole's force in double
// support its share 1 - kappa of the ground reaction with its centre of pressure at the sole's
// centre, as the scripted gait splits the load. A start, not a solution: the optimiser restores
// the collocation rows the interpolation misses.
#include "biped/optimize/node_constraints.hpp"
#include "biped/planning/walk.hpp"

namespace biped {

// The problem must ask for the walk's speed, step length and double-support fraction (the
// same nodes then fall in double support); otherwise an InputError naming the problem file's
// key and both values.
NlpPoint scripted_start(const Walk& walk, const ProblemSpec& problem, const StanceModel& model);

}  // namespace biped
