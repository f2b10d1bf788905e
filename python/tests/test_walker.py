"""bipedgen.optimize(robot="rabbit"), a robot of the generic core, against `biped optimize --robot rabbit`:
the same cost to 1e-9 and the same gait.csv columns; a problem given as a dict; the CLI's messages."""
import csv
import json
import subprocess

import numpy as np
import pytest
import yaml

import bipedgen


@pytest.fixture(scope="module")
def cli_rabbit(biped_exe, tmp_path_factory):
    out = tmp_path_factory.mktemp("cli") / "rabbit"
    subprocess.run([biped_exe, "optimize", "--robot", "rabbit", "--out", str(out)], check=True, capture_output=True)
    return out


def test_rabbit_from_python_is_the_cli_step(cli_rabbit):
    step, summary = bipedgen.optimize(robot="rabbit")
    cli = json.loads((cli_rabbit / "summary.json").read_text())
    assert list(summary) == list(cli)
    assert abs(summary["cost"] - cli["cost"]) <= 1e-9 * abs(cli["cost"])
    assert summary["iterations"] == cli["iterations"]
    with open(cli_rabbit / "gait.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert list(step) == list(rows[0])
    for name, values in step.items():
        assert values.shape == (len(rows),), name
        np.testing.assert_allclose(values, [float(r[name]) for r in rows], rtol=1e-12, atol=1e-12, err_msg=name)


def test_rabbit_problem_as_a_dict():
    with open(bipedgen.bundled_problem.replace("optimize.yaml", "rabbit_walk.yaml")) as f:
        problem = yaml.safe_load(f)
    problem["speed"] = 0.6
    _, summary = bipedgen.optimize(problem=problem, robot="rabbit")
    assert summary["speed"] == 0.6
    assert summary["problem"] == "problem file dict"
    assert summary["step_period"] == pytest.approx(problem["step_length"] / 0.6)


def test_rabbit_bad_input_is_the_cli_message():
    with open(bipedgen.bundled_problem.replace("optimize.yaml", "rabbit_walk.yaml")) as f:
        problem = yaml.safe_load(f)
    problem["start_pose"]["ankle"] = 0.1
    with pytest.raises(bipedgen.InputError, match="start_pose.ankle"):
        bipedgen.optimize(problem=problem, robot="rabbit")
    with pytest.raises(bipedgen.InputError, match="gait, from_scripted and start are the paper robot's"):
        bipedgen.optimize(robot="rabbit", from_scripted=True)
