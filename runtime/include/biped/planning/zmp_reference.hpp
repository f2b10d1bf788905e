#pragma once
// Where the ZMP should be (section 4): in double support from the rear sole
// to the front sole, in single support inside the stance sole; continuous
// from step to step. And kappa (19), the share of the front leg.
#include <vector>

#include "biped/planning/gait_spec.hpp"

namespace biped {

// x of the reference at time t of a step, in the stance-foot frame.
double zmp_reference(const GaitSpec& gait, double t);
// (19): x_right / (x_right + x_left), the distances of the ZMP from the rear
// (right) and front (left) sole centres, i.e. linear between them; beyond a
// sole centre 1 or 0 (that sole carries alone: (19) as printed would fold
// back there); 1 in single support.
double kappa(double x, double rear_x, bool double_support);

}  // namespace biped
