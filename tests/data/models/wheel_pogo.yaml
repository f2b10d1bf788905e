# A robot of no paper, written from docs/model_file.md alone for the MJCF test: a wheel rolling
# on the ground (d = r theta), a telescoping leg on its axle, a body with a tail at a fixed tilt,
# and a toe held ground-level from the hip.
name: wheel_pogo
gravity: g
parameters:
  mw:   {kind: mass, doc: wheel}
  ml:   {kind: mass, doc: leg}
  mb:   {kind: mass, doc: body}
  mt:   {kind: mass, doc: "tail tip, a point mass"}
  mo:   {kind: mass, doc: "toe, a point mass"}
  Iw:   {kind: inertia}
  Il:   {kind: inertia}
  Ib:   {kind: inertia}
  r:    {kind: length, doc: wheel radius}
  L0:   {kind: length, doc: "leg length, axle to hip, at zero extension"}
  cl:   {kind: length, doc: "leg centre of mass from the axle, at zero extension"}
  cb:   {kind: length, doc: "body centre of mass from the hip"}
  lt:   {kind: length, doc: tail length}
  ox:   {kind: length, doc: "toe ahead of the hip"}
  tilt: {kind: angle, doc: "tail against the body"}
  g:    {kind: acceleration}
coordinates:
  s:   {kind: length, doc: "wheel travel"}
  phi: {kind: angle, doc: leg}
  e:   {kind: length, doc: "leg extension"}
  psi: {kind: angle, doc: body}
derived_angles:
  roll: s/r
points:
  axle:   {at: [s, r]}
  ground: {from: axle, offset: [0, -r]}
  hip:    {from: axle, length: L0 + e, angle: phi}
  tail:   {from: hip, length: -lt, angle: psi + tilt}
  toe:    {from: hip, offset: [ox, 0]}
bodies:
  wheel:    {mass: mw, inertia: Iw, com: {point: axle}, angle: roll}
  leg:      {mass: ml, inertia: Il, com: {from: axle, length: cl + e, angle: phi}, angle: phi}
  body:     {mass: mb, inertia: Ib, com: {from: hip, length: cb, angle: psi}, angle: psi}
  tailmass: {mass: mt, com: {point: tail}}
  toemass:  {mass: mo, com: {point: toe}}
models:
  whole: {coordinates: [s, phi, e, psi], bodies: [wheel, leg, body, tailmass, toemass]}
  upper: {coordinates: [psi], bodies: [body, tailmass], origin: hip}
contacts:
  wheel: {point: ground, rolling: {radius: r, coordinate: s, length: 0.05}}
  toe:   {point: toe, shape: point}
actuated: [phi, e, psi]
limits:
  extension: "e <= L0 - cl"
parameter_constraints:
  cl: {holds: "cl <= L0", doc: "the leg's centre of mass lies on the leg"}
