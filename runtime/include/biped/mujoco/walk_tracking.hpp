#pragma once
// The tracking law of the MuJoCo replay: the desired motion in the paper's
// coordinates is the plan's acceleration plus PD feedback on every
// coordinate, the torso's th3 included (a computed-torque law: the feedback
// goes through the same inverse dynamics as the feed-forward, so the
// unactuated torso is steered through the stance leg). In double support the
// result is projected onto the closed chain (the rear sole (7) does not
// accelerate).
#include "biped/mujoco/walker_pose.hpp"
#include "biped/planning/lower_body.hpp"

namespace biped {

struct TrackingGains {
  double omega = 30;  // rad/s, bandwidth of the error dynamics
  double zeta = 1;    // damping ratio
};

// What the plan asks for at one instant (physical legs).
struct PlanState {
  Q q, qd, qdd;
  bool double_support;
  bool left_stance;
  double kappa = 1;  // the plan's front (stance) sole share of the normal force: 1 in single support
};

// The tie's acceleration (the right sole's pitch against the base's) that turns the swing sole
// level with the floor, with the same gains: in left stance the right sole's own pitch (base's
// plus tie), in right stance the base's (the left sole's; the tie then turns the base back).
double level_tie(const WalkerState& measured, bool left_stance, const TrackingGains& gains);

// measured: the paper's coordinates of the physical legs, and their rates
Q desired_acceleration(const FullConstants& k, const PlanState& plan, const Q& measured, const Q& measured_rate,
                       const TrackingGains& gains);

}  // namespace biped
