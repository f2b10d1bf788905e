# The compass gait of Goswami, Thuilot and Espiau (1998), generator/models/compass_gait.yaml:
# their robot's numbers (biped passive's bundled robot). SI units.
m: 5.0       # each leg, a point mass at a from its foot
mh: 10.0     # the hip
a: 0.5       # foot to the leg's mass
b: 0.5       # the leg's mass to the hip
g: 9.81
