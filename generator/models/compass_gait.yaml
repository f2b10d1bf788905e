# The compass gait: the passive walker of A. Goswami, B. Thuilot and B. Espiau, "A study of the
# passive gait of a compass-like biped robot: symmetry and chaos", The International Journal of
# Robotics Research 17(12), 1282-1301, 1998. Two straight legs of length a + b hinged at the hip,
# each a point mass m at a from its foot (b from the hip), a point mass mh at the hip; point feet.
# Their robot: m = 5 kg, mh = 10 kg, a = b = 0.5 m (tests/data/compass_gait_params.yaml).
# Frame: origin at the stance foot, x forward, y up. Angles are absolute, from the vertical,
# positive towards +x, as every model of this project: a link of length l at angle phi from point
# p ends at p + l*(sin(phi), cos(phi)) (the paper measures its angles the other way round).
name: compass_gait
gravity: g

parameters:
  m:  {kind: mass,   doc: "each leg, a point mass at a from its foot"}
  mh: {kind: mass,   doc: "the hip, a point mass"}
  a:  {kind: length, doc: "foot to the leg's mass"}
  b:  {kind: length, doc: "the leg's mass to the hip"}
  g:  {kind: acceleration, doc: gravity}

coordinates:
  th_st: {kind: angle, doc: "stance leg, from the vertical"}
  th_sw: {kind: angle, doc: "swing leg, from the vertical"}

points:
  foot_st: {at: [0, 0]}                                      # the stance foot: the origin
  hip:     {from: foot_st, length: a + b, angle: th_st}
  foot_sw: {from: hip, length: -(a + b), angle: th_sw}       # the swing foot, below the hip

bodies:              # point masses: no inertia, no angle
  leg_st: {mass: m,  com: {from: foot_st, length: a, angle: th_st}}
  hipmass: {mass: mh, com: {point: hip}}
  leg_sw: {mass: m,  com: {from: hip, length: -b, angle: th_sw}}

models:
  single_support:
    doc: "the stance foot pinned to the ground: the swing phase"
    coordinates: [th_st, th_sw]
    bodies: [leg_st, hipmass, leg_sw]
  floating:
    doc: "single_support on a free base at the stance foot (base_x, base_y; no pitch: the stance leg's absolute angle turns the robot about its point foot), for impacts"
    base: foot_st
    base_pitch: false
    coordinates: [th_st, th_sw]
    bodies: [leg_st, hipmass, leg_sw]

# Walking roles (docs/model_file.md).
contacts:
  foot_st: {point: foot_st, shape: point}
  foot_sw: {point: foot_sw, shape: point}
legs:                # at heel strike the swing leg becomes the stance leg
  stance: foot_st
  swing: foot_sw
  swap: {th_st: th_sw, th_sw: th_st}
actuated: []         # passive: no motor (a hip motor would be [th_sw])
