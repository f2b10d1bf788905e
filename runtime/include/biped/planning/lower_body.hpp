#pragma once
// The lower body over one step (sections 2.1, 2.2), on the generated full_ss
// kinematics, in the stance-foot frame: coordinates [d1L, th2L, th3, d1R, th2R]
// with L the stance (front) leg and R the rear / swing leg of this step.
//
// "Straight" knee: the thigh continues the shank axis, th2 = beta + th1 (the
// paper writes th2 = th1, its beta = 0). Knee flexion is beta + th1 - th2: a
// human-like knee bends with flexion > 0, the knee ahead of the foot-hip line.
//
// Double support: the stance knee stays straight, the rear knee bends from
// straight to alpha by a minimum-jerk s(t), and d1L, d1R follow from the rear
// sole staying at (-step, 0), eq. (7), by Newton. Double support has one
// degree of freedom (s), so every rate is s' times a function of s; and
// s'(0) = 0 is forced, since the stance knee is straight through single
// support and that leg is the next step's rear knee: the paper's gait comes
// to rest at touch-down. Ending double support at rest too keeps the stance
// leg's single-support motion monotonic (with s'(T_ds) > 0 the stance leg,
// pushed backwards by the bending rear knee, overshoots far behind the foot).
// Single support: the stance leg rolls on (a quintic in d1L matching position,
// rate and acceleration at lift-off and at the next touch-down), the swing
// sole follows a minimum-jerk path from (-step, 0) to (+step, 0) lifted by a
// bump of the clearance, and d1R, th2R follow by Newton.
#include <string>
#include <vector>

#include "biped/planning/gait_spec.hpp"
#include "biped/planning/state.hpp"

namespace biped {

struct LowerBodySample {
  double t;
  Phase phase;
  Q q, qd, qdd;             // th3 entries are zero: the torso is solved later
  double swing_x, swing_y;  // the rear / swing sole centre
};

struct LowerBodyPlan {
  std::vector<LowerBodySample> samples;  // t = 0, dt, ..., T - dt (t = T is the next step's t = 0)
  double q_jump_max = 0;                 // largest jump of q at lift-off and at touch-down (legs swapped)
  double qd_jump_max = 0;                // the same for q'
};

LowerBodyPlan plan_lower_body(const FullConstants& k, const RobotGeometry& robot, const GaitSpec& gait);
// The same into `plan`, reusing its storage.
void plan_lower_body(const FullConstants& k, const RobotGeometry& robot, const GaitSpec& gait, LowerBodyPlan& plan);

// The touch-down pose: both knees straight, the feet one step apart. Returns d1 of the front leg.
double touchdown_front_d1(const RobotGeometry& robot, double step_length);

}  // namespace biped
