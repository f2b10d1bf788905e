# Default gait for the default robot (robot.yaml). The paper gives no numbers
# but alpha; these make a slow walk: 0.20 m steps of 1.4 s (0.14 m/s), a
# fifth of each step in double support, 4 cm of swing clearance, 20 cm soles.
# (The paper's gait comes to rest at every touch-down, see docs/walk.md: slow
# and short steps keep the torso motion moderate, within about +-20 deg.)
step_length: 0.20
step_period: 1.4
double_support_fraction: 0.2
alpha_deg: 14            # rear knee flexion at the end of double support (the paper's value)
swing_clearance: 0.04
sole_length: 0.20
sample_period: 0.001
steps: 4
zmp_reference:
  shape: smooth          # rear sole to front sole in double support: smooth (quintic) or linear
  single_support_travel: 0.10   # the ZMP rolls 10 cm forward, heel to toe, inside the stance sole
? [step_length, 0.2]
: 1
