#include "biped/planning/state.hpp"

namespace biped {

RobotGeometry geometry_of(const ParameterSet& robot) {
  const robot_model::Params<double> p = params_of(robot);
  return {p.R, p.beta, p.l1, p.l2};
}

Q swap_legs(const Q& v) {
  Q w = v;
  w(d1L) = v(d1R);
  w(th2L) = v(th2R);
  w(d1R) = v(d1L);
  w(th2R) = v(th2L);
  return w;
}

}  // namespace biped
