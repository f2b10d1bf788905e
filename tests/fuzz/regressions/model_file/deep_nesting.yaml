name: x
parameters: {m: {kind: mass}}
gravity: m
coordinates: {q: {kind: angle}}
points: {p: {at: [((((((((((((((m)))))))))))))), 0]}}
bodies: {b: {mass: m, com: {point: p}}}
models: {only: {coordinates: [q], bodies: [b]}}
