#include "bipedgen/zmp_symbolic.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "bipedgen/monomial_split.hpp"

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

ZmpSplit zmp_split(const ZmpExpression& z, const ModelKinematics& k) {
  const auto b = std::find_if(k.q.begin(), k.q.end(), [&](const Coordinate& c) { return c.name == k.balance; });
  const auto& angles = k.ring->angles();
  const auto a = std::find_if(angles.begin(), angles.end(), [&](const BaseAngle& x) { return x.name == k.balance; });
  if (b == k.q.end() || a == angles.end()) throw std::logic_error("zmp_split: '" + k.balance + "' is not an angle coordinate");
  const GiNaC::lst vars{a->s, a->c, b->qd, b->qdd};
  std::map<std::array<int, 4>, ZmpSplitTerm> terms;
  const auto add = [&](const ex& poly, ex ZmpSplitTerm::*part) {
    for (const auto& [monomial, coefficient] : split_monomials(poly, vars)) {
      std::array<int, 4> e{};
      for (size_t v = 0; v < 4; ++v) e[v] = monomial.degree(vars.op(v));
      ZmpSplitTerm& t = terms.try_emplace(e, ZmpSplitTerm{e, 0, 0}).first->second;
      t.*part += coefficient;
    }
  };
  add(z.numerator, &ZmpSplitTerm::moment);
  add(z.denominator, &ZmpSplitTerm::force);
  ZmpSplit split{static_cast<size_t>(b - k.q.begin()), {}};
  for (auto& [e, t] : terms) split.terms.push_back(t);
  return split;
}

}  // namespace bipedgen
