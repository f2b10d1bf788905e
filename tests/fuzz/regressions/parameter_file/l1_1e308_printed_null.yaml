# Default robot: the paper gives no numbers, so these are chosen to be
# plausible for a 1.5 m, 20.7 kg walker with a heavy torso (the paper's
# premise: the torso balances the robot). Inertias are about each COM
# (slender rods: m l^2 / 12). SI units, radians.
m0: 0.4      # foot, at the sole centre
m1: 1.2      # shank
m2: 2.0      # thigh
m: 1.5       # hip actuators, a point mass at the hip
m3: 12.0     # torso: heavy, as the paper asks
I1: 0.016
I2: 0.0294
I3: 0.36
b1: 0.22     # shank COM from the circle centre a
b2: 0.20     # thigh COM from the knee
b3: 0.30     # torso COM above the hip
l1: 1e308     # shank: circle centre a to knee
l2: 0.42     # thigh: knee to hip
R: 0.10      # rolling gear radius: d = R theta
beta: 0.0    # shank axis offset
g: 9.81
