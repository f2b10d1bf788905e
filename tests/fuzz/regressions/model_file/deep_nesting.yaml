name: x
parameters: {m: {kind: mass}}
gravity: m
coordinates: {q: {kind: angle}}
points: {p: {from: origin, length: ((((((((((((((m)))))))))))))), angle: q}}
bodies: {b: {mass: m, com: {point: p}}}
models: {only: {coordinates: [q], bodies: [b]}}
