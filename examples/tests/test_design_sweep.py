"""examples/design_sweep.py on a 2-worker LocalCluster over a small grid: the table, the figure, the
progress on stderr; every row is what the planner gives for that point on its own; a step out of
reach is a row with the planner's reason."""
import csv
import pathlib
import subprocess
import sys

import pytest
import yaml
from PIL import Image

import bipedgen

SCRIPT = pathlib.Path(__file__).parents[1] / "design_sweep.py"
sys.path.insert(0, str(SCRIPT.parent))
import design_sweep  # noqa: E402


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep")
    run = subprocess.run(
        [sys.executable, str(SCRIPT), "--out", str(out), "--workers", "2", "--torso-mass", "6,15", "--leg-scale", "1",
         "--sole-length", "0.2", "--step-length", "0.2,1.0"],
        capture_output=True, text=True, check=True, timeout=120,
    )
    with open(out / "sweep.csv") as f:
        rows = list(csv.DictReader(f))
    return out, run, rows


def test_the_table_has_one_row_a_point_in_grid_order(sweep):
    _, run, rows = sweep
    assert [(r["torso_mass"], r["step_length"]) for r in rows] == [("6.0", "0.2"), ("6.0", "1.0"), ("15.0", "0.2"), ("15.0", "1.0")]
    assert "4 points on 2 workers" in run.stderr and "100% Completed" in run.stderr
    assert "4 points, 2 feasible" in run.stdout


def test_each_row_is_the_planners_result_for_its_point(sweep):
    _, _, rows = sweep
    base_gait = yaml.safe_load(open(bipedgen.bundled_gait))
    robot = design_sweep.variant(dict(bipedgen.load_parameters().values), 15.0, 1.0)
    gait = dict(base_gait, step_length=0.2, sole_length=0.2, steps=2)
    gait["zmp_reference"] = dict(base_gait["zmp_reference"], single_support_travel=0.1)
    local = bipedgen.gait_summary(robot, gait)
    assert float(rows[2]["theta3_max"]) == local["torso"]["theta3_max"]
    assert float(rows[2]["zmp_margin_min"]) == local["zmp_margin_min"] > 0


def test_a_heavier_torso_swings_less(sweep):
    _, _, rows = sweep
    swing = {r["torso_mass"]: float(r["theta3_max"]) - float(r["theta3_min"]) for r in rows if r["feasible"] == "True"}
    assert swing["15.0"] < swing["6.0"]


def test_a_step_out_of_reach_is_a_row_with_the_reason(sweep):
    _, _, rows = sweep
    assert rows[1]["feasible"] == "False" and "out of reach" in rows[1]["problem"]


def test_the_figure_is_written(sweep):
    out, _, _ = sweep
    with Image.open(out / "sweep.png") as image:
        assert image.format == "PNG" and image.size[0] > 400
