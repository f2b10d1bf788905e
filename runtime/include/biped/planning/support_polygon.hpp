#pragma once
// The support polygon of the planar robot: the interval of x covered by the
// soles on the floor. In single support the stance sole, centred at
// stance_x; in double support also the rear sole, one step behind it.
#include <algorithm>

#include "biped/planning/gait_spec.hpp"

namespace biped {

struct SupportPolygon {
  double back, front;  // x of its edges
  // Signed distance from x to the nearest edge (> 0 inside).
  [[nodiscard]] double margin(double x) const { return std::min(x - back, front - x); }
};

SupportPolygon support_polygon(const GaitSpec& gait, double stance_x, bool double_support);

}  // namespace biped
