#!/usr/bin/python3
"""The SymPy peer of `make bench`: derives full_ss the way a SymPy user would.

The same kinematics as generator/models/paper_biped.yaml (points (2)-(7),
the seven bodies of full_ss, angles absolute from the vertical: a link of
length l at angle a from p ends at p + l (sin a, cos a)), then T and P, H as
the Hessian of T in q', the Coriolis vector c by the Christoffel symbols of H,
G = dP/dq, then `cse` and `ccode` of H, c, G. Run by Debian's /usr/bin/python3
(python3-sympy), in a fresh process per measurement.

Prints one JSON object on stdout: "seconds" and "cpu_seconds" (derive + cse
+ ccode, timed inside this process by time.perf_counter and
time.process_time, import and start-up excluded),
"operations" (sympy.count_ops of the cse output) and "code_chars". With
--check JSON ({"parameter": value, ..., "q": [5], "qd": [5]}) it also
evaluates H, c, G there (after the timer) and adds them, so the benchmark can
confirm that SymPy derived the same model as the generator.

With --chain N it derives an N-link planar chain instead (fixed base, absolute
angles th0..th(N-1), link i of length l_i with its COM at c_i along it, mass
m_i, inertia I_i: tests/data/models/chain20.yaml's kinematics, the model files
bench/bench_chain.cpp writes), the same pipeline and the same JSON.
"""
import json
import sys
import time

import sympy as sp

PARAMETERS = "m0 m1 m2 m m3 I1 I2 I3 b1 b2 b3 l1 l2 R beta g"
COORDINATES = "d1L th2L th3 d1R th2R"


def link(p, length, angle):
    """p + length (sin angle, cos angle)"""
    return sp.Matrix([p[0] + length * sp.sin(angle), p[1] + length * sp.cos(angle)])


def full_ss_bodies(s, q):
    """(mass, inertia, COM, absolute angle) of the bodies of full_ss, from the model file's points"""
    d1L, th2L, th3, d1R, th2R = q
    phiL = s["beta"] + d1L / s["R"]  # derived angle th1L = d1L/R, shank angle beta + th1L
    phiR = s["beta"] + d1R / s["R"]
    aL = sp.Matrix([d1L, s["R"]])
    kneeL = link(aL, s["l1"], phiL)
    hip = link(kneeL, s["l2"], th2L)
    kneeR = link(hip, -s["l2"], th2R)
    aR = link(kneeR, -s["l1"], phiR)
    soleR = aR + sp.Matrix([-d1R, -s["R"]])
    return [
        (s["m1"], s["I1"], link(aL, s["b1"], phiL), phiL),  # shankL
        (s["m2"], s["I2"], link(kneeL, s["b2"], th2L), th2L),  # thighL
        (s["m"], 0, hip, 0),  # hipmass
        (s["m3"], s["I3"], link(hip, s["b3"], th3), th3),  # torso
        (s["m2"], s["I2"], link(hip, -(s["l2"] - s["b2"]), th2R), th2R),  # thighR
        (s["m1"], s["I1"], link(kneeR, -(s["l1"] - s["b1"]), phiR), phiR),  # shankR
        (s["m0"], 0, soleR, 0),  # footR, does not rotate
    ]


def chain_bodies(s, q):
    """(mass, inertia, COM, absolute angle) of the links of an N-link chain: p0 = 0, p(i+1) = p(i) + l_i (sin th_i, cos th_i)"""
    p = sp.Matrix([0, 0])
    bodies = []
    for i, th in enumerate(q):
        bodies.append((s[f"m{i}"], s[f"I{i}"], link(p, s[f"c{i}"], th), th))
        p = link(p, s[f"l{i}"], th)
    return bodies


def derive(s, q, qd, bodies=full_ss_bodies):
    """H, c, G of full_ss (or of the model `bodies` gives) by Lagrange: T, P, H = Hessian of T in q', c from the Christoffel symbols, G = dP/dq"""
    T = 0
    P = 0
    for mass, inertia, com, angle in bodies(s, q):
        v = com.jacobian(q) * qd
        w = sp.Matrix([angle]).jacobian(q) * qd
        T += mass * (v[0] ** 2 + v[1] ** 2) / 2 + inertia * w[0] ** 2 / 2
        P += mass * s["g"] * com[1]
    T = sp.expand(T)
    n = len(q)
    H = sp.hessian(T, qd)
    dH = [H.diff(qk) for qk in q]
    c = sp.Matrix([
        sp.expand(sum((dH[k][i, j] - dH[i][j, k] / 2) * qd[j] * qd[k] for j in range(n) for k in range(n)))
        for i in range(n)
    ])
    G = sp.Matrix([sp.diff(P, qi) for qi in q])
    return H, c, G


def emit(H, c, G):
    """cse over H, c and G together, then C code for every temporary and output"""
    outputs = list(H) + list(c) + list(G)
    temporaries, reduced = sp.cse(outputs)
    lines = [f"const double {name} = {sp.ccode(value)};" for name, value in temporaries]
    lines += [f"out[{i}] = {sp.ccode(e)};" for i, e in enumerate(reduced)]
    operations = sum(sp.count_ops(value) for _, value in temporaries) + sum(sp.count_ops(e) for e in reduced)
    return "\n".join(lines), operations


def evaluate(s, q, qd, H, c, G, at):
    """H, c, G at the numbers of --check (parameters by name, q, qd)"""
    values = {s[name]: at[name] for name in PARAMETERS.split()}
    values.update(zip(q, at["q"]))
    values.update(zip(qd, at["qd"]))
    f = sp.lambdify(list(values), [list(H.T), list(c), list(G)], "math")  # H.T: column-major, as Eigen
    Hn, cn, Gn = f(*values.values())
    return {"H": [float(x) for x in Hn], "c": [float(x) for x in cn], "G": [float(x) for x in Gn]}


def main():
    at, links = None, 0
    if len(sys.argv) == 3 and sys.argv[1] == "--check":
        at = json.loads(sys.argv[2])
    elif len(sys.argv) == 3 and sys.argv[1] == "--chain" and sys.argv[2].isdigit() and int(sys.argv[2]) >= 1:
        links = int(sys.argv[2])
    elif len(sys.argv) != 1:
        print("usage: sympy_pipeline.py [--check JSON | --chain N]", file=sys.stderr)
        return 2
    start, start_cpu = time.perf_counter(), time.process_time()
    parameters, coordinates, bodies = PARAMETERS, COORDINATES, full_ss_bodies
    if links > 0:
        parameters = " ".join(f"m{i} I{i} l{i} c{i}" for i in range(links)) + " g"
        coordinates, bodies = " ".join(f"th{i}" for i in range(links)), chain_bodies
    s = {name: sp.Symbol(name, real=True) for name in parameters.split()}
    q = sp.Matrix(sp.symbols(coordinates, real=True))
    qd = sp.Matrix(sp.symbols(" ".join(n + "_dot" for n in coordinates.split()), real=True))
    H, c, G = derive(s, q, qd, bodies)
    code, operations = emit(H, c, G)
    result = {"seconds": time.perf_counter() - start, "cpu_seconds": time.process_time() - start_cpu, "operations": operations, "code_chars": len(code)}
    if at is not None:
        result.update(evaluate(s, q, qd, H, c, G, at))
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
