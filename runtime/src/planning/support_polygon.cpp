#include "biped/planning/support_polygon.hpp"

namespace biped {

SupportPolygon support_polygon(const GaitSpec& g, double stance_x, bool double_support) {
  return {stance_x - (double_support ? g.step_length : 0) - g.sole_length / 2, stance_x + g.sole_length / 2};
}

}  // namespace biped
