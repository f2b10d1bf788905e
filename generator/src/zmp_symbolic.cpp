#include "bipedgen/zmp_symbolic.hpp"

#include <stdexcept>

namespace bipedgen {
using GiNaC::ex;

ZmpExpression zmp_first_principles(const ModelKinematics& k) {
  const GiNaC::symbol x("x_zmp");
  ex moment = 0;  // about (x, 0), counter-clockwise positive (z out of the plane)
  for (const BodyKinematics& b : k.bodies) {
    const ex fx = -b.mass * b.acceleration[0];
    const ex fy = -b.mass * (b.acceleration[1] + k.gravity);
    // (r - p) x F, z component
    moment += (b.position[0] - x) * fy - b.position[1] * fx;
    // the body's inertial torque about +z, -dL_z/dt: the paper's angles grow clockwise
    // (towards +x), so L_z = -I omega and the torque is +I omega_dot (MuJoCo's floating-base
    // inverse dynamics found the opposite sign of a first version)
    if (b.rotates) moment += b.inertia * b.omega_dot;
  }
  // The balance is linear in x: moment(x) = moment(0) + x * dmoment/dx = 0.
  moment = moment.expand();
  const ex slope = moment.diff(x);
  if (slope.has(x) || slope.is_zero()) {
    throw std::logic_error("the moment balance has no unique zero-moment point");
  }
  // x = -moment(0) / slope: the moment of the ground reaction about the origin
  // over the vertical ground reaction, sum m (y'' + g) > 0 for a robot on the ground
  return {k.ring->reduce(-moment.subs(x == 0)), k.ring->reduce(slope)};
}

}  // namespace bipedgen
