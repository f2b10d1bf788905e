#pragma once
// One posture of the robot as gnuplot line segments (cm): the stance sole's centre, the leg
// chain through the generated full_ss points, the torso to twice its centre of mass, and the
// stance sole; segments separated by blank lines. For the walk's and the optimised step's
// stick-figure strips.
#include <string>

#include "biped/planning/generated_models.hpp"
#include "biped/planning/state.hpp"

namespace biped {

// q in the stance-first order of full_ss; the stance sole centred at stance_x, sole_length long.
std::string stick_figure(const FullConstants& k, const Q& q, double stance_x, double sole_length);

}  // namespace biped
