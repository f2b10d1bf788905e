#!/usr/bin/python3
"""The compass gait's passive walk by an independent route, against `biped passive`.

The equations are the closed forms of A. Goswami, B. Thuilot and B. Espiau, "A study of the passive
gait of a compass-like biped robot: symmetry and chaos", IJRR 17(12), 1998, typed from the paper
(not from bipedgen's generated code):

    M(th) th'' + N(th, th') th' + g(th) = 0,   th = (th_ns, th_s)
    M = [[m b^2, -m l b cos(th_s - th_ns)], [-m l b cos(th_s - th_ns), (mh + m) l^2 + m a^2]]
    N = [[0, m l b sin(th_s - th_ns) th_s'], [-m l b sin(th_s - th_ns) th_ns', 0]]
    g = [m b sin(th_ns), -(mh l + m a + m l) sin(th_s)] * g0

with l = a + b, angles from the vertical, counter-clockwise positive, the robot walking downhill
towards +x on a slope phi; heel strike where th_ns + th_s + 2 phi = 0 (both feet on the slope; the
legs passing each other at mid-stance do not meet this: the paper's compass gait ignores the foot's
scuffing), and the impact

    Q+(alpha) th'+ = Q-(alpha) th'-,  th+ = (th_s-, th_ns-),  alpha = (th_ns - th_s) / 2 (half the legs' angle)
    Q- = [[-m a b, -m a b + (mh l^2 + 2 m a l) cos(2 alpha)], [0, -m a b]]
    Q+ = [[m b (b - l cos(2 alpha)), m l (l - b cos(2 alpha)) + m a^2 + mh l^2], [m b^2, -m b l cos(2 alpha)]]

(the angular momentum of the whole robot about the struck foot, and of the old stance leg about
the hip, conserved). Integrated by scipy's solve_ivp (DOP853) with its event location; the
period-one gait by scipy.optimize.fsolve on the stride map from just after heel strike, reduced to
(th_s, th_ns', th_s') (th_ns = -th_s - 2 phi there); the eigenvalues of its central-difference
Jacobian. bipedgen's angles are positive clockwise (towards +x): th_st = -th_s, th_sw = -th_ns.

Usage: passive_goswami.py BIPED_EXE WORK_DIR PARAMS.yaml:SLOPE_DEG[:GUESS_FILE] ...
Runs `biped passive` on each case and fails (exit 1) when the fixed point, the period, the step
length or the eigenvalues differ by more than 1e-6.
"""
import json
import os
import subprocess
import sys

import numpy as np
import yaml
from scipy.integrate import solve_ivp
from scipy.optimize import fsolve

TOL = 1e-6


class Compass:
    def __init__(self, params, slope_rad):
        self.m, self.mh, self.a, self.b, self.g0 = (float(params[k]) for k in ("m", "mh", "a", "b", "g"))
        self.l = self.a + self.b
        self.phi = slope_rad

    def rhs(self, _t, x):
        m, mh, a, b, l, g0 = self.m, self.mh, self.a, self.b, self.l, self.g0
        th_ns, th_s, w_ns, w_s = x
        cs, sn = np.cos(th_s - th_ns), np.sin(th_s - th_ns)
        M = np.array([[m * b * b, -m * l * b * cs], [-m * l * b * cs, (mh + m) * l * l + m * a * a]])
        N = np.array([[0.0, m * l * b * sn * w_s], [-m * l * b * sn * w_ns, 0.0]])
        G = np.array([m * b * np.sin(th_ns), -(mh * l + m * a + m * l) * np.sin(th_s)]) * g0
        acc = np.linalg.solve(M, -N @ np.array([w_ns, w_s]) - G)
        return [w_ns, w_s, acc[0], acc[1]]

    def impact(self, x):
        m, mh, a, b, l = self.m, self.mh, self.a, self.b, self.l
        th_ns, th_s, w_ns, w_s = x
        c2 = np.cos(th_ns - th_s)  # cos(2 alpha)
        Qm = np.array([[-m * a * b, -m * a * b + (mh * l * l + 2 * m * a * l) * c2], [0.0, -m * a * b]])
        Qp = np.array([[m * b * (b - l * c2), m * l * (l - b * c2) + m * a * a + mh * l * l], [m * b * b, -m * b * l * c2]])
        w_plus = np.linalg.solve(Qp, Qm @ np.array([w_ns, w_s]))
        return np.array([th_s, th_ns, w_plus[0], w_plus[1]])

    def full(self, z):  # z = (th_s, th_ns', th_s') just after heel strike
        return np.array([-z[0] - 2 * self.phi, z[0], z[1], z[2]])

    def step(self, z):
        """One step from z: (z after the next heel strike, the step's time, the state before the impact)."""
        t_min = 1e-3 * np.sqrt(self.l / self.g0)  # not the start itself, where the feet are on the slope too

        def strike(_t, x):  # both feet on the slope; accepted below only with the stance leg past the normal
            return x[0] + x[1] + 2 * self.phi

        strike.direction = -1

        def fall(_t, x):  # the hip down to the slope
            return np.pi / 2 - abs(x[1] + self.phi)

        fall.terminal = True
        t_max = 20 * np.sqrt(self.l / self.g0)
        sol = solve_ivp(self.rhs, (0, t_max), self.full(z), method="DOP853", rtol=1e-12, atol=1e-12, events=(strike, fall))
        for t, x in zip(sol.t_events[0], sol.y_events[0]):
            if t > t_min and x[1] + self.phi < 0:
                x_plus = self.impact(x)
                return np.array([x_plus[1], x_plus[2], x_plus[3]]), t, x
        raise RuntimeError("no heel strike")

    def stride(self, z):
        return self.step(z)[0]


def bipedgen_to_reduced(fp):
    """bipedgen's fixed point (clockwise angles, th_st, th_sw) as (th_s, th_ns', th_s')."""
    return np.array([-fp["th_st"], -fp["th_sw_dot"], -fp["th_st_dot"]])


def solve(model, z0):
    z, info, ier, msg = fsolve(lambda z: model.stride(z) - z, z0, xtol=1e-13, full_output=True)
    if ier != 1:
        raise RuntimeError("fsolve: " + msg)
    # central differences at h and h/2, Richardson-extrapolated (their h^2 error cancels): the
    # eigenvalues to about 1e-7, so the comparison below judges both routes' accuracy
    def central(h):
        D = np.zeros((3, 3))
        for j in range(3):
            e = np.zeros(3)
            e[j] = h
            D[:, j] = (model.stride(z + e) - model.stride(z - e)) / (2 * h)
        return D

    J = (4 * central(5e-5) - central(1e-4)) / 3
    return z, np.linalg.eigvals(J)


def check_case(biped, work, case):
    parts = case.split(":")
    params_file, slope_deg = parts[0], float(parts[1])
    out = os.path.join(work, f"{os.path.basename(params_file).split('.')[0]}_{slope_deg:g}")
    cmd = [biped, "passive", "--params", params_file, "--slope", f"{slope_deg:g}", "--out", out]
    if len(parts) > 2:
        cmd += ["--guess", parts[2]]
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode != 0:
        print(f"FAIL {case}: biped passive exited {run.returncode}: {run.stderr}")
        return False
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    with open(params_file) as f:
        params = yaml.safe_load(f)
    model = Compass(params, np.radians(slope_deg))
    # fsolve starts from biped's answer moved by a few per cent: it must find the same gait itself
    z0 = bipedgen_to_reduced(summary["fixed_point"]) * 1.03
    z, eig = solve(model, z0)
    _, period, x_minus = model.step(z)
    l = model.l
    step_length = 2 * l * np.sin((x_minus[0] - x_minus[1]) / 2)  # the feet's distance at heel strike
    ours = {"th_st": -z[0], "th_sw": z[0] + 2 * model.phi, "th_st_dot": -z[2], "th_sw_dot": -z[1]}
    errors = {}
    for key, value in ours.items():
        errors["fixed_point." + key] = abs(summary["fixed_point"][key] - value)
    errors["step_period"] = abs(summary["step_period"] - period)
    errors["step_length"] = abs(summary["step_length"] - step_length)
    theirs = sorted((complex(re, im) for re, im in summary["eigenvalues"]), key=lambda c: (-abs(c), c.real, c.imag))
    mine = sorted(eig, key=lambda c: (-abs(c), c.real, c.imag))
    if len(theirs) != len(mine):
        print(f"FAIL {case}: {len(theirs)} eigenvalues, expected {len(mine)}")
        return False
    # pair each eigenvalue with its nearest (a conjugate pair sorts either way round)
    left = list(mine)
    for i, c in enumerate(theirs):
        j = int(np.argmin([abs(c - d) for d in left]))
        errors[f"eigenvalue {i}"] = abs(c - left.pop(j))
    stable = bool(np.all(np.abs(eig) < 1))
    worst = max(errors, key=errors.get)
    print(f"{case}: fixed point (th_st, th_sw, th_st_dot, th_sw_dot) = "
          f"({ours['th_st']:.9f}, {ours['th_sw']:.9f}, {ours['th_st_dot']:.9f}, {ours['th_sw_dot']:.9f}), "
          f"period {period:.9f} s, step {step_length:.9f} m, eigenvalues {np.round(eig, 6)}, stable {stable}; "
          f"worst difference {errors[worst]:.2e} ({worst})")
    ok = errors[worst] <= TOL and stable == summary["stable"]
    if not ok:
        print(f"FAIL {case}: " + ", ".join(f"{k} {v:.2e}" for k, v in errors.items() if v > TOL) +
              (f"; stable {summary['stable']} vs {stable}" if stable != summary["stable"] else ""))
    return ok


def main(argv):
    if len(argv) < 4:
        print(__doc__)
        return 2
    biped, work = argv[1], argv[2]
    os.makedirs(work, exist_ok=True)
    results = [check_case(biped, work, case) for case in argv[3:]]
    return 0 if all(results) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
