# The scripted gait as an optimiser's problem with the paper's own constraints
# (`biped optimize --problem this --from-scripted`): the scripted gait's point
# (optimize_scripted_point.yaml) plus paper_constraints: the stance knee straight,
# the rear knee to alpha at lift-off, the ZMP on gait.yaml's reference. The
# optimiser chooses what those leave free (the stance leg's roll, the swing's
# path, the rear knee's profile); docs/optimize.md says how close that is to
# `biped gait`'s own motion.
speed: 0.142857142857143     # m/s: 0.2 m / 1.4 s
step_length: 0.20
sole_length: 0.20
cop_margin: 0.04             # m: the reference keeps 5 cm inside the sole (single_support_travel 0.10)
swing_clearance: 0.01             # m over the middle half of single support (the scripted sole: 1.7 cm at its edges, 4 cm in the middle)
clearance_window: 0.5
friction: 0.7
normal_force_min: 10
torque_limit: {d1L: 400, th2L: 150, th3: 150, d1R: 400, th2R: 150}
rate_limit: {d1L: 2, th2L: 10, th3: 10, d1R: 2, th2R: 10}
nodes: 80                    # 40 let the rear sole wander 2.4 mm off the floor in double support (0.015 mm with 80)
objective: torque_squared
double_support_fraction: 0.2
paper_constraints: true
alpha_deg: 14
zmp_reference: {shape: [smooth], single_support_travel: 0.10}
