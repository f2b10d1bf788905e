#pragma once
// One sample of a step, in the step's own frame (the stance sole at x = 0, the
// left leg standing), placed as step k of a walk: shifted k step periods on and
// k step lengths forward, the legs swapped on odd steps. How plan_walk and
// walk_from_step (planned_walk.hpp) both repeat their step.
#include "biped/planning/walk.hpp"

namespace biped {

inline WalkSample placed_in_walk(const WalkSample& s, int k, double step_period, double step_length) {
  const double offset = k * step_length;
  const auto physical = [k](const Q& v) { return k % 2 == 1 ? swap_legs(v) : v; };
  return {k * step_period + s.t,
          k,
          s.phase,
          physical(s.q),
          physical(s.qd),
          physical(s.qdd),
          s.x_zmp + offset,
          s.zmp_reference + offset,
          s.kappa,
          physical(s.tau_decoupled),
          physical(s.tau_coupled),
          s.swing_x + offset,
          s.swing_y,
          offset};
}

}  // namespace biped
