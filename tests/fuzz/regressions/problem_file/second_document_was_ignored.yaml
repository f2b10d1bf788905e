# Default problem of `biped optimize` for the default robot (robot.yaml): one
# periodic single-support step with the legs swapped at touch-down. SI units.
speed: 0.7               # m/s (5x the scripted gait's 0.14 m/s)
step_length: 0.40        # m; the step period is step_length / speed
sole_length: 0.20        # m, as the scripted gait's
cop_margin: 0.02         # m: the centre of pressure stays 2 cm inside the sole
swing_clearance: 0.03    # m over the middle half of the step
clearance_window: 0.5
friction: 0.7
normal_force_min: 10     # N
torque_limit: {d1L: 400, th2L: 150, th3: 150, d1R: 400, th2R: 150}   # N (racks) and N m
rate_limit: {d1L: 2, th2L: 10, th3: 10, d1R: 2, th2R: 10}           # m/s (racks) and rad/s
nodes: 40
objective: torque_squared   # or cost_of_transport, zmp_margin (docs/optimize.md)
# double_support_fraction: 0.2   # a step that starts in double support (docs/optimize.md); 0 here; {min: 0.1, max: 0.3}: free
---
nodes: 80
