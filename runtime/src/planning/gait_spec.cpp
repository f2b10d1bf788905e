#include "biped/planning/gait_spec.hpp"

#include <cmath>

namespace biped {

int GaitSpec::samples_per_step() const { return static_cast<int>(std::lround(step_period / sample_period)); }

}  // namespace biped
