#!/usr/bin/env python3
"""Writes the MuJoCo replay tables of docs/mujoco.md (bandwidth x timestep,
model error, the largest push walked through) by running `biped simulate`.

    make replay-tables        (or: replay_tables.py BIPED ROBOT GAIT > tables.md)

Standard library only; every number comes from a run made here.
"""
import concurrent.futures
import json
import os
import re
import subprocess
import sys
import tempfile

BIPED, ROBOT, GAIT = sys.argv[1:4] if len(sys.argv) == 4 else sys.exit(__doc__)
WORK = tempfile.mkdtemp(prefix="replay_tables_")


def simulate(*options):
    """simulation_summary.json's planned_torso entry of one replay."""
    out = os.path.join(WORK, "run%d" % abs(hash(options)))
    result = subprocess.run([BIPED, "simulate", "--params", ROBOT, "--gait", GAIT, "--out", out, *map(str, options)],
                            capture_output=True, text=True, check=False)
    if result.returncode != 0:
        sys.exit("biped simulate %s failed: %s" % (" ".join(map(str, options)), result.stderr))
    return json.loads(result.stdout)["planned_torso"]


def parallel(jobs):
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        return list(pool.map(lambda args: simulate(*args), jobs))


def outcome(r):
    if r["fell"]:
        return "falls at %.2f s" % r["fell_at"]
    return "walks, %.1f mm, %+.1f mm" % (1e3 * r["cop_error_rms"], 1e3 * r["cop_margin_min"])


def bandwidth_table():
    bandwidths, timesteps = [10, 15, 30, 60], [0.00025, 0.0005, 0.001, 0.002]
    runs = parallel([("--bandwidth", w, "--timestep", h) for w in bandwidths for h in timesteps])
    lines = ["| bandwidth \\ timestep | " + " | ".join("%g ms" % (1e3 * h) for h in timesteps) + " |",
             "|---" * (len(timesteps) + 1) + "|"]
    for i, w in enumerate(bandwidths):
        cells = [outcome(runs[i * len(timesteps) + j]) for j in range(len(timesteps))]
        lines.append("| %d rad/s | %s |" % (w, " | ".join(cells)))
    return "## Bandwidth and timestep\n\n" + "\n".join(lines) + "\n"


def robot_text():
    with open(ROBOT) as f:
        return f.read()


def variant(name, scale):
    """A parameter file with some values scaled (or shifted, for keys in `scale` given as ('+', d))."""
    text = robot_text()
    for key, how in scale.items():
        def edit(m):
            value = float(m.group(2))
            return m.group(1) + repr(value + how[1] if isinstance(how, tuple) else value * how)
        text = re.sub(r"^(%s:\s*)([-0-9.eE]+)" % re.escape(key), edit, text, flags=re.M)
    path = os.path.join(WORK, name + ".yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


def model_error_table():
    legs = {k: 0.8 for k in ("m0", "m1", "m2", "I1", "I2")}
    cases = [("exact", {}), ("torso mass and inertia x 0.8", {"m3": 0.8, "I3": 0.8}), ("torso x 1.2", {"m3": 1.2, "I3": 1.2}),
             ("torso x 1.5", {"m3": 1.5, "I3": 1.5}), ("torso COM b3 - 3 cm", {"b3": ("+", -0.03)}),
             ("torso COM b3 + 5 cm", {"b3": ("+", 0.05)}), ("legs' masses and inertias x 0.8", legs),
             ("legs x 1.5", {k: 1.5 for k in legs}),
             ("every mass and inertia x 1.1", {k: 1.1 for k in ("m0", "m1", "m2", "m", "m3", "I1", "I2", "I3")})]
    jobs = []
    for i, (name, scale) in enumerate(cases):
        path = variant("variant%d" % i, scale)
        for controller in ("mujoco", "generated"):
            jobs.append(("--true-params", path, "--controller", controller))
    runs = parallel(jobs)
    lines = ["| MuJoCo's robot, against the known one | walks | COP - planned ZMP, RMS | largest tilt of a sole on the floor | largest slip |",
             "|---|---|---|---|---|"]
    for i, (name, _) in enumerate(cases):
        a, b = runs[2 * i], runs[2 * i + 1]
        both = lambda key, scale, unit: "%.1f / %.1f %s" % (scale * a[key], scale * b[key], unit)
        walked = "%d / %d steps" % (a["steps_completed"], b["steps_completed"])
        lines.append("| %s | %s | %s | %s | %s |" % (name, walked, both("cop_error_rms", 1e3, "mm"), both("sole_tilt_max", 1e3, "mrad"),
                                                    "%.2f / %.2f mm" % (1e3 * a["foot_slip_max"], 1e3 * b["foot_slip_max"])))
    return "## Model error (`--true-params`)\n\n(MuJoCo inverse dynamics / generated model)\n\n" + "\n".join(lines) + "\n"


def largest_push(at, sign, controller, high=100.0, steps=7):
    """Bisection on the force of a 0.1 s push at `at` that the walk survives (N)."""
    low = 0.0
    for _ in range(steps):
        mid = (low + high) / 2
        if simulate("--push", "%g,%g,0.1" % (at, sign * mid), "--controller", controller)["fell"]:
            high = mid
        else:
            low = mid
    return low


def push_table():
    rows = [("mid single support (t = 2.24 s)", 2.24), ("mid double support (t = 1.54 s)", 1.54)]
    jobs = [(at, sign, c) for _, at in rows for sign in (1, -1) for c in ("mujoco", "generated")]
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        forces = list(pool.map(lambda j: largest_push(*j), jobs))
    lines = ["| when | forward | backward |", "|---|---|---|"]
    for i, (name, _) in enumerate(rows):
        f = forces[4 * i:4 * i + 4]
        lines.append("| %s | %.0f / %.0f N | %.0f / %.0f N |" % (name, f[0], f[1], f[2], f[3]))
    return ("## Pushes (`--push`)\n\nThe largest 0.1 s push walked through (bisection to %.1f N; MuJoCo inverse dynamics / "
            "generated model)\n\n" % (100.0 / 2 ** 7)) + "\n".join(lines) + "\n"


print("# MuJoCo replay tables\n\nWritten by runtime/scripts/replay_tables.py (default robot and gait).\n")
for table in (bandwidth_table, model_error_table, push_table):
    print(table())
    sys.stdout.flush()
