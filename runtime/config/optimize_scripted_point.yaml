# The scripted gait's point (`biped gait` with gait.yaml: 0.2 m steps of 1.4 s,
# a fifth of each in double support) as an optimiser's problem, for
# `biped optimize --problem this --from-scripted`: the same speed, step and
# double support, the scripted gait's 5 cm ZMP margin; the optimum must cost
# no more than the scripted step does (summary.json: cost_ratio_to_scripted).
speed: 0.142857142857143     # m/s: 0.2 m / 1.4 s
step_length: 0.20
sole_length: 0.20
cop_margin: 0.05             # m, as the scripted gait's ZMP keeps
swing_clearance: 0.02        # m over the middle half of single support (the scripted sole peaks at 4 cm)
clearance_window: 0.5
friction: 0.7
normal_force_min: 10
torque_limit: {d1L: 400, th2L: 150, th3: 150, d1R: 400, th2R: 150}
rate_limit: {d1L: 2, th2L: 10, th3: 10, d1R: 2, th2R: 10}
nodes: 40
objective: torque_squared
double_support_fraction: 0.2
