#!/usr/bin/python3
"""Load the robot, plan its walk and plot the ZMP against the support polygon and the joint torques.

    PYTHONPATH=build/python /usr/bin/python3 examples/plot_walk.py --out walk.png [--params robot.yaml] [--gait gait.yaml]

Headless (matplotlib's Agg backend): writes one PNG and prints the smallest ZMP margin.
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import bipedgen  # noqa: E402


def plot_walk(walk, path):
    t = walk["time"]
    figure, (zmp, torque) = plt.subplots(2, 1, sharex=True, figsize=(9, 6.5), constrained_layout=True)
    zmp.fill_between(t, 100 * walk["support_back"], 100 * walk["support_front"], color="#d8f0d8", label="support polygon")
    zmp.plot(t, 100 * walk["zmp_reference"], "k--", lw=1, label="ZMP reference")
    zmp.plot(t, 100 * walk["x_zmp"], lw=2, label="ZMP (planned torso)")
    zmp.set_ylabel("x (cm)")
    zmp.set_title("ZMP and the support polygon")
    zmp.legend(loc="upper left")
    for joint in bipedgen.models.full_ss.coordinate_names:
        torque.plot(t, walk[f"tau_coupled_{joint}"], lw=1.2, label=joint)
    torque.set_xlabel("time (s)")
    torque.set_ylabel("N m (th), N (d)")
    torque.set_title("joint torques, full model (rear foot's share in double support)")
    torque.legend(loc="upper left", ncol=5)
    figure.savefig(path, dpi=110)
    plt.close(figure)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", required=True, help="the PNG to write")
    parser.add_argument("--params", help="parameter file (default: the bundled robot)")
    parser.add_argument("--gait", help="gait file (default: the bundled gait)")
    args = parser.parse_args()
    try:
        walk = bipedgen.plan_gait(args.params, args.gait)
    except ValueError as error:  # the runtime's message: file, key, problem
        print(f"plot_walk.py: {error}", file=sys.stderr)
        return 2
    plot_walk(walk, args.out)
    margin = min(min(z - b, f - z) for z, b, f in zip(walk["x_zmp"], walk["support_back"], walk["support_front"]))
    print(f"{len(walk['time'])} samples, {walk['step'].max() + 1:.0f} steps; smallest ZMP margin {1000 * margin:.1f} mm; wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
