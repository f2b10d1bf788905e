# The simplest walking model of Garcia, Chatterjee, Ruina and Coleman (1998) as a compass gait
# (generator/models/compass_gait.yaml): the hip mass mh much larger than the feet's m (m/mh = 1e-4,
# their limit is m/mh -> 0), the leg's mass at its foot (a = 1e-6 m, the parameter file's smallest
# length, for their a = 0), legs of length a + b = 1 m and g = 1: their scaled units (time in
# sqrt(l/g)). tests/test_passive.cpp.
m: 1.0e-4
mh: 1.0
a: 1.0e-6
b: 0.999999
g: 1.0
