# A planar chain of 20 links on a fixed base, absolute angles (4 parameters a link): the largest
# model the generator accepts (docs/model_file.md#size measures its derive + emit time with it).
name: chain20
gravity: g
parameters:
  m0: {kind: mass}
  I0: {kind: inertia}
  l0: {kind: length}
  c0: {kind: length}
  m1: {kind: mass}
  I1: {kind: inertia}
  l1: {kind: length}
  c1: {kind: length}
  m2: {kind: mass}
  I2: {kind: inertia}
  l2: {kind: length}
  c2: {kind: length}
  m3: {kind: mass}
  I3: {kind: inertia}
  l3: {kind: length}
  c3: {kind: length}
  m4: {kind: mass}
  I4: {kind: inertia}
  l4: {kind: length}
  c4: {kind: length}
  m5: {kind: mass}
  I5: {kind: inertia}
  l5: {kind: length}
  c5: {kind: length}
  m6: {kind: mass}
  I6: {kind: inertia}
  l6: {kind: length}
  c6: {kind: length}
  m7: {kind: mass}
  I7: {kind: inertia}
  l7: {kind: length}
  c7: {kind: length}
  m8: {kind: mass}
  I8: {kind: inertia}
  l8: {kind: length}
  c8: {kind: length}
  m9: {kind: mass}
  I9: {kind: inertia}
  l9: {kind: length}
  c9: {kind: length}
  m10: {kind: mass}
  I10: {kind: inertia}
  l10: {kind: length}
  c10: {kind: length}
  m11: {kind: mass}
  I11: {kind: inertia}
  l11: {kind: length}
  c11: {kind: length}
  m12: {kind: mass}
  I12: {kind: inertia}
  l12: {kind: length}
  c12: {kind: length}
  m13: {kind: mass}
  I13: {kind: inertia}
  l13: {kind: length}
  c13: {kind: length}
  m14: {kind: mass}
  I14: {kind: inertia}
  l14: {kind: length}
  c14: {kind: length}
  m15: {kind: mass}
  I15: {kind: inertia}
  l15: {kind: length}
  c15: {kind: length}
  m16: {kind: mass}
  I16: {kind: inertia}
  l16: {kind: length}
  c16: {kind: length}
  m17: {kind: mass}
  I17: {kind: inertia}
  l17: {kind: length}
  c17: {kind: length}
  m18: {kind: mass}
  I18: {kind: inertia}
  l18: {kind: length}
  c18: {kind: length}
  m19: {kind: mass}
  I19: {kind: inertia}
  l19: {kind: length}
  c19: {kind: length}
  g: {kind: acceleration}
coordinates:
  th0: {kind: angle}
  th1: {kind: angle}
  th2: {kind: angle}
  th3: {kind: angle}
  th4: {kind: angle}
  th5: {kind: angle}
  th6: {kind: angle}
  th7: {kind: angle}
  th8: {kind: angle}
  th9: {kind: angle}
  th10: {kind: angle}
  th11: {kind: angle}
  th12: {kind: angle}
  th13: {kind: angle}
  th14: {kind: angle}
  th15: {kind: angle}
  th16: {kind: angle}
  th17: {kind: angle}
  th18: {kind: angle}
  th19: {kind: angle}
points:
  p0: {at: [0, 0]}
  p1: {from: p0, length: l0, angle: th0}
  p2: {from: p1, length: l1, angle: th1}
  p3: {from: p2, length: l2, angle: th2}
  p4: {from: p3, length: l3, angle: th3}
  p5: {from: p4, length: l4, angle: th4}
  p6: {from: p5, length: l5, angle: th5}
  p7: {from: p6, length: l6, angle: th6}
  p8: {from: p7, length: l7, angle: th7}
  p9: {from: p8, length: l8, angle: th8}
  p10: {from: p9, length: l9, angle: th9}
  p11: {from: p10, length: l10, angle: th10}
  p12: {from: p11, length: l11, angle: th11}
  p13: {from: p12, length: l12, angle: th12}
  p14: {from: p13, length: l13, angle: th13}
  p15: {from: p14, length: l14, angle: th14}
  p16: {from: p15, length: l15, angle: th15}
  p17: {from: p16, length: l16, angle: th16}
  p18: {from: p17, length: l17, angle: th17}
  p19: {from: p18, length: l18, angle: th18}
  p20: {from: p19, length: l19, angle: th19}
bodies:
  link0: {mass: m0, inertia: I0, com: {from: p0, length: c0, angle: th0}, angle: th0}
  link1: {mass: m1, inertia: I1, com: {from: p1, length: c1, angle: th1}, angle: th1}
  link2: {mass: m2, inertia: I2, com: {from: p2, length: c2, angle: th2}, angle: th2}
  link3: {mass: m3, inertia: I3, com: {from: p3, length: c3, angle: th3}, angle: th3}
  link4: {mass: m4, inertia: I4, com: {from: p4, length: c4, angle: th4}, angle: th4}
  link5: {mass: m5, inertia: I5, com: {from: p5, length: c5, angle: th5}, angle: th5}
  link6: {mass: m6, inertia: I6, com: {from: p6, length: c6, angle: th6}, angle: th6}
  link7: {mass: m7, inertia: I7, com: {from: p7, length: c7, angle: th7}, angle: th7}
  link8: {mass: m8, inertia: I8, com: {from: p8, length: c8, angle: th8}, angle: th8}
  link9: {mass: m9, inertia: I9, com: {from: p9, length: c9, angle: th9}, angle: th9}
  link10: {mass: m10, inertia: I10, com: {from: p10, length: c10, angle: th10}, angle: th10}
  link11: {mass: m11, inertia: I11, com: {from: p11, length: c11, angle: th11}, angle: th11}
  link12: {mass: m12, inertia: I12, com: {from: p12, length: c12, angle: th12}, angle: th12}
  link13: {mass: m13, inertia: I13, com: {from: p13, length: c13, angle: th13}, angle: th13}
  link14: {mass: m14, inertia: I14, com: {from: p14, length: c14, angle: th14}, angle: th14}
  link15: {mass: m15, inertia: I15, com: {from: p15, length: c15, angle: th15}, angle: th15}
  link16: {mass: m16, inertia: I16, com: {from: p16, length: c16, angle: th16}, angle: th16}
  link17: {mass: m17, inertia: I17, com: {from: p17, length: c17, angle: th17}, angle: th17}
  link18: {mass: m18, inertia: I18, com: {from: p18, length: c18, angle: th18}, angle: th18}
  link19: {mass: m19, inertia: I19, com: {from: p19, length: c19, angle: th19}, angle: th19}
models:
  chain: {coordinates: [th0, th1, th2, th3, th4, th5, th6, th7, th8, th9, th10, th11, th12, th13, th14, th15, th16, th17, th18, th19], bodies: [link0, link1, link2, link3, link4, link5, link6, link7, link8, link9, link10, link11, link12, link13, link14, link15, link16, link17, link18, link19]}
