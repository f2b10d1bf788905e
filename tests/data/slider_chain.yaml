# A robot that is not the paper's, for the physics checks of `bipedgen verify`
# (tests/test_physics_check.cpp): a cart (a point mass) sliding on the ground
# and carrying a planar three-link chain whose middle link telescopes (its
# extension a length coordinate); the first link is mounted at a fixed tilt.
# Angles as in every model file: absolute, from the vertical, positive towards +x.
name: slider_chain
gravity: g

parameters:
  mc:   {kind: mass,    doc: "cart, a point mass"}
  m1:   {kind: mass}
  m2:   {kind: mass,    doc: "the telescoping link's sliding part"}
  m3:   {kind: mass}
  I1:   {kind: inertia}
  I2:   {kind: inertia}
  I3:   {kind: inertia}
  l1:   {kind: length}
  l2:   {kind: length,  doc: "the telescoping link at zero extension"}
  b1:   {kind: length}
  b2:   {kind: length}
  b3:   {kind: length}
  tilt: {kind: angle,   doc: "constant offset of the first link's mount"}
  g:    {kind: acceleration}

coordinates:
  x:   {kind: length, doc: "cart travel"}
  a1:  {kind: angle}
  a2:  {kind: angle}
  ext: {kind: length, doc: "extension of the middle link"}
  a3:  {kind: angle}

points:
  cart:  {at: [x, 0]}
  elbow: {from: cart, length: l1, angle: tilt + a1}
  wrist: {from: elbow, length: l2 + ext, angle: a2}

bodies:
  cartmass: {mass: mc, com: {point: cart}}
  link1: {mass: m1, inertia: I1, com: {from: cart, length: b1, angle: tilt + a1}, angle: tilt + a1}
  link2: {mass: m2, inertia: I2, com: {from: elbow, length: b2 + ext, angle: a2}, angle: a2}
  link3: {mass: m3, inertia: I3, com: {from: wrist, length: b3, angle: a3}, angle: a3}

models:
  chain:
    doc: "the whole robot on its cart"
    coordinates: [x, a1, a2, ext, a3]
    bodies: [cartmass, link1, link2, link3]
  arm:
    doc: "the outer two links, the elbow held fixed"
    coordinates: [a2, ext, a3]
    bodies: [link2, link3]
    origin: elbow
