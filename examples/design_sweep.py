#!/usr/bin/python3
"""A design sweep on dask.distributed: plan the walk of every robot variant x gait setting of a grid.

    PYTHONPATH=build/python /usr/bin/python3 examples/design_sweep.py --out sweep/            # a LocalCluster here
    ... examples/design_sweep.py --scheduler tcp://10.0.0.5:8786 --out sweep/                 # a real cluster

The variants scale the bundled robot: the torso's mass (m3), the legs' length (l1, l2 and the centres
of mass b1, b2 by one factor, the inertias by its square, as for slender rods) and the soles' length;
the gait settings vary the step length and period. Each point is one task (bipedgen.gait_summary: the
runtime's planner); a point the robot cannot walk is a row with its reason (the planner's message).
Writes sweep.csv (one row a point, in grid order) and sweep.png (the torso's swing over the grid);
progress on stderr. On a real cluster every worker must import bipedgen (the same build, PYTHONPATH).
"""
import argparse
import contextlib
import itertools
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402
from dask.distributed import progress  # noqa: E402

import bipedgen  # noqa: E402
from grid_runs import add_cluster_options, cluster_client, numbers, write_table  # noqa: E402

COLUMNS = ["torso_mass", "leg_scale", "sole_length", "step_length", "step_period", "feasible", "zmp_margin_min",
           "theta3_min", "theta3_max", "knee_flexion_min", "swing_clearance_min", "problem"]


def variant(base, torso_mass, leg_scale):
    """The bundled robot with a torso of torso_mass (kg) and legs scaled by leg_scale."""
    p = dict(base, m3=torso_mass)
    for length in ("l1", "l2", "b1", "b2", "R"):
        p[length] = base[length] * leg_scale
    for inertia in ("I1", "I2"):
        p[inertia] = base[inertia] * leg_scale**2
    return p


def evaluate(point, base_robot, base_gait, steps):
    """One grid point on a worker: plan the walk, keep the numbers a designer compares."""
    torso_mass, leg_scale, sole_length, step_length, step_period = point
    gait = dict(base_gait, sole_length=sole_length, step_length=step_length, step_period=step_period, steps=steps)
    gait["zmp_reference"] = dict(base_gait["zmp_reference"], single_support_travel=sole_length / 2)
    row = dict(zip(COLUMNS[:5], point))
    try:
        s = bipedgen.gait_summary(variant(base_robot, torso_mass, leg_scale), gait)
    except ValueError as error:  # a gait the robot cannot walk: the planner says why
        return dict(row, feasible=False, problem=str(error))
    return dict(row, feasible=s["zmp_margin_min"] > 0, zmp_margin_min=s["zmp_margin_min"], theta3_min=s["torso"]["theta3_min"],
                theta3_max=s["torso"]["theta3_max"], knee_flexion_min=s["knee_flexion_min"],
                swing_clearance_min=s["swing_clearance_min"], problem="")


def run_sweep(client, grid, steps):
    base_robot = dict(bipedgen.load_parameters().values)
    with open(bipedgen.bundled_gait) as f:
        base_gait = yaml.safe_load(f)
    robot, gait = client.scatter(base_robot, broadcast=True), client.scatter(base_gait, broadcast=True)
    futures = client.map(evaluate, grid, base_robot=robot, base_gait=gait, steps=steps, pure=False)
    with contextlib.redirect_stdout(sys.stderr):  # distributed's text progress bar, on stderr
        progress(futures)
    print(f"design_sweep: {len(grid)} points done", file=sys.stderr)
    return client.gather(futures)


def plot_sweep(rows, path):
    """The torso's swing (the ZMP's price) against torso mass: a line per leg scale, a panel per sole length,
    for the first gait setting; infeasible points are left out."""
    soles = sorted({r["sole_length"] for r in rows})
    first_gait = (rows[0]["step_length"], rows[0]["step_period"])
    figure, axes = plt.subplots(1, len(soles), figsize=(4.5 * len(soles), 3.8), squeeze=False, sharey=True, constrained_layout=True)
    for ax, sole in zip(axes[0], soles):
        for scale in sorted({r["leg_scale"] for r in rows}):
            line = [r for r in rows if r["sole_length"] == sole and r["leg_scale"] == scale and r["feasible"]
                    and (r["step_length"], r["step_period"]) == first_gait]
            swing = [math.degrees(r["theta3_max"] - r["theta3_min"]) for r in line]
            ax.plot([r["torso_mass"] for r in line], swing, "o-", label=f"legs x {scale:g}")
        ax.set_title(f"sole {100 * sole:g} cm, step {100 * first_gait[0]:g} cm / {first_gait[1]:g} s")
        ax.set_xlabel("torso mass (kg)")
    axes[0][0].set_ylabel("torso swing, max - min (deg)")
    axes[0][0].legend()
    figure.savefig(path + ".tmp.png", dpi=100)
    plt.close(figure)
    os.replace(path + ".tmp.png", path)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_cluster_options(parser, "directory for sweep.csv and sweep.png")
    parser.add_argument("--torso-mass", type=numbers, default=[6.0, 9.0, 12.0, 15.0], help="kg, comma-separated")
    parser.add_argument("--leg-scale", type=numbers, default=[0.9, 1.0, 1.1], help="factors on the legs' lengths")
    parser.add_argument("--sole-length", type=numbers, default=[0.16, 0.20], help="m")
    parser.add_argument("--step-length", type=numbers, default=[0.20], help="m")
    parser.add_argument("--step-period", type=numbers, default=[1.4], help="s")
    parser.add_argument("--steps", type=int, default=2, help="steps planned per point")
    args = parser.parse_args()
    grid = list(itertools.product(args.torso_mass, args.leg_scale, args.sole_length, args.step_length, args.step_period))
    os.makedirs(args.out, exist_ok=True)
    with cluster_client(args) as client:
        print(f"design_sweep: {len(grid)} points on {len(client.scheduler_info()['workers'])} workers ({client.scheduler.address})",
              file=sys.stderr)
        rows = run_sweep(client, grid, args.steps)
    write_table(rows, COLUMNS, os.path.join(args.out, "sweep.csv"))
    plot_sweep(rows, os.path.join(args.out, "sweep.png"))
    feasible = sum(1 for r in rows if r["feasible"])
    print(f"{len(rows)} points, {feasible} feasible; wrote {args.out}/sweep.csv and sweep.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
