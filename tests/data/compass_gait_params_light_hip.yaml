# A second compass gait (generator/models/compass_gait.yaml) for tests/passive_goswami.py: a lighter
# hip than Goswami et al.'s robot (mh/m = 1.5) and the legs' masses nearer the hip. SI units.
m: 4.0
mh: 6.0
a: 0.6
b: 0.4
g: 9.81
