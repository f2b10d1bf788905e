#pragma once
// The cold-start guess of a step: the start pose (stance leg leaning back with
// the hip half a step behind the stance sole, the rear sole a step behind on
// the floor), its leg-swapped twin at the end, interpolated linearly, with the
// swing knee bending over single support to lift the sole; rates and
// accelerations are the exact derivatives of that path (from lift-off on). In
// double support the rear sole's force takes the share of the ground reaction
// that falls linearly from all of it to none.
#include <vector>

#include "biped/optimize/node_constraints.hpp"

namespace biped {

std::vector<double> initial_guess(const StanceModel& m, const ProblemSpec& p, const Transcription& t);

}  // namespace biped
