#!/usr/bin/python3
"""A gait library on dask.distributed: the optimized step (bipedgen.optimize, IPOPT) at every speed x step
length of a grid.

    PYTHONPATH=build/python /usr/bin/python3 examples/gait_library.py --out library/            # a LocalCluster here
    ... examples/gait_library.py --scheduler tcp://10.0.0.5:8786 --out library/                 # a real cluster

The bundled problem (runtime/config/optimize.yaml, or --problem) at each point. One task a step length:
a chain through the speeds in increasing order, each solve warm-started from the last feasible step of
its chain (its path in the new time and its multipliers, as biped optimize --sweep does), or from the cold
guess when the chain has none or the warm start finds no step. A point with no feasible step is a row
with the optimizer's reason. Writes gait_library.csv (one row a point, in grid order) and
gait_library.png (the cost over speed and step length, infeasible points crossed out); progress on
stderr, a summary on stdout. On a real cluster every worker must import bipedgen (the same build).
"""
import argparse
import contextlib
import os
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402
from dask.distributed import progress  # noqa: E402

import bipedgen  # noqa: E402
from grid_runs import add_cluster_options, cluster_client, numbers, write_table  # noqa: E402

COLUMNS = ["step_length", "speed", "feasible", "cost", "cost_of_transport", "iterations", "solve_time_s", "wall_s", "start",
           "problem"]


def solve(problem, start):
    """One point: the summary and the step, or the optimizer's reason (InputError: no feasible step)."""
    try:
        step, summary = bipedgen.optimize(problem=problem, start=start)
        return step, summary, ""
    except bipedgen.InputError as error:
        return None, None, str(error)


def chain(step_length, speeds, base_problem):
    """One step length's points on a worker, through the speeds in order, each warm-started from the last
    feasible step of the chain (the cold guess if there is none, or if the warm start fails)."""
    rows, last = [], None
    for speed in sorted(speeds):
        problem = dict(base_problem, speed=speed, step_length=step_length)
        t0 = time.monotonic()
        step, summary, why = solve(problem, last) if last is not None else (None, None, "")
        start = "warm"
        if step is None:
            step, summary, why = solve(problem, None)
            start = "cold"
        row = dict(step_length=step_length, speed=speed, wall_s=time.monotonic() - t0, start=start)
        if step is None:
            rows.append(dict(row, feasible=False, problem=why))
            continue
        last = step
        rows.append(dict(row, feasible=True, cost=summary["cost"], cost_of_transport=summary["cost_of_transport"],
                         iterations=summary["iterations"], solve_time_s=summary["solve_time_s"], problem=""))
    return rows


def run_library(client, speeds, step_lengths, base_problem):
    problem = client.scatter(base_problem, broadcast=True)
    futures = client.map(chain, step_lengths, speeds=speeds, base_problem=problem, pure=False)
    with contextlib.redirect_stdout(sys.stderr):  # distributed's text progress bar, on stderr
        progress(futures)
    by_length = {rows[0]["step_length"]: rows for rows in client.gather(futures)}
    return [row for length in step_lengths for row in by_length[length]]  # grid order: step length, then speed


def plot_library(rows, speeds, step_lengths, objective, path):
    """The cost over the grid (a cell a point, colour on a log scale), infeasible cells crossed out."""
    cost = np.full((len(step_lengths), len(speeds)), np.nan)
    for r in rows:
        if r["feasible"]:
            cost[step_lengths.index(r["step_length"]), speeds.index(r["speed"])] = r["cost"]
    figure, ax = plt.subplots(figsize=(1.2 * len(speeds) + 3, 0.9 * len(step_lengths) + 2), constrained_layout=True)
    feasible = cost[np.isfinite(cost)]
    norm = matplotlib.colors.LogNorm(feasible.min(), feasible.max()) if feasible.size and feasible.min() > 0 else None
    image = ax.imshow(cost, origin="lower", aspect="auto", norm=norm, cmap="viridis")
    for i, length in enumerate(step_lengths):
        for j, speed in enumerate(speeds):
            if np.isfinite(cost[i, j]):
                ax.text(j, i, f"{cost[i, j]:.3g}", ha="center", va="center", color="white", fontsize=8)
            else:
                ax.plot(j, i, "x", color="red", markersize=14, markeredgewidth=2)
    ax.set_xticks(range(len(speeds)), [f"{v:g}" for v in speeds])
    ax.set_yticks(range(len(step_lengths)), [f"{s:g}" for s in step_lengths])
    ax.set_xlabel("speed (m/s)")
    ax.set_ylabel("step length (m)")
    ax.set_title("optimized step: cost (x: no feasible step)")
    figure.colorbar(image, ax=ax, label=f"cost ({objective})")
    figure.savefig(path + ".tmp.png", dpi=100)
    plt.close(figure)
    os.replace(path + ".tmp.png", path)


def counted(n, noun):
    return f"{n} {noun}{'' if n == 1 else 's'}"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_cluster_options(parser, "directory for gait_library.csv and gait_library.png")
    parser.add_argument("--problem", default=bipedgen.bundled_problem,
                        help="problem file (default: the bundled optimize.yaml)")
    parser.add_argument("--speeds", type=numbers, default=[0.3, 0.5, 0.7, 0.9, 1.1, 1.3], help="m/s, comma-separated")
    parser.add_argument("--step-lengths", type=numbers, default=[0.2, 0.3, 0.4, 0.5], help="m, comma-separated")
    args = parser.parse_args()
    with open(args.problem) as f:
        base_problem = yaml.safe_load(f)
    os.makedirs(args.out, exist_ok=True)
    with cluster_client(args) as client:  # processes: IPOPT solves one step at a time in a process
        workers = counted(len(client.scheduler_info()["workers"]), "worker")
        print(f"gait_library: {counted(len(args.speeds) * len(args.step_lengths), 'point')} on {workers}", file=sys.stderr)
        t0 = time.monotonic()
        rows = run_library(client, sorted(args.speeds), args.step_lengths, base_problem)
        wall = time.monotonic() - t0
    write_table(rows, COLUMNS, os.path.join(args.out, "gait_library.csv"))
    plot_library(rows, sorted(args.speeds), args.step_lengths, base_problem.get("objective", "torque_squared"),
                 os.path.join(args.out, "gait_library.png"))
    feasible = [r for r in rows if r["feasible"]]
    print(f"gait_library: {counted(len(rows), 'point')}, {len(feasible)} feasible, on {workers} in {wall:.2f} s wall "
          f"({wall / len(rows):.3f} s per gait; solving {sum(r['wall_s'] for r in rows):.2f} s in all)")


if __name__ == "__main__":
    main()
