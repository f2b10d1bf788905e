# RABBIT's periodic walk at 0.75 m/s (biped optimize --robot rabbit), as FROST's RABBIT example
# asks: the integral of |u|^2, |u| <= 100 N m, friction 0.6, swing clearance 0.1 m at mid-step;
# here on point feet that land with zero velocity (no impact). Angles in rad.
speed: 0.75
step_length: 0.4
intervals: 24
friction: 0.6
normal_force_min: 0
swing_clearance: 0.1
torque_limit: 100
rate_limit: 20
start_pose:         # the guess's pose at the step's start: moved to put the swing foot down
  th_torso: 0.1
  hip_st: -0.35
  knee_st: 0.2
  hip_sw: 0.1
  knee_sw: 0.2
