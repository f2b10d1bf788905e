# The planar 5-DOF rolling-foot biped of Najafi, Bagheri and Farrokhi,
# "Motion Dynamics of a Bipedal Walking Robot By Means of a Passive Model".
# Frame: origin at the centre of the stance (left) sole, x forward, y up.
# Angles are absolute, from the vertical, positive towards +x: a link of
# length l at angle phi from point p ends at p + l*(sin(phi), cos(phi)).
name: paper_biped
gravity: g

parameters:          # the paper's symbols; kind decides validation (> 0 unless angle)
  m0:   {kind: mass,    doc: "foot (part 1), a point mass at the sole centre"}
  m1:   {kind: mass,    doc: shank}
  m2:   {kind: mass,    doc: thigh}
  m:    {kind: mass,    doc: "point mass at the hip A"}
  m3:   {kind: mass,    doc: torso}
  I1:   {kind: inertia, doc: "shank, about its centre of mass"}
  I2:   {kind: inertia, doc: "thigh, about its centre of mass"}
  I3:   {kind: inertia, doc: "torso, about its centre of mass"}
  b1:   {kind: length,  doc: "shank centre of mass, from the circle centre a"}
  b2:   {kind: length,  doc: "thigh centre of mass, from the knee"}
  b3:   {kind: length,  doc: "torso centre of mass, from the hip"}
  l1:   {kind: length,  doc: "shank, circle centre a to knee"}
  l2:   {kind: length,  doc: "thigh, knee to hip"}
  R:    {kind: length,  doc: "radius of the shank's rolling gear"}
  beta: {kind: angle,   doc: "constant offset of the shank axis"}
  g:    {kind: acceleration, doc: gravity}

coordinates:         # the paper's joint variables
  d1L:  {kind: length, doc: "stance (left) foot rack travel"}
  th2L: {kind: angle,  doc: "stance thigh"}
  th3:  {kind: angle,  doc: torso}
  d1R:  {kind: length, doc: "swing (right) foot rack travel"}
  th2R: {kind: angle,  doc: "swing thigh"}

derived_angles:      # rolling constraint (1): d = R theta
  th1L: d1L/R
  th1R: d1R/R

points:              # the chain from the stance foot, eqs. (2)-(7)
  aL:    {at: [d1L, R]}                                  # (2) centre a of the stance shank's circle
  kneeL: {from: aL, length: l1, angle: beta + th1L}      # (3)
  hip:   {from: kneeL, length: l2, angle: th2L}          # (4) the hip A
  kneeR: {from: hip, length: -l2, angle: th2R}           # (5)
  aR:    {from: kneeR, length: -l1, angle: beta + th1R}  # (6)
  soleR: {from: aR, offset: [-d1R, -R]}                  # (7) centre of the swing sole
  soleL: {at: [0, 0]}                                    # centre of the stance sole: the origin

bodies:              # mass, inertia about the COM, COM, absolute angle
  shankL: {mass: m1, inertia: I1, com: {from: aL, length: b1, angle: beta + th1L}, angle: beta + th1L}
  thighL: {mass: m2, inertia: I2, com: {from: kneeL, length: b2, angle: th2L}, angle: th2L}
  hipmass: {mass: m, com: {point: hip}}
  torso:  {mass: m3, inertia: I3, com: {from: hip, length: b3, angle: th3}, angle: th3}
  thighR: {mass: m2, inertia: I2, com: {from: hip, length: -(l2 - b2), angle: th2R}, angle: th2R}
  shankR: {mass: m1, inertia: I1, com: {from: kneeR, length: -(l1 - b1), angle: beta + th1R}, angle: beta + th1R}
  footR:  {mass: m0, com: {point: soleR}}                # the foot does not rotate (3)
  footL:  {mass: m0, com: {point: soleL}}                # the stance foot: it moves on a free base only

models:              # views of the one description above
  stance_torso:
    doc: "3.1.1: stance leg and torso, swing leg neglected"
    coordinates: [d1L, th2L, th3]
    bodies: [shankL, thighL, hipmass, torso]
  swing:
    doc: "3.1.2: swing leg hanging from a fixed hip"
    coordinates: [d1R, th2R]
    bodies: [thighR, shankR, footR]
    origin: hip
  full_ss:
    doc: "single support without the paper's decoupling; soleR on the ground is the double-support constraint (7)"
    coordinates: [d1L, th2L, th3, d1R, th2R]
    bodies: [shankL, thighL, hipmass, torso, thighR, shankR, footR]
    constraints: [soleR]
    balance: th3             # the torso balances the ZMP (section 4): emit the ZMP split on it
  floating:
    doc: "full_ss on a free base at the stance sole (base_x, base_y, base_pitch): the whole robot in flight, for simulation and impacts; the swing sole stays parallel to the stance sole"
    base: soleL
    coordinates: [d1L, th2L, th3, d1R, th2R]
    bodies: [footL, shankL, thighL, hipmass, torso, thighR, shankR, footR]

# Walking roles (docs/model_file.md): what a simulator and the runtime need beyond the dynamics.
contacts:            # the soles roll on their racks (d = R theta); 0.20 m soles, as runtime/config/gait.yaml
  soleL: {point: soleL, rolling: {radius: R, coordinate: d1L, length: 0.2}}
  soleR: {point: soleR, rolling: {radius: R, coordinate: d1R, length: 0.2}}
legs:                # at touch-down the swing leg becomes the stance leg
  stance: soleL
  swing: soleR
  swap: {d1L: d1R, th2L: th2R, th3: th3, d1R: d1L, th2R: th2L}
actuated: [d1L, th2L, th3, d1R, th2R]
limits:              # the knees bend one way only: shank axis at or ahead of the thigh
  knee_flexion_L: {holds: "beta + th1L - th2L >= 0", doc: stance knee}
  knee_flexion_R: {holds: "beta + th1R - th2R >= 0", doc: swing knee}
parameter_constraints:   # a parameter file must satisfy these
  b1: {holds: "b1 <= l1", doc: "the shank's centre of mass lies on the shank"}
  b2: {holds: "b2 <= l2", doc: "the thigh's centre of mass lies on the thigh"}
