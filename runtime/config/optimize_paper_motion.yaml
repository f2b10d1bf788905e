# biped gait's own motion found again by the optimiser (`biped optimize --problem this`):
# optimize_paper.yaml's point and paper constraints, and the scripted gait's lower body
# held at the nodes (paper_lower_body: true; from the gait file, bundled or --gait), so
# the optimiser finds the torso the ZMP reference asks for and the split of double
# support's load. docs/optimize.md compares the result with `biped gait`'s.
speed: 0.142857142857143     # m/s: 0.2 m / 1.4 s
step_length: 0.20
sole_length: 0.20
cop_margin: 0.04
swing_clearance: 0.01
clearance_window: 0.5
friction: 0.7
normal_force_min: 10
torque_limit: {d1L: 400, th2L: 150, th3: 150, d1R: 400, th2R: 150}
rate_limit: {d1L: 2, th2L: 10, th3: 10, d1R: 2, th2R: 10}
nodes: 80
objective: torque_squared
double_support_fraction: 0.2
paper_constraints: true
paper_lower_body: true
alpha_deg: 14
zmp_reference: {shape: smooth, single_support_travel: 0.10}
