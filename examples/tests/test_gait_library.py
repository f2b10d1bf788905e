"""examples/gait_library.py on a 2-worker LocalCluster over a 2 x 2 grid: the table in grid order, each
row what bipedgen.optimize gives for that point from the same start (the cold guess, or the chain's last
step), a point with no feasible step a row with the optimizer's reason, infeasible cells crossed out in
the figure."""
import csv
import pathlib
import subprocess
import sys

import numpy as np
import pytest
import yaml
from PIL import Image

import bipedgen

SCRIPT = pathlib.Path(__file__).parents[1] / "gait_library.py"
sys.path.insert(0, str(SCRIPT.parent))
import gait_library  # noqa: E402

PROBLEM = yaml.safe_load(open(bipedgen.bundled_problem))


@pytest.fixture(scope="module")
def library(tmp_path_factory):
    out = tmp_path_factory.mktemp("library")
    run = subprocess.run([sys.executable, str(SCRIPT), "--out", str(out), "--workers", "2", "--speeds", "2.5,0.7",
                          "--step-lengths", "0.2,0.4"], capture_output=True, text=True, check=True, timeout=200)
    with open(out / "gait_library.csv") as f:
        rows = list(csv.DictReader(f))
    return out, run, rows


def test_the_table_has_one_row_a_point_in_grid_order(library):
    _, run, rows = library
    assert [(r["step_length"], r["speed"]) for r in rows] == [("0.2", "0.7"), ("0.2", "2.5"), ("0.4", "0.7"), ("0.4", "2.5")]
    assert "4 points on 2 workers" in run.stderr and "100% Completed" in run.stderr
    assert "4 points, 3 feasible, on 2 workers" in run.stdout


def test_each_row_is_the_optimizers_step_from_the_same_start(library):
    _, _, rows = library
    first, first_summary = bipedgen.optimize(problem=dict(PROBLEM, speed=0.7, step_length=0.4))
    assert rows[2]["start"] == "cold"
    assert float(rows[2]["cost"]) == pytest.approx(first_summary["cost"], rel=1e-9)
    _, warm = bipedgen.optimize(problem=dict(PROBLEM, speed=2.5, step_length=0.4), start=first)
    assert rows[3]["start"] == "warm"
    assert float(rows[3]["cost"]) == pytest.approx(warm["cost"], rel=1e-9)
    assert int(rows[3]["iterations"]) == warm["iterations"]


def test_a_point_with_no_feasible_step_is_a_row_with_the_reason(library):
    _, _, rows = library
    assert rows[1]["feasible"] == "False" and rows[1]["cost"] == ""
    assert "no feasible step found" in rows[1]["problem"]
    assert rows[1]["start"] == "cold"  # the warm start failed, then the cold guess


def test_a_scheduler_address_runs_it_on_that_cluster(tmp_path):
    from dask.distributed import LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        run = subprocess.run([sys.executable, str(SCRIPT), "--out", str(tmp_path), "--scheduler", cluster.scheduler_address,
                              "--speeds", "0.7", "--step-lengths", "0.4"], capture_output=True, text=True, check=True, timeout=120)
    assert "1 point on 1 worker" in run.stderr
    with open(tmp_path / "gait_library.csv") as f:
        (row,) = list(csv.DictReader(f))
    assert row["feasible"] == "True" and row["start"] == "cold"


def red_pixels(path):
    pixels = np.asarray(Image.open(path).convert("RGB")).astype(int)
    return int(np.sum((pixels[..., 0] > 200) & (pixels[..., 1] < 60) & (pixels[..., 2] < 60)))


def test_the_figure_crosses_out_the_infeasible_cells(library, tmp_path):
    out, _, rows = library
    assert red_pixels(out / "gait_library.png") > 50
    feasible = [dict(step_length=0.2, speed=0.7, feasible=True, cost=1.0), dict(step_length=0.2, speed=2.5, feasible=True, cost=2.0)]
    gait_library.plot_library(feasible, [0.7, 2.5], [0.2], "torque_squared", str(tmp_path / "all.png"))
    assert red_pixels(tmp_path / "all.png") == 0
